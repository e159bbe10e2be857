// The emulation's seeded fault decisions on pheromone messages
// (launcher/dds/faults.h), in process: the same message always gets the same
// answer, the shares match the settings, and a loss window holds only in its
// ticks and its region.
#include "launcher/dds/faults.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace antsar::emu {
namespace {

constexpr int kMessages = 20000;

// The share of (sender, receiver) pairs at tick `tick` that pred says yes to.
template <class Pred>
double share(Pred pred) {
  int yes = 0;
  for (int k = 0; k < kMessages; ++k) yes += pred(k % 200, k / 200) ? 1 : 0;
  return static_cast<double>(yes) / kMessages;
}

TEST(FaultDecisions, NoSettingNeverLosesDelaysOrDuplicates) {
  const Faults f;
  EXPECT_FALSE(f.any());
  EXPECT_EQ(share([&](int s, int r) { return f.lost(s, r, 7, 0) || f.duplicated(s, r, 7, 1) || f.delay(s, r, 7, 0) != 0; }),
            0.0);
}

TEST(FaultDecisions, TheSameMessageAlwaysGetsTheSameAnswerAndTheSeedChangesThem) {
  Faults f;
  f.loss = 0.5;
  f.seed = 11;
  Faults g = f;
  g.seed = 12;
  int same = 0, differ = 0;
  for (int k = 0; k < 1000; ++k) {
    const bool a = f.lost(k % 50, k / 50, 100 + k, k % 2);
    EXPECT_EQ(a, f.lost(k % 50, k / 50, 100 + k, k % 2)) << k;  // asked again: the same
    (a == g.lost(k % 50, k / 50, 100 + k, k % 2) ? same : differ)++;
  }
  // Another seed is another draw: about half the answers differ.
  EXPECT_GT(differ, 400);
  EXPECT_GT(same, 400);
}

TEST(FaultDecisions, LossAndDuplicateSharesFollowTheirSettings) {
  Faults f;
  f.loss = 0.3;
  f.duplicate = 0.1;
  f.seed = 5;
  EXPECT_NEAR(share([&](int s, int r) { return f.lost(s, r, 9, 0); }), 0.3, 0.015);
  EXPECT_NEAR(share([&](int s, int r) { return f.duplicated(s, r, 9, 0); }), 0.1, 0.01);
  // Loss and duplicates are drawn apart (salts 1 and 2): not the same pairs.
  EXPECT_NEAR(share([&](int s, int r) { return f.lost(s, r, 9, 0) && f.duplicated(s, r, 9, 0); }), 0.03, 0.006);
}

TEST(FaultDecisions, DelayStaysWithinTheJitterAndNeverBelowZero) {
  Faults f;
  f.delay_ms = 50;
  f.jitter_ms = 20;
  int lo = 1 << 30, hi = -1;
  for (int k = 0; k < kMessages; ++k) {
    const int d = f.delay(k % 200, k / 200, 3, 0);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_EQ(lo, 30);
  EXPECT_EQ(hi, 70);
  Faults g;
  g.jitter_ms = 20;  // no delay: the low half of the jitter is 0, never negative
  EXPECT_NEAR(share([&](int s, int r) { return g.delay(s, r, 3, 0) == 0; }), 21.0 / 41.0, 0.02);
}

TEST(FaultDecisions, ALossWindowHoldsOnlyInItsTicksAndItsRegion) {
  FaultSpec w;
  w.kind = FaultSpec::Kind::Loss;
  w.tick = 10;
  w.until = 20;
  w.loss = 1.0;
  w.cut = 'r';
  w.x0 = 2, w.y0 = 2, w.x1 = 4, w.y1 = 4;
  FaultSpec other;  // not a loss: no window
  other.kind = FaultSpec::Kind::Cut;
  Faults f;
  f.add_windows({w, other});
  ASSERT_EQ(f.windows.size(), 1u);
  EXPECT_TRUE(f.any());
  const Cell in{3, 3}, out{5, 3};
  EXPECT_FALSE(f.lost(1, 2, 9, 0, in));   // before the window
  EXPECT_TRUE(f.lost(1, 2, 10, 0, in));   // its first tick
  EXPECT_TRUE(f.lost(1, 2, 19, 0, in));   // its last tick
  EXPECT_FALSE(f.lost(1, 2, 20, 0, in));  // [from, until): over
  EXPECT_FALSE(f.lost(1, 2, 15, 0, out)); // outside the rectangle
  // A window only raises: the base setting stands outside it and where it
  // is higher.
  f.loss = 1.0;
  EXPECT_TRUE(f.lost(1, 2, 25, 0, out));
}

}  // namespace
}  // namespace antsar::emu
