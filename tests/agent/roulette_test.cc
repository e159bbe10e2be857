#include "agent/roulette.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/agent/agent_test_util.h"
#include "world/rng.h"

namespace antsar {
namespace {

using agent_test::chi_critical_999;
using agent_test::chi_square;
using agent_test::normalise;

std::vector<int64_t> draw(const std::vector<double>& w, uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<int64_t> counts(w.size(), 0);
  for (int i = 0; i < n; ++i) {
    const int k = roulette(w, rng.uniform());
    EXPECT_GE(k, 0);
    EXPECT_LT(k, static_cast<int>(w.size()));
    if (k >= 0 && k < static_cast<int>(w.size())) ++counts[static_cast<size_t>(k)];
  }
  return counts;
}

TEST(Roulette, FrequenciesMatchWeightsChiSquare) {
  const std::vector<double> w = {1.0, 2.0, 3.0, 4.0, 5.0};
  const auto counts = draw(w, 12345, 100000);
  const double chi = chi_square(counts, normalise(w));
  EXPECT_LT(chi, chi_critical_999(4)) << "roulette frequencies do not follow the weights";
  // The same sample is far from uniform: the test has the power to fail.
  EXPECT_GT(chi_square(counts, std::vector<double>(5, 0.2)), 1000.0);
}

TEST(Roulette, FrequenciesMatchUnevenWeightsChiSquare) {
  // Weights of the size the models produce, (20 + n)^-2, very unequal.
  std::vector<double> w;
  for (double n : {0.0, 5.0, 40.0, 1.0, 200.0}) w.push_back(1.0 / ((20.0 + n) * (20.0 + n)));
  const auto counts = draw(w, 99, 100000);
  EXPECT_LT(chi_square(counts, normalise(w)), chi_critical_999(4));
}

TEST(Roulette, ZeroWeightsAreNeverPicked) {
  const std::vector<double> w = {0.0, 3.0, 0.0, 1.0, 0.0};
  const auto counts = draw(w, 7, 20000);
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[2], 0);
  EXPECT_EQ(counts[4], 0);
  EXPECT_LT(chi_square({counts[1], counts[3]}, {0.75, 0.25}), chi_critical_999(1));
  // u = 0 skips a leading zero weight.
  EXPECT_EQ(roulette(w, 0.0), 1);
}

TEST(Roulette, UCloseToOnePicksLastPositiveWeight) {
  const double top = std::nextafter(1.0, 0.0);
  EXPECT_EQ(roulette(std::vector<double>{1.0, 2.0, 3.0}, top), 2);
  EXPECT_EQ(roulette(std::vector<double>{1.0, 2.0, 0.0, 0.0}, top), 1);  // never a trailing zero
  EXPECT_EQ(roulette(std::vector<double>{0.1, 0.2, 0.7}, top), 2);
  EXPECT_EQ(roulette(std::vector<double>{1e-300, 1e300}, top), 1);
  EXPECT_EQ(roulette(std::vector<double>{0.0, 0.0, 5.0}, top), 2);
  EXPECT_EQ(roulette(std::vector<double>{4.0}, top), 0);
  EXPECT_EQ(roulette(std::vector<double>{4.0}, 0.0), 0);
}

TEST(Roulette, PicksTheIntervalUFallsIn) {
  // Cumulative bounds 1, 2, 4 of 4: i is picked for u * 4 in [cum_{i-1}, cum_i).
  const std::vector<double> w = {1.0, 1.0, 2.0};
  EXPECT_EQ(roulette(w, 0.0), 0);
  EXPECT_EQ(roulette(w, 0.2499), 0);
  EXPECT_EQ(roulette(w, 0.25), 1);  // the boundary belongs to the next slot
  EXPECT_EQ(roulette(w, 0.4999), 1);
  EXPECT_EQ(roulette(w, 0.5), 2);
  EXPECT_EQ(roulette(w, 0.9999), 2);
  for (int k = 0; k < 1000; ++k) {
    const double u = k / 1000.0;
    const int expected = u < 0.25 ? 0 : (u < 0.5 ? 1 : 2);
    ASSERT_EQ(roulette(w, u), expected) << "u=" << u;
  }
}

}  // namespace
}  // namespace antsar
