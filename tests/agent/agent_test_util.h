// Helpers shared by the agent tests: chi-square goodness of fit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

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

}  // namespace antsar::agent_test
