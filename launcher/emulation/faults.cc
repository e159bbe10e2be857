#include "launcher/emulation/faults.h"

#include "world/rng.h"

namespace antsar::emu {
namespace {

uint64_t hash(uint64_t seed, int sender, int receiver, int64_t tick, int kind, uint64_t salt) {
  uint64_t h = mix_seed(seed, salt);
  h = mix_seed(h, static_cast<uint64_t>(sender) << 32 | static_cast<uint32_t>(receiver));
  h = mix_seed(h, static_cast<uint64_t>(tick) << 8 | static_cast<uint64_t>(kind));
  return h;
}

double unit(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

}  // namespace

bool Faults::lost(int sender, int receiver, int64_t tick, int kind) const {
  return loss > 0 && unit(hash(seed, sender, receiver, tick, kind, 1)) < loss;
}

bool Faults::duplicated(int sender, int receiver, int64_t tick, int kind) const {
  return duplicate > 0 && unit(hash(seed, sender, receiver, tick, kind, 2)) < duplicate;
}

int Faults::delay(int sender, int receiver, int64_t tick, int kind) const {
  int d = delay_ms;
  if (jitter_ms > 0) {
    const uint64_t span = 2 * static_cast<uint64_t>(jitter_ms) + 1;
    d += static_cast<int>(hash(seed, sender, receiver, tick, kind, 3) % span) - jitter_ms;
  }
  return d < 0 ? 0 : d;
}

}  // namespace antsar::emu
