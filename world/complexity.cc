#include "world/complexity.h"

#include <algorithm>

namespace antsar {

std::vector<Cell> shortest_path(const Grid& grid, Cell a, Cell b) {
  if (!grid.open(a) || !grid.open(b)) return {};
  if (a == b) return {a};
  const int n = grid.size();
  std::vector<int32_t> parent(static_cast<size_t>(n), -1);
  std::vector<int32_t> queue;
  queue.reserve(static_cast<size_t>(n));
  const int ia = grid.index(a), ib = grid.index(b);
  parent[static_cast<size_t>(ia)] = ia;
  queue.push_back(ia);
  bool found = false;
  for (size_t head = 0; head < queue.size() && !found; ++head) {
    const Cell c = grid.cell(queue[head]);
    for (Dir d : kSteps) {
      const Cell nb = step(c, d);
      if (!grid.open(nb)) continue;
      const int in = grid.index(nb);
      if (parent[static_cast<size_t>(in)] >= 0) continue;
      parent[static_cast<size_t>(in)] = queue[head];
      if (in == ib) {
        found = true;
        break;
      }
      queue.push_back(in);
    }
  }
  if (!found) return {};
  std::vector<Cell> path;
  for (int i = ib; i != ia; i = parent[static_cast<size_t>(i)]) path.push_back(grid.cell(i));
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

int count_turns(const std::vector<Cell>& path) {
  int turns = 0;
  for (size_t i = 2; i < path.size(); ++i) {
    const Dir d1 = dir_between(path[i - 2], path[i - 1]);
    const Dir d2 = dir_between(path[i - 1], path[i]);
    if (d1 != d2) ++turns;
  }
  return turns;
}

int complexity(const Grid& grid) {
  const auto path = shortest_path(grid, grid.base(), grid.target());
  if (path.empty()) return -1;
  return count_turns(path);
}

}  // namespace antsar
