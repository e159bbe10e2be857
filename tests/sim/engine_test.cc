// End-to-end behaviour of the in-process engine (SPEC sections 3-4).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "launcher/sim/engine.h"
#include "tests/sim/engine_test_util.h"
#include "tests/test_mazes.h"
#include "world/link_table.h"
#include "world/maze_io.h"

namespace antsar {
namespace {

using engine_test::expect_valid_route;
using test::kUMaze;  // S and T two cells apart through a wall: the chain runs the U

using engine_test::write_temp;

TEST(Engine, SameScenarioSameJson) {
  Scenario s;
  s.radio.walls = WallModel::Penetrable;
  s.seed = 7;
  const std::string a = result_json(run_scenario(s));
  const std::string b = result_json(run_scenario(s));
  EXPECT_EQ(a, b);
  s.seed = 8;
  EXPECT_NE(a, result_json(run_scenario(s)));
}

TEST(Engine, ThreadCountDoesNotChangeTheResult) {
  Scenario s;
  s.model.model = Model::IAAR;
  s.radio.walls = WallModel::Penetrable;
  RunOptions one, two;
  two.threads = 2;
  EXPECT_EQ(result_json(run_scenario(s, one)), result_json(run_scenario(s, two)));
}

// The radio splits the receivers between the threads; a dense swarm makes
// every part serve catch-ups from senders in the others.
TEST(Engine, ThreadCountDoesNotChangeTheResultOfADenseSwarm) {
  Scenario s;
  s.preset = "M3";
  s.agents = 300;
  s.max_ticks = 300;
  const std::string one = result_json(run_scenario(s));
  for (const int threads : {2, 3}) {
    RunOptions o;
    o.threads = threads;
    EXPECT_EQ(one, result_json(run_scenario(s, o))) << threads << " threads";
  }
}

class EveryModel : public testing::TestWithParam<Model> {};

TEST_P(EveryModel, FindsTheVictimAndClosesTheChainOnM1) {
  Scenario s;
  s.preset = "M1";
  s.agents = 100;
  s.model.model = GetParam();
  s.radio.walls = WallModel::Penetrable;
  s.max_ticks = 50000;
  const RunResult r = run_scenario(s);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.reason, "ok");
  EXPECT_TRUE(r.ok);
  EXPECT_GT(r.phase1.ticks, 0);
  EXPECT_GE(r.phase1.team_steps, r.phase1.ticks);  // someone walked every tick
  EXPECT_GT(r.phase1.coverage, 0.0);
  EXPECT_LE(r.phase1.coverage, 1.0);
  EXPECT_GE(r.phase1.mapped_coverage, r.phase1.coverage);  // every visited cell is in its visitor's map
  EXPECT_EQ(r.ret.released + r.ret.stranded + r.phase2.hops, s.agents);
  expect_valid_route(s, r);
  // Every released agent is home at the end; route agents hold their cells.
  const Grid g = scenario_grid(s);
  std::vector<bool> on_route(s.agents, false);
  for (int a : r.phase2.route) on_route[a] = true;
  for (int a = 0; a < s.agents; ++a) {
    if (!on_route[a] && r.ret.stranded == 0) {
      EXPECT_EQ(r.final_positions[a], g.base()) << "agent " << a;
    }
  }
  for (size_t k = 0; k < r.phase2.route.size(); ++k)
    EXPECT_EQ(r.final_positions[r.phase2.route[k]], r.phase2.route_cells[k]);
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         testing::Values(Model::Random, Model::AA, Model::IAA, Model::IAAB, Model::IAAR),
                         [](const auto& info) {
                           std::string n = model_name(info.param);
                           std::erase(n, '-');
                           return n;
                         });

TEST(Engine, ImpenetrableUMazeNeedsTheDepthProcedure) {
  Scenario s;
  s.maze_file = write_temp("umaze.txt", kUMaze);
  s.agents = 20;
  s.seed = 1;
  const RunResult r = run_scenario(s);
  ASSERT_TRUE(r.ok) << r.reason;
  // S and T are 2 m apart through a wall: no direct link, so T's agent was
  // not connected at discovery and the chain grew over later ticks.
  EXPECT_GT(r.phase2.ticks, 0);
  EXPECT_GT(r.phase2.stopped, 1);
  // Along the U the route needs at least ceil(42 / 5) = 9 links.
  EXPECT_GE(r.phase2.hops, 9);
  EXPECT_GE(r.phase2.cost, 42.0 - 1e-9);
  expect_valid_route(s, r);
}

TEST(Engine, PenetrableWallsLetTheVictimLinkStraightToBase) {
  Scenario s;
  s.maze_file = write_temp("umaze2.txt", kUMaze);
  s.agents = 5;
  s.radio.walls = WallModel::Penetrable;  // d_eff = 2 * 10^(4.4349/28) = 2.88 m <= 5
  const RunResult r = run_scenario(s);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.phase2.ticks, 0);
  EXPECT_EQ(r.phase2.hops, 1);
  EXPECT_NEAR(r.phase2.cost, 2.0 * std::pow(10.0, 4.4349 / 28.0), 1e-9);
}

