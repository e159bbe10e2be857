#include "launcher/sim/in_process_radio.h"

#include "launcher/sim/parallel.h"
#include "launcher/sim/result.h"
#include "world/cell.h"

namespace antsar {

InProcessRadio::InProcessRadio(std::vector<AgentController>& team, const Medium& medium, const WorldState& world,
                               int threads)
    : team_(team), medium_(medium), world_(world), threads_(threads), deposits_(world.grid().size()),
      placed_(team.size(), 0), shared_(team.size(), 0), cursors_(team.size() * team.size(), 0) {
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

void InProcessRadio::send(AgentController& a) {
  const int i = a.id();
  sharers_.push_back(i);
  shared_[i] = tick_;
  const PheromoneEntry e = a.last_deposit();
  CellDeposits& d = deposits_[e.cell];
  if (d.agent < 0) deposit_cells_.push_back(static_cast<int>(e.cell));
  if (e.value > d.first) {
    d.second = d.first;
    d.first = e.value;
    d.agent = i;
  } else if (e.value > d.second) {
    d.second = e.value;
  }
}

// Receivers in the Morton order of their cells: neighbours' catch-ups come
// from the same few senders, whose maps then stay in cache. Every
// receiver's outcome is independent of the order. Agents move a cell a
// tick, so last tick's order is nearly sorted: it is kept (minus those no
// longer sharing, plus new ones) and insertion-sorted.
void InProcessRadio::order_sharers() {
  size_t kept = 0;
  for (auto& [code, j] : order_) {
    if (shared_[j] != tick_ || placed_[j] != tick_ - 1) continue;
    placed_[j] = tick_;
    order_[kept++] = {morton_code(world_.position(j)), j};
  }
  order_.resize(kept);
  for (int j : sharers_) {
    if (placed_[j] != tick_) {
      placed_[j] = tick_;
      order_.push_back({morton_code(world_.position(j)), j});
    }
  }
  for (size_t k = 1; k < order_.size(); ++k) {
    const auto x = order_[k];
    size_t m = k;
    for (; m > 0 && x < order_[m - 1]; --m) order_[m] = order_[m - 1];
    order_[m] = x;
  }
}

// Per receiver: what its newcomers offer it (reads the senders' maps,
// writes its inbox and that pair's exchange record), then the counts:
// a catch-up per newcomer, a deposit per agent someone hears.
void InProcessRadio::carry() {
  order_sharers();
  sizes_.assign(n(), 0);
  const uint32_t tick = tick_;
  for_each_agent(static_cast<int>(order_.size()), threads_, [&](int k) {
    const int j = order_[k].second;
    PheromoneInbox& inbox = inbox_[j];
    if (k + 1 < static_cast<int>(order_.size())) {  // the next receiver's exchange records, ahead of need
      const int next = order_[k + 1].second;
      const uint32_t* row = cursors_.data() + static_cast<size_t>(next) * n();
      for (int i : medium_.newcomers(next)) {
        __builtin_prefetch(row + i);
        team_[i].map().prefetch();
      }
    }
    int64_t b = 0;
    uint32_t* row = cursors_.data() + static_cast<size_t>(j) * n();
    for (int i : medium_.newcomers(j)) b += message_bytes(InProcessExchange::offer_kept(team_[i], row[i], tick, inbox));
    sizes_[j] = b;
  });
  for (int j : sharers_) {
    sent_ += static_cast<int64_t>(medium_.newcomers(j).size());
    bytes_ += sizes_[j];
  }
  for (int i = 0; i < n(); ++i) {
    if (!medium_.heard(i)) continue;
    ++sent_;
    bytes_ += message_bytes(1);
  }
}

// The catch-ups offered, then the deposits heard, from this tick's record
// of them (the maps have been read): only occupied cells in range can have
// one, and an agent never hears its own.
void InProcessRadio::collect(AgentController& a) {
  const int j = a.id();
  InProcessExchange::take(a, inbox_[j], tick_);
  for (int c : medium_.occupied_in_range(j)) {
    const CellDeposits& d = deposits_[c];
    InProcessExchange::hear(a, static_cast<uint32_t>(c), d.agent == j ? d.second : d.first, tick_);
  }
}

void InProcessRadio::forget(int a) {
  inbox_[a] = PheromoneInbox(team_[a].map());
  for (int j = 0; j < n(); ++j) cursors_[static_cast<size_t>(j) * n() + a] = 0;
}

}  // namespace antsar
