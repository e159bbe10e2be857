// End to end on the in-process engine: the built-ins are valid against the
// real scenario keys and metrics, a small sweep writes every output file,
// an interrupted sweep resumes to the same runs.csv, failed runs are rows,
// invalid files are rejected with file:line:col.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "launcher/sweep/emulation_backend.h"
#include "launcher/sweep/engine_backend.h"
#include "launcher/sweep/experiment.h"
#include "launcher/sweep/plan.h"
#include "launcher/sweep/report.h"
#include "launcher/sweep/runner.h"
#include "launcher/sweep/sweep_command.h"
#include "tests/sweep/xml_check.h"

namespace antsar::sweep {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Small and quick: the benchmark maze B8 with a few agents.
const char* kTiny = R"(
name = "tiny"
title = "Tiny sweep"
layouts = [0, 1]
repetitions = 2
metrics = ["phase1.team_steps", "phase1.ticks", "phase1.coverage", "phase2.hops"]
success = "found"
[fixed]
preset = "B8"
max_ticks = 3000
[grid]
agents = [3, 6]
model = ["iAA", "random"]
[[figure]]
name = "steps"
kind = "lines"
x = "agents"
series = ["model"]
y = ["phase1.team_steps"]
[[figure]]
name = "cov"
kind = "bars"
x = "model"
y = ["phase1.coverage"]
)";

class EngineSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("antsar_sweep_engine_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(root_ / name) << text;
    return root_ / name;
  }
  int sweep(SweepArgs a, std::string* out = nullptr, std::string* err = nullptr) {
    std::ostringstream o, e;
    a.quiet = true;
    int rc = sweep_main(a, o, e);
    if (out) *out = o.str();
    if (err) *err = e.str();
    return rc;
  }
  fs::path root_;
};

// Every built-in is valid for the engine it is made for: the in-process
// one, or (a name ending in -dds) the emulation, whose runs are antsar run.
TEST_F(EngineSweep, BuiltinsAreValidForTheEngine) {
  const Backend inproc = engine_backend();
  const Backend dds = emulation_backend({});
  for (const auto& builtin : builtins()) {
    SCOPED_TRACE(builtin.name);
    const bool over_dds = std::string_view(builtin.name).ends_with("-dds");
    const Backend& b = over_dds ? dds : inproc;
    if (over_dds) {
      EXPECT_THROW(load_experiment(builtin.name, inproc), SweepError) << "refused in-process";
    }
    Experiment e = load_experiment(builtin.name, b);
    Plan plan = make_plan(e, b);
    EXPECT_FALSE(plan.runs.empty());
  }
}

TEST_F(EngineSweep, CanonicalSettingsIgnoreDefaultsAndOrder) {
  Backend b = engine_backend();
  const Params a = b.canonical({{"preset", "M3"}, {"agents", "100"}, {"model", "iAA"}});
  EXPECT_EQ(a, (Params{{"preset", "M3"}}));
  // The maze's own target written out is the default.
  EXPECT_EQ(b.canonical({{"target", "49,49"}, {"preset", "M3"}}), a);
  EXPECT_EQ(b.canonical({{"target", "25,25"}, {"preset", "M3"}}),
            (Params{{"preset", "M3"}, {"target", "25,25"}}));
  EXPECT_EQ(b.canonical({{"agents", "200"}, {"walls", "penetrable"}}),
            b.canonical({{"walls", "penetrable"}, {"agents", "200"}}));
}

