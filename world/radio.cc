#include "world/radio.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace antsar {

double path_loss(const RadioParams& p, double distance_m, int walls) {
  return 20.0 * std::log10(p.freq_mhz) + p.n * std::log10(std::max(distance_m, p.d0)) - 28.0 +
         p.wall_db * walls;
}

int wall_count(const Grid& grid, Cell a, Cell b) {
  return wall_count_if(a, b, [&grid](Cell c) { return grid.wall(c); });
}

double distance_m(const RadioParams& p, Cell a, Cell b) {
  const double dx = static_cast<double>(b.x) - a.x;
  const double dy = static_cast<double>(b.y) - a.y;
  return p.cell_size * std::sqrt(dx * dx + dy * dy);
}

std::optional<double> link_cost_from(const RadioParams& p, double d, int walls) {
  if (p.walls == WallModel::Impenetrable) {
    if (d > p.range || walls != 0) return std::nullopt;
    return d;
  }
  const double base = std::max(d, p.d0);
  const double d_eff = walls == 0 ? base : base * std::pow(10.0, p.wall_db * walls / p.n);
  if (d_eff > p.range) return std::nullopt;
  return d_eff;
}

std::optional<double> link_cost(const Grid& grid, const RadioParams& p, Cell a, Cell b) {
  return link_cost_if(p, a, b, [&grid](Cell c) { return grid.wall(c); });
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
