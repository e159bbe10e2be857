// An agent's home distances (SPEC section 4): for every cell, the length in
// steps of the shortest 4-connected path to the base through the cells the
// agent's own map knows. It is the length of home_path(), kept as one BFS
// field from the base that is rebuilt only when the set of known cells has
// changed, so asking every tick costs a lookup.
// Invariant: distance(from) == home_path(map, width, from, base).size() - 1,
// or kNoWayHome where home_path finds no way. One field serves one map
// object for its life (its known_version() never repeats).
#pragma once

#include <climits>
#include <cstdint>
#include <vector>

#include "agent/pheromone_map.h"
#include "world/cell.h"

namespace antsar {

inline constexpr int kNoWayHome = INT_MAX;

class HomeField {
 public:
  // Steps from `from` to `base` through known cells (`from` and `base`
  // themselves need not be known), on a grid `width` cells wide.
  int distance(const PheromoneMap& map, int width, Cell from, Cell base);

 private:
  void rebuild(const PheromoneMap& map, int width, Cell base);

  std::vector<int32_t> dist_;  // per grid cell, -1 = not reached
  uint64_t version_ = 0;
  Cell base_{-1, -1};
  int width_ = 0;
  bool built_ = false;
};

}  // namespace antsar
