#include "agent/home_field.h"

#include <algorithm>
#include <deque>

namespace antsar {

void HomeField::rebuild(const PheromoneMap& map, int width, Cell base) {
  const int n = map.size();
  const int height = width > 0 ? n / width : 0;
  dist_.assign(static_cast<size_t>(n), -1);
  version_ = map.known_version();
  base_ = base;
  width_ = width;
  built_ = true;
  if (base.x < 0 || base.y < 0 || base.x >= width || base.y >= height) return;
  const int start = base.y * width + base.x;
  dist_[start] = 0;
  std::deque<int> queue{start};
  while (!queue.empty()) {
    const int at = queue.front();
    queue.pop_front();
    const Cell c{at % width, at / width};
    for (Dir d : kSteps) {
      const Cell nb = step(c, d);
      if (nb.x < 0 || nb.y < 0 || nb.x >= width || nb.y >= height) continue;
      const int ni = nb.y * width + nb.x;
      if (dist_[ni] >= 0 || !map.known(ni)) continue;
      dist_[ni] = dist_[at] + 1;
      queue.push_back(ni);
    }
  }
}

int HomeField::distance(const PheromoneMap& map, int width, Cell from, Cell base) {
  const int n = map.size();
  if (width <= 0 || n % width != 0) return kNoWayHome;
  const int height = n / width;
  auto inside = [&](Cell c) { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; };
  if (!inside(from) || !inside(base)) return kNoWayHome;
  if (from == base) return 0;
  if (!built_ || version_ != map.known_version() || base_ != base || width_ != width) rebuild(map, width, base);
  const int at = from.y * width + from.x;
  if (map.known(at)) return dist_[at] >= 0 ? dist_[at] : kNoWayHome;
  // An unknown start is passable itself, like home_path's: one step to the
  // nearest known neighbour that reaches the base (or the base itself).
  int best = kNoWayHome;
  for (Dir d : kSteps) {
    const Cell nb = step(from, d);
    if (!inside(nb)) continue;
    const int ni = nb.y * width + nb.x;
    if (nb == base || (map.known(ni) && dist_[ni] >= 0)) best = std::min(best, dist_[ni] + 1);
  }
  return best;
}

}  // namespace antsar
