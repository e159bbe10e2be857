// The result of one run: what SPEC sections 3 and 4 call metrics, plus the
// resolved scenario. Both engines (in-process and DDS) produce this.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "agent/controller.h"
#include "launcher/sim/route_repair.h"
#include "launcher/sim/scenario.h"
#include "world/cell.h"
#include "world/grid.h"

namespace antsar {

struct RunResult {
  bool found = false;
  bool ok = false;           // found and the chain closed and everyone returned
  std::string reason;        // "ok" or why the run failed
  int64_t ticks = 0;         // ticks run in all

  struct Phase1 {
    int64_t ticks = 0;       // discovery tick
    int64_t team_steps = 0;  // displacements summed over agents
    double team_energy = 0.0;
    double coverage = 0.0;         // share of open cells stood on
    double mapped_coverage = 0.0;  // share of open cells in the union of maps
    int target_agent = -1;
  } phase1;

  struct Phase2 {
    bool closed = false;
    int64_t ticks = 0;       // from discovery to a closed chain
    int hops = 0;            // links in the route
    double cost = 0.0;       // sum of link costs, m
    std::vector<int> route;  // agent ids from the victim to the base
    std::vector<Cell> route_cells;
    int stopped = 0;         // agents the depth procedure stopped
    double energy = 0.0;     // team energy spent from discovery to closing
  } phase2;

  struct Return {
    int64_t ticks = 0;       // from closing to the last agent home
    double energy = 0.0;     // released agents' energy on the way home
    double hover_energy = 0.0;  // route relays hovering meanwhile
    int released = 0;
    int stranded = 0;        // released agents whose map knew no way home (they hold)
  } ret;

  struct Messages {
    int64_t sent = 0;
    int64_t bytes = 0;
    double sent_per_agent = 0.0;
    double bytes_per_agent = 0.0;
    int64_t dropped = 0;     // invalid entries ignored by receivers
  } messages;

  double total_energy = 0.0;
  int complexity = -1;
  int open_cells = 0;
  int path_length = -1;      // steps of the shortest maze path from S to T
  Scenario scenario;

  // How the in-process engine stored the pheromone maps (SPEC's values are
  // the same either way; the 16-bit form is the fast one): "16-bit" for the
  // whole run, or "32-bit" from the tick the first map had to widen, and
  // why. In the JSON as "engine" (in-process runs only: empty storage is
  // not written).
  struct Engine {
    std::string map_storage;
    int64_t widened_at_tick = -1;
    WideningReason widened_because = WideningReason::None;
  } engine;

  // The scenario's faults as they acted, in schedule order (in the JSON as
  // "faults" when the scenario has any): the tick each acted at (-1: it
  // never came, e.g. "at discovery" in a run that found no one) and, for a
  // kill, the agents it named and how many of them were still alive; for
  // a restart, those it named (for "restart dead": those it brought back)
  // and how many of them were dead and came back.
  struct FaultRecord {
    std::string fault;
    int64_t tick = -1;
    std::vector<int> agents;
    int killed = 0;
    int restarted = -1;  // -1: not a restart
    // RestartRelay: how many times a relay took up from the last state (the
    // engine: its mission restored from its own checkpoint); -1 otherwise.
    int relay_restarted = -1;
  };
  std::vector<FaultRecord> faults;

  // Route repairs after the chain closed, in order (in the JSON as
  // "repairs" when there are any, each with its ticks: repaired - broke, or
  // -1 if it never linked up).
  std::vector<RouteRepair> repairs;

  // Extra JSON object text (e.g. the emulation's own figures), written
  // under "emulation" when not empty.
  std::string extra_json;

  // Every agent at the end: where it stands and its state (in the JSON as
  // "agents", so a failed chain can be read: stopped agents off the route,
  // route relays, moving and released ones).
  std::vector<Cell> final_positions;
  std::vector<AgentState> final_states;
  // Agents dead at the end (a kill, or a process that died), in the JSON as
  // "dead": true on those agents only; a dead agent's state is its last.
  std::vector<bool> final_dead;
  // For pictures (not in the JSON): visit counts.
  std::vector<uint32_t> visits;  // per grid cell
};

// The fault schedule's records before the run: each fault's text and the
// agents it names or picks (fault_agents), not yet acted (tick -1); a
// restart with 0 agents brought back. Both engines fill in the rest.
std::vector<RunResult::FaultRecord> fault_records(const Scenario& s);

// Fills what both engines derive the same way at the end of a run: per-agent
// message figures, the maze's complexity, size and S-T path length, the
// resolved scenario (with the maze's base and target), final positions and
// states, and visit counts.
void finish_result(RunResult& r, const Scenario& s, const Grid& grid, std::span<const Cell> positions,
                   std::span<const uint32_t> visits, std::span<const AgentState> states);

// Ticks the route spent broken, summed over the repairs (one never repaired
// counts to the run's end).
double repair_ticks(const RunResult& r);

// Flat (name, value) metrics for tables: found, phase1.ticks, ... in a fixed order.
std::vector<std::pair<std::string, double>> flat_metrics(const RunResult& r);

// The JSON text of a result (indent < 0: one line).
std::string result_json(const RunResult& r, int indent = 2);
// A short human summary, several lines.
std::string result_summary(const RunResult& r);

// The bytes a pheromone message counts on the wire model both engines use:
// a 16-byte header (sender, receiver, tick, kind, count) + 8 bytes an entry.
constexpr int64_t message_bytes(int64_t entries) { return 16 + 8 * entries; }

}  // namespace antsar
