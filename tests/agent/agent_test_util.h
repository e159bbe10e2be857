// Helpers shared by the agent tests: chi-square goodness of fit.
#pragma once

#include <cstddef>
#include <deque>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "agent/pheromone_map.h"
#include "world/cell.h"

namespace antsar::agent_test {

// Pearson's chi-square statistic of observed counts against probabilities.
inline double chi_square(const std::vector<int64_t>& counts, const std::vector<double>& probs) {
  if (counts.size() != probs.size()) throw std::invalid_argument("chi_square: size mismatch");
  int64_t n = 0;
  for (int64_t c : counts) n += c;
  double chi = 0.0;
  for (size_t i = 0; i < counts.size(); ++i) {
    const double e = static_cast<double>(n) * probs[i];
    const double d = static_cast<double>(counts[i]) - e;
    chi += d * d / e;
  }
  return chi;
}

// The 99.9% critical value of the chi-square distribution for `dof` degrees
// of freedom (1..5).
inline double chi_critical_999(int dof) {
  static const double table[] = {0.0, 10.828, 13.816, 16.266, 18.467, 20.515};
  if (dof < 1 || dof > 5) throw std::invalid_argument("chi_critical_999: dof out of table");
  return table[dof];
}

inline std::vector<double> normalise(std::vector<double> w) {
  double s = 0.0;
  for (double x : w) s += x;
  for (double& x : w) x /= s;
  return w;
}

// Reference: BFS hop count from `from` to `base` over known cells (plus the
// two end points), -1 if unreachable.
inline int reference_hops(const PheromoneMap& m, int w, int h, Cell from, Cell base) {
  auto id = [w](Cell c) { return c.y * w + c.x; };
  std::vector<int> dist(static_cast<size_t>(w * h), -1);
  std::deque<Cell> q{from};
  dist[static_cast<size_t>(id(from))] = 0;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    if (c == base) return dist[static_cast<size_t>(id(c))];
    for (Dir d : kSteps) {
      const Cell n = step(c, d);
      if (n.x < 0 || n.y < 0 || n.x >= w || n.y >= h) continue;
      if (dist[static_cast<size_t>(id(n))] >= 0) continue;
      if (!m.known(id(n)) && !(n == base)) continue;
      dist[static_cast<size_t>(id(n))] = dist[static_cast<size_t>(id(c))] + 1;
      q.push_back(n);
    }
  }
  return -1;
}

}  // namespace antsar::agent_test
