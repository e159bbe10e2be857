// Seeded, deterministic fault decisions for pheromone traffic, made in the
// transport layer (never in the agents' logic). Loss and delay are decided
// by the receiving side from a hash of (seed, sender, receiver, tick, kind),
// so a receiver knows at once which messages it will never see and does not
// wait for them; duplicates are sent by the sending side.
#pragma once

#include <cstdint>
#include <vector>

#include "launcher/sim/fault_schedule.h"
#include "world/cell.h"

namespace antsar::emu {

struct Faults {
  double loss = 0.0;       // probability a pheromone message is lost, per receiver
  double duplicate = 0.0;  // probability a message is sent twice
  int delay_ms = 0;        // extra latency before a received message is merged
  int jitter_ms = 0;       // uniform +- jitter on top of delay
  uint64_t seed = 1;
  // Windows of ticks [from, until) in which each setting is raised to the
  // window's own (the scenario's `loss ... from T1 to T2` faults).
  struct Window {
    int64_t from = 0, until = 0;
    double loss = 0.0, duplicate = 0.0;
    int delay_ms = 0, jitter_ms = 0;
    FaultSpec region;  // where it holds (FaultSpec::inside)
  };
  std::vector<Window> windows;
  // Adds a window for every Loss fault of the schedule.
  void add_windows(const std::vector<FaultSpec>& faults);

  bool any() const { return loss > 0 || duplicate > 0 || delay_ms > 0 || jitter_ms > 0 || !windows.empty(); }
  // `where`: the receiver's cell (a duplicate: the sender's), for windows
  // with a region.
  bool lost(int sender, int receiver, int64_t tick, int kind, Cell where = {}) const;
  bool duplicated(int sender, int receiver, int64_t tick, int kind, Cell where = {}) const;
  int delay(int sender, int receiver, int64_t tick, int kind, Cell where = {}) const;
};

}  // namespace antsar::emu
