// Precomputed links: for every open cell, the open cells it links to (within
// range under the wall model) and the cost. Built once per maze, it turns
// "who hears whom" into a table lookup. Invariant: symmetric, and a cell
// links to itself (cost 0 impenetrable, max(0,d0) penetrable).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "world/grid.h"
#include "world/radio.h"

namespace antsar {

class LinkTable {
 public:
  struct Link {
    int32_t cell;  // grid index of the other cell
    double cost;   // link cost in metres
  };

  LinkTable(const Grid& grid, const RadioParams& params);

  // Links of the open cell with grid index `cell`, sorted by cell index.
  std::span<const Link> links(int cell) const {
    return {links_.data() + offsets_[cell], links_.data() + offsets_[cell + 1]};
  }
  // Cost of the link between grid indices a and b, or a negative number if
  // none (binary search in a's list).
  double cost(int a, int b) const;
  // A copy without the links between cells a != b for which cut(a, b) (grid
  // indices, asked with a < b): a radio partition. Every cell
  // keeps its link to itself, and the copy stays symmetric and sorted.
  LinkTable without(const std::function<bool(int a, int b)>& cut) const;
  const Grid& grid() const { return *grid_; }
  const RadioParams& params() const { return params_; }

 private:
  LinkTable() = default;
  const Grid* grid_ = nullptr;
  RadioParams params_;
  std::vector<uint32_t> offsets_;  // size grid.size() + 1
  std::vector<Link> links_;
};

}  // namespace antsar
