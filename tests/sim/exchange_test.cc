// The exchange written once (launcher/sim/exchange.h): the tick code's
// order of calls, and the in-process radio (the engine's fast path, no
// payload built) against a radio that sends every payload in full the way
// an agent process does (catch_up() and receive()): the same maps to the
// stamp, the same moves, the same message and byte counts.
#include "launcher/sim/exchange.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "launcher/sim/in_process_radio.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "launcher/sim/team.h"
#include "launcher/sim/world_state.h"
#include "world/link_table.h"
#include "world/radio.h"

namespace antsar {
namespace {

// Records what the tick code asks of it.
class LogRadio : public Radio {
 public:
  void begin(uint32_t tick) override { log.push_back("begin " + std::to_string(tick)); }
  void send(AgentController& a) override { log.push_back("send " + std::to_string(a.id())); }
  void carry() override { log.push_back("carry"); }
  std::vector<std::string> log;
};

TEST(Exchange, EverySharerSendsThenTheRadioCarries) {
  Scenario s;
  s.agents = 4;
  const Grid grid = scenario_grid(s);
  std::vector<AgentController> team = make_team(s, grid, beacon_field(grid, s.radio), false, false);
  LogRadio radio;
  const std::vector<bool> sharing = {true, false, true, false};
  exchange(radio, 7, 4, [&](int k) -> AgentController& { return team[k]; }, [&](int k) { return sharing[k]; });
  EXPECT_EQ(radio.log, (std::vector<std::string>{"begin 7", "send 0", "send 2", "carry"}));
  // Nobody sharing: the radio still opens and carries the tick (a process
  // whose agents all hover still hears its delivery).
  radio.log.clear();
  exchange(radio, 8, 4, [&](int k) -> AgentController& { return team[k]; }, [](int) { return false; });
  EXPECT_EQ(radio.log, (std::vector<std::string>{"begin 8", "carry"}));
}

// The agent processes' way, in one address space: every payload built in
// full and merged by receive() (the medium's lists say who hears whom),
// each by the agents that sent, once every payload is built.
class PayloadRadio : public Radio {
 public:
  PayloadRadio(std::vector<AgentController>& team, const Medium& medium)
      : team_(team), medium_(medium), heard_(team.size()) {}
  void begin(uint32_t tick) override {
    tick_ = tick;
    for (auto& h : heard_) h.clear();
    senders_.clear();
  }
  void send(AgentController& a) override {
    const int i = a.id();
    senders_.push_back(i);
    if (!medium_.neighbours(i).empty()) {
      for (int j : medium_.neighbours(i)) heard_[j].push_back(a.last_deposit());
      ++sent;
      bytes += message_bytes(1);
    }
    for (int j : medium_.newcomers(i)) {
      std::vector<PheromoneEntry> payload;
      a.catch_up(j, tick_, payload);
      heard_[j].insert(heard_[j].end(), payload.begin(), payload.end());
      ++sent;
      bytes += message_bytes(static_cast<int64_t>(payload.size()));
    }
  }
  void carry() override {
    for (int i : senders_) EXPECT_EQ(team_[i].receive(heard_[i], tick_), 0);
  }
  int64_t sent = 0, bytes = 0;

