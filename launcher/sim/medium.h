// The radio medium for pheromone messages: who hears whom this tick, and
// who has just come into range (not in range at the previous update).
// Swappable and separate from the agents' logic; links come from the
// LinkTable (SPEC section 2, either wall model).
// Kept as bitsets of agents: one per occupied cell (the agents in range of
// that cell, found by ORing the occupants of every cell it links to), so a
// dense swarm costs words, not pairs. Newcomers are "in range now and not
// before", a word-wise and-not.
// Invariant: neighbour and newcomer lists are sorted by agent id; in range
// is symmetric; an agent is never its own neighbour.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "world/cell.h"
#include "world/link_table.h"

namespace antsar {

class Medium {
 public:
  // Keeps a pointer to `links`, which must outlive the medium (or its next
  // relink()).
  Medium(const LinkTable& links, int agents);

  // From the next update on, links come from `links` (a table of the same
  // grid, which must outlive its use here): a radio cut begins or ends.
  void relink(const LinkTable& links);

  // Recomputes who is in range among agents with participating[i] true.
  void update(std::span<const Cell> positions, const std::vector<bool>& participating);

  // Whether anyone is in range of the agent.
  bool heard(int agent) const { return heard_[agent]; }
  std::span<const int> neighbours(int agent) const;  // built on first use after an update
  std::span<const int> newcomers(int agent) const {
    return std::span<const int>(fresh_.data() + fresh_begin_[agent], fresh_begin_[agent + 1] - fresh_begin_[agent]);
  }
  // The occupied cells the agent's cell links to (its own included), in no
  // particular order: where everything it hears this tick comes from.
  // Empty for an agent not participating.
  std::span<const int> occupied_in_range(int agent) const {
    const int c = cell_now_[agent];
    if (c < 0) return {};
    const auto k = static_cast<size_t>(slot_now_[c]);
    return std::span<const int>(linked_.data() + linked_begin_[k], linked_begin_[k + 1] - linked_begin_[k]);
  }

 private:
  using Word = uint64_t;
  template <size_t W>
  void link_pass(size_t cells);
  template <size_t W>
  void newcomer_pass();
  const Word* range_of(int agent, const std::vector<int>& cell_of, const std::vector<int32_t>& slot_of,
                       const std::vector<Word>& bits) const;

  const LinkTable* links_;
  int n_;
  size_t words_;
  // This update's and the previous one's: per agent its cell (-1 when not
  // participating), per occupied cell its slot in `range` (-1 otherwise),
  // and per slot the agents in range of that cell.
  std::vector<int> cell_now_, cell_before_;
  std::vector<int32_t> slot_now_, slot_before_;
  std::vector<Word> occupants_, range_now_, range_before_;
  std::vector<int> occupied_, occupied_before_;  // cells occupied, in slot order
  // Per slot of this update: the occupied cells it links to, as
  // linked_[linked_begin_[k] .. linked_begin_[k + 1]).
  std::vector<int> linked_;
  std::vector<size_t> linked_begin_;
  // Per grid cell the cells it links to (the link table's, without costs):
  // linked_cells_[linked_cells_begin_[c] .. linked_cells_begin_[c + 1]).
  std::vector<int> linked_cells_;
  std::vector<size_t> linked_cells_begin_;
  std::vector<char> heard_;
  // Per agent its newcomers, as fresh_[fresh_begin_[i] .. fresh_begin_[i + 1]).
  std::vector<int> fresh_;
  std::vector<size_t> fresh_begin_;
  mutable std::vector<std::vector<int>> now_;
  std::vector<Word> nobody_;  // all zero: the range before of an agent that was not in the medium
  mutable bool lists_built_ = false;
};

}  // namespace antsar
