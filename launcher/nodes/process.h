// What every process of an emulation run shares besides the wire: the
// command-line options, the participant on the project's configuration
// (secured or not), the parent watch, the faults a process acts on itself,
// and how a main ends on an exception.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <stdexcept>
#include <string>

#include "launcher/dds/dds.h"
#include "launcher/sim/scenario.h"

namespace antsar::emu {

enum class Clock { Lockstep, Free };

// Options every emulation process takes.
struct ProcessOptions {
  std::string scenario_file;
  int domain = 0;
  uint64_t run = 0;
  int dds_loss = 0;            // permille, Cyclone's XmitLossiness
  Clock clock = Clock::Lockstep;
  int tick_ms = 100;           // free-run period
  int timeout_ms = 5000;       // lockstep: how long to wait for a missing move / message
  int startup_ms = 120000;     // how long to wait for everyone at start-up
  int parent_pid = 0;          // exit when this process is gone (0: not watched)
  int processes = 1;           // agent processes in the run (to wait for their endpoints)
  int heartbeat_ms = 0;        // Cyclone heartbeat interval (0: the shipped config's; under loss see participant_options)
  int spdp_ms = 0;             // Cyclone SPDP interval (0: the shipped config's 5 s, 1 s under loss)
  int dds_copies = 0;          // copies of each lockstep sample (0: auto_copies(dds_loss))
  // Star: the world and the relay are discovery hubs, agent processes
  // discover only them (dds::Discovery::Star); multicast: everyone everyone.
  dds::Discovery discovery = dds::Discovery::Star;
  // The one network interface of the run's DDS (loopback unless a run
  // spans hosts), and star: where the hubs are asked (comma-separated, e.g.
  // the world's and the relay's hosts; empty: the interface's own address).
  std::string interface_name = "lo";
  std::string hub_address;
  std::string ready_file;      // written once the process's participant exists
  // DDS Security: the folder antsar certs wrote (empty: off). Each process
  // takes its own identity's files from it (launcher/security/policy.h).
  std::string secure_dir;

  void add_to(CLI::App& app);
  // Lockstep: how long to wait for a tick's orders, or for what precedes
  // them (the agents' reports), when a message is missing: the exchange
  // before them may itself wait timeout_ms.
  int orders_wait_ms() const { return std::max(timeout_ms * 4, 20000); }
  // How long the relay waits for the world's next tick before it gives up.
  int silence_after_tick_ms() const { return std::max(timeout_ms * 4, 30000); }
  // How long the world waits, at a restart's tick, for a restarted agent's
  // new process to be ready: within --startup-ms, and well within the
  // relay's patience (the world sends no tick meanwhile).
  int restart_wait_ms() const { return std::min(startup_ms, silence_after_tick_ms() / 2); }
  // How many times each lockstep sample goes out (dds::CopiedWriter): the
  // main one and copies - 1 best-effort copies.
  int copies() const { return dds_copies > 0 ? dds_copies : auto_copies(dds_loss); }
  // Without loss 1; under loss the fewest copies, at least 2, that all
  // lose a sample at most 1% of the time (loss^copies <= 0.01), at most
  // kMaxAutoCopies: 2 up to 100 per mille, 3 to 215, 4 to 316. Measured
  // with best-effort moves and batches (asks_repair), 20 agents, 3 runs
  // each, medians, ticks/s: 10 per mille 82 with one copy, 414 with two;
  // 50: 27 and 340; 100: 17.6 with one, 329 with two, 267 with three (10
  // agents 26, 685, 636); 300: 76.5 with two, 217 with three, 244 with
  // four. (One copy is the reliable stream alone, whose every lost sample
  // waits for a heartbeat, 5 ms at the hubs under loss.)
  static constexpr int kMaxAutoCopies = 6;
  static int auto_copies(int permille);
  // Lockstep with copies: the world asks for what it waits for
  // (dds::Resend), and the agents' moves and batches, which it asks for,
  // go best-effort: the asks their only repair (no heartbeats, ACKNACKs or
  // retransmissions of samples a copy brought already). Measured, 20
  // agents at 300 per mille, 3-5 runs each with the quiet resend: reliable
  // 125-152 ticks/s, best-effort 233-244.
  bool asks_repair() const { return clock == Clock::Lockstep && copies() > 1; }
  // The QoS of a stream the world asks for: best-effort if asks_repair().
  dds::Qos asked_for(dds::Qos q) const {
    if (asks_repair()) q.best_effort();
    return q;
  }
  Scenario scenario() const;   // loads scenario_file (throws ScenarioError)
};

// Exits the process (code 3) if the parent died; also sets PDEATHSIG.
void watch_parent(int parent_pid);

// The roles of a run's processes in discovery: with star discovery the
// world and the relay are the hubs (participant indexes 0 and 1), which
// must be up, in that order, before the agent processes start.
enum class Role { World, Relay, Agent };

// The scenario's faults that are this process's to act on, at the end of
// tick `tick` (after its orders; discovered_now / closed_now: they said
// so): SIGKILLs itself for a kill of its role (or, an agent process, of
// one of its agents), or stops itself for a pause (a helper process sends
// SIGCONT when the pause is over). Each is logged first, naming `program`.
// first, count: the agents an agent process hosts (the world and the
// relay host none).
void act_on_faults(const Scenario& s, Role role, int first, int count, int64_t tick, bool discovered_now,
                   bool closed_now, const char* program);


// The configuration of one process's participant (role: hub index,
// heartbeat and SPDP timing under loss), without its peers' address and
// security files (make_participant adds them).
dds::ConfigOptions participant_options(const ProcessOptions& o, Role role);

// The participant of one process, on the project's loopback-only config;
// then writes o.ready_file (if named), so a launcher can start what needs it.
// With o.secure_dir: secured with the identity of the role (an agent
// process: that of its first id), whose files are checked first; throws
// Refused naming the file and the reason if they are bad or Cyclone
// refuses them.
dds::Participant make_participant(const ProcessOptions& o, Role role, int first_id = 0);

// A secured process refused to start (bad or missing certificate, key or
// document): it exits with kRefusedExit before it takes part in the run.
class Refused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The world's start-up deadline passed with processes missing: exits with
// kNotAllReadyExit (the launcher reports a run that never started).
class NotAllReady : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// A process main's last word on an exception: prints "<program>: error:
// <what>" (or "refused:") to stderr and returns the exit code (2, or
// kRefusedExit for Refused, kNotAllReadyExit for NotAllReady).
int exit_on(const char* program, const std::exception& e);

}  // namespace antsar::emu
