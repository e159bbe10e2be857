// Wrapper behaviour: two participants in one process, deletion order,
// waits with deadlines, errors.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "tests/dds/dds_test_util.h"

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;
using testing::kDomainBase;

TEST(DdsLifecycle, TwoParticipantsInOneProcess) {
  Domain d(kDomainBase + 40);
  Participant world(d), agent(d);
  Topic<antsar_Move> tm_a(agent), tm_w(world);
  Topic<antsar_test_Ping> tc_a(agent), tc_w(world);
  Writer<antsar_Move> move_out(agent, tm_a);
  Reader<antsar_Move> move_in(world, tm_w);
  Writer<antsar_test_Ping> cmd_out(world, tc_w);
  Reader<antsar_test_Ping> cmd_in(agent, tc_a);
  ASSERT_TRUE(move_out.wait_for_readers(1, 5s));
  ASSERT_TRUE(cmd_out.wait_for_readers(1, 5s));
  EXPECT_TRUE(move_in.wait_for_writers(1, 1s));
  EXPECT_EQ(move_out.matched().current, 1u);
  EXPECT_EQ(move_in.matched().current, 1u);

  move_out.write(antsar_Move{12, 0, 5, 3, 9.5, 1});
  EXPECT_TRUE(testing::take_until<antsar_Move>(move_in, 5000ms, [](const antsar_Move& m, const SampleInfo& i) {
    EXPECT_TRUE(i.new_instance);
    return m.id == 12 && m.tick == 5 && m.dir == 3;
  }));
  cmd_out.write(antsar_test_Ping{5, 12, 2});
  EXPECT_TRUE(testing::take_until<antsar_test_Ping>(cmd_in, 5000ms, [](const antsar_test_Ping& c, const SampleInfo&) {
    return c.id == 12 && c.code == 2;
  }));
}

TEST(DdsLifecycle, ChildrenTolerateParticipantDeletedFirst) {
  std::optional<Participant> p;
  p.emplace(kDomainBase + 41);
  Topic<antsar_Move> t(*p);
  Writer<antsar_Move> w(*p, t);
  Reader<antsar_Move> r(*p, t);
  ASSERT_TRUE(r.wait_for_writers(1, 5s));
  (void)r.wait_for(1ms);  // creates the reader's waitset + condition
  EXPECT_TRUE(w.alive());
  p.reset();  // deletes the participant, its children, and the domain it owns
  EXPECT_FALSE(w.alive());
  EXPECT_FALSE(r.alive());
  EXPECT_FALSE(t.alive());
  try {
    w.write(antsar_Move{1, 0, 1, 1, 1, 1});
    FAIL() << "write on a deleted writer";
  } catch (const Error& e) {
    EXPECT_LT(e.code(), 0);
    EXPECT_NE(std::string(e.what()).find("dds_write"), std::string::npos);
  }
  // t, w, r destructors run now: must not crash or throw.
}

TEST(DdsLifecycle, DomainDeletedBeforeParticipants) {
  std::optional<Domain> d;
  d.emplace(kDomainBase + 42);
  Participant a(*d);
  Topic<antsar_test_Ping> t(a);
  Reader<antsar_test_Ping> r(a, t);
  d.reset();
  EXPECT_FALSE(a.alive());
  EXPECT_FALSE(r.alive());
  // and a new domain with that id can be created again
  Domain again(kDomainBase + 42);
  Participant b(again);
  EXPECT_TRUE(b.alive());
}

TEST(DdsLifecycle, MovedEntitiesKeepOwnership) {
  Participant p(kDomainBase + 43);
  Topic<antsar_test_Ping> t(p);
  std::vector<Reader<antsar_test_Ping>> readers;
  for (int i = 0; i < 3; ++i) readers.emplace_back(p, t);
  Writer<antsar_test_Ping> w(p, t);
  ASSERT_TRUE(w.wait_for_readers(3, 5s));
  Writer<antsar_test_Ping> w2 = std::move(w);
  EXPECT_FALSE(w.alive());
  w2.write(antsar_test_Ping{1, 2, 3});
  for (auto& r : readers)
    EXPECT_TRUE(testing::take_until<antsar_test_Ping>(r, 5000ms, [](const antsar_test_Ping& c, const SampleInfo&) {
      return c.code == 3;
    }));
  readers.erase(readers.begin());
  EXPECT_TRUE(w2.wait_for_readers(2, 1s));
  EXPECT_FALSE(w2.wait_for_readers(3, 100ms));
}

