// The radio model (SPEC section 2): ITU indoor path loss with a wall term,
// the supercover wall count, the beacon field and the link rule between two
// cells under the impenetrable or penetrable wall model.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <optional>

#include "world/grid.h"

namespace antsar {

enum class WallModel { Impenetrable, Penetrable };

struct RadioParams {
  double freq_mhz = 2400.0;
  double n = 28.0;              // distance power loss coefficient N
  double wall_db = 4.4349;      // loss per wall cell, dB
  double d0 = 1.0;              // reference distance, m
  double beacon_dbm = 20.0;     // victim beacon power
  double range = 5.0;           // link range R, m
  double cell_size = 1.0;       // metres per cell
  WallModel walls = WallModel::Impenetrable;
};

// PL(d, c) = 20 log10(f) + N log10(max(d, d0)) - 28 + w c   [dB]
double path_loss(const RadioParams& p, double distance_m, int walls);

// Number of wall cells touched by the straight segment between the centres
// of a and b (supercover: every cell the segment touches, corners included).
// Cells outside the grid count as wall.
int wall_count(const Grid& grid, Cell a, Cell b);
// The same count with `is_wall(Cell)` deciding what a wall is (an agent
// judging walls from its own map counts the cells it does not know).
template <class IsWall>
int wall_count_if(Cell a, Cell b, IsWall is_wall);

// Euclidean distance between cell centres in metres.
double distance_m(const RadioParams& p, Cell a, Cell b);

// The link cost between cells a and b, or nullopt if there is no link:
// impenetrable: c == 0 and d <= R, cost d;
// penetrable: d_eff = max(d, d0) * 10^(w c / N) <= R, cost d_eff.
std::optional<double> link_cost(const Grid& grid, const RadioParams& p, Cell a, Cell b);
// The same rule with walls judged by `is_wall(Cell)`.
template <class IsWall>
std::optional<double> link_cost_if(const RadioParams& p, Cell a, Cell b, IsWall is_wall);

// RSSI(cell) = beacon_dbm - PL(d, c) from the target, for every open cell;
// wall cells hold -infinity. Indexed (y, x).
Eigen::ArrayXXd beacon_field(const Grid& grid, const RadioParams& p);

// ---- templates -------------------------------------------------------------

// Supercover traversal between the centres of a and b in exact integer
// arithmetic. With dx = |bx-ax|, dy = |by-ay|, the segment crosses its i-th
// vertical cell boundary (i = 0..dx-1) at parameter t = (i + 1/2) / dx and its
// j-th horizontal boundary at t = (j + 1/2) / dy. Comparing
// (2i+1)*dy with (2j+1)*dx decides which comes first; equality is an exact
// corner crossing, where both side cells are touched before the diagonal step.
template <class IsWall>
int wall_count_if(Cell a, Cell b, IsWall is_wall) {
  const int64_t dx = b.x > a.x ? int64_t{b.x} - a.x : int64_t{a.x} - b.x;
  const int64_t dy = b.y > a.y ? int64_t{b.y} - a.y : int64_t{a.y} - b.y;
  const int sx = b.x > a.x ? 1 : -1;
  const int sy = b.y > a.y ? 1 : -1;
  int count = is_wall(a) ? 1 : 0;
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
      count += is_wall(Cell{c.x + sx, c.y}) ? 1 : 0;
      count += is_wall(Cell{c.x, c.y + sy}) ? 1 : 0;
      c.x += sx;
      c.y += sy;
      ++i;
      ++j;
    }
    count += is_wall(c) ? 1 : 0;
  }
  return count;
}

// The link rule once distance and wall count are known.
std::optional<double> link_cost_from(const RadioParams& p, double distance_m, int walls);

template <class IsWall>
std::optional<double> link_cost_if(const RadioParams& p, Cell a, Cell b, IsWall is_wall) {
  const double d = distance_m(p, a, b);
  // Walls only lengthen a link: beyond range no count is needed.
  if (std::max(d, p.walls == WallModel::Impenetrable ? 0.0 : p.d0) > p.range) return std::nullopt;
  return link_cost_from(p, d, wall_count_if(a, b, is_wall));
}

}  // namespace antsar
