// The roulette wheel: picks index i with probability w_i / sum(w).
#pragma once

#include <span>

namespace antsar {

// u in [0, 1). Returns the first i with u * sum(w) < w_0 + ... + w_i; weights
// must be >= 0 with a positive sum. Falls back to the last positive weight
// when rounding leaves u * sum at the very top.
int roulette(std::span<const double> weights, double u);

}  // namespace antsar
