// Shortest paths on the open grid and the maze complexity metric.
#pragma once

#include <vector>

#include "world/grid.h"

namespace antsar {

// BFS shortest 4-connected open path from a to b, both ends included; empty if
// none. Tie-break: neighbours are expanded in the fixed order E, W, N, S, so
// the path is unique for a given grid.
std::vector<Cell> shortest_path(const Grid& grid, Cell a, Cell b);

// Number of 90-degree turns along a path (a direction change between
// consecutive steps counts one).
int count_turns(const std::vector<Cell>& path);

// SPEC's complexity: turns along shortest_path(base, target); -1 if none.
int complexity(const Grid& grid);

}  // namespace antsar
