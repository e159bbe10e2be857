#include "launcher/sweep/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace antsar::sweep {

double t_quantile_975(int df) {
  static constexpr double kSmall[31] = {
      0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
      2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  struct Point {
    int df;
    double t;
  };
  static constexpr Point kLarge[] = {{30, 2.042}, {40, 2.021},   {50, 2.009},  {60, 2.000},
                                     {80, 1.990}, {100, 1.984},  {120, 1.980}, {1000, 1.962}};
  if (df < 1) return std::numeric_limits<double>::quiet_NaN();
  if (df <= 30) return kSmall[df];
  for (size_t i = 1; i < std::size(kLarge); ++i) {
    if (df <= kLarge[i].df) {
      // linear in 1/df between the two table points
      double x0 = 1.0 / kLarge[i - 1].df, x1 = 1.0 / kLarge[i].df, x = 1.0 / df;
      return kLarge[i - 1].t + (kLarge[i].t - kLarge[i - 1].t) * (x - x0) / (x1 - x0);
    }
  }
  double x = 1000.0 / df;  // towards 1.960 at infinity
  return 1.960 + (1.962 - 1.960) * x;
}

Summary summarize(const std::vector<double>& values, int n_failed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Summary s;
  s.n_failed = n_failed;
  s.n_used = static_cast<int>(values.size());
  s.n = s.n_used + n_failed;
  s.mean = s.sd = s.ci_lo = s.ci_hi = s.min = s.max = nan;
  if (values.empty()) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / values.size();
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  if (values.size() >= 2) {
    double ss = 0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (values.size() - 1));
    double half = t_quantile_975(static_cast<int>(values.size()) - 1) * s.sd /
                  std::sqrt(static_cast<double>(values.size()));
    s.ci_lo = s.mean - half;
    s.ci_hi = s.mean + half;
  }
  return s;
}

}  // namespace antsar::sweep
