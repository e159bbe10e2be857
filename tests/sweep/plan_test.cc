// Grid expansion and seeding: the same definition always gives the same
// runs and seeds; every (setting, layout, repetition) gets its own seed.
#include "launcher/sweep/plan.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/sweep/fake_backend.h"
#include "world/rng.h"

namespace antsar::sweep {
namespace {

using testing::fake_backend;

const char* kGrid = R"(
name = "g"
layouts = 2
repetitions = 3
metrics = ["phase1.ticks"]
[fixed]
model = "AA"
[grid]
preset = ["M1", "M3"]
agents = [10, 20, 30]
)";

TEST(Plan, CartesianProductFirstAxisOutermost) {
  Backend b = fake_backend();
  Plan plan = make_plan(parse_experiment(kGrid, "g.toml", b), b);
  ASSERT_EQ(plan.parts.size(), 1u);
  const auto& settings = plan.parts[0].settings;
  ASSERT_EQ(settings.size(), 6u);
  EXPECT_EQ(plan.runs.size(), 6u * 2 * 3);
  std::vector<std::string> order;
  for (auto& s : settings) order.push_back(s.swept[0].second + "/" + s.swept[1].second);
  EXPECT_EQ(order, (std::vector<std::string>{"M1/10", "M1/20", "M1/30", "M3/10", "M3/20", "M3/30"}));
  EXPECT_EQ(settings[0].params, (Params{{"model", "AA"}, {"preset", "M1"}, {"agents", "10"}}));
  // Canonical key: non-default keys in a fixed (name) order.
  EXPECT_EQ(settings[0].key, "agents=10;model=AA");
  EXPECT_EQ(settings[3].key, "agents=10;model=AA;preset=M3");
  // Layouts then repetitions innermost, each setting's runs contiguous.
  const auto& r = settings[1].runs;
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(plan.runs[r[0]].layout, 0);
  EXPECT_EQ(plan.runs[r[0]].repetition, 0);
  EXPECT_EQ(plan.runs[r[2]].repetition, 2);
  EXPECT_EQ(plan.runs[r[3]].layout, 1);
  EXPECT_EQ(plan.runs[r[3]].repetition, 0);
}

TEST(Plan, SameDefinitionSameSeedsAllDistinct) {
  Backend b = fake_backend();
  Plan p1 = make_plan(parse_experiment(kGrid, "g.toml", b), b);
  Plan p2 = make_plan(parse_experiment(kGrid, "elsewhere/g.toml", b), b);
  ASSERT_EQ(p1.runs.size(), p2.runs.size());
  std::set<uint64_t> seeds;
  std::set<std::string> ids;
  for (size_t i = 0; i < p1.runs.size(); ++i) {
    EXPECT_EQ(p1.runs[i].seed, p2.runs[i].seed);
    EXPECT_EQ(p1.runs[i].run_id, p2.runs[i].run_id);
    seeds.insert(p1.runs[i].seed);
    ids.insert(p1.runs[i].run_id);
  }
  EXPECT_EQ(seeds.size(), p1.runs.size());
  EXPECT_EQ(ids.size(), p1.runs.size());
}

TEST(Plan, SeedIsAStableHashOfExperimentSettingLayoutRepetition) {
  // The formula, spelled out (so a change to it is deliberate).
  uint64_t s = mix_seed(hash_name("g"), hash_name("agents=10;model=AA"));
  s = mix_seed(mix_seed(s, 1), 2);
  EXPECT_EQ(run_seed("g", "agents=10;model=AA", 1, 2), (s >> 1) | 1);
  // A pinned value: identical on every platform and build.
  EXPECT_EQ(hash_name("models"), 0xbb021c3315a8cc0bull);
  EXPECT_NE(run_seed("g", "k", 0, 0), run_seed("h", "k", 0, 0));
  EXPECT_NE(run_seed("g", "k", 0, 0), run_seed("g", "k2", 0, 0));
  EXPECT_NE(run_seed("g", "k", 0, 0), run_seed("g", "k", 1, 0));
  EXPECT_NE(run_seed("g", "k", 0, 0), run_seed("g", "k", 0, 1));
  EXPECT_EQ(run_id("g", "k", 3, 7).substr(16), "-l003-r0007");
}

TEST(Plan, SeedsDoNotDependOnOverridesOfOtherSettings) {
  // Dropping a value from an axis keeps the other settings' seeds: seeds
  // come from the setting's own parameters, not its position in the grid.
  Backend b = fake_backend();
  Plan full = make_plan(parse_experiment(kGrid, "g.toml", b), b);
  std::string fewer = kGrid;
  fewer.replace(fewer.find("[10, 20, 30]"), 12, "[30]");
  Plan part = make_plan(parse_experiment(fewer, "g.toml", b), b);
  std::set<uint64_t> all;
  for (auto& r : full.runs) all.insert(r.seed);
  for (auto& r : part.runs) EXPECT_TRUE(all.count(r.seed)) << r.run_id;
}

TEST(Plan, IdenticalScenariosAreSharedBetweenParts) {
  Backend b = fake_backend();
  Experiment e = load_experiment("paper", b);
  Plan plan = make_plan(e, b);
  size_t listed = 0;
  for (auto& pp : plan.parts)
    for (auto& s : pp.settings) listed += s.runs.size();
  // size (iAA, 100 agents, M1-M5) is inside agents (iAA, 100..600, M1-M5).
  EXPECT_GT(listed, plan.runs.size());
  size_t in_size = 0, shared = 0;
  for (auto& r : plan.runs) {
    bool size = false, agents = false;
    for (size_t p : r.parts) {
      if (e.parts[p].name == "size") size = true;
      if (e.parts[p].name == "agents") agents = true;
    }
    in_size += size;
    shared += size && agents;
  }
  EXPECT_EQ(in_size, 5u * 10 * 5);
  EXPECT_EQ(shared, in_size);
  // Whole study (50 runs per setting): table1 50 mazes + models 750 + size
  // 250 + agents 1500 + benchmark 600 + coverage 150 + relay 1200, less
  // what is shared.
  EXPECT_EQ(listed, 50u + 750 + 250 + 1500 + 600 + 150 + 1200);
}

TEST(Plan, MazePartsHaveOneRepetition) {
  Backend b = fake_backend();
  Plan plan = make_plan(load_experiment("table1", b), b);
  EXPECT_EQ(plan.runs.size(), 50u);
  for (auto& r : plan.runs) {
    EXPECT_EQ(r.kind, Kind::Maze);
    EXPECT_EQ(r.setting_key.rfind("maze|", 0), 0u);
  }
}

TEST(Plan, DuplicateSettingsAcrossBlocksPlannedOnce) {
  Backend b = fake_backend();
  Experiment e = parse_experiment(R"(
metrics = ["phase1.ticks"]
[[grid]]
agents = [100, 20]
[[grid]]
agents = [20]
model = ["iAA"]
)", "dup.toml", b);
  Plan plan = make_plan(e, b);
  EXPECT_EQ(plan.parts[0].settings.size(), 2u);  // agents=20 and agents=20,model=iAA are one
  EXPECT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(plan.parts[0].settings[0].key, "");  // all defaults
}

}  // namespace
}  // namespace antsar::sweep
