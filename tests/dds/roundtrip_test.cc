// Write/take round trip of every antsar topic type in one process.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "launcher/dds/protocol.h"
#include "tests/dds/dds_test_util.h"

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;
using testing::kDomainBase;
using testing::take_until;

TEST(DdsRoundTrip, WorldTick) {
  Participant p(kDomainBase + 1);
  Topic<antsar_WorldTick> t(p);
  Writer<antsar_WorldTick> w(p, t);
  Reader<antsar_WorldTick> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));

  std::vector<uint16_t> nb0{2, 3}, nb1{1}, new0{3}, none;
  std::vector<antsar_AgentTick> agents(2);
  agents[0] = {1, 10, -20, 3, 0x5, -61.5, false, true, true, {}, {}};
  agents[1] = {2, 11, 21, 0, 0xF, -40.25, true, true, false, {}, {}};
  borrow(agents[0].neighbours, nb0);
  borrow(agents[0].newcomers, new0);
  borrow(agents[1].neighbours, nb1);
  borrow(agents[1].newcomers, none);
  antsar_WorldTick s{};
  s.run = 0x1234567890ULL;
  s.tick = 42;
  s.phase = 1;
  s.reports_due = true;
  borrow(s.agents, agents);
  w.write(s);

  bool ok = take_until<antsar_WorldTick>(r, 5000ms, [](const antsar_WorldTick& x, const SampleInfo& i) {
    EXPECT_TRUE(i.valid);
    EXPECT_EQ(i.instance_state, InstanceState::kAlive);
    EXPECT_EQ(x.run, 0x1234567890ULL);
    EXPECT_EQ(x.tick, 42);
    EXPECT_EQ(x.phase, 1);
    EXPECT_TRUE(x.reports_due);
    auto a = view(x.agents);
    EXPECT_EQ(a.size(), 2u);
    if (a.size() != 2) return true;
    EXPECT_EQ(a[0].id, 1);
    EXPECT_EQ(a[0].x, 10);
    EXPECT_EQ(a[0].y, -20);
    EXPECT_EQ(a[0].done, 3);
    EXPECT_EQ(a[0].open_mask, 0x5);
    EXPECT_DOUBLE_EQ(a[0].rssi, -61.5);
    EXPECT_FALSE(a[0].on_target);
    EXPECT_TRUE(a[0].sharing);
    EXPECT_EQ(to_vector(a[0].neighbours), (std::vector<uint16_t>{2, 3}));
    EXPECT_EQ(to_vector(a[0].newcomers), (std::vector<uint16_t>{3}));
    EXPECT_EQ(a[1].id, 2);
    EXPECT_TRUE(a[1].on_target);
    EXPECT_FALSE(a[1].sharing);
    EXPECT_EQ(to_vector(a[1].neighbours), (std::vector<uint16_t>{1}));
    EXPECT_TRUE(view(a[1].newcomers).empty());
    return true;
  });
  EXPECT_TRUE(ok);
}

TEST(DdsRoundTrip, Move) {
  Participant p(kDomainBase + 2);
  Topic<antsar_Move> t(p);
  Writer<antsar_Move> w(p, t);
  Reader<antsar_Move> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  for (uint16_t id = 1; id <= 3; ++id) {
    antsar_Move m{id, 9, 7, static_cast<uint8_t>(id % 5), 100.0 - id, 2};
    w.write(m);
  }
  std::vector<uint16_t> seen;
  take_until<antsar_Move>(r, 5000ms, [&](const antsar_Move& m, const SampleInfo&) {
    EXPECT_EQ(m.run, 9u);
    EXPECT_EQ(m.tick, 7);
    EXPECT_EQ(m.dir, m.id % 5);
    EXPECT_DOUBLE_EQ(m.energy, 100.0 - m.id);
    EXPECT_EQ(m.state, 2);
    seen.push_back(m.id);
    return seen.size() == 3;
  });
  EXPECT_EQ(seen, (std::vector<uint16_t>{1, 2, 3}));
  // keyed: three instances
  antsar_Move key{2, 0, 0, 0, 0, 0};
  EXPECT_NE(r.lookup(key), DDS_HANDLE_NIL);
}

