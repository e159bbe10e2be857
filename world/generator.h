// Perfect-maze generation by the growing-tree algorithm (SPEC section 1).
// Rooms are the odd cells (2i+1, 2j+1) of a W x H grid (W, H odd); carving
// joins rooms through the wall cell between them. Each iteration picks the
// newest active room with probability p, a uniformly random active room
// otherwise, and carves to a random unvisited neighbour room.
// Invariant: with braid = 0 the open cells form a tree (exactly one path
// between any two open cells); the result depends only on the arguments.
#pragma once

#include <cstdint>

#include "world/grid.h"

namespace antsar {

struct GeneratorParams {
  int width = 27;      // odd, >= 5
  int height = 27;     // odd, >= 5
  double p = 0.7;      // probability of picking the newest active room
  double braid = 0.0;  // share of dead ends opened to make loops, [0, 1]
  uint64_t seed = 1;
};

// Base (1,1), target (W-2, H-2).
Grid generate_maze(const GeneratorParams& params);

}  // namespace antsar
