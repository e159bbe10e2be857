#include "launcher/sim/medium.h"

#include <algorithm>

namespace antsar {

Medium::Medium(const LinkTable& links, int agents)
    : links_(&links), n_(agents), words_((static_cast<size_t>(std::max(agents, 0)) + 63) / 64),
      cell_now_(agents, -1), cell_before_(agents, -1), slot_now_(links.grid().size(), -1),
      slot_before_(links.grid().size(), -1), heard_(agents, 0), fresh_begin_(agents + 1, 0), now_(agents), nobody_(words_, 0) {
  links_ = nullptr;
  relink(links);
}

void Medium::relink(const LinkTable& links) {
  if (&links == links_) return;
  links_ = &links;
  const int cells = links.grid().size();
  linked_cells_.clear();
  linked_cells_begin_.assign(static_cast<size_t>(cells) + 1, 0);
  for (int c = 0; c < cells; ++c) {
    linked_cells_begin_[c] = linked_cells_.size();
    for (const LinkTable::Link& l : links.links(c)) linked_cells_.push_back(l.cell);
  }
  linked_cells_begin_[cells] = linked_cells_.size();
}

const Medium::Word* Medium::range_of(int agent, const std::vector<int>& cell_of,
                                     const std::vector<int32_t>& slot_of, const std::vector<Word>& bits) const {
  const int c = cell_of[agent];
  if (c < 0) return nullptr;
  return bits.data() + static_cast<size_t>(slot_of[c]) * words_;
}

// The agents in range of each occupied cell. W: words per bitset known at
// compile time (0: words_), so the common teams' inner loops unroll.
template <size_t W>
void Medium::link_pass(size_t cells) {
  const size_t words = W ? W : words_;
  const int32_t* slot = slot_now_.data();
  const Word* occupants = occupants_.data();
  const int* linked_cells = linked_cells_.data();
  int* linked = linked_.data();
  size_t len = 0;
  for (size_t k = 0; k < cells; ++k) {
    Word* out = range_now_.data() + k * words;
    linked_begin_[k] = len;
    const int c = occupied_[k];
    // Known widths are ORed in registers (out[] would be a chain through memory).
    Word acc[W ? W : 1] = {};
    for (size_t x = linked_cells_begin_[c]; x < linked_cells_begin_[c + 1]; ++x) {
      const int other = linked_cells[x];
      const int32_t s = slot[other];
      linked[len] = other;
      len += s >= 0;
      // -1 (not occupied) as unsigned is above every row: min() picks the empty one.
      const Word* in = occupants + std::min<size_t>(static_cast<uint32_t>(s), cells) * words;
      if constexpr (W > 0) {
        for (size_t w = 0; w < W; ++w) acc[w] |= in[w];
      } else {
        for (size_t w = 0; w < words; ++w) out[w] |= in[w];
      }
    }
    if constexpr (W > 0)
      for (size_t w = 0; w < W; ++w) out[w] = acc[w];
  }
  linked_begin_[cells] = len;
}

// Per agent: whether anyone is in range, and who is in range now and was
// not at the update before.
template <size_t W>
void Medium::newcomer_pass() {
  const size_t words = W ? W : words_;
  // Written through a pointer, room for a whole team ensured per agent (an
  // agent has fewer than n_ newcomers): fresh_ is longer than its use,
  // which fresh_begin_ bounds.
  size_t at = 0;
  for (int i = 0; i < n_; ++i) {
    fresh_begin_[i] = at;
    heard_[i] = 0;
    const Word* now = range_of(i, cell_now_, slot_now_, range_now_);
    if (!now) continue;
    const Word* before = range_of(i, cell_before_, slot_before_, range_before_);
    if (!before) before = nobody_.data();
    // Grown by a quarter (resize writes every element: doubling would
    // fault in twice the pages the first, all-newcomers tick needs).
    if (fresh_.size() < at + static_cast<size_t>(n_)) fresh_.resize(at + n_ + at / 4);
    int* out = fresh_.data() + at;
    const size_t own = static_cast<size_t>(i / 64);
    const Word self = Word{1} << (i % 64);
    Word others = 0;
    for (size_t w = 0; w < words; ++w) {
      const Word mine = w == own ? self : 0;
      const Word here = now[w] & ~mine;
      others |= here;
      Word bits = here & ~before[w];
      while (bits) {
        *out++ = static_cast<int>(w * 64) + __builtin_ctzll(bits);
        bits &= bits - 1;
      }
    }
    at = static_cast<size_t>(out - fresh_.data());
    heard_[i] = others != 0;
  }
  fresh_begin_[n_] = at;
}

void Medium::update(std::span<const Cell> positions, const std::vector<bool>& participating) {
  const Grid& grid = links_->grid();
  std::swap(cell_now_, cell_before_);
  std::swap(slot_now_, slot_before_);
  std::swap(range_now_, range_before_);
  std::swap(occupied_, occupied_before_);
  for (int c : occupied_) slot_now_[c] = -1;  // both held the update before last
  occupied_.clear();
  // Occupied cells get slots in order of first occupant; occupants as bits.
  for (int i = 0; i < n_; ++i) {
    cell_now_[i] = -1;
    if (!participating[i]) continue;
    const int c = grid.index(positions[i]);
    cell_now_[i] = c;
    if (slot_now_[c] < 0) {
      slot_now_[c] = static_cast<int32_t>(occupied_.size());
      occupied_.push_back(c);
    }
  }
  const size_t cells = occupied_.size();
  occupants_.assign((cells + 1) * words_, 0);  // row `cells`: nobody (for cells not occupied)
  for (int i = 0; i < n_; ++i)
    if (cell_now_[i] >= 0)
      occupants_[static_cast<size_t>(slot_now_[cell_now_[i]]) * words_ + i / 64] |= Word{1} << (i % 64);
  // The agents in range of an occupied cell: the occupants of every cell it
  // links to (itself included).
  // Without branches on who is occupied (not predictable): a cell not
  // occupied ORs the empty row and is written to linked_ but not kept.
  range_now_.assign(cells * words_, 0);
  linked_begin_.assign(cells + 1, 0);
  size_t most = 0;
  for (int c : occupied_) most += linked_cells_begin_[c + 1] - linked_cells_begin_[c];
  if (linked_.size() < most) linked_.resize(most);
  if (words_ == 1) {
    link_pass<1>(cells);
    newcomer_pass<1>();
  } else if (words_ == 2) {
    link_pass<2>(cells);
    newcomer_pass<2>();
  } else {
    link_pass<0>(cells);
    newcomer_pass<0>();
  }
  lists_built_ = false;
}

std::span<const int> Medium::neighbours(int agent) const {
  if (!lists_built_) {
    for (int i = 0; i < n_; ++i) {
      auto& list = now_[i];
      list.clear();
      const Word* now = range_of(i, cell_now_, slot_now_, range_now_);
      if (!now) continue;
      for (size_t w = 0; w < words_; ++w) {
        Word bits = now[w];
        if (w == static_cast<size_t>(i / 64)) bits &= ~(Word{1} << (i % 64));
        while (bits) {
          list.push_back(static_cast<int>(w * 64) + __builtin_ctzll(bits));
          bits &= bits - 1;
        }
      }
    }
    lists_built_ = true;
  }
  return now_[agent];
}

}  // namespace antsar
