// The radio medium for pheromone messages: who hears whom this tick, and
// who has just come into range (not in range at the previous update).
// Swappable and separate from the agents' logic; links come from the
// LinkTable (SPEC section 2, either wall model).
// Invariant: neighbour lists are sorted by agent id and symmetric.
#pragma once

#include <span>
#include <vector>

#include "world/cell.h"
#include "world/link_table.h"

namespace antsar {

class Medium {
 public:
  Medium(const LinkTable& links, int agents);

  // Recomputes the neighbour lists among agents with participating[i] true.
  void update(std::span<const Cell> positions, const std::vector<bool>& participating);

  std::span<const int> neighbours(int agent) const { return now_[agent]; }
  std::span<const int> newcomers(int agent) const { return fresh_[agent]; }

 private:
  const LinkTable* links_;
  std::vector<std::vector<int>> now_, before_, fresh_;
  std::vector<int> head_, next_;
};

}  // namespace antsar
