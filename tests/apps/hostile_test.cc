// Malformed and hostile samples injected into a running emulation are
// validated, counted and dropped: they never crash a process and never
// change the result (it stays equal to antsar sim's).
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "launcher/dds/dds.h"
#include "launcher/dds/topics.h"
#include "launcher/dds/protocol.h"
#include "process_util.h"
#include "sim_result.h"
#include "tests/test_mazes.h"

namespace antsar {
namespace {

using nlohmann::json;

// Publishes, for every world tick it sees, one sample of each kind of
// malformed pheromone traffic, to the medium and straight into the
// partitions of agent processes 0 and 1, and malformed HomeReports to the
// relay.
void inject(int domain, std::atomic<bool>& stop, std::atomic<int>& ticks_seen) {
  dds::Participant p(domain, dds::config_xml());
  dds::Topic<antsar_WorldTick> tick_t(p);
  dds::Topic<antsar_Delivery> del_t(p);
  dds::Topic<antsar_HomeReports> home_t(p);
  // Into agent process 0's partition: the relay takes reports only from
  // that process's own participant.
  dds::Writer<antsar_HomeReports> to_relay(p, home_t, dds::topic_qos::home_reports().partition(emu::sender_partition(0)));
  dds::Writer<antsar_WorldTick> forged_ticks(p, tick_t);  // to the relay
  dds::Reader<antsar_WorldTick> ticks(p, tick_t);
  // An agent process sends the medium one batch (a Delivery) a tick, in its
  // own partition: here those of processes 0..9 (and of none).
  std::map<int, dds::Writer<antsar_Delivery>> to_medium;
  for (int first : {0, 1, 2, 3, 4, 9999})
    to_medium.emplace(first, dds::Writer<antsar_Delivery>(p, del_t, dds::topic_qos::pheromone().partition(emu::sender_partition(first))));
  dds::Writer<antsar_Delivery> to_a0(p, del_t, dds::topic_qos::delivery().partition(emu::delivery_partition(0)));
  dds::Writer<antsar_Delivery> to_a1(p, del_t, dds::topic_qos::delivery().partition(emu::delivery_partition(1)));
  using E = std::vector<PheromoneEntry>;
  const emu::WireEntries bad_cell(E{{1u << 30, 5.0f}});
  const emu::WireEntries nan_value(E{{3, std::numeric_limits<float>::quiet_NaN()}});
  const emu::WireEntries huge(E(100000, PheromoneEntry{1, 1.0f}));
  const emu::WireEntries fine(E{{30, 1.0f}});
  while (!stop) {
    if (!ticks.wait_for(std::chrono::milliseconds(50))) continue;
    std::vector<int32_t> seen;
    uint64_t run = 0;
    std::vector<antsar_AgentTick> views;
    ticks.take([&](const antsar_WorldTick& t, const dds::SampleInfo&) {
      // Not our own forgeries (this participant hears its own writer) nor
      // the world's last tick, which has no agents.
      const antsar_AgentTick* a = t.agents._buffer;
      if (t.agents._length < 2 || a[0].id != 0 || a[1].id != 1 || a[0].x == 30000 || a[0].done > 4 ||
          a[0].open_mask > 15)
        return;
      seen.push_back(t.tick);
      run = t.run;
      views.assign(t.agents._buffer, t.agents._buffer + t.agents._length);
    });
    // The next tick, forged from this one: in each, one agent off the grid,
    // a move or a mask that does not exist, or entries out of id order.
    // Agents and relay must drop them whole (the next tick is then the
    // world's own).
    for (int kind = 0; kind < 4 && !seen.empty() && !views.empty(); ++kind) {
      std::vector<antsar_AgentTick> bad = views;
      for (auto& v : bad) v.neighbours = v.newcomers = {};
      if (kind == 0) bad[0].x = 30000;
      if (kind == 1) bad[0].done = 9;
      if (kind == 2) bad[0].open_mask = 0xff;
      if (kind == 3 && bad.size() > 1) std::swap(bad[0].id, bad[1].id);
      antsar_WorldTick t{};
      t.run = run;
      t.tick = seen.back() + 1;
      dds::borrow(t.agents, bad);
      forged_ticks.write(t);
      // And agent 0's own view as its process is sent it, in its Delivery
      // stream (kind 3: agent 1's).
      std::vector<antsar_AgentTick> mine = {bad[0]};
      if (kind == 3) mine[0].id = 1;
      dds::borrow(t.agents, mine);
      std::vector<antsar_WorldTick> view = {t};
      antsar_Delivery d{};
      d.run = run;
      d.tick = t.tick;
      d.first = 0;
      dds::borrow(d.view, view);
      to_a0.write(d);
    }
    for (int32_t tick : seen) {
      ++ticks_seen;
      // A message and the entries its delivery carries (all of them its own).
      struct Msg {
        antsar_Pheromone m;
        const emu::WireEntries* e;
      };
      auto msg = [&](uint16_t sender, int32_t at, uint16_t receiver, uint8_t kind,
                     const emu::WireEntries& e) {
        antsar_Pheromone m{};
        m.sender = sender;
        m.tick = at;
        m.receiver = receiver;
        m.kind = kind;
        emu::set_range(m, 0, e.size());
        return Msg{m, &e};
      };
      // One message in a delivery of its own, as from (or to) process `first`.
      const auto send = [&](const Msg& x, uint16_t first, dds::Writer<antsar_Delivery>& to) {
        std::vector<antsar_Pheromone> one = {x.m};
        antsar_Delivery d{};
        d.run = run;
        d.tick = tick;
        d.first = first;
        dds::borrow(d.messages, one);
        x.e->lend(d);
        to.write(d);
      };
      // To the medium, each in a batch of its sender's process: unknown
      // sender, a tick from the future, an oversized sequence, a cell
      // outside the map, a NaN value, a bad kind; and a batch of agent 5's
      // message from agent 0's process.
      for (const Msg& x :
           {msg(9999, tick, dds::kBroadcast, 0, fine), msg(0, tick + 1000, dds::kBroadcast, 0, fine),
            msg(1, tick, 2, 1, huge), msg(2, tick, dds::kBroadcast, 0, bad_cell),
            msg(3, tick, 0, 1, nan_value), msg(4, tick, 0, 7, fine), msg(5, tick, dds::kBroadcast, 0, fine)}) {
        const uint16_t first = x.m.sender == 5 ? 0 : x.m.sender;
        send(x, first, to_medium.at(first));
      }
      // A message whose range runs past its delivery's entries.
      Msg past = msg(1, tick, 2, 1, fine);
      emu::set_range(past.m, 0, 2);
      send(past, 1, to_medium.at(1));
      // Straight to agent processes: deliveries with the same faults inside,
      // a wrong first id, and a tick from the future.
      for (const Msg& x : {msg(9999, tick, dds::kBroadcast, 0, fine), msg(1, tick, 0, 1, bad_cell)}) send(x, 0, to_a0);
      antsar_Delivery wrong_first{};
      wrong_first.run = run;
      wrong_first.tick = tick;
      wrong_first.first = 7;
      to_a1.write(wrong_first);
      // To the relay: reports naming an agent that does not exist, a home
      // distance and a relay point that cannot be in this maze.
      for (int kind = 0; kind < 3; ++kind) {
        std::vector<antsar_HomeReport> one(1);
        one[0].id = kind == 0 ? 9999 : 2;
        one[0].home_distance = kind == 1 ? 1 << 28 : 3;
        one[0].has_point = kind == 2;
        one[0].point_x = kind == 2 ? -4 : 0;
        antsar_HomeReports h{};
        h.run = run;
        h.tick = tick;
        h.first = static_cast<uint16_t>(200 + kind);
        dds::borrow(h.agents, one);
        to_relay.write(h);
      }
      antsar_Delivery future{};
      future.run = run;
      future.tick = tick + 500;
      future.first = 1;
      to_a1.write(future);
    }
  }
}

TEST(Hostile, MalformedSamplesAreDroppedCountedAndChangeNothing) {
  const int domain = 199;
  const std::string maze = testing::TempDir() + "hostile_maze.txt";
  std::ofstream(maze) << test::kUMaze;
  const std::string json_path = testing::TempDir() + "hostile.json";
  // Impenetrable walls: the chain forms over 30 ticks, so the relay is
  // waiting for HomeReports while the injector sends its own.
  const std::vector<std::string> flags = {"--maze", maze, "--agents", "10", "--walls", "impenetrable"};
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", std::to_string(domain), "--json",
                                   json_path, "--quiet", "--timeout-ms", "20000", "--wall-timeout", "120",
                                   "--preset", "M1", "--agents", "100", "--walls", "impenetrable",
                                   // Every process discovers every other, so the injector (a
                                   // participant of its own) reaches the agents too: with star
                                   // discovery they would never hear of it.
                                   "--discovery", "multicast"};
  args.insert(args.end(), flags.begin(), flags.end());

