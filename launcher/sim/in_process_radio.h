// The in-process engine's radio: the whole team in one address space, so no
// payload is ever built. A sharing agent's deposit is noted in a table of
// this tick's deposits per cell (the deposits heard at one cell reduce to
// their maximum); each receiver's inbox is raised, tile by tile, to what
// its newcomers' catch-ups would carry (each sender's cells changed since
// the pair's last exchange), sender by sender, so a sender's tiles are
// fetched once for all its newcomers. Every payload is read from the
// post-deposit maps before anyone merges (carry() offers the whole tick,
// then each receiver takes its inbox and the deposits it hears), so the
// outcome does not depend on the order of delivery. The maps and the
// message counts are those of sending every payload in full
// (tests/sim/exchange_test.cc).
//
// An InProcessRadio keeps references to the team, the medium and the world
// it is given: all three must outlive it.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/controller.h"
#include "agent/map_memory.h"
#include "launcher/sim/exchange.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/world_state.h"

namespace antsar {

class InProcessRadio final : public Radio {
 public:
  // The radio of `team` (agent i is team[i]) over `medium`, which the
  // caller updates before each tick's exchange; `threads` for carry().
  InProcessRadio(std::vector<AgentController>& team, const Medium& medium, const WorldState& world, int threads);

  void begin(uint32_t tick) override;
  // `a` is one of the team's controllers (its place there is its id).
  void send(AgentController& a) override;
  void carry() override;

  // Agent `a` restarted with a fresh map: its own records of its exchanges
  // start empty, while its peers' records of it stand (they do not know).
  void forget(int a);

  // Messages carried so far and their bytes (message_bytes).
  int64_t sent() const { return sent_; }
  int64_t bytes() const { return bytes_; }

 private:
  // The two largest deposits of this tick in one cell, and whose the largest is.
  struct CellDeposits {
    float first = -1.0f, second = -1.0f;  // -1: none (map values are >= 0)
    int agent = -1;
  };
  int n() const { return static_cast<int>(team_.size()); }
  // Agent a's id, from where it sits in the team (team[i] is agent i), not
  // read from the controller: one cache line fewer per agent and tick.
  int id_of(const AgentController& a) const { return static_cast<int>(&a - team_.data()); }
  void order_sharers();
  void offer(int part);
  void merge(int j);
  void rebuild_receivers();
  static constexpr uint32_t kResortTicks = 4;

  std::vector<AgentController>& team_;
  const Medium& medium_;
  const WorldState& world_;
  int threads_;
  uint32_t tick_ = 0;
  std::vector<int> sharers_;              // this tick's, in the order they sent
  std::vector<PheromoneInbox> inbox_;     // per receiver: what it is offered this tick
  std::vector<int64_t> sizes_;            // per receiver: bytes of the catch-ups it was sent
  std::vector<CellDeposits> deposits_;    // per grid cell, this tick
  std::vector<int> deposit_cells_;        // cells with a deposit this tick
  // This tick's sharers as Morton code of the cell << 32 | id (one integer
  // compare orders them by cell, then id).
  std::vector<uint64_t> order_;
  // morton_code(c) == spread_x_[c.x] | spread_y_[c.y]: the grid's rows and
  // columns spread once, two loads a code.
  std::vector<uint32_t> spread_x_, spread_y_;
  std::vector<int> receivers_;                    // their ids, in that order
  std::vector<uint32_t> placed_;  // per agent: the last tick it was in order_ (0: never)
  std::vector<uint32_t> shared_;  // per agent: the last tick it sent (0: never)
  // carry()'s parts of the receivers (one per thread), each agent's part.
  int parts_ = 1;
  std::vector<int> part_;
  // Every pair's exchange record (the stamp of its last catch-up), row i
  // holding what sender i keeps of its receivers: a sender's loop reads one row.
  MapVector<uint32_t> cursors_;  // in the maps' pool (map_memory.h): read at random, like them
  int64_t sent_ = 0, bytes_ = 0;
};

// Inline: the engine calls it through exchange() for every agent and tick.
inline void InProcessRadio::send(AgentController& a) {
  const int i = id_of(a);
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

}  // namespace antsar
