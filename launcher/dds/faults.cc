#include "launcher/dds/faults.h"

#include <algorithm>

#include "world/seeds.h"

namespace antsar::emu {
namespace {

uint64_t hash(uint64_t seed, int sender, int receiver, int64_t tick, int kind, uint64_t salt) {
  return message_fault_hash(seed, salt, sender, receiver, tick, kind);
}

double unit(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }


// The settings in force at `tick`: the base ones, each raised by every
// window that holds the tick.
Faults::Window in_force(const Faults& f, int64_t tick, Cell where) {
  Faults::Window w{0, 0, f.loss, f.duplicate, f.delay_ms, f.jitter_ms, {}};
  for (const Faults::Window& x : f.windows) {
    if (tick < x.from || tick >= x.until || !x.region.inside(where.x, where.y)) continue;
    w.loss = std::max(w.loss, x.loss);
    w.duplicate = std::max(w.duplicate, x.duplicate);
    w.delay_ms = std::max(w.delay_ms, x.delay_ms);
    w.jitter_ms = std::max(w.jitter_ms, x.jitter_ms);
  }
  return w;
}

}  // namespace

void Faults::add_windows(const std::vector<FaultSpec>& faults) {
  for (const FaultSpec& f : faults)
    if (f.kind == FaultSpec::Kind::Loss) windows.push_back({f.tick, f.until, f.loss, f.duplicate, f.delay_ms, f.jitter_ms, f});
}

bool Faults::lost(int sender, int receiver, int64_t tick, int kind, Cell where) const {
  const double p = in_force(*this, tick, where).loss;
  return p > 0 && unit(hash(seed, sender, receiver, tick, kind, 1)) < p;
}

bool Faults::duplicated(int sender, int receiver, int64_t tick, int kind, Cell where) const {
  const double p = in_force(*this, tick, where).duplicate;
  return p > 0 && unit(hash(seed, sender, receiver, tick, kind, 2)) < p;
}

int Faults::delay(int sender, int receiver, int64_t tick, int kind, Cell where) const {
  const Window w = in_force(*this, tick, where);
  int d = w.delay_ms;
  if (w.jitter_ms > 0) {
    const uint64_t span = 2 * static_cast<uint64_t>(w.jitter_ms) + 1;
    d += static_cast<int>(hash(seed, sender, receiver, tick, kind, 3) % span) - w.jitter_ms;
  }
  return d < 0 ? 0 : d;
}

}  // namespace antsar::emu
