// The roulette wheel: picks index i with probability w_i / sum(w).
#pragma once

#include <cstddef>
#include <span>

namespace antsar {

// u in [0, 1). Returns the first i with u * sum(w) < w_0 + ... + w_i; weights
// must be >= 0 with a positive sum. Falls back to the last positive weight
// when rounding leaves u * sum at the very top.
// Inline: it runs once per agent per tick, on four or five weights.
inline int roulette(std::span<const double> weights, double u) {
  double total = 0.0;
  for (double w : weights) total += w;
  const double target = u * total;
  double acc = 0.0;
  int last_positive = -1;
  for (int i = 0; i < static_cast<int>(weights.size()); ++i) {
    if (weights[i] <= 0.0) continue;
    acc += weights[i];
    last_positive = i;
    if (target < acc) return i;
  }
  return last_positive;
}

// The same pick for weights that are never NaN, without a branch on the
// draw: the weights being >= 0, the running sums never fall, so the first
// i with u * sum < w_0 + ... + w_i is the number of running sums not above
// u * sum (that sum grew at i, so w_i > 0). When none is above (rounding
// left u * sum at the very top), roulette() gives the fallback.
template <size_t N>
int roulette_nonnegative(const double (&weights)[N], double u) {
  double total = 0.0;
  for (double w : weights) total += w;
  const double target = u * total;
  double acc = 0.0;
  int k = 0;
  for (double w : weights) {
    acc += w;
    k += !(target < acc);
  }
  return k < static_cast<int>(N) ? k : roulette(std::span<const double>(weights, N), u);
}

}  // namespace antsar
