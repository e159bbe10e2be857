// dds::Resend (launcher/dds/resend.h): when a waiting lockstep stage
// writes its copies again.
#include "launcher/dds/resend.h"

#include <gtest/gtest.h>

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;
using Clock = Resend::Clock;

// Waits of the given lengths, each ended without a resend.
void learn(Resend& r, std::initializer_list<Clock::duration> waits) {
  Clock::time_point t{};
  for (Clock::duration w : waits) {
    r.begin(t);
    r.end(t + w);
    t += 1s;
  }
}

TEST(Resend, OffItIsNeverDueAndWakesAtTheLimit) {
  Resend r(false);
  const Clock::time_point t{};
  r.begin(t);
  EXPECT_FALSE(r.due(t + 1h));
  EXPECT_EQ(r.wake(t + 1h), t + 1h);
  EXPECT_EQ(r.count(), 0u);
}

TEST(Resend, WithoutHistoryTheFirstResendComesAfterTwoMilliseconds) {
  Resend r(true);
  const Clock::time_point t{};
  r.begin(t);
  EXPECT_FALSE(r.due(t + 1999us));
  EXPECT_EQ(r.wake(t + 1h), t + 2ms);
  EXPECT_TRUE(r.due(t + 2ms));
  EXPECT_FALSE(r.due(t + 2ms)) << "once per resend";
}

TEST(Resend, TheFirstGapIsOneAndAHalfTimesTheLowerQuartile) {
  Resend r(true);
  // 15 waits: the quick ones 1 ms, the lossy ones 9 ms (the median).
  learn(r, {1ms, 1ms, 1ms, 1ms, 1ms, 9ms, 9ms, 9ms, 9ms, 9ms, 9ms, 9ms, 9ms, 9ms, 9ms});
  EXPECT_EQ(r.first_gap(), 1500us);
}

TEST(Resend, TheFirstGapHasAFloorAndACeiling) {
  Resend quick(true, 200us, 20ms);
  learn(quick, {10us, 10us, 10us, 10us});
  EXPECT_EQ(quick.first_gap(), 200us);
  Resend slow(true, 200us, 20ms);
  learn(slow, {1s, 1s, 1s, 1s});
  EXPECT_EQ(slow.first_gap(), 20ms);
}

TEST(Resend, GapsDoubleUpToTheCeiling) {
  Resend r(true, 200us, 5ms);
  learn(r, {1ms, 1ms, 1ms, 1ms});
  const Clock::time_point t{};
  r.begin(t);
  Clock::time_point at = t + 1500us;
  std::vector<Clock::duration> gaps;
  for (int k = 0; k < 5; ++k) {
    ASSERT_FALSE(r.due(at - 1us));
    ASSERT_TRUE(r.due(at));
    const Clock::time_point next = r.wake(at + 1h);
    gaps.push_back(next - at);
    at = next;
  }
  EXPECT_EQ(gaps, (std::vector<Clock::duration>{3ms, 5ms, 5ms, 5ms, 5ms}));
  EXPECT_EQ(r.count(), 5u);
}

TEST(Resend, NotWaitingItIsNeverDue) {
  Resend r(true);
  const Clock::time_point t{};
  EXPECT_FALSE(r.due(t + 1h)) << "before any wait";
  r.begin(t);
  r.end(t + 1ms);
  EXPECT_FALSE(r.due(t + 1h)) << "after the wait ended";
  EXPECT_EQ(r.wake(t + 1h), t + 1h);
}

// The window holds the last 15 waits: old ones fall out.
TEST(Resend, OnlyTheLastWaitsCount) {
  Resend r(true, 1us, 1h);
  learn(r, {8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms, 8ms});
  EXPECT_EQ(r.first_gap(), 12ms);
  learn(r, {2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms, 2ms});
  EXPECT_EQ(r.first_gap(), 3ms);
}

// A burst of samples and then silence: what is missing is likely lost, so
// the resend comes `quiet` after the last sample, long before the gap.
TEST(Resend, QuietAfterSamplesBringsTheResendForward) {
  Resend r(true, 200us, 20ms, 300us);
  learn(r, {8ms, 8ms, 8ms, 8ms});  // first gap 12 ms
  const Clock::time_point t{};
  r.begin(t);
  EXPECT_EQ(r.wake(t + 1h), t + 12ms) << "nothing heard yet: the gap";
  r.heard(t + 1ms);
  r.heard(t + 1100us);
  EXPECT_EQ(r.wake(t + 1h), t + 1400us);
  EXPECT_FALSE(r.due(t + 1399us));
  EXPECT_TRUE(r.due(t + 1400us));
  EXPECT_EQ(r.resends(), 1);
  EXPECT_EQ(r.wake(t + 1h), t + 1400us + 12ms) << "a quiet resend keeps the gap, and needs new samples";
  EXPECT_FALSE(r.due(t + 5ms));
  r.heard(t + 6ms);
  EXPECT_TRUE(r.due(t + 6300us));
  EXPECT_EQ(r.resends(), 2);
  EXPECT_TRUE(r.due(t + 6300us + 12ms)) << "then the gap";
  EXPECT_EQ(r.wake(t + 1h), t + 6300us + 12ms + 20ms) << "doubled, within the ceiling";
  EXPECT_EQ(r.count(), 3u);
  r.end(t + 40ms);
  r.begin(t + 1s);
  EXPECT_EQ(r.resends(), 0) << "counted per wait";
  r.heard(t + 1s);
  EXPECT_FALSE(r.due(t + 1s + 299us));
}

TEST(Resend, OffOrNotWaitingSamplesBringNothing) {
  Resend off(false);
  const Clock::time_point t{};
  off.begin(t);
  off.heard(t);
  EXPECT_FALSE(off.due(t + 1h));
  Resend idle(true);
  idle.heard(t);
  EXPECT_FALSE(idle.due(t + 1h));
  idle.begin(t + 1s);
  EXPECT_FALSE(idle.due(t + 1s + 1ms)) << "a sample before the wait is not of it";
}

}  // namespace
}  // namespace antsar::dds
