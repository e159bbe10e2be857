// Scenario keys, TOML loading and its errors.
#include <gtest/gtest.h>

#include "launcher/sim/scenario.h"
#include "world/maze_io.h"

namespace antsar {
namespace {

std::string error_of(const std::string& toml) {
  try {
    parse_scenario(toml, "exp.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, DefaultsAreSpecs) {
  Scenario s;
  EXPECT_EQ(s.agents, 100);
  EXPECT_EQ(s.model.model, Model::IAA);
  EXPECT_EQ(s.model.c, 20.0);
  EXPECT_EQ(s.model.alpha, 2.0);
  EXPECT_EQ(s.model.aa_cap, 5.0);
  EXPECT_EQ(s.radio.range, 5.0);
  EXPECT_EQ(s.radio.wall_db, 4.4349);
  EXPECT_EQ(s.max_ticks, 100000);
}

TEST(Scenario, TomlSetsEveryKindOfValue) {
  Scenario s = parse_scenario(
      "preset = \"M3\"\nlayout = 4\nagents = 42\nmodel = \"iAA-B\"\nwalls = \"penetrable\"\n"
      "range = 6.5\nstay = false\ntarget = [3, 5]\nseed = 99\n",
      "x.toml");
  EXPECT_EQ(s.preset, "M3");
  EXPECT_EQ(s.layout, 4);
  EXPECT_EQ(s.agents, 42);
  EXPECT_EQ(s.model.model, Model::IAAB);
  EXPECT_EQ(s.radio.walls, WallModel::Penetrable);
  EXPECT_EQ(s.radio.range, 6.5);
  EXPECT_FALSE(s.model.allow_stay);
  ASSERT_TRUE(s.target.has_value());
  EXPECT_EQ(*s.target, (Cell{3, 5}));
  EXPECT_EQ(s.seed, 99u);
}

// antsar run hands every process its scenario as scenario_toml(): a maze
// path holding any character must come back the same (found by
// tests/fuzz/fuzz_scenario: a line break came back as an empty path).
TEST(Scenario, TomlTextOfAScenarioParsesBackToTheSameScenario) {
  for (const std::string& path : {std::string("mazes/a b.maze"), std::string("\n"), std::string("a\nb"),
                                 std::string("q\"uote\\back"), std::string("tab\there\x01\x7f"),
                                 std::string("caf\xc3\xa9")}) {
    Scenario s;
    s.maze_file = path;
    s.agents = 7;
    const std::string text = scenario_toml(s);
    const Scenario back = parse_scenario(text, "back.toml");
    EXPECT_EQ(back.maze_file, path) << text;
    EXPECT_EQ(scenario_toml(back), text);
  }
}

TEST(Scenario, MinusZeroIsZero) {
  const Scenario s = parse_scenario("evaporation = -0.0\ncap = -0.0\n", "z.toml");
  EXPECT_EQ(get_param(s, "evaporation"), "0");
  EXPECT_EQ(scenario_toml(parse_scenario(scenario_toml(s), "again.toml")), scenario_toml(s));
}

TEST(Scenario, UnknownKeyNamesFileLineAndColumn) {
  EXPECT_EQ(error_of("agents = 3\n  agnets = 4\n"), "exp.toml:2:3: unknown key 'agnets'");
}

TEST(Scenario, OutOfRangeValueNamesTheLine) {
  EXPECT_EQ(error_of("\nagents = 0\n"), "exp.toml:2:10: agents must be in [1, 65535], got 0");
  EXPECT_EQ(error_of("layout = 10\n"), "exp.toml:1:10: layout must be in [0, 9], got 10");
  // The maps' 32-bit stamps (2 x tick + 1) bound a run's length.
  EXPECT_EQ(error_of("max_ticks = 2147483648\n"),
            "exp.toml:1:13: max_ticks must be in [1, 2147483647], got 2147483648");
  EXPECT_EQ(error_of("evaporation = 1.5\n"), "exp.toml:1:15: evaporation must be in [0, 1], got 1.5");
}

TEST(Scenario, BadValuesAreRejected) {
  EXPECT_EQ(error_of("model = \"ants\"\n"),
            "exp.toml:1:9: model must be one of random, AA, iAA, iAA-B, iAA-R, got 'ants'");
  EXPECT_EQ(error_of("agents = \"many\"\n"), "exp.toml:1:10: agents must be a whole number (a TOML integer), got 'many'");
  EXPECT_EQ(error_of("target = [1, 2, 3]\n"), "exp.toml:1:10: target must be a cell [x, y], got [ 1, 2, 3 ]");
  EXPECT_EQ(error_of("preset = \"M9\"\n"),
            "exp.toml:1:10: preset must be one of M1, M2, M3, M4, M5, B8, B15, got 'M9'");
  EXPECT_NE(error_of("agents = \n"), "");  // TOML syntax error, with a position
  EXPECT_EQ(error_of("agents = \n").rfind("exp.toml:1:", 0), 0u);
}

TEST(Scenario, SetAndGetRoundTripForEveryKey) {
  Scenario s;
  for (const ParamInfo& k : scenario_keys()) {
    const std::string v = get_param(s, k.key);
    EXPECT_EQ(set_param(s, k.key, v), "") << k.key << " = " << v;
    EXPECT_EQ(get_param(s, k.key), v) << k.key;
  }
  EXPECT_EQ(set_param(s, "nope", "1"), "unknown key 'nope'");
}

TEST(Scenario, BaseOrTargetOnAWallIsRejected) {
  Scenario s;
  s.target = Cell{0, 0};
  EXPECT_THROW(scenario_grid(s), ScenarioError);
  s.target = Cell{1, 1};
  s.base = Cell{1, 1};
  EXPECT_THROW(scenario_grid(s), ScenarioError);  // S == T
}

TEST(Scenario, MissingMazeFileIsAMazeError) {
  Scenario s;
  s.maze_file = "/nonexistent/maze.txt";
  EXPECT_THROW(scenario_grid(s), MazeError);
}

// Input that cannot hurt: every value of the wrong TOML type, every
// cross-field problem placed at its key, every size the machine cannot hold
// refused before anything is allocated.
TEST(Scenario, ValuesOfTheWrongTypeAreRefusedNotGuessed) {
  EXPECT_EQ(error_of("agents = 5.0\n"), "exp.toml:1:10: agents must be a whole number (a TOML integer), got 5.0");
  EXPECT_EQ(error_of("maze = true\n"), "exp.toml:1:8: maze must be a string, got true");
  EXPECT_EQ(error_of("stay = \"yes\"\n"), "exp.toml:1:8: stay must be true or false, got 'yes'");
  EXPECT_EQ(error_of("range = 6\n"), "");  // a real takes an integer
  EXPECT_EQ(error_of("target = \"3,5\"\n").find("must be"), std::string::npos);  // a cell takes "x,y"
}

TEST(Scenario, CrossFieldProblemsArePlacedAtTheirKey) {
  EXPECT_EQ(error_of("agents = 3\nrange = 0\n"), "exp.toml:2:9: range: must be positive, got 0");
  EXPECT_EQ(error_of("preset = \"B8\"\ntarget = [40, 40]\n"),
            "exp.toml:2:10: target: cell (40,40) is not an open cell of the maze");
  EXPECT_EQ(error_of("preset = \"B8\"\nbase = [1, 1]\ntarget = [1, 1]\n"),
            "exp.toml:3:10: target: cell (1,1) is both the base and the target");
  EXPECT_EQ(error_of("preset = \"B8\"\nbase = [0, 0]\n"), "exp.toml:2:8: base: cell (0,0) is not an open cell of the maze");
}

TEST(Scenario, WeightsOutsideADoubleAreRefused) {
  EXPECT_EQ(error_of("c = 1e9\nalpha = 35.0\n"),
            "exp.toml:2:9: alpha: the weights (c + n)^-alpha reach 10^-315 with c = 1000000000, alpha = 35, n up "
            "to 100000, beyond what a double holds exactly (10^-300 .. 10^300): lower alpha or c");
  EXPECT_NE(error_of("model = \"AA\"\nc = 1e9\nalpha = 35.0\n").find("(c + n)^alpha reach 10^315"), std::string::npos);
  EXPECT_EQ(error_of("c = 0\n"), "exp.toml:1:5: c: c = 0 makes the weight (c + n)^-alpha infinite on every cell an "
                                  "agent has not seen; c must be positive for iAA");
  // Not refused: random ignores the weights, alpha 0 makes them 1, and a
  // steep alpha is fine on a short run (n stays small).
  EXPECT_EQ(error_of("model = \"random\"\nc = 0\n"), "");
  EXPECT_EQ(error_of("alpha = 0.0\nc = 0\n"), "");
  EXPECT_EQ(error_of("alpha = 100.0\nmax_ticks = 5\n"), "");
  EXPECT_NE(error_of("alpha = 100.0\n"), "");  // (20 + 100000)^-100
}

TEST(Scenario, ATeamTheMachineCannotHoldIsRefusedBeforeAllocating) {
  Scenario s;
  s.preset = "B8";
  s.agents = 65535;
  try {
    (void)scenario_grid(s);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("agents: 65535 agents on a 17x17 maze with range 5 m need about ", 0), 0u) << what;
    EXPECT_NE(what.find("(half this machine's memory)"), std::string::npos) << what;
  }
  // The footprint grows with the pairs of agents and with the radio links.
  s.agents = 100;
  const Grid g = scenario_grid(s);
  const ScenarioFootprint small = scenario_footprint(s, g);
  s.agents = 200;
  EXPECT_NEAR(scenario_footprint(s, g).pairs, 4 * small.pairs, 1e-6);
  s.radio.range = 10;
  EXPECT_GT(scenario_footprint(s, g).links, small.links);
  EXPECT_LT(small.total, memory_budget_bytes());
  // The wire's 16-bit ids bound the key itself.
  EXPECT_EQ(error_of("agents = 65536\n"), "exp.toml:1:10: agents must be in [1, 65535], got 65536");
}

TEST(Scenario, AScenarioFileIsReadUpToItsCap) {
  try {
    (void)load_scenario("/dev/zero");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: larger than 1048576 bytes, the limit for this file");
  }
}

}  // namespace
}  // namespace antsar
