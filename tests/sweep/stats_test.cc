// Summary statistics against hand-computed values.
#include "launcher/sweep/stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace antsar::sweep {
namespace {

TEST(Stats, HandComputed) {
  // values 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squares 32,
  // sample variance 32/7, sd 2.13809; t(0.975, 7) = 2.365,
  // half-width 2.365 * 2.13809 / sqrt(8) = 1.78778.
  Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9}, 0);
  EXPECT_EQ(s.n, 8);
  EXPECT_EQ(s.n_failed, 0);
  EXPECT_EQ(s.n_used, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138089935, 1e-9);
  EXPECT_NEAR(s.ci_lo, 5.0 - 1.787772, 1e-6);
  EXPECT_NEAR(s.ci_hi, 5.0 + 1.787772, 1e-6);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(Stats, FailedRunsCountButAreExcluded) {
  // 10, 20, 30 succeed, two failed: n 5, mean 20, sd 10,
  // t(0.975, 2) = 4.303, half-width 4.303 * 10 / sqrt(3) = 24.8434.
  Summary s = summarize({10, 20, 30}, 2);
  EXPECT_EQ(s.n, 5);
  EXPECT_EQ(s.n_failed, 2);
  EXPECT_EQ(s.n_used, 3);
  EXPECT_DOUBLE_EQ(s.mean, 20.0);
  EXPECT_DOUBLE_EQ(s.sd, 10.0);
  EXPECT_NEAR(s.ci_hi - s.mean, 24.84339, 1e-5);
  EXPECT_EQ(s.min, 10.0);
  EXPECT_EQ(s.max, 30.0);
}

TEST(Stats, DegenerateSamples) {
  Summary one = summarize({3.5}, 0);
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci_lo));
  EXPECT_EQ(one.min, 3.5);
  Summary none = summarize({}, 4);
  EXPECT_EQ(none.n, 4);
  EXPECT_EQ(none.n_failed, 4);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.max));
  Summary same = summarize({7, 7, 7}, 0);
  EXPECT_EQ(same.sd, 0.0);
  EXPECT_EQ(same.ci_lo, 7.0);
  EXPECT_EQ(same.ci_hi, 7.0);
}

TEST(Stats, StudentT) {
  EXPECT_DOUBLE_EQ(t_quantile_975(1), 12.706);
  EXPECT_DOUBLE_EQ(t_quantile_975(4), 2.776);
  EXPECT_DOUBLE_EQ(t_quantile_975(29), 2.045);
  EXPECT_DOUBLE_EQ(t_quantile_975(30), 2.042);
  EXPECT_DOUBLE_EQ(t_quantile_975(40), 2.021);
  EXPECT_DOUBLE_EQ(t_quantile_975(60), 2.000);
  EXPECT_NEAR(t_quantile_975(49), 2.010, 0.001);  // exact 2.0096
  EXPECT_NEAR(t_quantile_975(99), 1.984, 0.001);  // exact 1.9842
  EXPECT_NEAR(t_quantile_975(499), 1.965, 0.001); // exact 1.9647
  EXPECT_NEAR(t_quantile_975(1000000), 1.960, 0.0001);
  // Decreasing in df.
  for (int df = 1; df < 2000; ++df) EXPECT_GE(t_quantile_975(df), t_quantile_975(df + 1)) << df;
}

}  // namespace
}  // namespace antsar::sweep
