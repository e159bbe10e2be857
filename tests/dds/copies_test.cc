// CopiedWriter / CopiedReader (launcher/dds/copies.h): each sample handed
// on once and in its writer's order, whichever of its copies came first.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "tests/dds/dds_test_util.h"

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::kDomainBase;

dds_time_t stamp(uint32_t serial, uint32_t number) {
  return static_cast<dds_time_t>((static_cast<uint64_t>(serial) << kCopyNumberBits) | number);
}
const std::array<uint8_t, 16> kA{1}, kB{2};

TEST(CopyOrder, AReliableSampleGoesOnUnlessACopyOfItWent) {
  CopyOrder o;
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_TRUE(o.copy(kA, stamp(1, 2)));      // the next one: goes on
  EXPECT_FALSE(o.reliable(kA, stamp(1, 2)));  // its reliable sample: already on
  EXPECT_FALSE(o.copy(kA, stamp(1, 2)));      // a second copy
  EXPECT_TRUE(o.reliable(kA, stamp(1, 3)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 3)));
  EXPECT_EQ(o.dropped(), 3u);
}

TEST(CopyOrder, ACopyAheadOfAMissingSampleWaitsForItsReliableOne) {
  CopyOrder o;
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 3)));     // 2 is not here yet
  EXPECT_TRUE(o.reliable(kA, stamp(1, 2)));   // in order
  EXPECT_TRUE(o.reliable(kA, stamp(1, 3)));   // its copy did not go on
  EXPECT_TRUE(o.copy(kA, stamp(1, 4)));
}

TEST(CopyOrder, OnlyAWritersFirstSampleStartsAStreamFromACopy) {
  CopyOrder o;
  EXPECT_FALSE(o.copy(kA, stamp(1, 5)));  // joined late: earlier ones may be on their way
  EXPECT_TRUE(o.copy(kB, stamp(1, 1)));   // nothing before it
  EXPECT_FALSE(o.reliable(kB, stamp(1, 1)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 5)));
}

TEST(CopyOrder, AReliableStreamMaySkipWhatItsWriterDropped) {
  CopyOrder o;
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 7)));  // keep_last history: 2..6 gone
  EXPECT_FALSE(o.copy(kA, stamp(1, 6)));
  EXPECT_TRUE(o.copy(kA, stamp(1, 8)));
}

TEST(CopyOrder, WritersAreToldApartByParticipantAndSerial) {
  CopyOrder o;
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_TRUE(o.reliable(kA, stamp(2, 1)));  // another writer of the same participant
  EXPECT_TRUE(o.reliable(kB, stamp(1, 1)));  // another participant
  EXPECT_TRUE(o.copy(kA, stamp(2, 2)));
  EXPECT_TRUE(o.copy(kB, stamp(1, 2)));
  EXPECT_FALSE(o.reliable(kA, stamp(2, 2)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 2)));
}

TEST(CopyOrder, AWriterWithoutCopiesIsPassedAsItIs) {
  // Its samples carry the time (about 1.7e18 ns), not a stamp.
  CopyOrder o;
  const dds_time_t now = dds_time();
  EXPECT_TRUE(o.reliable(kA, now));
  EXPECT_TRUE(o.reliable(kA, now - 5));  // no order of its own is imposed
  EXPECT_FALSE(o.copy(kA, now + 1));     // a "copy" without a stamp is nobody's
  EXPECT_FALSE(o.copy(kA, 0));
}

TEST(CopyOrder, MadeUpWritersCannotGrowItWithoutBound) {
  CopyOrder o;
  for (uint32_t s = 1; s <= CopyOrder::kMaxStreams; ++s) ASSERT_TRUE(o.copy(kB, stamp(s, 1)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 1)));     // full: a new writer's copies are dropped
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));  // and its reliable samples pass untracked
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_TRUE(o.copy(kB, stamp(7, 2)));      // writers it follows go on as before
}

// With gaps (a best-effort main endpoint, launcher/dds/copies.h): any
// order, each number once, whichever endpoint brought it.
TEST(CopyOrder, WithGapsEachSampleGoesOnOnceInAnyOrder) {
  CopyOrder o(true);
  EXPECT_TRUE(o.gaps());
  EXPECT_TRUE(o.copy(kA, stamp(1, 5)));      // a stream may start anywhere
  EXPECT_TRUE(o.copy(kA, stamp(1, 7)));      // 6 lost so far
  EXPECT_FALSE(o.reliable(kA, stamp(1, 7)));  // its main sample: already on
  EXPECT_FALSE(o.copy(kA, stamp(1, 5)));
  EXPECT_FALSE(o.had(kA, stamp(1, 6)));
  EXPECT_TRUE(o.copy(kA, stamp(1, 6))) << "written again (the reader masks the again bit), the lost one goes on";
  EXPECT_TRUE(o.had(kA, stamp(1, 6)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 6)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 8)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 8)));
  EXPECT_EQ(o.dropped(), 4u);
}

