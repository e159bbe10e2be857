// Seeded, deterministic fault decisions for pheromone traffic, made in the
// transport layer (never in the agents' logic). Loss and delay are decided
// by the receiving side from a hash of (seed, sender, receiver, tick, kind),
// so a receiver knows at once which messages it will never see and does not
// wait for them; duplicates are sent by the sending side.
#pragma once

#include <cstdint>

namespace antsar::emu {

struct Faults {
  double loss = 0.0;       // probability a pheromone message is lost, per receiver
  double duplicate = 0.0;  // probability a message is sent twice
  int delay_ms = 0;        // extra latency before a received message is merged
  int jitter_ms = 0;       // uniform +- jitter on top of delay
  uint64_t seed = 1;

  bool any() const { return loss > 0 || duplicate > 0 || delay_ms > 0 || jitter_ms > 0; }
  bool lost(int sender, int receiver, int64_t tick, int kind) const;
  bool duplicated(int sender, int receiver, int64_t tick, int kind) const;
  int delay(int sender, int receiver, int64_t tick, int kind) const;
};

}  // namespace antsar::emu
