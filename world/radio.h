// The radio model (SPEC section 2): ITU indoor path loss with a wall term,
// the supercover wall count, the beacon field and the link rule between two
// cells under the impenetrable or penetrable wall model.
#pragma once

#include <Eigen/Core>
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

// Euclidean distance between cell centres in metres.
double distance_m(const RadioParams& p, Cell a, Cell b);

// The link cost between cells a and b, or nullopt if there is no link:
// impenetrable: c == 0 and d <= R, cost d;
// penetrable: d_eff = max(d, d0) * 10^(w c / N) <= R, cost d_eff.
std::optional<double> link_cost(const Grid& grid, const RadioParams& p, Cell a, Cell b);

// RSSI(cell) = beacon_dbm - PL(d, c) from the target, for every open cell;
// wall cells hold -infinity. Indexed (y, x).
Eigen::ArrayXXd beacon_field(const Grid& grid, const RadioParams& p);

}  // namespace antsar
