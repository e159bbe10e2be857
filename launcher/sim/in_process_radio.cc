#include "launcher/sim/in_process_radio.h"

#include <algorithm>

#include "launcher/sim/parallel.h"
#include "launcher/sim/result.h"
#include "world/cell.h"

namespace antsar {

InProcessRadio::InProcessRadio(std::vector<AgentController>& team, const Medium& medium, const WorldState& world,
                               int threads)
    : team_(team), medium_(medium), world_(world), threads_(threads), deposits_(world.grid().size()),
      placed_(team.size(), 0), shared_(team.size(), 0), part_(team.size(), 0), cursors_(team.size() * team.size(), 0) {
  for (int x = 0; x < world.grid().width(); ++x) spread_x_.push_back(morton_code({x, 0}));
  for (int y = 0; y < world.grid().height(); ++y) spread_y_.push_back(morton_code({0, y}));
  inbox_.reserve(team_.size());
  for (const auto& a : team_) inbox_.emplace_back(a.map());
  sharers_.reserve(team_.size());
}

void InProcessRadio::begin(uint32_t tick) {
  tick_ = tick;
  sharers_.clear();
  for (int c : deposit_cells_) deposits_[c] = CellDeposits{};
  deposit_cells_.clear();
}

// Receivers in (about) the Morton order of their cells: neighbours'
// catch-ups come from the same few senders, whose maps then stay in cache.
// Every receiver's outcome is independent of the order. Last tick's order
// is kept (minus those no longer sharing, plus new ones at the end) and,
// agents moving a cell a tick, insertion-sorted now and then.
void InProcessRadio::order_sharers() {
  const auto key = [this](int j) {
    const Cell c = world_.position(j);
    return uint64_t{spread_x_[c.x] | spread_y_[c.y]} << 32 | static_cast<uint32_t>(j);
  };
  size_t kept = 0;
  for (const uint64_t k : order_) {
    const int j = static_cast<int>(k & 0xffffffffu);
    if (shared_[j] != tick_ || placed_[j] != tick_ - 1) continue;
    placed_[j] = tick_;
    order_[kept++] = key(j);
  }
  order_.resize(kept);
  for (int j : sharers_) {
    if (placed_[j] != tick_) {
      placed_[j] = tick_;
      order_.push_back(key(j));
    }
  }
  // Sorted every kResortTicks ticks: in between the order stays near enough
  // (measured on the M3 run of 100 agents to discovery: 1.3% faster than
  // sorting every tick).
  if (tick_ % kResortTicks != 0) return rebuild_receivers();
  for (size_t k = 1; k < order_.size(); ++k) {
    const auto x = order_[k];
    size_t m = k;
    for (; m > 0 && x < order_[m - 1]; --m) order_[m] = order_[m - 1];
    order_[m] = x;
  }
  rebuild_receivers();
}

void InProcessRadio::rebuild_receivers() {
  receivers_.clear();
  for (const uint64_t k : order_) receivers_.push_back(static_cast<int>(k & 0xffffffffu));
}

// Sender by sender, in the receivers' order: a sender's tiles come from
// memory once a tick and then from the cache for each of its newcomers (j
// is new to i exactly when i is new to j: in range is symmetric). Writes
// the inboxes, sizes and exchange records of part `part`'s receivers only,
// so the parts can run at once (every sender's map is only read).
void InProcessRadio::offer(int part) {
  const uint32_t tick = tick_;
  const int count = static_cast<int>(receivers_.size());
  const bool all = parts_ == 1;
  for (int k = 0; k < count; ++k) {
    const int i = receivers_[k];
    if (k + 1 < count) {  // the next sender's exchange records, ahead of need
      const int next = receivers_[k + 1];
      const uint32_t* ahead = cursors_.data() + static_cast<size_t>(next) * n();
      for (int j : medium_.newcomers(next)) __builtin_prefetch(ahead + j);
    }
    const AgentController& sender = team_[i];
    uint32_t* row = cursors_.data() + static_cast<size_t>(i) * n();
    for (int j : medium_.newcomers(i))
      if (all || part_[j] == part)
        sizes_[j] += message_bytes(InProcessExchange::offer_kept(sender, row[j], tick, inbox_[j]));
  }
}

// The catch-ups offered (offer()), then the counts (a catch-up per
// newcomer, a deposit per agent someone hears), then the merges.
void InProcessRadio::carry() {
  order_sharers();
  sizes_.assign(n(), 0);
  const int count = static_cast<int>(receivers_.size());
  parts_ = std::max(1, std::min(threads_, count));
  if (parts_ > 1)
    for (int k = 0; k < count; ++k) part_[receivers_[k]] = static_cast<int>(static_cast<int64_t>(k) * parts_ / count);
  for_each_agent(parts_, threads_, [&](int p) { offer(p); });
  for (int j : sharers_) {
    sent_ += static_cast<int64_t>(medium_.newcomers(j).size());
    bytes_ += sizes_[j];
  }
  for (int i = 0; i < n(); ++i) {
    if (!medium_.heard(i)) continue;
    ++sent_;
    bytes_ += message_bytes(1);
  }
  // Every payload has been read: the receivers merge, in the same order.
  for_each_agent(count, threads_, [&](int k) { merge(receivers_[k]); });
}

// The catch-ups offered, then the deposits heard, from this tick's record
// of them (the maps have been read): only occupied cells in range can have
// one, and an agent never hears its own.
void InProcessRadio::merge(int j) {
  AgentController& a = team_[j];
  const uint32_t tick = tick_;
  // Only a newcomer's catch-ups fill an inbox (j heard from i exactly when
  // i is new to j): without one, the take has nothing to merge.
  if (!medium_.newcomers(j).empty()) InProcessExchange::take(a, inbox_[j], tick);
  const CellDeposits* deposits = deposits_.data();  // held in a register across the merges
  for (int c : medium_.occupied_in_range(j)) {
    const CellDeposits& d = deposits[c];
    InProcessExchange::hear(a, static_cast<uint32_t>(c), d.agent == j ? d.second : d.first, tick);
  }
}

void InProcessRadio::forget(int a) {
  inbox_[a] = PheromoneInbox(team_[a].map());
  for (int j = 0; j < n(); ++j) cursors_[static_cast<size_t>(a) * n() + j] = 0;
}

}  // namespace antsar
