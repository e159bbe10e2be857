// Helpers shared by the world tests.
#pragma once

#include <string>
#include <vector>

#include "world/grid.h"

namespace antsar::testing {

// Builds a grid from rows of '#', '.', 'S', 'T' without validation (crafted
// test grids need not be valid mazes).
inline Grid grid_from(const std::vector<std::string>& rows) {
  Grid g(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const char ch = rows[static_cast<size_t>(y)][static_cast<size_t>(x)];
      g.set_open({x, y}, ch != '#');
      if (ch == 'S') g.set_base({x, y});
      if (ch == 'T') g.set_target({x, y});
    }
  }
  return g;
}

}  // namespace antsar::testing
