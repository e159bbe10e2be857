// Every seed of antsar and how it is derived, in one place. Same seeds,
// same bits: every program (antsar sim, antsar run, antsar sweep) derives
// them only here.
//
// A run has three:
//  - the run seed (scenario key `seed`, `--seed`): agent i draws its moves
//    from agent_stream(seed, i); a seeded kill ("kill 30% at ...", the k-th
//    fault of the schedule) picks its agents from fault_pick_state(seed, k).
//  - the layout seed: layout L of preset P is grown from layout_seed(P's
//    name, L), the same in every run of any seed.
//  - the fault seed (antsar run `--fault-seed`): whether the emulation's
//    fault layer loses, delays or duplicates one pheromone message is a hash
//    of (fault seed, what is decided, sender, receiver, tick, kind):
//    message_fault_hash. Both ends of a link compute it without talking.
// A sweep gives each of its runs a run seed from (experiment, setting,
// layout, repetition): sweep_run_seed.
#pragma once

#include <cstdint>

#include "world/rng.h"

namespace antsar {

// Agent `agent`'s random stream in the run of run seed `seed`.
constexpr Rng agent_stream(uint64_t seed, int agent) { return Rng::stream(seed, static_cast<uint64_t>(agent)); }

// The SplitMix64 state a seeded pick of agents starts from: the k-th fault
// (1-based) of the schedule in the run of run seed `seed`.
constexpr uint64_t fault_pick_state(uint64_t seed, int k) {
  return seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(k) + 0xFA17;
}

// The maze generator's seed for layout `layout` of the preset named `preset`.
constexpr uint64_t layout_seed(const char* preset, int layout) {
  return mix_seed(hash_name(preset), static_cast<uint64_t>(layout));
}

// The hash one fault decision on one pheromone message is drawn from
// (`salt` tells the decisions apart: loss, delay, duplicate).
constexpr uint64_t message_fault_hash(uint64_t fault_seed, uint64_t salt, int sender, int receiver, int64_t tick,
                                      int kind) {
  uint64_t h = mix_seed(fault_seed, salt);
  h = mix_seed(h, static_cast<uint64_t>(sender) << 32 | static_cast<uint32_t>(receiver));
  h = mix_seed(h, static_cast<uint64_t>(tick) << 8 | static_cast<uint64_t>(kind));
  return h;
}

// A sweep setting's hash: of its experiment's name and the setting's
// canonical text `key` (also the stem of its run ids).
constexpr uint64_t sweep_setting_hash(const char* experiment, const char* key) {
  return mix_seed(hash_name(experiment), hash_name(key));
}

// The run seed of repetition `repetition` on layout `layout` of setting
// `key` in experiment `experiment`: positive, never 0.
constexpr uint64_t sweep_run_seed(const char* experiment, const char* key, int layout, int repetition) {
  uint64_t s = sweep_setting_hash(experiment, key);
  s = mix_seed(s, static_cast<uint64_t>(layout));
  s = mix_seed(s, static_cast<uint64_t>(repetition));
  return (s >> 1) | 1;  // printed and parsed as text: positive and away from 0
}

}  // namespace antsar
