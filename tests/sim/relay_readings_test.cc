// Phase II readings end to end (SPEC section 4): relay_rule x relay_motion
// on crafted mazes and M1, the run's end when the agents run out, and the
// per-agent states of the result.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "launcher/sim/engine.h"
#include "tests/sim/engine_test_util.h"
#include "world/link_table.h"

namespace antsar {
namespace {

std::string u_maze_file() { return engine_test::umaze_file("relay-readings-umaze.txt"); }

// The U maze needs about nine relays with impenetrable walls: three agents
// cannot close it. Every rule that may stop them uses them up and the run
// ends at once with the reason, long before max_ticks; `strict` never
// stops an agent of infinite depth, so it waits for max_relay_ticks.
TEST(RelayReadings, NotEnoughAgentsEndsTheRunAtOnce) {
  Scenario s;
  s.maze_file = u_maze_file();
  s.agents = 3;
  s.seed = 1;
  for (RelayRules rules : {RelayRules{RelayRule::Home, RelayMotion::Recruit},
                           RelayRules{RelayRule::Paper, RelayMotion::Model},
                           RelayRules{RelayRule::Home, RelayMotion::Model}}) {
    s.relay = rules;
    const RunResult r = run_scenario(s);
    const std::string what = std::string(relay_rule_name(rules.rule)) + "/" + relay_motion_name(rules.motion);
    ASSERT_TRUE(r.found) << what;
    EXPECT_FALSE(r.ok) << what;
    EXPECT_EQ(r.reason, "not enough agents to close the chain") << what;
    EXPECT_LT(r.ticks, r.phase1.ticks + 1000) << what;
    EXPECT_EQ(r.phase2.stopped, 3) << what;
    EXPECT_FALSE(r.phase2.closed) << what;
    // The picture of a failed chain: every agent stopped, none on a route.
    const auto j = nlohmann::json::parse(result_json(r));
    ASSERT_EQ(j["agents"].size(), 3u);
    for (const auto& a : j["agents"]) {
      EXPECT_EQ(a["state"], "stopped") << what;
      EXPECT_FALSE(a["on_route"].get<bool>());
    }
  }
  s.relay = {RelayRule::Strict, RelayMotion::Model};
  s.max_relay_ticks = 50;
  const RunResult strict = run_scenario(s);
  EXPECT_EQ(strict.reason, "max_relay_ticks reached before the chain closed");
  EXPECT_EQ(strict.ticks, strict.phase1.ticks + 50);
  EXPECT_LT(strict.phase2.stopped, 3);
}

using engine_test::expect_valid_route;

// M1, 50 agents, impenetrable walls: with the defaults (home rule,
// recruiting motion) the chain closes for every model, over a real route of
// stopped agents; the result lists them as route relays.
class DefaultsClose : public testing::TestWithParam<Model> {};

TEST_P(DefaultsClose, OnM1WithFiftyAgents) {
  Scenario s;
  s.agents = 50;
  s.seed = 11;
  s.model.model = GetParam();
  s.stop_after = "relay";
  s.max_relay_ticks = 30000;
  const RunResult r = run_scenario(s);
  ASSERT_TRUE(r.ok) << r.reason;
  expect_valid_route(s, r);
  EXPECT_GE(r.phase2.stopped, r.phase2.hops);
  EXPECT_EQ(r.path_length, 56);
  const auto j = nlohmann::json::parse(result_json(r));
  int on_route = 0;
  for (const auto& a : j["agents"]) {
    if (!a["on_route"].get<bool>()) continue;
    ++on_route;
    EXPECT_EQ(a["state"], "holding");
  }
  EXPECT_EQ(on_route, r.phase2.hops);
  EXPECT_DOUBLE_EQ(j["phase2"]["ticks_per_path"].get<double>(), static_cast<double>(r.phase2.ticks) / 56.0);
}

INSTANTIATE_TEST_SUITE_P(Models, DefaultsClose,
                         testing::Values(Model::Random, Model::AA, Model::IAA, Model::IAAB, Model::IAAR),
                         [](const auto& info) {
                           std::string n = model_name(info.param);
                           std::erase(n, '-');
                           return n;
                         });

// Recruiting moves the swarm to the chain: on the U maze it closes far
// sooner than with the paper's motion, over the same kind of route.
TEST(RelayReadings, RecruitingClosesFasterThanThePapersMotionOnTheUMaze) {
  Scenario s;
  s.maze_file = u_maze_file();
  s.agents = 20;
  s.stop_after = "relay";
  int64_t recruit = 0, model = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    s.seed = seed;
    s.relay = {RelayRule::Home, RelayMotion::Recruit};
    const RunResult a = run_scenario(s);
    s.relay = {RelayRule::Home, RelayMotion::Model};
    const RunResult b = run_scenario(s);
    ASSERT_TRUE(a.ok && b.ok) << a.reason << " / " << b.reason;
    EXPECT_EQ(a.phase1.ticks, b.phase1.ticks);  // Phase I is the same run
    recruit += a.phase2.ticks;
    model += b.phase2.ticks;
  }
  EXPECT_LT(2 * recruit, model) << "recruit " << recruit << " ticks, model " << model;
}

}  // namespace
}  // namespace antsar
