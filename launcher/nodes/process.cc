#include "launcher/nodes/process.h"

#include <csignal>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <sys/prctl.h>
#include <unistd.h>
#include <sys/wait.h>

#include <spdlog/spdlog.h>

#include "launcher/dds/bind.h"
#include "launcher/process/exit_codes.h"
#include "launcher/process/network.h"
#include "launcher/security/policy.h"
#include "launcher/security/pki.h"
#include "world/text_file.h"

namespace antsar::emu {

void ProcessOptions::add_to(CLI::App& app) {
  app.add_option("--scenario", scenario_file, "resolved scenario TOML (antsar run writes it)")->required()
      ->check(CLI::ExistingFile);
  app.add_option("--domain", domain, "DDS domain id of the run")->required()->check(CLI::Range(0, 230));
  app.add_option("--run", run, "run id (all processes of a run share it)")->required();
  app.add_option("--dds-loss", dds_loss, "Cyclone XmitLossiness, per mille of all packets")
      ->check(CLI::Range(0, 1000));
  app.add_option("--clock", clock, "lockstep or free")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Clock>{{"lockstep", Clock::Lockstep},
                                                                       {"free", Clock::Free}}));
  app.add_option("--tick-ms", tick_ms, "free-run tick period, ms")->check(CLI::Range(1, 60000));
  app.add_option("--timeout-ms", timeout_ms, "lockstep wait for a missing move or message, ms")
      ->check(CLI::Range(1, 3600000));
  app.add_option("--startup-ms", startup_ms, "wait for every process at start-up, ms")
      ->check(CLI::Range(1, 3600000));
  app.add_option("--parent-pid", parent_pid, "exit when this process is gone");
  app.add_option("--processes", processes, "number of agent processes in the run")->check(CLI::Range(1, 100000));
  app.add_option("--heartbeat-ms", heartbeat_ms, "Cyclone heartbeat interval, ms (0: the shipped config's)")
      ->check(CLI::Range(0, 60000));
  app.add_option("--spdp-ms", spdp_ms,
                 "Cyclone SPDP interval, ms (0: the shipped config's 5 s; a restarted relay hears of each agent "
                 "process at its next one)")
      ->check(CLI::Range(0, 60000));
  app.add_option("--dds-copies", dds_copies,
                 "copies of each lockstep sample: the main one and best-effort ones beside it (0: 1 without "
                 "--dds-loss, else the fewest, at least 2, that all lose a sample at most 1% of the time)")
      ->check(CLI::Range(0, 8));
  app.add_option("--discovery", discovery,
                 "star: agent processes discover only the world and the relay (started first); multicast: "
                 "every process every other")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, dds::Discovery>{{"star", dds::Discovery::Star}, {"multicast", dds::Discovery::Multicast}}));
  app.add_option("--interface", interface_name, "the network interface of the run's DDS (default lo)");
  app.add_option("--hub-address", hub_address,
                 "star: the address(es) the world and the relay are asked at, comma-separated (default: the "
                 "interface's own)");
  app.add_option("--ready-file", ready_file, "write this file once the DDS participant exists");
  app.add_option("--secure", secure_dir, "DDS Security: the folder antsar certs wrote (this role's identity in it)");
}

Scenario ProcessOptions::scenario() const { return load_scenario(scenario_file); }

int ProcessOptions::auto_copies(int permille) {
  if (permille <= 0) return 1;
  // loss^k <= 1/100 with loss = permille / 1000: permille^k <= 1000^k / 100
  // (1000^6 < 2^64).
  uint64_t lost = 1, all = 1;
  for (int k = 1; k <= kMaxAutoCopies; ++k) {
    lost *= static_cast<uint64_t>(std::min(permille, 1000));
    all *= 1000;
    if (k >= 2 && lost <= all / 100) return k;
  }
  return kMaxAutoCopies;
}

void watch_parent(int parent_pid) {
  if (parent_pid <= 0) return;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent_pid) std::_Exit(3);
}

namespace {

// The identity's files, checked; throws Refused.
dds::SecurityFiles security_files(const std::string& dir, Role role, int first_id) {
  namespace sec = antsar::security;
  const std::string who = role == Role::World   ? "world"
                          : role == Role::Relay ? "relay"
                                                : sec::agent_identity_in(dir, first_id);
  const sec::IdentityFiles f = sec::files_of(std::filesystem::absolute(dir).string(), who);
  try {
    sec::check_files(f, static_cast<int64_t>(std::time(nullptr)));
  } catch (const sec::PkiError& e) {
    throw Refused(e.what());
  }
  return {f.ca, f.cert, f.key, f.governance, f.permissions};
}

}  // namespace

int exit_on(const char* program, const std::exception& e) {
  const bool refused = dynamic_cast<const Refused*>(&e) != nullptr;
  std::fprintf(stderr, "%s: %s: %s\n", program, refused ? "refused" : "error", e.what());
  if (refused) return kRefusedExit;
  return dynamic_cast<const NotAllReady*>(&e) ? kNotAllReadyExit : 2;
}