TEST(DdsRoundTrip, PheromoneBatchIgnoresOwnParticipant) {
  Domain d(kDomainBase + 3);
  Participant a(d), b(d);
  // A batch of pheromone messages on its way to the medium (the QoS of
  // topic_qos::pheromone()).
  Topic<antsar_Delivery> ta(a), tb(b);
  const Qos q = topic_qos::pheromone();
  Writer<antsar_Delivery> w(a, ta, q);
  Reader<antsar_Delivery> own(a, ta, q);    // same participant: ignore_local
  Reader<antsar_Delivery> other(b, tb, q);  // another participant: receives
  ASSERT_TRUE(w.wait_for_readers(1, 5s));

  const emu::WireEntries e(std::vector<antsar::PheromoneEntry>{{17, 0.5f}, {4000000000u, -1.25f}});
  std::vector<antsar_Pheromone> batch(1);
  batch[0].sender = 9;
  batch[0].tick = 3;
  batch[0].receiver = kBroadcast;
  batch[0].kind = kPheromoneCatchUp;
  emu::set_range(batch[0], 0, e.size());
  antsar_Delivery s{};
  s.tick = 3;
  s.first = 9;
  borrow(s.messages, batch);
  e.lend(s);
  w.write(s);

  EXPECT_TRUE(take_until<antsar_Delivery>(other, 5000ms, [](const antsar_Delivery& d, const SampleInfo&) {
    EXPECT_EQ(d.first, 9);
    EXPECT_EQ(d.messages._length, 1u);
    if (d.messages._length != 1) return true;
    const antsar_Pheromone& x = d.messages._buffer[0];
    EXPECT_EQ(x.sender, 9);
    EXPECT_EQ(x.tick, 3);
    EXPECT_EQ(x.receiver, 0xFFFF);
    EXPECT_EQ(x.kind, 1);
    const std::vector<antsar::PheromoneEntry> v = emu::entries_of(d, x);
    EXPECT_EQ(v.size(), 2u);
    if (v.size() == 2) {
      EXPECT_EQ(v[0].cell, 17u);
      EXPECT_FLOAT_EQ(v[0].value, 0.5f);
      EXPECT_EQ(v[1].cell, 4000000000u);
      EXPECT_FLOAT_EQ(v[1].value, -1.25f);
    }
    return true;
  }));
  EXPECT_FALSE(own.wait_for(200ms));
  EXPECT_EQ(own.take([](const antsar_Delivery&, const SampleInfo&) {}), 0u);
}

TEST(DdsRoundTrip, AgentStatus) {
  Participant p(kDomainBase + 4);
  Topic<antsar_AgentStatus> t(p);
  Writer<antsar_AgentStatus> w(p, t);
  Reader<antsar_AgentStatus> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  antsar_AgentStatus s{5, 77, 4242, 3, 99, 100, 200, 300};
  w.write(s);
  EXPECT_TRUE(take_until<antsar_AgentStatus>(r, 5000ms, [](const antsar_AgentStatus& x, const SampleInfo& i) {
    EXPECT_EQ(x.id, 5);
    EXPECT_EQ(x.run, 77u);
    EXPECT_EQ(x.pid, 4242u);
    EXPECT_EQ(x.state, 3);
    EXPECT_EQ(x.tick, 99);
    EXPECT_EQ(x.moves, 100u);
    EXPECT_EQ(x.pheromone_sent, 200u);
    EXPECT_EQ(x.pheromone_recv, 300u);
    EXPECT_EQ(i.instance_state, InstanceState::kAlive);
    return true;
  }));
  EXPECT_EQ(r.liveliness().alive, 1u);
}

TEST(DdsRoundTrip, Command) {
  Participant p(kDomainBase + 5);
  Topic<antsar_test_Ping> t(p);
  Writer<antsar_test_Ping> w(p, t);
  Reader<antsar_test_Ping> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  for (int i = 0; i < 100; ++i) w.write(antsar_test_Ping{i, static_cast<uint16_t>(i), static_cast<uint8_t>(i % 3)});
  int next = 0;
  take_until<antsar_test_Ping>(r, 5000ms, [&](const antsar_test_Ping& c, const SampleInfo&) {
    EXPECT_EQ(c.tick, next);  // keep_all, in order
    EXPECT_EQ(c.id, next);
    EXPECT_EQ(c.code, next % 3);
    ++next;
    return next == 100;
  });
  EXPECT_EQ(next, 100);
}

TEST(DdsRoundTrip, SetupLateJoiner) {
  Participant p(kDomainBase + 6);
  Topic<antsar_Setup> t(p);
  Writer<antsar_Setup> w(p, t);
  std::vector<float> v(64 * 48);
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i) * 0.25f;
  antsar_Setup s{};
  s.run = 77;
  s.width = 64;
  s.height = 48;
  s.base_x = 1;
  s.base_y = 2;
  s.agents = 600;
  borrow(s.prior, v);
  w.write(s);
  // The reader joins after the write: transient_local delivers it.
  Reader<antsar_Setup> r(p, t);
  EXPECT_TRUE(take_until<antsar_Setup>(r, 5000ms, [&](const antsar_Setup& x, const SampleInfo&) {
    EXPECT_EQ(x.run, 77u);
    EXPECT_EQ(x.width, 64);
    EXPECT_EQ(x.height, 48);
    EXPECT_EQ(x.agents, 600);
    EXPECT_EQ(to_vector(x.prior), v);
    return true;
  }));
}

TEST(DdsRoundTrip, RunResult) {
  Participant p(kDomainBase + 7);
  Topic<antsar_RunResult> t(p);
  Writer<antsar_RunResult> w(p, t);
  Reader<antsar_RunResult> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  const std::string json = R"({"found":true,"ticks":1234,"note":"\u00e9"})" + std::string(20000, ' ');
  antsar_RunResult s{};
  s.run = 3;
  borrow(s.json, json);
  w.write(s);
  EXPECT_TRUE(take_until<antsar_RunResult>(r, 5000ms, [&](const antsar_RunResult& x, const SampleInfo&) {
    EXPECT_EQ(x.run, 3u);
    EXPECT_EQ(std::string(x.json), json);
    return true;
  }));
}

}  // namespace
}  // namespace antsar::dds
