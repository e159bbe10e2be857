// The world's truth during a run: every agent's position, what it senses,
// which cells were stood on. It applies moves (a move into a wall is refused
// and becomes a stay) and is the only place that reads the maze for agents.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "agent/sense.h"
#include "world/grid.h"

namespace antsar {

class WorldState {
 public:
  // All agents start at the grid's base. Keeps a pointer to `grid`, which
  // must outlive it; `beacon` is read here only.
  WorldState(const Grid& grid, const Eigen::ArrayXXd& beacon, int agents);

  const Grid& grid() const { return *grid_; }
  int agents() const { return static_cast<int>(pos_.size()); }
  Cell position(int agent) const { return pos_[agent]; }
  std::span<const Cell> positions() const { return pos_; }
  Sense sense(int agent) const;

  // Applies one agent's move; returns what was done (Stay if refused).
  Dir apply(int agent, Dir wanted);

  int64_t team_steps() const { return steps_; }
  std::span<const uint32_t> visits() const { return visits_; }
  // Share of open cells that some agent has stood on.
  double coverage() const { return static_cast<double>(covered_) / open_; }

 private:
  const Grid* grid_;
  std::vector<Cell> pos_;
  std::vector<uint32_t> visits_;
  // Per grid cell: which of its four neighbours are open (Sense::open_mask)
  // and its beacon strength, read once at the start.
  std::vector<uint8_t> open_mask_;
  std::vector<double> rssi_;
  int64_t steps_ = 0;
  int covered_ = 0;
  int open_ = 1;
};

}  // namespace antsar
