#include "launcher/sim/team.h"

#include <cmath>
#include <limits>

namespace antsar {

std::vector<float> beacon_prior(const Grid& grid, const Eigen::ArrayXXd& beacon, double b) {
  double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.open({x, y})) {
        hi = std::max(hi, beacon(y, x));
        lo = std::min(lo, beacon(y, x));
      }
  std::vector<float> prior(grid.size(), 0.0f);
  const double span = hi - lo;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.open({x, y}) && span > 0)
        prior[grid.index({x, y})] = static_cast<float>(b * (hi - beacon(y, x)) / span);
  return prior;
}

AgentConfig agent_config(const Scenario& s, int width, int height, Cell base, int id,
                         std::shared_ptr<const std::vector<float>> prior) {
  AgentConfig c;
  c.id = id;
  c.agents = s.agents;
  c.width = width;
  c.height = height;
  c.base = base;
  c.run_seed = s.seed;
  c.model = s.model;
  c.energy = s.energy;
  c.radio = s.radio;
  if (s.model.model == Model::IAAB) c.prior = std::move(prior);
  return c;
}

std::vector<AgentController> make_team(const Scenario& s, const Grid& grid, const Eigen::ArrayXXd& beacon,
                                       bool wide_maps, bool plain_layout) {
  std::shared_ptr<const std::vector<float>> prior;
  if (s.model.model == Model::IAAB)
    prior = std::make_shared<const std::vector<float>>(beacon_prior(grid, beacon, s.model.beacon_b));
  std::shared_ptr<const PheromoneMap::Layout> layout;
  if (plain_layout) {
    layout = PheromoneMap::tile_layout(grid.width(), grid.height());
  } else {
    std::vector<int> open;
    for (int c = 0; c < grid.size(); ++c)
      if (grid.open(grid.cell(c))) open.push_back(c);
    layout = PheromoneMap::compact_layout(grid.width(), grid.height(), open);
  }
  std::vector<AgentController> team;
  team.reserve(s.agents);
  for (int i = 0; i < s.agents; ++i) {
    AgentConfig c = agent_config(s, grid.width(), grid.height(), grid.base(), i, prior);
    c.wide_map = wide_maps;
    c.map_layout = layout;
    team.emplace_back(c);
  }
  return team;
}

double known_share(const std::vector<uint8_t>& known, const Grid& grid) {
  int count = 0;
  for (int c = 0; c < grid.size(); ++c) count += known[c] && grid.open(grid.cell(c));
  return static_cast<double>(count) / std::max(1, grid.open_count());
}

int ControllerReports::home_distance(int id) const {
  AgentController* a = agent_(id);
  if (!a) return kUnreachable;
  const int h = a->home_distance();
  return h == kNoWayHome ? kUnreachable : h;
}

std::optional<AgentReports::Point> ControllerReports::relay_point(int id) const {
  AgentController* a = agent_(id);
  if (!a) return std::nullopt;
  const std::optional<RelayPoint> p = a->relay_point();
  if (!p) return std::nullopt;
  return Point{p->cell, p->home_distance};
}

MissionLimits mission_limits(const Scenario& s) {
  MissionLimits l;
  l.max_ticks = s.max_ticks;
  l.max_relay_ticks = s.max_relay_ticks;
  l.last = last_phase(s.stop_after);
  return l;
}

}  // namespace antsar
