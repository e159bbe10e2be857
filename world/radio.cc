#include "world/radio.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace antsar {

double path_loss(const RadioParams& p, double distance_m, int walls) {
  return 20.0 * std::log10(p.freq_mhz) + p.n * std::log10(std::max(distance_m, p.d0)) - 28.0 +
         p.wall_db * walls;
}

// Supercover traversal between the centres of a and b in exact integer
// arithmetic. With dx = |bx-ax|, dy = |by-ay|, the segment crosses its i-th
// vertical cell boundary (i = 0..dx-1) at parameter t = (i + 1/2) / dx and its
// j-th horizontal boundary at t = (j + 1/2) / dy. Comparing
// (2i+1)*dy with (2j+1)*dx decides which comes first; equality is an exact
// corner crossing, where both side cells are touched before the diagonal step.
int wall_count(const Grid& grid, Cell a, Cell b) {
  const int64_t dx = std::llabs(static_cast<int64_t>(b.x) - a.x);
  const int64_t dy = std::llabs(static_cast<int64_t>(b.y) - a.y);
  const int sx = b.x > a.x ? 1 : -1;
  const int sy = b.y > a.y ? 1 : -1;
  int count = grid.wall(a) ? 1 : 0;
  Cell c = a;
  int64_t i = 0, j = 0;
  while (i < dx || j < dy) {
    int64_t cmp;  // < 0: vertical boundary first (step x), > 0: step y, 0: corner
    if (i == dx) {
      cmp = 1;
    } else if (j == dy) {
      cmp = -1;
    } else {
      const int64_t lhs = (2 * i + 1) * dy, rhs = (2 * j + 1) * dx;
      cmp = lhs < rhs ? -1 : (lhs > rhs ? 1 : 0);
    }
    if (cmp < 0) {
      c.x += sx;
      ++i;
    } else if (cmp > 0) {
      c.y += sy;
      ++j;
    } else {
      count += grid.wall({c.x + sx, c.y}) ? 1 : 0;
      count += grid.wall({c.x, c.y + sy}) ? 1 : 0;
      c.x += sx;
      c.y += sy;
      ++i;
      ++j;
    }
    count += grid.wall(c) ? 1 : 0;
  }
  return count;
}

double distance_m(const RadioParams& p, Cell a, Cell b) {
  const double dx = static_cast<double>(b.x) - a.x;
  const double dy = static_cast<double>(b.y) - a.y;
  return p.cell_size * std::sqrt(dx * dx + dy * dy);
}

std::optional<double> link_cost(const Grid& grid, const RadioParams& p, Cell a, Cell b) {
  const double d = distance_m(p, a, b);
  if (p.walls == WallModel::Impenetrable) {
    if (d > p.range) return std::nullopt;
    if (wall_count(grid, a, b) != 0) return std::nullopt;
    return d;
  }
  const double base = std::max(d, p.d0);
  if (base > p.range) return std::nullopt;  // walls only lengthen the link
  const int c = wall_count(grid, a, b);
  const double d_eff = c == 0 ? base : base * std::pow(10.0, p.wall_db * c / p.n);
  if (d_eff > p.range) return std::nullopt;
  return d_eff;
}

Eigen::ArrayXXd beacon_field(const Grid& grid, const RadioParams& p) {
  Eigen::ArrayXXd field(grid.height(), grid.width());
  const Cell t = grid.target();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Cell c{x, y};
      if (!grid.open(c)) {
        field(y, x) = -std::numeric_limits<double>::infinity();
      } else {
        field(y, x) = p.beacon_dbm - path_loss(p, distance_m(p, t, c), wall_count(grid, t, c));
      }
    }
  }
  return field;
}

}  // namespace antsar
