#include "agent/home_path.h"

#include <algorithm>
#include <deque>

namespace antsar {

std::vector<Cell> home_path(const PheromoneMap& map, int width, Cell from, Cell base) {
  const int n = map.size();
  if (width <= 0 || n % width != 0) return {};
  const int height = n / width;
  auto inside = [&](Cell c) { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; };
  if (!inside(from) || !inside(base)) return {};
  auto index = [width](Cell c) { return c.y * width + c.x; };
  const int start = index(from), goal = index(base);
  std::vector<int> parent(n, -1);
  parent[start] = start;
  std::deque<int> queue{start};
  while (!queue.empty() && parent[goal] < 0) {
    const int at = queue.front();
    queue.pop_front();
    const Cell c{at % width, at / width};
    for (Dir d : kSteps) {
      const Cell nb = step(c, d);
      if (!inside(nb)) continue;
      const int ni = index(nb);
      if (parent[ni] >= 0 || (!map.known(ni) && ni != goal)) continue;
      parent[ni] = at;
      queue.push_back(ni);
    }
  }
  if (parent[goal] < 0) return {};
  std::vector<Cell> path;
  for (int at = goal; at != start; at = parent[at]) path.push_back({at % width, at / width});
  path.push_back(from);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace antsar