dds::ConfigOptions participant_options(const ProcessOptions& o, Role role) {
  dds::ConfigOptions c;
  c.permille_loss = o.dds_loss;
  if (o.heartbeat_ms > 0) {
    c.heartbeat_interval = std::to_string(o.heartbeat_ms) + " ms";
  } else if (o.dds_loss > 0 && role != Role::Agent) {
    // Under loss the hubs heartbeat at 5 ms within Cyclone's floors, the
    // agent processes at the loss config's 1 ms (config.cc): with 1 ms at
    // the hubs too, their discovery writers, each with every process as a
    // lossy reader, kept both cores busy and 50 processes at 300 permille
    // never matched (2 of 50 within 120 s); with 5 ms they matched in 6.4
    // s. 10 and 20 agents tick as fast either way (3 runs each: 218-251
    // against 228-284, 75-123 against 80-132; the lockstep samples'
    // losses are mended by the world's asks, Resend).
    c.heartbeat_interval = "5 ms";
  }
  // An SPDP every second under loss (Cyclone's 5 s otherwise): a lost
  // announcement then costs a second, not five. 20 agents at 300 permille
  // matched in 1.3-4.3 s against 10-16 s; 10 agents in 1.1-3.1 s against
  // 5-20 s.
  if (o.spdp_ms > 0) c.spdp_interval = std::to_string(o.spdp_ms) + " ms";
  else if (o.dds_loss > 0) c.spdp_interval = "1000 ms";
  c.discovery = o.discovery;
  c.hubs = 2;
  c.hub_index = role == Role::World ? 0 : role == Role::Relay ? 1 : -1;
  c.interface_name = o.interface_name;
  return c;
}

dds::Participant make_participant(const ProcessOptions& o, Role role, int first_id) {
  // Every unicast socket on the interface's own address, not on 0.0.0.0
  // where any interface of the host reaches it (idl/bind.h).
  const std::string address = ipv4_of_interface(o.interface_name);
  dds::bind_unicast_to(address);
  dds::ConfigOptions c = participant_options(o, role);
  c.peer = o.hub_address.empty() ? address : o.hub_address;
  if (!o.secure_dir.empty()) c.security = security_files(o.secure_dir, role, first_id);
  std::optional<dds::Participant> p;
  try {
    p.emplace(o.domain, dds::config_xml(c));
  } catch (const dds::Error& e) {
    if (!c.security.enabled()) throw;
    // What our checks do not see (a document Cyclone cannot use): Cyclone's
    // log has the detail.
    throw Refused(c.security.permissions + ": Cyclone refused the secured participant (" + e.what() + ")");
  }
  if (!o.ready_file.empty()) write_text_file(o.ready_file, "ready\n");
  return std::move(*p);
}

namespace {

// Stops this process for `ms` milliseconds: a forked helper (which only
// sleeps and signals) sends the SIGCONT. The helper dies with this process
// (a paused process killed from outside must not leave it sleeping).
void pause_self(int ms) {
  const pid_t me = getpid();
  const pid_t helper = fork();
  if (helper == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != me) _exit(0);  // it died before the line above
    timespec t{ms / 1000, static_cast<long>(ms % 1000) * 1000000L};
    while (nanosleep(&t, &t) != 0) {
    }
    kill(me, SIGCONT);
    _exit(0);
  }
  if (helper < 0) return;  // no helper, no pause: it would never end
  raise(SIGSTOP);
  waitpid(helper, nullptr, 0);
}

}  // namespace

void act_on_faults(const Scenario& s, Role role, int first, int count, int64_t tick, bool discovered_now,
                   bool closed_now, const char* program) {
  const auto mine = [&](const FaultSpec& f, int index) {
    if (f.kind == FaultSpec::Kind::KillAgents) {
      if (role != Role::Agent) return false;
      for (int a : fault_agents(f, s.agents, s.seed, index))
        if (a >= first && a < first + count) return true;
      return false;
    }
    // A loss window acts in the receivers' fault layer; a restart in the
    // launcher (a new process) and the world (which admits it again).
    if (f.kind == FaultSpec::Kind::Loss || f.kind == FaultSpec::Kind::Restart) return false;
    switch (f.process) {
      case FaultSpec::Process::World: return role == Role::World;
      case FaultSpec::Process::Relay: return role == Role::Relay;
      case FaultSpec::Process::Agent: return role == Role::Agent && f.agent >= first && f.agent < first + count;
    }
    return false;
  };
  for (size_t k = 0; k < s.faults.size(); ++k) {
    const FaultSpec& f = s.faults[k];
    if (!f.due(tick, discovered_now, closed_now) || !mine(f, static_cast<int>(k) + 1)) continue;
    spdlog::warn("{}: fault '{}' acts at tick {}", program, format_fault(f), tick);
    spdlog::default_logger()->flush();
    if (f.kind == FaultSpec::Kind::Pause) pause_self(f.ms);
    else raise(SIGKILL);
  }
}

}  // namespace antsar::emu