// A packed process writes one move per agent it hosts: a tick's first ones
// may be lost and its last ones come. The window keeps kWindow numbers.
TEST(CopyOrder, WithGapsTheWindowKeepsTheLastSixtyFourNumbers) {
  CopyOrder o(true);
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 100)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 100 - CopyOrder::kWindow))) << "older than the window: dropped";
  EXPECT_TRUE(o.had(kA, stamp(1, 100 - CopyOrder::kWindow)));
  EXPECT_TRUE(o.copy(kA, stamp(1, 101 - CopyOrder::kWindow))) << "the oldest it keeps";
  EXPECT_FALSE(o.had(kA, stamp(1, 99)));
  EXPECT_TRUE(o.copy(kA, stamp(1, 99)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1000)));  // a leap clears the window
  EXPECT_FALSE(o.had(kA, stamp(1, 999)));
  EXPECT_TRUE(o.copy(kA, stamp(1, 999)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 999)));
}

TEST(CopyOrder, WithGapsUnstampedAndMadeUpWritersAreBoundedToo) {
  CopyOrder o(true);
  EXPECT_TRUE(o.reliable(kA, dds_time()));  // a writer without copies: passed as it is
  EXPECT_FALSE(o.copy(kA, 0));
  for (uint32_t s = 1; s <= CopyOrder::kMaxStreams; ++s) ASSERT_TRUE(o.copy(kB, stamp(s, 3)));
  EXPECT_FALSE(o.copy(kA, stamp(1, 1)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1)));
  EXPECT_TRUE(o.reliable(kA, stamp(1, 1))) << "untracked";
  EXPECT_TRUE(o.copy(kB, stamp(7, 2)));
  EXPECT_FALSE(o.copy(kB, stamp(7, 2)));
}

// 300 pings written through 30% packet loss with two best-effort copies
// each: the reader hands on every one, once, in the order written. Two
// processes, so the loss (Cyclone's XmitLossiness) applies between them.
TEST(CopiedStream, EverySampleOnceAndInOrderThroughLoss) {
  const dds_domainid_t domain = kDomainBase + 80;
  constexpr int kPings = 300;
  ASSERT_EQ(testing::thread_count(), 1) << "fork needs a single-threaded parent";
  Child writer([domain](int fd) {
    Participant p(domain, config_xml(300));
    Topic<antsar_test_Ping> t(p);
    CopiedWriter<antsar_test_Ping> w(p, t, TopicTraits<antsar_test_Ping>::qos(), 3);
    w.start_copies(p);
    if (!w.wait_for_readers(1, 20s)) return 2;
    std::this_thread::sleep_for(1s);  // the twin endpoints match too
    testing::signal_ready(fd);
    for (int i = 1; i <= kPings; ++i) {
      antsar_test_Ping s{i, 7, 0};
      w.write(s);
      std::this_thread::sleep_for(1ms);
    }
    for (;;) pause();  // until SIGKILLed: the reliable stream is still mending
  });
  ASSERT_GT(writer.pid(), 0);
  Participant p(domain, config_xml(300));
  Topic<antsar_test_Ping> t(p);
  CopiedReader<antsar_test_Ping> r(p, t, TopicTraits<antsar_test_Ping>::qos(), 3);
  r.start_copies(p);
  ASSERT_TRUE(writer.wait_ready(30s));
  std::vector<int> got;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (static_cast<int>(got.size()) < kPings && std::chrono::steady_clock::now() < deadline) {
    r.take([&](const antsar_test_Ping& s, const SampleInfo&) { got.push_back(s.tick); });
    r.wait_until(std::min(deadline, std::chrono::steady_clock::now() + 100ms));
  }
  std::this_thread::sleep_for(200ms);  // late copies and repairs: none may go on
  r.take([&](const antsar_test_Ping& s, const SampleInfo&) { got.push_back(s.tick); });
  writer.kill();
  ASSERT_EQ(static_cast<int>(got.size()), kPings);
  for (int i = 0; i < kPings; ++i) ASSERT_EQ(got[static_cast<size_t>(i)], i + 1) << "at position " << i;
  // Copies did arrive (and the second ones, or those ahead of a missing
  // sample, were dropped): about 2 x 300 x 0.7 of them.
  EXPECT_GT(r.copies_dropped(), 100u);
}