TEST(Engine, MaxTicksFailsCleanlyWithTheReason) {
  Scenario s;
  s.preset = "M3";
  s.agents = 2;
  s.max_ticks = 50;
  const RunResult r = run_scenario(s);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.ticks, 50);
  EXPECT_EQ(r.reason, "max_ticks reached before discovery");
  const auto j = nlohmann::json::parse(result_json(r));
  EXPECT_EQ(j["found"], false);
  EXPECT_EQ(j["reason"], "max_ticks reached before discovery");
  EXPECT_EQ(j["phase2"]["closed"], false);
}

TEST(Engine, NoSharingSendsNothing) {
  Scenario s;
  s.agents = 20;
  s.sharing = false;
  s.max_ticks = 300;
  const RunResult r = run_scenario(s);
  EXPECT_EQ(r.messages.sent, 0);
  EXPECT_EQ(r.messages.bytes, 0);
  s.sharing = true;
  const RunResult shared = run_scenario(s);
  EXPECT_GT(shared.messages.sent, 0);
  EXPECT_EQ(shared.messages.bytes % 8, 0);
  // Shared maps hold at least what the agent saw itself.
  EXPECT_GE(shared.messages.bytes, 24 * shared.messages.sent);
}

TEST(Engine, JsonHasTheDocumentedFields) {
  Scenario s;
  s.agents = 90;
  s.radio.walls = WallModel::Penetrable;
  const auto j = nlohmann::json::parse(result_json(run_scenario(s)));
  for (const char* k : {"found", "reason", "phase1", "phase2", "return", "messages", "scenario"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"ticks", "team_steps", "team_energy", "coverage", "mapped_coverage"})
    EXPECT_TRUE(j["phase1"].contains(k)) << k;
  for (const char* k : {"closed", "ticks", "hops", "cost", "route"}) EXPECT_TRUE(j["phase2"].contains(k)) << k;
  EXPECT_TRUE(j["return"].contains("energy"));
  EXPECT_TRUE(j["messages"].contains("sent"));
  EXPECT_TRUE(j["messages"].contains("bytes"));
  EXPECT_EQ(j["scenario"]["seed"], 1);
  EXPECT_EQ(j["scenario"]["agents"], 90);
  EXPECT_EQ(j["scenario"]["walls"], "penetrable");
  EXPECT_EQ(j["scenario"]["base"], nlohmann::json::array({1, 1}));
  EXPECT_EQ(j["scenario"]["target"], nlohmann::json::array({25, 25}));
}

TEST(Engine, EnergyFollowsTheTable) {
  // Team energy at discovery is at least a hover per agent-tick and at most
  // a backward step per agent-tick.
  Scenario s;
  s.radio.walls = WallModel::Penetrable;
  const RunResult r = run_scenario(s);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.phase1.team_energy, 0.5 * s.agents * r.phase1.ticks);
  EXPECT_LE(r.phase1.team_energy, 2.0 * s.agents * r.phase1.ticks);
}

}  // namespace
}  // namespace antsar

namespace antsar {
namespace {

// M1, 200 agents, impenetrable walls: under the strict depth rule with the
// paper's motion the chain is still open after 1500 ticks; the defaults
// (home rule, recruiting motion) close it, over a real route.
TEST(Engine, DefaultRelayReadingsCloseWhereTheStrictRuleWaits) {
  Scenario s;
  s.agents = 200;
  s.seed = 3;
  s.max_ticks = 1500;
  s.stop_after = "relay";
  s.relay = {RelayRule::Strict, RelayMotion::Model};
  const RunResult strict = run_scenario(s);
  ASSERT_TRUE(strict.found);
  EXPECT_FALSE(strict.phase2.closed);
  EXPECT_FALSE(strict.ok);
  s.relay = {};
  const RunResult home = run_scenario(s);
  EXPECT_TRUE(home.ok) << home.reason;
  expect_valid_route(s, home);
  // Phase I does not depend on the relay readings.
  EXPECT_EQ(home.phase1.ticks, strict.phase1.ticks);
  EXPECT_EQ(home.phase1.team_steps, strict.phase1.team_steps);
}

TEST(Engine, StopAfterEndsTheRunAtThatPhase) {
  Scenario s;
  s.radio.walls = WallModel::Penetrable;
  const RunResult full = run_scenario(s);
  ASSERT_TRUE(full.ok);
  s.stop_after = "search";
  const RunResult search = run_scenario(s);
  EXPECT_TRUE(search.ok);
  EXPECT_EQ(search.ticks, full.phase1.ticks);  // same run up to discovery, then done
  EXPECT_EQ(search.phase1.team_steps, full.phase1.team_steps);
  EXPECT_FALSE(search.phase2.closed);
  s.stop_after = "relay";
  const RunResult relay = run_scenario(s);
  EXPECT_TRUE(relay.ok);
  EXPECT_TRUE(relay.phase2.closed);
  EXPECT_EQ(relay.ticks, full.phase1.ticks + full.phase2.ticks);
  EXPECT_EQ(relay.phase2.route, full.phase2.route);
  EXPECT_EQ(relay.ret.ticks, 0);
}

}  // namespace
}  // namespace antsar
