// Summary statistics of one metric over the runs of one setting.
// Failed runs count in n and n_failed; their metric values are left out of
// the mean, sd, CI, min and max (a failed run stopped at max_ticks, so its
// numbers are censored, not samples).
#pragma once

#include <vector>

namespace antsar::sweep {

struct Summary {
  int n = 0;          // runs of the setting, failed ones included
  int n_failed = 0;
  int n_used = 0;     // values the statistics are computed from
  double mean = 0.0;  // NaN when n_used == 0
  double sd = 0.0;    // sample sd (n-1); NaN when n_used < 2
  double ci_lo = 0.0, ci_hi = 0.0;  // 95% CI of the mean (Student t); NaN when n_used < 2
  double min = 0.0, max = 0.0;      // NaN when n_used == 0
};

// Two-sided 95% Student t quantile t_{0.975, df} (df >= 1): a table to
// df 30, then interpolated in 1/df towards 1.96.
double t_quantile_975(int df);

// `values` are the successful runs' values; `n_failed` the failed runs.
Summary summarize(const std::vector<double>& values, int n_failed);

}  // namespace antsar::sweep
