// The in-process engine's radio: the whole team in one address space, so no
// payload is ever built. A sharing agent's deposit is noted in a table of
// this tick's deposits per cell (the deposits heard at one cell reduce to
// their maximum); each receiver's inbox is raised, tile by tile, to what
// its newcomers' catch-ups would carry (each sender's cells changed since
// the pair's last exchange), and merged when it collects. Every payload is
// read from the post-deposit maps before anyone merges, so the outcome
// does not depend on the order of delivery. The maps and the message
// counts are those of sending every payload in full (tests/sim).
//
// An InProcessRadio keeps references to the team, the medium and the world
// it is given: all three must outlive it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "agent/controller.h"
#include "launcher/sim/exchange.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/world_state.h"

namespace antsar {

class InProcessRadio : public Radio {
 public:
  // The radio of `team` (agent i is team[i]) over `medium`, which the
  // caller updates before each tick's exchange; `threads` for carry().
  InProcessRadio(std::vector<AgentController>& team, const Medium& medium, const WorldState& world, int threads);

  void begin(uint32_t tick) override;
  void send(AgentController& a) override;
  void carry() override;
  void collect(AgentController& a) override;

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
  void order_sharers();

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
  std::vector<std::pair<uint32_t, int>> order_;  // (Morton code of the cell, id) of this tick's sharers
  std::vector<uint32_t> placed_;  // per agent: the last tick it was in order_ (0: never)
  std::vector<uint32_t> shared_;  // per agent: the last tick it sent (0: never)
  // Every pair's exchange record (the stamp of its last catch-up), row j
  // holding what j's senders keep of j: a receiver's loop reads one row.
  std::vector<uint32_t> cursors_;
  int64_t sent_ = 0, bytes_ = 0;
};

}  // namespace antsar
