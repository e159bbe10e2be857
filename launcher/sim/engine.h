// The in-process engine: runs a whole scenario (search, relay, return) with
// the world, medium, agent and relay libraries wired together directly.
// Invariant: the result depends only on the scenario, never on the thread
// count or timing.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "agent/controller.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "world/cell.h"

namespace antsar {

struct Progress {
  int64_t tick = 0;
  Phase phase = Phase::Search;
  int searching = 0;
  double coverage = 0.0;
};

struct RunOptions {
  int threads = 1;
  int64_t progress_every = 0;  // ticks between progress callbacks; 0 = never
  std::function<void(const Progress&)> progress;
  // Every map in its 32-bit form from the start (the exact slower path the
  // engine otherwise takes only when the 16-bit form cannot hold a value).
  bool wide_maps = false;
  // The maps in plain 8 x 8 tiles, as the agent processes keep them, instead
  // of the compact layout of the maze's open cells (storage only: the
  // results are the same).
  bool plain_map_layout = false;
  // Called after each tick's exchange with the agents' cells (agent i's is
  // positions[i]) and who shared that tick (none with sharing off): for a
  // tool that records or replays trajectories (tests/bench/sharing_bound.cc).
  std::function<void(int64_t tick, std::span<const Cell> positions, const std::vector<bool>& sharing)> on_tick;
  // Called once at the end of the run with the team (agent i is team[i]),
  // their maps as they ended.
  std::function<void(std::span<const AgentController> team)> on_end;
};

RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace antsar
