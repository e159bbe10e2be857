// A run's fault schedule: what goes wrong and when, as data (the scenario
// key `faults`, or [[faults]] tables in a scenario file). Both engines read
// the same schedule: antsar sim acts on the faults that are about agents
// (kill), antsar run on every kind, each process acting on its own part (an
// agent process kills or pauses itself, the world and the relay likewise,
// the receiving side applies a loss window).
//
// The text form, faults separated by ';' (also what get_param gives back):
//   kill 3,7 at 120             agents 3 and 7 die at the end of tick 120
//   kill 30% at discovery       a seeded 30% of the team die when T is found
//   kill 5 at closure           agent 5 dies when the relay chain closes
//   restart 3,7 at 300          agents 3 and 7, if dead, rejoin at the end of
//                               tick 300 (also at discovery, at closure;
//                               "restart dead at 300": every dead agent): a
//                               fresh controller (empty map, no relay point,
//                               searching, at rest) where its drone fell,
//                               with the energy it had spent; it learns the
//                               map again through catch-ups
//   kill relay at 200           (also: kill world at 200)
//   restart relay at 200        the relay dies at the end of tick 200 (also
//                               at discovery, at closure) and a new relay
//                               process takes up from the state the old one
//                               last sent (the world keeps it): the run goes
//                               on as if nothing happened (antsar sim
//                               restores its mission from that state too).
//                               One restart per such fault, whatever killed
//                               the relay
//   pause world at 200 for 1500ms   (also: pause relay ..., pause agent 4 ...)
//   loss 0.3 from 100 to 400    pheromone loss raised to 0.3 for ticks 100..399;
//                               also: delay 50ms, jitter 10ms, duplicate 0.1;
//                               ... in rect=X0,Y0,X1,Y1: only for receivers (a
//                               duplicate: senders) standing in the rectangle
//   cut x=20 from 100 to 400    no radio link between cells west of x = 20 and
//                               the others (also y=N; rect=X0,Y0,X1,Y1: no link
//                               leaves the rectangle), for sharing and relay
//                               alike, in both engines
// A fault "at" a tick acts after that tick's orders: the agent took part in
// the tick and is gone from the next one.
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace antsar {

// One line: "fault N: reason" (N counts from 1).
class FaultError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FaultSpec {
  enum class Kind { KillAgents, KillProcess, Pause, Loss, Cut, Restart, RestartRelay };
  enum class When { Tick, Discovery, Closure };
  enum class Process { World, Relay, Agent };
  Kind kind = Kind::KillAgents;
  // KillAgents: these ids, or else a seeded share of the team (0 < share <= 1).
  // Restart: these ids, or else (empty) every agent dead when it acts.
  std::vector<int> agents;
  double share = 0.0;
  When when = When::Tick;
  int64_t tick = 0;   // at (When::Tick); Loss, Cut: the first tick of the window
  int64_t until = 0;  // Loss, Cut: the window is [tick, until)
  // KillProcess, Pause: whose process (an agent's: the process hosting it).
  Process process = Process::World;
  int agent = -1;
  int ms = 0;  // Pause: for how long
  // Loss: what holds during the window (pheromone messages, per receiver).
  double loss = 0.0, duplicate = 0.0;
  int delay_ms = 0, jitter_ms = 0;
  // Cut: 'x' or 'y' (a line between at - 1 and at) or 'r' (the inclusive
  // rectangle x0,y0 .. x1,y1); Loss: 'r' when it holds only in the rectangle.
  char cut = 0;
  int at = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  // Whether a Cut parts the cells (x, y) and (bx, by).
  bool cuts(int ax, int ay, int bx, int by) const;
  bool holds(int64_t at_tick) const { return at_tick >= tick && at_tick < until; }
  // Loss: whether a cell is in its region (every cell, without one).
  bool inside(int x, int y) const;

  // Whether the fault acts at the end of a tick whose orders did (or did
  // not) announce discovery / closure. Loss windows are never "due".
  bool due(int64_t at_tick, bool discovered_now, bool closed_now) const;
  // Faults only antsar run can act on (processes, DDS messages).
  bool needs_processes() const {
    return kind != Kind::KillAgents && kind != Kind::Cut && kind != Kind::Restart && kind != Kind::RestartRelay;
  }
  // KillAgents and Restart: about agents, at a tick, discovery or closure.
  bool about_agents() const { return kind == Kind::KillAgents || kind == Kind::Restart; }
  // Restart: whether it names `agent` (every agent, for "restart dead").
  bool restarts(int agent) const {
    return kind == Kind::Restart && (agents.empty() || std::find(agents.begin(), agents.end(), agent) != agents.end());
  }
};

// How many faults of the schedule are of this kind.
inline int count_of(const std::vector<FaultSpec>& faults, FaultSpec::Kind kind) {
  return static_cast<int>(std::count_if(faults.begin(), faults.end(), [kind](const FaultSpec& f) { return f.kind == kind; }));
}

// Parses the text form; throws FaultError. Empty text: no faults.
std::vector<FaultSpec> parse_faults(std::string_view text);
// The canonical text form (parse_faults of it gives the same schedule).
std::string format_faults(const std::vector<FaultSpec>& faults);
std::string format_fault(const FaultSpec& f);
// The ids a KillAgents fault names in a team of `agents`: its list (ids
// outside the team left out), or round(share x agents) ids drawn by a
// permutation seeded from (seed, index of the fault): the same in every
// process and engine. A Restart: its list (empty for "restart dead").
std::vector<int> fault_agents(const FaultSpec& f, int agents, uint64_t seed, int index);
// A problem of the schedule for a team of `agents` (an id or a process
// outside it), as "fault N: reason"; empty if none.
std::string check_faults(const std::vector<FaultSpec>& faults, int agents);

}  // namespace antsar
