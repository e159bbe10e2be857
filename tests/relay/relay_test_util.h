// Helpers shared by the relay tests: crafted grids, a grid + link table that
// stay together, random agent layouts and a Floyd-Warshall reference.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "relay/agent_graph.h"
#include "world/grid.h"
#include "world/link_table.h"
#include "world/radio.h"
#include "world/rng.h"

namespace antsar::relay_test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A W x H grid with a wall border and an open interior; base (1,1).
inline Grid room(int w, int h) {
  Grid g(w, h);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) g.set_open({x, y}, true);
  g.set_base({1, 1});
  g.set_target({w - 2, h - 2});
  return g;
}

// Rows of '#' (wall) and anything else (open); no validation.
inline Grid grid_from(const std::vector<std::string>& rows) {
  Grid g(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) g.set_open({x, y}, rows[static_cast<size_t>(y)][static_cast<size_t>(x)] != '#');
  return g;
}

// A grid and its link table (which points at the grid): built in place,
// never copied or moved.
struct Scene {
  Scene(Grid g, const RadioParams& p) : grid(std::move(g)), links(grid, p) {}
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Grid grid;
  LinkTable links;
};

inline RadioParams radio(WallModel walls, double range = 5.0) {
  RadioParams p;
  p.walls = walls;
  p.range = range;
  return p;
}

inline std::vector<Cell> open_cells(const Grid& g) {
  std::vector<Cell> cells;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.open({x, y})) cells.push_back({x, y});
  return cells;
}

inline std::vector<Cell> random_positions(Rng& rng, const Grid& g, int n) {
  const auto cells = open_cells(g);
  std::vector<Cell> pos;
  for (int i = 0; i < n; ++i) pos.push_back(cells[rng.below(cells.size())]);
  return pos;
}

// Random room with some interior walls.
inline Grid random_room(Rng& rng, int w, int h, double wall_share) {
  Grid g = room(w, h);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x)
      if (!(x == 1 && y == 1) && rng.uniform() < wall_share) g.set_open({x, y}, false);
  return g;
}

// All-pairs cheapest costs over the graph's edges where only nodes with
// allowed[k] may be intermediate (Floyd-Warshall restricted to those k).
inline std::vector<std::vector<double>> floyd(const AgentGraph& g, const std::vector<bool>& allowed) {
  const int n = g.nodes();
  std::vector<std::vector<double>> d(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(n), kInf));
  for (int a = 0; a < n; ++a) {
    d[a][a] = 0.0;
    for (const Edge& e : g.edges(a)) d[a][e.to] = std::min(d[a][e.to], e.cost);
  }
  for (int k = 0; k < n; ++k) {
    if (!allowed[k]) continue;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
  }
  return d;
}

}  // namespace antsar::relay_test