TEST(CopiedStream, OneCopyIsThePlainReliableStream) {
  Participant p(kDomainBase + 81);
  Topic<antsar_test_Ping> t(p);
  CopiedWriter<antsar_test_Ping> w(p, t, TopicTraits<antsar_test_Ping>::qos(), 1);
  CopiedReader<antsar_test_Ping> r(p, t, TopicTraits<antsar_test_Ping>::qos(), 1);
  w.start_copies(p);
  r.start_copies(p);  // one copy: nothing to start
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  EXPECT_EQ(w.copies(), 1);
  for (int i = 1; i <= 5; ++i) {
    antsar_test_Ping s{i, 1, 0};
    w.write(s);
  }
  std::vector<int> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.size() < 5 && r.wait_until(deadline))
    r.take([&](const antsar_test_Ping& s, const SampleInfo&) { got.push_back(s.tick); });
  EXPECT_EQ(got, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(r.copies_dropped(), 0u);
}

// The ticks of the pings a reader hands on within d.
std::vector<int> taken_for(CopiedReader<antsar_test_Ping>& r, std::chrono::milliseconds d) {
  std::vector<int> got;
  const auto until = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < until) {
    r.take([&](const antsar_test_Ping& s, const SampleInfo&) { got.push_back(s.tick); });
    r.wait_until(std::min(until, std::chrono::steady_clock::now() + 20ms));
  }
  return got;
}

// again(): a reader that has the sample drops the copies written again and
// counts one ask for them (whichever copy comes); a reader that lacks it
// takes them as that write, and no ask.
TEST(CopiedStream, WrittenAgainIsAnAskWhereTheSampleCameAndTheSampleWhereItDidNot) {
  Participant p(kDomainBase + 84);
  Topic<antsar_test_Ping> t(p);
  CopiedWriter<antsar_test_Ping> w(p, t, TopicTraits<antsar_test_Ping>::qos(), 3);
  CopiedReader<antsar_test_Ping> r(p, t, TopicTraits<antsar_test_Ping>::qos(), 3);
  w.start_copies(p);
  r.start_copies(p);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  const auto take_for = [&](std::chrono::milliseconds d) { return taken_for(r, d); };
  std::this_thread::sleep_for(500ms);  // the twin endpoints match too
  const antsar_test_Ping one{1, 1, 0};
  const dds_time_t stamp = w.write(one);
  EXPECT_NE(stamp, 0);
  EXPECT_EQ(take_for(300ms), std::vector<int>{1});
  EXPECT_EQ(r.asked(), 0u) << "plain copies are no ask";
  w.again(one, stamp);
  EXPECT_TRUE(take_for(300ms).empty()) << "the sample is here: its copies go no further";
  EXPECT_EQ(r.asked(), 1u) << "two copies written again: one ask";
  std::this_thread::sleep_for(200ms);
  w.again(one, stamp);
  take_for(300ms);
  EXPECT_EQ(r.asked(), 2u) << "asked again later: a second ask";

  // A reader that joins now never had sample 1 (volatile): written again,
  // it is taken as that write, and is no ask.
  CopiedReader<antsar_test_Ping> late(p, t, TopicTraits<antsar_test_Ping>::qos(), 3);
  late.start_copies(p);
  ASSERT_TRUE(w.wait_for_readers(2, 5s));
  std::this_thread::sleep_for(500ms);
  w.again(one, stamp);
  EXPECT_EQ(taken_for(late, 300ms), std::vector<int>{1}) << "once, though two copies came";
  EXPECT_EQ(late.asked(), 0u);
  EXPECT_TRUE(take_for(100ms).empty());
  EXPECT_EQ(r.asked(), 3u);
}

// Its own domain (108): the test above writes the same ping on 184, and ctest
// runs the two side by side.
TEST(CopiedStream, WithoutCopiesNothingIsWrittenAgain) {
  Participant p(kDomainBase + 8);
  Topic<antsar_test_Ping> t(p);
  CopiedWriter<antsar_test_Ping> w(p, t, TopicTraits<antsar_test_Ping>::qos(), 1);
  CopiedReader<antsar_test_Ping> r(p, t, TopicTraits<antsar_test_Ping>::qos(), 1);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  const antsar_test_Ping one{1, 1, 0};
  EXPECT_EQ(w.write(one), 0) << "no stamp without copies";
  w.again(one, 0);
  EXPECT_EQ(taken_for(r, 300ms), std::vector<int>{1});
  EXPECT_EQ(r.asked(), 0u);
}

}  // namespace
}  // namespace antsar::dds
