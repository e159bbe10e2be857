// The way back to base over the cells an agent's own map knows.
#pragma once

#include <vector>

#include "agent/pheromone_map.h"
#include "world/cell.h"

namespace antsar {

// Shortest 4-connected path from `from` to `base` (both included) through
// cells with a non-zero value in `map` (plus `from` and `base` themselves;
// `base` may be any goal, such as a relay point),
// on a grid `width` cells wide; BFS with the fixed order E, W, N, S.
// Empty if the map knows no way.
std::vector<Cell> home_path(const PheromoneMap& map, int width, Cell from, Cell base);

}  // namespace antsar
