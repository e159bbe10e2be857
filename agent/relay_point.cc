#include "agent/relay_point.h"

namespace antsar {

std::optional<RelayPoint> relay_point(const PheromoneMap& map, int width, std::span<const Cell> home,
                                      const RadioParams& radio) {
  if (home.empty() || width <= 0) return std::nullopt;
  const int height = map.size() / width;
  const Cell me = home.front(), base = home.back();
  auto is_wall = [&](Cell c) {
    if (c.x < 0 || c.y < 0 || c.x >= width || c.y >= height) return true;
    return c != base && c != me && !map.known(c.y * width + c.x);
  };
  // The way home may turn back within range, so every cell of it is a
  // candidate; the farthest along it that links wins.
  size_t best = 0;
  for (size_t k = 1; k < home.size(); ++k)
    if (link_cost_if(radio, me, home[k], is_wall)) best = k;
  return RelayPoint{home[best], static_cast<int>(home.size() - 1 - best)};
}

}  // namespace antsar