TEST(DdsLifecycle, WaitHonoursDeadline) {
  Participant p(kDomainBase + 44);
  Topic<antsar_WorldTick> t(p);
  Reader<antsar_WorldTick> r(p, t);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(r.wait_for(150ms));
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(took, 140ms);
  EXPECT_LT(took, 1000ms);
  EXPECT_FALSE(r.wait_until(std::chrono::steady_clock::now() - 1s));  // past deadline: poll
}

TEST(DdsLifecycle, WaitSetWithGuardAndTwoReaders) {
  Participant p(kDomainBase + 45);
  Topic<antsar_Move> tm(p);
  Topic<antsar_test_Ping> tc(p);
  Reader<antsar_Move> rm(p, tm);
  Reader<antsar_test_Ping> rc(p, tc);
  Writer<antsar_test_Ping> wc(p, tc);
  ReadCondition cm(rm), cc(rc);
  GuardCondition stop(p);
  WaitSet ws(p);
  ws.attach(cm, 1);
  ws.attach(cc, 2);
  ws.attach(stop, 3);
  EXPECT_TRUE(ws.wait_for(50ms).empty());
  ASSERT_TRUE(wc.wait_for_readers(1, 5s));
  wc.write(antsar_test_Ping{0, 0, 1});
  auto got = ws.wait_for(5s);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], 2);
  EXPECT_EQ(rc.take([](const antsar_test_Ping&, const SampleInfo&) {}), 1u);
  stop.set();
  got = ws.wait_for(5s);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], 3);
  EXPECT_TRUE(stop.take());
  EXPECT_TRUE(ws.wait_for(20ms).empty());
}

TEST(DdsLifecycle, ReadThenTake) {
  Participant p(kDomainBase + 46);
  Topic<antsar_Move> t(p);
  Writer<antsar_Move> w(p, t);
  Reader<antsar_Move> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  for (uint16_t i = 0; i < 200; ++i) w.write(antsar_Move{i, 0, 1, 0, 0, 0});  // > one batch
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  size_t n = 0;  // read_all reads one batch per call; NOT_READ: only new ones
  while (n < 200 && std::chrono::steady_clock::now() < deadline) {
    const size_t k = r.read_all([](const antsar_Move&, const SampleInfo& i) { EXPECT_TRUE(i.not_read); },
                                DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE);
    n += k;
    if (k == 0) std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(n, 200u);
  // everything read once: an ANY_STATE read sees them again, marked read
  EXPECT_EQ(r.read_all([](const antsar_Move&, const SampleInfo& i) { EXPECT_FALSE(i.not_read); }),
            static_cast<size_t>(Reader<antsar_Move>::kBatch));
  std::vector<uint16_t> ids;
  size_t taken = r.take([&](const antsar_Move& m, const SampleInfo& i) {
    ids.push_back(m.id);
    (void)i;
  });
  EXPECT_EQ(taken, 200u);
  EXPECT_EQ(ids.size(), 200u);
}

}  // namespace
}  // namespace antsar::dds

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;

TEST(DdsLifecycle, TopicFilterPerReader) {
  Participant p(testing::kDomainBase + 47);
  Topic<antsar_Delivery> tw(p), tr_near(p), tr_all(p);
  // Only what is addressed to process 5 (or to everyone, 0xFFFF) enters
  // this reader.
  tr_near.set_filter([](const antsar_Delivery& s) { return s.first == 5 || s.first == kBroadcast; });
  const Qos q = Qos().reliable().keep_all();
  Writer<antsar_Delivery> w(p, tw, q);
  Reader<antsar_Delivery> near(p, tr_near, q), all(p, tr_all, q);
  ASSERT_TRUE(w.wait_for_readers(2, 5s));
  for (uint16_t to : {uint16_t{5}, uint16_t{6}, kBroadcast, uint16_t{7}}) {
    antsar_Delivery s{};
    s.first = to;
    w.write(s);
  }
  std::vector<uint16_t> got_all, got_near;
  testing::take_until<antsar_Delivery>(all, 5000ms, [&](const antsar_Delivery& s, const SampleInfo&) {
    got_all.push_back(s.first);
    return got_all.size() == 4;
  });
  near.take([&](const antsar_Delivery& s, const SampleInfo&) { got_near.push_back(s.first); });
  EXPECT_EQ(got_all, (std::vector<uint16_t>{5, 6, kBroadcast, 7}));
  EXPECT_EQ(got_near, (std::vector<uint16_t>{5, kBroadcast}));
  tr_near.set_filter(nullptr);
}

}  // namespace
}  // namespace antsar::dds
