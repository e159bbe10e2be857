// Deterministic random numbers: xoshiro256** seeded through SplitMix64.
// Invariant: the same (seed, stream) pair yields the same sequence on every
// platform and build, so runs are reproducible bit for bit. The standard
// library's distributions are not used because their output is not portable.
#pragma once

#include <cstdint>

namespace antsar {

constexpr uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Mixes several words into one seed (order matters).
constexpr uint64_t mix_seed(uint64_t a, uint64_t b) {
  uint64_t s = a ^ (b * 0xD1342543DE82EF95ull + 0x2545F4914F6CDD1Dull);
  splitmix64(s);
  return splitmix64(s);
}

// Stable 64-bit FNV-1a hash of a string, for seeding from names.
constexpr uint64_t hash_name(const char* s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (; *s; ++s) h = (h ^ static_cast<uint8_t>(*s)) * 0x100000001b3ull;
  return h;
}

class Rng {
 public:
  explicit constexpr Rng(uint64_t seed = 1) {
    uint64_t st = seed;
    for (auto& w : s_) w = splitmix64(st);
  }
  // Stream `stream` of the run seeded with `seed` (e.g. one per agent).
  static constexpr Rng stream(uint64_t seed, uint64_t stream) {
    return Rng(mix_seed(seed, stream + 1));
  }

  constexpr uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform integer in [0, n), n > 0 (Lemire's method without bias).
  uint64_t below(uint64_t n) {
    unsigned __int128 m = static_cast<unsigned __int128>(next()) * n;
    uint64_t l = static_cast<uint64_t>(m);
    if (l < n) {
      const uint64_t t = -n % n;
      while (l < t) {
        m = static_cast<unsigned __int128>(next()) * n;
        l = static_cast<uint64_t>(m);
      }
    }
    return static_cast<uint64_t>(m >> 64);
  }

 private:
  static constexpr uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4]{};
};

}  // namespace antsar