TEST_F(EngineSweep, SmallSweepWritesEveryOutput) {
  SweepArgs a;
  a.experiment = write("tiny.toml", kTiny).string();
  a.out = (root_ / "out").string();
  a.jobs = 2;
  std::string err;
  ASSERT_EQ(sweep(a, nullptr, &err), 0) << err;
  const fs::path out = root_ / "out";
  for (const char* f : {"runs.csv", "summary.csv", "report.md", "steps.svg", "cov.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  CsvTable runs;
  ASSERT_TRUE(read_csv_file((out / "runs.csv").string(), runs));
  EXPECT_EQ(runs.rows.size(), 4u * 2 * 2);
  EXPECT_EQ(runs.dropped, 0u);
  // Every scenario key and every metric is a column.
  for (auto& k : scenario_keys())
    EXPECT_NE(std::find(runs.header.begin(), runs.header.end(), k.key), runs.header.end()) << k.key;
  for (auto& [m, v] : flat_metrics(RunResult{}))
    EXPECT_NE(std::find(runs.header.begin(), runs.header.end(), m), runs.header.end()) << m;
  for (const char* svg : {"steps.svg", "cov.svg"}) EXPECT_EQ(testing::xml_problem(slurp(out / svg)), "") << svg;
  std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("![Tiny sweep](steps.svg)"), std::string::npos) << report;
  EXPECT_NE(report.find("| agents | model | n | failed |"), std::string::npos);
  CsvTable summary;
  ASSERT_TRUE(read_csv_file((out / "summary.csv").string(), summary));
  EXPECT_EQ(summary.rows.size(), 4u * 4);

  // The same command again reuses every run and rewrites nothing differently.
  std::string before = slurp(out / "runs.csv");
  ASSERT_EQ(sweep(a), 0);
  EXPECT_EQ(slurp(out / "runs.csv"), before);
  EXPECT_NE(slurp(out / "report.md").find("16 reused from runs.csv"), std::string::npos);
}

TEST_F(EngineSweep, InterruptedSweepResumesToTheSameRunsCsv) {
  Backend b = engine_backend();
  Experiment e = parse_experiment(kTiny, "tiny.toml", b);
  Plan plan = make_plan(e, b);
  RunnerOptions o;
  o.progress = 0;
  std::ostringstream log;
  o.log = &log;
  RunnerStats st;
  o.out_dir = (root_ / "whole").string();
  o.jobs = 2;
  run_plan(e, plan, b, o, st);
  ASSERT_TRUE(st.complete);
  o.out_dir = (root_ / "resumed").string();
  o.jobs = 1;
  o.stop_after = 5;
  run_plan(e, plan, b, o, st);
  ASSERT_FALSE(st.complete);
  { std::ofstream(root_ / "resumed" / "runs.csv", std::ios::app) << "0123,tiny,ti"; }
  o.jobs = 2;
  o.stop_after = std::numeric_limits<size_t>::max();
  run_plan(e, plan, b, o, st);
  EXPECT_TRUE(st.complete);
  EXPECT_EQ(st.reused, 5u);
  EXPECT_EQ(slurp(root_ / "resumed" / "runs.csv"), slurp(root_ / "whole" / "runs.csv"));
}

TEST_F(EngineSweep, FailedRunsAreRowsWithTheirReason) {
  std::string text = kTiny;
  text.replace(text.find("max_ticks = 3000"), 16, "max_ticks = 2");
  SweepArgs a;
  a.experiment = write("fail.toml", text).string();
  a.out = (root_ / "fail").string();
  ASSERT_EQ(sweep(a), 0);  // failed runs are results, not an error
  CsvTable runs;
  ASSERT_TRUE(read_csv_file((root_ / "fail" / "runs.csv").string(), runs));
  ASSERT_EQ(runs.rows.size(), 16u);
  const size_t c_status = std::find(runs.header.begin(), runs.header.end(), "status") - runs.header.begin();
  const size_t c_reason = std::find(runs.header.begin(), runs.header.end(), "reason") - runs.header.begin();
  for (auto& r : runs.rows) {
    EXPECT_EQ(r[c_status], "failed");
    EXPECT_NE(r[c_reason].find("max_ticks"), std::string::npos) << r[c_reason];
  }
  CsvTable summary;
  ASSERT_TRUE(read_csv_file((root_ / "fail" / "summary.csv").string(), summary));
  for (auto& r : summary.rows) {
    EXPECT_EQ(r[5], "4");  // n
    EXPECT_EQ(r[6], "4");  // n_failed
    EXPECT_EQ(r[7], "");   // no mean
  }
  EXPECT_NE(slurp(root_ / "fail" / "report.md").find("Failed runs by reason"), std::string::npos);
}

TEST_F(EngineSweep, InvalidExperimentsAreRejectedWithFileLine) {
  SweepArgs a;
  a.experiment = write("bad.toml", "metrics = [\"phase1.ticks\"]\n[grid]\nagents = [10, 0]\n").string();
  std::string err;
  EXPECT_EQ(sweep(a, nullptr, &err), 2);
  EXPECT_NE(err.find(a.experiment + ":3:15: bad value for 'agents': agents must be in [1,"), std::string::npos)
      << err;
  a.experiment = write("bad2.toml", "metrics = [\"phase1.tciks\"]\n").string();
  EXPECT_EQ(sweep(a, nullptr, &err), 2);
  EXPECT_NE(err.find(a.experiment + ":1:12: unknown metric 'phase1.tciks'"), std::string::npos) << err;
  a.experiment = "no-such-experiment";
  EXPECT_EQ(sweep(a, nullptr, &err), 2);
  a.experiment = "models";
  a.engine = "mpi";
  EXPECT_EQ(sweep(a, nullptr, &err), 2);
  EXPECT_NE(err.find("unknown engine 'mpi' (inproc or dds)"), std::string::npos) << err;
  a.engine = "inproc";
  a.set = {"agents=100"};  // swept by... no: fixed in models, so allowed
  a.dry_run = true;
  EXPECT_EQ(sweep(a), 0);
  a.set = {"model=AA"};  // swept by models
  EXPECT_EQ(sweep(a, nullptr, &err), 2);
  a.set = {"nokey=1"};
  EXPECT_EQ(sweep(a, nullptr, &err), 2);
  EXPECT_NE(err.find("unknown scenario key 'nokey'"), std::string::npos);
}

TEST_F(EngineSweep, CommandLine) {
  CLI::App app;
  add_sweep_command(app);
  ::testing::internal::CaptureStdout();
  app.parse(std::vector<std::string>{"--list", "sweep"});  // CLI11 takes args reversed
  std::string listed = ::testing::internal::GetCapturedStdout();
  for (auto& b : builtins()) EXPECT_NE(listed.find(b.name), std::string::npos) << b.name;

  // --set takes one value each time, so the experiment can follow it.
  CLI::App app3;
  add_sweep_command(app3);
  ::testing::internal::CaptureStdout();
  EXPECT_NO_THROW(app3.parse(std::vector<std::string>{"--dry-run", "models", "agents=7", "--set",
                                                      "max_ticks=5", "--set", "sweep"}));
  std::string plan = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(plan.find("sweep models: 1 part(s), 450 runs"), std::string::npos) << plan;

  CLI::App app2;
  add_sweep_command(app2);
  try {
    app2.parse(std::vector<std::string>{"mpi", "--engine", "models", "sweep"});
    FAIL() << "--engine mpi accepted";
  } catch (const CLI::RuntimeError& e) {
    EXPECT_EQ(e.get_exit_code(), 2);
  }
}

}  // namespace
}  // namespace antsar::sweep

