// Experiment definitions: the built-ins parse, and invalid files are
// rejected with file:line:col.
#include "launcher/sweep/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/sweep/fake_backend.h"

namespace antsar::sweep {
namespace {

using testing::fake_backend;

std::string error_of(const std::string& text, const std::string& source = "exp.toml") {
  try {
    parse_experiment(text, source, fake_backend());
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Experiment, EveryBuiltinParses) {
  Backend b = fake_backend();
  for (const auto& builtin : builtins()) {
    SCOPED_TRACE(builtin.name);
    Experiment e = load_experiment(builtin.name, b);
    EXPECT_EQ(e.name, builtin.name);
    ASSERT_FALSE(e.parts.empty());
    for (auto& p : e.parts) EXPECT_FALSE(p.metrics.empty());
  }
}

TEST(Experiment, PaperIsEveryFigureAtFullScale) {
  Experiment e = load_experiment("paper", fake_backend());
  std::vector<std::string> names;
  for (auto& p : e.parts) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"table1", "models", "size", "agents", "benchmark",
                                             "coverage", "relay"}));
  for (auto& p : e.parts) {
    EXPECT_EQ(p.layouts.size(), 10u) << p.name;
    EXPECT_EQ(p.repetitions, p.kind == Kind::Maze ? 1 : 5) << p.name;  // 50 runs per setting
  }
}

TEST(Experiment, ParsesGridFixedFiguresInFileOrder) {
  Experiment e = parse_experiment(R"(
name = "t"
layouts = [0, 2]
repetitions = 3
metrics = ["phase1.team_steps", "phase1.ticks"]
[fixed]
model = "iAA"
max_ticks = 5000
[grid]
preset = ["M3", "M1"]
agents = [10, 20, 30]
target = [[5, 5], "7,7"]
[[figure]]
x = "agents"
series = "preset"
y = ["phase1.team_steps"]
)", "t.toml", fake_backend());
  ASSERT_EQ(e.parts.size(), 1u);
  const Part& p = e.parts[0];
  EXPECT_EQ(p.layouts, (std::vector<int>{0, 2}));
  EXPECT_EQ(p.repetitions, 3);
  EXPECT_EQ(p.fixed, (Params{{"model", "iAA"}, {"max_ticks", "5000"}}));
  ASSERT_EQ(p.grid.size(), 1u);
  ASSERT_EQ(p.grid[0].size(), 3u);
  EXPECT_EQ(p.grid[0][0].key, "preset");  // file order, not alphabetical
  EXPECT_EQ(p.grid[0][0].values, (std::vector<std::string>{"M3", "M1"}));
  EXPECT_EQ(p.grid[0][1].values, (std::vector<std::string>{"10", "20", "30"}));
  EXPECT_EQ(p.grid[0][2].values, (std::vector<std::string>{"5,5", "7,7"}));
  ASSERT_EQ(p.figures.size(), 1u);
  EXPECT_EQ(p.figures[0].name, "t_fig1");
  EXPECT_EQ(p.figures[0].series, (std::vector<std::string>{"preset"}));
}

TEST(Experiment, ArrayOfGridBlocks) {
  Experiment e = parse_experiment(R"(
metrics = ["phase1.ticks"]
[[grid]]
preset = ["M1"]
agents = [10, 20]
[[grid]]
preset = ["M3"]
agents = [50]
)", "blocks.toml", fake_backend());
  ASSERT_EQ(e.parts[0].grid.size(), 2u);
  EXPECT_EQ(e.name, "blocks");  // the file stem
  EXPECT_EQ(e.parts[0].swept_keys(), (std::vector<std::string>{"preset", "agents"}));
}

