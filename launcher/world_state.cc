#include "launcher/world_state.h"

namespace antsar {

WorldState::WorldState(const Grid& grid, const Eigen::ArrayXXd& beacon, int agents)
    : grid_(&grid), beacon_(&beacon), pos_(agents, grid.base()), visits_(grid.size(), 0) {
  open_ = std::max(1, grid.open_count());
  visits_[grid.index(grid.base())] = static_cast<uint32_t>(agents);
  covered_ = 1;
}

Sense WorldState::sense(int agent) const {
  Sense s;
  s.pos = pos_[agent];
  for (Dir d : kSteps) {
    if (grid_->open(step(s.pos, d))) s.open_mask |= static_cast<uint8_t>(1u << (static_cast<int>(d) - 1));
  }
  s.rssi = (*beacon_)(s.pos.y, s.pos.x);
  s.on_target = s.pos == grid_->target();
  return s;
}

Dir WorldState::apply(int agent, Dir wanted) {
  const Cell to = step(pos_[agent], wanted);
  if (wanted == Dir::Stay || !grid_->open(to)) return Dir::Stay;
  pos_[agent] = to;
  ++steps_;
  uint32_t& v = visits_[grid_->index(to)];
  if (v++ == 0) ++covered_;
  return wanted;
}

}  // namespace antsar