  // The injector loads the machine: now and then an agent misses a tick's
  // messages at its deadline (seen once in CI: 4 missing, the run 20 s
  // longer). The run then says it is not deterministic, and is run again:
  // one of two runs must be the deterministic one and equal antsar sim's.
  json run;
  for (int attempt = 0; attempt < 2; ++attempt) {
    std::atomic<bool> stop{false};
    std::atomic<int> ticks_seen{0};
    std::thread injector;
    {
      test::Proc p = test::start(args, testing::TempDir() + "hostile.log");
      injector = std::thread(inject, domain, std::ref(stop), std::ref(ticks_seen));
      const int code = test::wait_for(p, std::chrono::seconds(150));
      stop = true;
      injector.join();
      EXPECT_EQ(code, 0) << test::slurp(testing::TempDir() + "hostile.log");
    }
    EXPECT_TRUE(test::none_left(domain));
    EXPECT_GT(ticks_seen.load(), 10);
    run = json::parse(test::slurp(json_path));
    const json e = run["emulation"];
    EXPECT_GT(e["medium_samples_rejected"].get<int>(), 0);
    EXPECT_GT(e["pheromone_samples_rejected"].get<int>(), 0);
    EXPECT_GT(e["relay_reports_rejected"].get<int>(), 0);
    // Batches in the partitions of processes that exist, from a participant
    // that is not theirs.
    EXPECT_GT(e["foreign_samples_dropped"].get<int>(), 0);
    EXPECT_EQ(e["relay_reports_missing"].get<int>(), 0);
    if (e["deterministic"].get<bool>()) break;
    std::fprintf(stderr, "hostile run %d not deterministic: %s\n", attempt + 1, e["nondeterminism"].dump().c_str());
  }
  ASSERT_TRUE(run["emulation"]["deterministic"].get<bool>()) << "two runs in a row not deterministic";
  run.erase("emulation");
  EXPECT_EQ(test::sim_result(flags, "hostile_sim").dump(1), run.dump(1));
}

// Hears the world's views in every agent process's delivery partition and
// replays each 40 times into the same partition: copies an agent must take
// once (their content is the world's own, so whichever copy comes first
// changes nothing), and more of them than a reader keeping the last 8
// samples can hold. With each, an AgentStatus of another run (as a second
// run on this domain would send) in that process's partition.
void replay(int domain, int processes, std::atomic<bool>& stop, std::atomic<int>& views_seen) {
  dds::Participant p(domain, dds::config_xml());
  dds::Topic<antsar_Delivery> del_t(p);
  std::vector<std::string> all;
  std::vector<dds::Writer<antsar_Delivery>> to;
  for (int f = 0; f < processes; ++f) {
    all.push_back(emu::delivery_partition(f));
    to.emplace_back(p, del_t, dds::topic_qos::delivery().partition(all.back()));
  }
  dds::Reader<antsar_Delivery> views(p, del_t, dds::topic_qos::delivery().keep_all().partitions(all).ignore_local_participant());
  dds::Topic<antsar_AgentStatus> status_t(p);
  std::vector<dds::Writer<antsar_AgentStatus>> status;
  for (int f = 0; f < processes; ++f)
    status.emplace_back(p, status_t, dds::topic_qos::agent_status().partition(emu::sender_partition(f)));
  while (!stop) {
    if (!views.wait_for(std::chrono::milliseconds(50))) continue;
    views.take([&](const antsar_Delivery& d, const dds::SampleInfo&) {
      // Not the pheromone deliveries: an agent takes every one it is sent.
      if (d.view._length == 0 || d.first >= processes) return;
      ++views_seen;
      for (int k = 0; k < 40; ++k) to[d.first].write(d);
      antsar_AgentStatus other{};
      other.id = static_cast<uint16_t>(9000 + d.first);  // no agent's instance
      other.run = d.run + 1;
      other.tick = d.tick;
      status[d.first].write(other);
    });
  }
}

// A flood of stale samples in its own delivery stream costs an agent no
// tick: the run stays deterministic and equal to antsar sim's.
TEST(Hostile, AFloodOfReplayedTicksLosesNoTick) {
  const int domain = 73;
  const std::string maze = testing::TempDir() + "replay_maze.txt";
  std::ofstream(maze) << test::kUMaze;
  const std::string json_path = testing::TempDir() + "replay.json";
  const std::vector<std::string> flags = {"--maze", maze, "--agents", "10", "--walls", "impenetrable"};
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", std::to_string(domain), "--json",
                                   json_path, "--quiet", "--timeout-ms", "20000", "--wall-timeout", "120",
                                   "--preset", "M1", "--discovery", "multicast"};
  args.insert(args.end(), flags.begin(), flags.end());
  std::atomic<bool> stop{false};
  std::atomic<int> views_seen{0};
  std::thread injector;
  {
    test::Proc p = test::start(args, testing::TempDir() + "replay.log");
    injector = std::thread(replay, domain, 10, std::ref(stop), std::ref(views_seen));
    const int code = test::wait_for(p, std::chrono::seconds(150));
    stop = true;
    injector.join();
    EXPECT_EQ(code, 0) << test::slurp(testing::TempDir() + "replay.log");
  }
  EXPECT_TRUE(test::none_left(domain));
  EXPECT_GT(views_seen.load(), 100);
  json run = json::parse(test::slurp(json_path));
  const json e = run["emulation"];
  EXPECT_EQ(e["nondeterminism"]["agent_views_missing"], 0) << e["nondeterminism"];
  EXPECT_GT(e["other_run_samples_dropped"].get<int>(), 0);
  EXPECT_TRUE(e["deterministic"].get<bool>()) << e["nondeterminism"];
  run.erase("emulation");
  EXPECT_EQ(test::sim_result(flags, "replay_sim").dump(1), run.dump(1));
}

}  // namespace
}  // namespace antsar
