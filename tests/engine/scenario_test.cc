// Scenario keys, TOML loading and its errors.
#include <gtest/gtest.h>

#include "launcher/scenario.h"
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

TEST(Scenario, UnknownKeyNamesFileLineAndColumn) {
  EXPECT_EQ(error_of("agents = 3\n  agnets = 4\n"), "exp.toml:2:3: unknown key 'agnets'");
}

TEST(Scenario, OutOfRangeValueNamesTheLine) {
  EXPECT_EQ(error_of("\nagents = 0\n"), "exp.toml:2:10: agents must be in [1, 100000], got 0");
  EXPECT_EQ(error_of("layout = 10\n"), "exp.toml:1:10: layout must be in [0, 9], got 10");
  // The maps' 32-bit stamps (2 x tick + 1) bound a run's length.
  EXPECT_EQ(error_of("max_ticks = 2147483648\n"),
            "exp.toml:1:13: max_ticks must be in [1, 2147483647], got 2147483648");
  EXPECT_EQ(error_of("evaporation = 1.5\n"), "exp.toml:1:15: evaporation must be in [0, 1], got 1.5");
}

TEST(Scenario, BadValuesAreRejected) {
  EXPECT_EQ(error_of("model = \"ants\"\n"),
            "exp.toml:1:9: model must be one of random, AA, iAA, iAA-B, iAA-R, got 'ants'");
  EXPECT_EQ(error_of("agents = \"many\"\n"), "exp.toml:1:10: agents must be a whole number, got 'many'");
  EXPECT_EQ(error_of("target = [1, 2, 3]\n"), "exp.toml:1:10: target: value of the wrong type");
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

}  // namespace
}  // namespace antsar