 private:
  std::vector<AgentController>& team_;
  const Medium& medium_;
  uint32_t tick_ = 0;
  std::vector<std::vector<PheromoneEntry>> heard_;
  std::vector<int> senders_;
};

// One team, its world and its medium; steps a tick the engine's way.
struct Swarm {
  explicit Swarm(const Scenario& s)
      : grid(scenario_grid(s)), links(grid, s.radio), beacon(beacon_field(grid, s.radio)),
        world(grid, beacon, s.agents), team(make_team(s, grid, beacon, false, false)), medium(links, s.agents),
        sharing(s.agents, true) {
    medium.update(world.positions(), sharing);
  }
  void tick(uint32_t t, Radio& radio) {
    for (int i = 0; i < static_cast<int>(team.size()); ++i) {
      const Dir d = world.apply(i, team[i].decide(world.sense(i)));
      team[i].moved(d, world.position(i), t);
    }
    for (size_t i = 0; i < team.size(); ++i) sharing[i] = shares(true, true, team[i].state());
    medium.update(world.positions(), sharing);
    exchange(radio, t, static_cast<int>(team.size()), [&](int k) -> AgentController& { return team[k]; },
             [&](int k) { return static_cast<bool>(sharing[k]); });
  }
  Grid grid;
  LinkTable links;
  Eigen::ArrayXXd beacon;
  WorldState world;
  std::vector<AgentController> team;
  Medium medium;
  std::vector<bool> sharing;
};

// Every model, each of whose maps and moves the exchange shapes: the
// emulation's equivalence with antsar sim then rests on the transport only
// (tests/apps runs it over DDS for the models whose setup crosses the wire).
class ExchangeOfModel : public testing::TestWithParam<Model> {};

// The same swarm twice, one over each radio.
struct TwoRadios {
  explicit TwoRadios(const Scenario& s)
      : fast(s), full(s), in_process(fast.team, fast.medium, fast.world, 1), payloads(full.team, full.medium) {}
  void tick(uint32_t t) {
    fast.tick(t, in_process);
    full.tick(t, payloads);
  }
  Swarm fast, full;
  InProcessRadio in_process;
  PayloadRadio payloads;
};

// Both swarms stand alike and their maps hold the same values and stamps.
void expect_same_swarms(const Swarm& fast, const Swarm& full, uint32_t t) {
  for (size_t i = 0; i < fast.team.size(); ++i) {
    ASSERT_EQ(fast.world.position(static_cast<int>(i)), full.world.position(static_cast<int>(i)))
        << "agent " << i << " tick " << t;
    const PheromoneMap& a = fast.team[i].map();
    const PheromoneMap& b = full.team[i].map();
    ASSERT_EQ(a.values(), b.values()) << "agent " << i << " tick " << t;
    for (int c = 0; c < a.size(); ++c) ASSERT_EQ(a.stamp(c), b.stamp(c)) << "agent " << i << " cell " << c;
  }
}

TEST_P(ExchangeOfModel, TheInProcessRadioGivesWhatFullPayloadsGive) {
  Scenario s;
  s.agents = 24;
  s.model.model = GetParam();
  TwoRadios two(s);
  for (uint32_t t = 1; t <= 250; ++t) {
    two.tick(t);
    ASSERT_NO_FATAL_FAILURE(expect_same_swarms(two.fast, two.full, t));
  }
  EXPECT_GT(two.payloads.sent, 0);
  EXPECT_EQ(two.in_process.sent(), two.payloads.sent);
  EXPECT_EQ(two.in_process.bytes(), two.payloads.bytes);
}

INSTANTIATE_TEST_SUITE_P(Models, ExchangeOfModel,
                         testing::Values(Model::Random, Model::AA, Model::IAA, Model::IAAB, Model::IAAR),
                         [](const auto& info) {
                           std::string name = model_name(info.param);
                           std::erase(name, '-');
                           return name;
                         });

TEST(Exchange, TheInProcessRadioDoesNotDependOnItsThreads) {
  Scenario s;
  s.agents = 24;
  Swarm one(s), two(s);
  InProcessRadio serial(one.team, one.medium, one.world, 1);
  InProcessRadio parallel(two.team, two.medium, two.world, 2);
  for (uint32_t t = 1; t <= 150; ++t) {
    one.tick(t, serial);
    two.tick(t, parallel);
  }
  for (int i = 0; i < s.agents; ++i) EXPECT_EQ(one.team[i].map().values(), two.team[i].map().values());
  EXPECT_EQ(serial.sent(), parallel.sent());
  EXPECT_EQ(serial.bytes(), parallel.bytes());
}

// A restarted agent (a fresh controller where it fell, InProcessRadio::
// forget) exchanges as a fresh agent process would: the same maps as full
// payloads give, and the same counts.
TEST(Exchange, ARestartedAgentExchangesAsAFreshProcessWould) {
  Scenario s;
  s.agents = 8;
  TwoRadios two(s);
  for (uint32_t t = 1; t <= 60; ++t) two.tick(t);
  for (Swarm* w : {&two.fast, &two.full}) {
    AgentController& a = w->team[3];
    a.restart(w->world.position(3), a.energy(), a.return_energy());
  }
  two.in_process.forget(3);
  EXPECT_EQ(two.fast.team[3].map().known_count(), 0);
  const int64_t before = two.payloads.bytes;
  for (uint32_t t = 61; t <= 200; ++t) {
    two.tick(t);
    ASSERT_NO_FATAL_FAILURE(expect_same_swarms(two.fast, two.full, t));
  }
  EXPECT_GT(two.payloads.bytes, before);
  EXPECT_GT(two.fast.team[3].map().known_count(), 0);
  EXPECT_EQ(two.in_process.bytes(), two.payloads.bytes);
}

}  // namespace
}  // namespace antsar