TEST(Experiment, RejectsWithFileLineColumn) {
  // Unknown top-level key.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\nfoo = 1\n"),
            "exp.toml:2:1: unknown key 'foo'");
  // A scenario key outside [fixed]/[grid] gets a hint.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\nagents = 5\n"),
            "exp.toml:2:1: unknown key 'agents' (scenario keys go in [fixed] or [grid])");
  // Unknown scenario key in the grid.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagnets = [1, 2]\n"),
            "exp.toml:3:1: unknown scenario key 'agnets' in [grid]");
  // A bad value is reported at the value itself.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\npreset = [\"M1\", \"M9\"]\n"),
            "exp.toml:3:17: bad value for 'preset': unknown preset 'M9'");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[fixed]\nagents = -3\n"),
            "exp.toml:3:10: bad value for 'agents': out of range");
  // Unknown metric.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\", \"phase9.steps\"]\n"),
            "exp.toml:1:28: unknown metric 'phase9.steps'");
  // Missing metrics.
  EXPECT_NE(error_of("[grid]\nagents = [1]\n").find("missing 'metrics'"), std::string::npos);
  // TOML syntax errors keep toml++'s place.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"\n").rfind("exp.toml:", 0), 0u);
  EXPECT_NE(error_of("metrics = [\"phase1.ticks\"]\n[grid\n").find("exp.toml:2:"), std::string::npos);
  // Wrong types.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\nrepetitions = \"ten\"\n"),
            "exp.toml:2:15: repetitions must be an integer");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\nrepetitions = 0\n"),
            "exp.toml:2:15: repetitions must be in [1, 1000000], got 0");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagents = []\n"),
            "exp.toml:3:10: grid key 'agents' has no values");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagents = [1, 1]\n"),
            "exp.toml:3:14: repeated value '1' for 'agents'");
  // seed and layout belong to the sweep.
  EXPECT_NE(error_of("metrics = [\"phase1.ticks\"]\n[fixed]\nseed = 4\n").find("exp.toml:3:1: 'seed' cannot"),
            std::string::npos);
  EXPECT_NE(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nlayout = [1]\n").find("exp.toml:3:1: 'layout' cannot"),
            std::string::npos);
  // Figure errors.
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagents = [1]\n[[figure]]\nx = \"preset\"\ny = [\"phase1.ticks\"]\n"),
            "exp.toml:5:5: x 'preset' is not a key of [grid]");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagents = [1]\n[[figure]]\nx = \"agents\"\ny = [\"phase1.team_steps\"]\n"),
            "exp.toml:6:5: metric 'phase1.team_steps' is not listed in 'metrics'");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagents = [1]\n[[figure]]\nx = \"agents\"\ny = [\"phase1.ticks\"]\nkind = \"pie\"\n"),
            "exp.toml:7:8: figure kind must be \"lines\" or \"bars\", got \"pie\"");
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\n[grid]\nagents = [1]\n[[figure]]\nx = \"agents\"\ny = [\"phase1.ticks\"]\ncolour = 1\n"),
            "exp.toml:7:1: unknown figure key 'colour'");
  // Fixed and swept at once.
  EXPECT_NE(error_of("metrics = [\"phase1.ticks\"]\n[fixed]\nagents = 3\n[grid]\nagents = [1]\n").find("both fixed and swept"),
            std::string::npos);
  EXPECT_EQ(error_of("metrics = [\"phase1.ticks\"]\nsuccess = \"nope\"\n"),
            "exp.toml:2:11: success must be \"ok\" or a metric that is non-zero on success (e.g. \"found\"), got \"nope\"");
  // Composite: an unknown include.
  EXPECT_EQ(error_of("include = [\"models\", \"nosuch\"]\n"),
            "exp.toml:1:22: include 'nosuch' is neither a built-in experiment nor a readable file");
}

TEST(Experiment, LoadsFilesAndIncludesRelativeToThem) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "antsar_sweep_experiment_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.toml") << "metrics = [\"phase1.ticks\"]\n[grid]\nagents = [1, 2]\n";
  std::ofstream(dir / "both.toml") << "include = [\"a.toml\", \"table1\"]\nlayouts = 2\n";
  std::ofstream(dir / "bad.toml") << "metrics = [\"phase1.ticks\"]\n\n[grid]\nagents = [1, \"x\"]\n";
  Experiment e = load_experiment((dir / "both.toml").string(), fake_backend());
  EXPECT_EQ(e.name, "both");
  ASSERT_EQ(e.parts.size(), 2u);
  EXPECT_EQ(e.parts[0].name, "a");
  EXPECT_EQ(e.parts[0].layouts, (std::vector<int>{0, 1}));
  EXPECT_EQ(e.parts[1].name, "table1");
  try {
    load_experiment((dir / "bad.toml").string(), fake_backend());
    FAIL() << "bad.toml accepted";
  } catch (const SweepError& err) {
    EXPECT_EQ(std::string(err.what()),
              (dir / "bad.toml").string() + ":4:14: bad value for 'agents': not an integer: 'x'");
  }
  EXPECT_THROW(load_experiment((dir / "missing.toml").string(), fake_backend()), SweepError);
  fs::remove_all(dir);
}

TEST(Experiment, Overrides) {
  Backend b = fake_backend();
  Experiment e = load_experiment("models", b);
  Overrides o;
  o.layouts = 3;
  o.repetitions = 2;
  o.set = {{"max_ticks", "500"}};
  apply_overrides(e, o, b);
  EXPECT_EQ(e.parts[0].layouts, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(e.parts[0].repetitions, 2);
  EXPECT_EQ(e.parts[0].fixed.back(), (Param{"max_ticks", "500"}));
  Overrides swept;
  swept.set = {{"model", "AA"}};
  EXPECT_THROW(apply_overrides(e, swept, b), SweepError);
  Overrides bad;
  bad.set = {{"max_ticks", "-1"}};
  EXPECT_THROW(apply_overrides(e, bad, b), SweepError);
  Overrides seed;
  seed.set = {{"seed", "3"}};
  EXPECT_THROW(apply_overrides(e, seed, b), SweepError);
}

}  // namespace
}  // namespace antsar::sweep
