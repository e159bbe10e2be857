// The one recorder of a run's result, for both engines. It takes the
// world's snapshots the tick they happen (at discovery: steps and coverage;
// at closing: the route and where its agents stand) and assembles the
// RunResult at the end from them, the mission's last word and each agent's
// own account of itself. The in-process engine feeds it from its
// controllers; the world-server from the agent processes' final reports.
//
// A Recorder keeps references to the Scenario and the Grid it is given:
// both must outlive it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "agent/controller.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "launcher/sim/world_state.h"
#include "world/grid.h"

namespace antsar {

// What one agent knows of itself at the end of a run.
struct AgentAccount {
  bool reported = true;  // false: its account never came (the fields are then 0)
  bool alive = true;     // false: killed, or its process died (RunResult::final_dead)
  AgentState state = AgentState::Searching;
  double energy = 0.0;
  double return_energy = 0.0;
  double energy_at_discovery = 0.0;  // before it obeyed the discovery tick's orders
  double energy_at_close = 0.0;      // before it obeyed the closing tick's orders
  // Releases it could not obey (its map knew no way home: it holds), in
  // all and up to the closing tick.
  int stranded = 0;
  int stranded_by_close = 0;

  // The agent's part of a tick's orders, the same in both engines: its
  // energy before the discovery's and the closing's orders act, and a
  // release it could not obey (`closed_earlier`: the chain closed on an
  // earlier tick).
  void before_orders(const Orders& o, double energy) {
    if (o.discovered) energy_at_discovery = energy;
    if (o.closed) energy_at_close = energy;
  }
  void note_stranding(bool closed_earlier) {
    ++stranded;
    stranded_by_close += !closed_earlier;
  }
};

// The mission's last word on the run (the relay's, in the emulation).
struct MissionOutcome {
  MissionEnd end = MissionEnd::Running;
  int stopped = 0;  // agents the depth procedure stopped
  std::vector<RouteRepair> repairs;
};

class Recorder {
 public:
  Recorder(const Scenario& s, const Grid& grid) : s_(s), grid_(grid), known_(grid.size(), 0) {}

  // Tick `tick`'s orders said the victim was found by `target_agent`:
  // the world's figures of that tick.
  void discovered(int64_t tick, int target_agent, const WorldState& world);
  // A cell some agent's map knew at discovery (any number of times; cells
  // outside the grid are ignored).
  void known_at_discovery(uint32_t cell) {
    if (cell < known_.size()) known_[cell] = 1;
  }
  void known_at_discovery(const PheromoneMap& map);
  // Tick `tick`'s orders closed the chain along `route` (victim to base)
  // of `cost` m and released `released` agents.
  void closed(int64_t tick, std::span<const int> route, double cost, int released, const WorldState& world);

  bool found() const { return discovery_tick_ >= 0; }
  bool closed() const { return closed_tick_ >= 0; }

  // The result after `ticks` ticks: `failure` (empty: none) overrides the
  // mission's end; agents[i] is agent i's account; `messages` the team's
  // message totals; final positions and visits from the world, final
  // states as the agents know them. Faults and the engine's figures are
  // the caller's to fill.
  RunResult finish(int64_t ticks, const std::string& failure, const MissionOutcome& mission,
                   std::span<const AgentAccount> agents, const RunResult::Messages& messages,
                   const WorldState& world, std::span<const AgentState> states) const;

 private:
  const Scenario& s_;
  const Grid& grid_;
  std::vector<uint8_t> known_;  // per grid cell: known to some map at discovery
  int64_t discovery_tick_ = -1, closed_tick_ = -1;
  int64_t steps_at_discovery_ = 0;
  double coverage_at_discovery_ = 0.0;
  int target_agent_ = -1;
  std::vector<int> route_;
  std::vector<Cell> route_cells_;
  double route_cost_ = 0.0;
  int released_ = 0;
};

}  // namespace antsar
