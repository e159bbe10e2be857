#include "launcher/sim/world_state.h"

#include <algorithm>

namespace antsar {

WorldState::WorldState(const Grid& grid, const Eigen::ArrayXXd& beacon, int agents)
    : grid_(&grid), pos_(agents, grid.base()), visits_(grid.size(), 0) {
  open_ = std::max(1, grid.open_count());
  visits_[grid.index(grid.base())] = static_cast<uint32_t>(agents);
  covered_ = 1;
  open_mask_.assign(grid.size(), 0);
  rssi_.assign(grid.size(), 0.0);
  for (int c = 0; c < grid.size(); ++c) {
    const Cell at = grid.cell(c);
    for (Dir d : kSteps)
      if (grid.open(step(at, d))) open_mask_[c] |= static_cast<uint8_t>(1u << (static_cast<int>(d) - 1));
    rssi_[c] = beacon(at.y, at.x);
  }
}

Sense WorldState::sense(int agent) const {
  Sense s;
  s.pos = pos_[agent];
  const int c = grid_->index(s.pos);
  s.open_mask = open_mask_[c];
  s.rssi = rssi_[c];
  s.on_target = s.pos == grid_->target();
  return s;
}

// Without a branch on the move (moves are random): a refused move is a
// step of zero, and the counters add 0 or 1.
Dir WorldState::apply(int agent, Dir wanted) {
  const Cell from = pos_[agent];
  const auto d = static_cast<unsigned>(wanted);
  // Bit d of (mask << 1) is "Dir d is open"; Stay's bit 0 is never set.
  const unsigned ok = (static_cast<unsigned>(open_mask_[grid_->index(from)]) << 1 >> (d & 7u) & 1u) & (d < 8u);
  const Dir done = static_cast<Dir>(d * ok);
  const Cell to = step(from, done);
  pos_[agent] = to;
  steps_ += ok;
  uint32_t& v = visits_[grid_->index(to)];
  covered_ += static_cast<int>(ok & (v == 0));
  v += ok;
  return done;
}

}  // namespace antsar
