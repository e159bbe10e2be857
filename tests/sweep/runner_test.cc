// The runner and the outputs, on the fake backend: resume gives the same
// runs.csv as an uninterrupted sweep; failed runs are rows with a reason,
// counted in the summary; every output file is written.
#include "launcher/sweep/runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "launcher/sweep/report.h"
#include "tests/sweep/fake_backend.h"
#include "tests/sweep/xml_check.h"

namespace antsar::sweep {
namespace {

namespace fs = std::filesystem;
using testing::fake_backend;

const char* kSmall = R"(
name = "small"
title = "A small sweep"
layouts = 2
repetitions = 4
metrics = ["phase1.team_steps", "phase1.ticks", "phase1.coverage"]
[fixed]
max_ticks = 160
[grid]
preset = ["M1", "M3"]
agents = [10, 20, 40]
[[figure]]
name = "steps"
kind = "lines"
x = "agents"
series = ["preset"]
y = ["phase1.team_steps", "phase1.ticks"]
[[figure]]
name = "cov"
kind = "bars"
x = "preset"
y = ["phase1.coverage"]
[reference]
key = "preset"
metric = "phase1.ticks"
label = "paper"
values = { M1 = 100, M3 = 200 }
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("antsar_sweep_runner_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  RunnerOptions options(const std::string& sub, int jobs = 2) {
    RunnerOptions o;
    o.out_dir = (root_ / sub).string();
    o.jobs = jobs;
    o.progress = 0;
    o.log = &log_;
    return o;
  }

  fs::path root_;
  std::ostringstream log_;
};

TEST_F(RunnerTest, ResumedSweepGivesTheSameRunsCsv) {
  Backend b = fake_backend();
  Experiment e = parse_experiment(kSmall, "small.toml", b);
  Plan plan = make_plan(e, b);
  ASSERT_EQ(plan.runs.size(), 6u * 2 * 4);

  RunnerStats whole;
  run_plan(e, plan, b, options("whole"), whole);
  EXPECT_TRUE(whole.complete);
  EXPECT_EQ(whole.executed, 48u);
  const std::string expected = slurp(root_ / "whole" / "runs.csv");

  // Interrupted after 7 runs, with a half-written row at the end.
  RunnerOptions o = options("resumed");
  o.stop_after = 7;
  RunnerStats first;
  run_plan(e, plan, b, o, first);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.executed, 7u);
  { std::ofstream(root_ / "resumed" / "runs.csv", std::ios::app) << "deadbeef-l000-r0000,small,sm"; }
  // Another interruption, then the rest, with a different job count.
  o.stop_after = 20;
  o.jobs = 1;
  RunnerStats second;
  run_plan(e, plan, b, o, second);
  EXPECT_EQ(second.reused, 7u);
  EXPECT_EQ(second.executed, 20u);
  o.stop_after = std::numeric_limits<size_t>::max();
  o.jobs = 3;
  RunnerStats third;
  run_plan(e, plan, b, o, third);
  EXPECT_EQ(third.reused, 27u);
  EXPECT_EQ(third.executed, 21u);
  EXPECT_TRUE(third.complete);
  EXPECT_EQ(slurp(root_ / "resumed" / "runs.csv"), expected);
  EXPECT_NE(log_.str().find("ignoring 1 incomplete row"), std::string::npos);

  // A finished sweep resumed runs nothing and leaves runs.csv as it is.
  std::map<std::string, int> calls;
  Backend counting = fake_backend(&calls);
  RunnerStats again;
  run_plan(e, plan, counting, options("whole", 1), again);
  EXPECT_EQ(again.executed, 0u);
  EXPECT_EQ(again.reused, 48u);
  EXPECT_TRUE(calls.empty());
  EXPECT_EQ(slurp(root_ / "whole" / "runs.csv"), expected);
}

TEST_F(RunnerTest, FreshIgnoresExistingRowsAndOtherColumnsAreRefused) {
  Backend b = fake_backend();
  Experiment e = parse_experiment(kSmall, "small.toml", b);
  Plan plan = make_plan(e, b);
  RunnerStats st;
  run_plan(e, plan, b, options("x"), st);
  RunnerOptions fresh = options("x");
  fresh.resume = false;
  run_plan(e, plan, b, fresh, st);
  EXPECT_EQ(st.executed, 48u);
  std::ofstream(root_ / "other.csv");
  fs::create_directories(root_ / "y");
  std::ofstream(root_ / "y" / "runs.csv") << "run_id,something_else\nabc,1\n";
  EXPECT_THROW(run_plan(e, plan, b, options("y"), st), SweepError);
}

TEST_F(RunnerTest, FailedRunsAreRowsWithTheirReasonAndCounted) {
  Backend b = fake_backend();
  Experiment e = parse_experiment(kSmall, "small.toml", b);
  Plan plan = make_plan(e, b);
  RunnerStats st;
  CsvTable rows = run_plan(e, plan, b, options("f"), st);
  CsvTable file;
  ASSERT_TRUE(read_csv_file((root_ / "f" / "runs.csv").string(), file));
  ASSERT_EQ(file.rows.size(), plan.runs.size());  // none dropped
  auto col = [&](const std::string& n) {
    return static_cast<size_t>(std::find(file.header.begin(), file.header.end(), n) - file.header.begin());
  };
  size_t failed = 0;
  for (auto& r : file.rows) {
    if (r[col("status")] == "failed") {
      ++failed;
      if (r[col("found")] == "0") {
        EXPECT_EQ(r[col("reason")], "max_ticks reached before discovery");
        EXPECT_EQ(r[col("phase1.ticks")], "160");
      } else {
        EXPECT_EQ(r[col("reason")], "max_ticks reached before the chain closed");
      }
    } else {
      EXPECT_EQ(r[col("reason")], "ok");
    }
  }
  ASSERT_GT(failed, 0u);  // the fake fails when 50 + seed % 200 > 160
  ASSERT_LT(failed, plan.runs.size());
  EXPECT_EQ(st.failed, failed);

  // Per setting: n counts every run, n_failed the failed ones, and the
  // mean is over the successful ones only.
  size_t counted = 0;
  for (const Setting& s : plan.parts[0].settings) {
    Summary sm = summarize_runs(rows, s.runs, "phase1.ticks");
    EXPECT_EQ(sm.n, 8);
    counted += sm.n_failed;
    double sum = 0;
    int ok = 0;
    for (size_t i : s.runs)
      if (rows.rows[i][col("status")] == "ok") {
        sum += std::stod(rows.rows[i][col("phase1.ticks")]);
        ++ok;
      }
    EXPECT_EQ(sm.n_used, ok);
    if (ok) {
      EXPECT_DOUBLE_EQ(sm.mean, sum / ok);
      EXPECT_LE(sm.max, 160);
    }
  }
  EXPECT_EQ(counted, failed);
}

TEST_F(RunnerTest, SuccessCriterionPerPart) {
  // success = "found": a run that found the victim but never closed the
  // chain counts for the Phase I statistics.
  Backend b = fake_backend();
  std::string text = kSmall;
  text.replace(text.find("metrics = "), 0, "success = \"found\"\n");
  Experiment e = parse_experiment(text, "small.toml", b);
  EXPECT_EQ(e.parts[0].success, "found");
  Plan plan = make_plan(e, b);
  RunnerStats st;
  CsvTable rows = run_plan(e, plan, b, options("s"), st);
  const auto& h = rows.header;
  const size_t c_found = std::find(h.begin(), h.end(), "found") - h.begin();
  const size_t c_status = std::find(h.begin(), h.end(), "status") - h.begin();
  int not_found = 0, failed_status = 0;
  for (auto& r : rows.rows) {
    not_found += r[c_found] == "0";
    failed_status += r[c_status] != "ok";
  }
  ASSERT_LT(not_found, failed_status);  // some found but failed later
  int n_failed_found = 0, n_failed_ok = 0;
  for (const Setting& s : plan.parts[0].settings) {
    n_failed_found += summarize_runs(rows, s.runs, "phase1.ticks", "found").n_failed;
    n_failed_ok += summarize_runs(rows, s.runs, "phase1.ticks", "ok").n_failed;
  }
  EXPECT_EQ(n_failed_found, not_found);
  EXPECT_EQ(n_failed_ok, failed_status);
  EXPECT_THROW(parse_experiment("metrics = [\"found\"]\nsuccess = \"nope\"\n", "x.toml", b), SweepError);
}

TEST_F(RunnerTest, SuccessShareIsTheShareOfSuccessfulRunsOverAllRuns) {
  Backend b = fake_backend();
  std::string text = kSmall;
  text.replace(text.find("metrics = ["), std::string("metrics = [").size(), "metrics = [\"success_share\", ");
  text.replace(text.find("metrics = "), 0, "success = \"found\"\n");
  Experiment e = parse_experiment(text, "small.toml", b);
  Plan plan = make_plan(e, b);
  RunnerStats st;
  CsvTable rows = run_plan(e, plan, b, options("share"), st);
  const size_t c_found = std::find(rows.header.begin(), rows.header.end(), "found") - rows.header.begin();
  int checked = 0;
  for (const Setting& s : plan.parts[0].settings) {
    int found = 0;
    for (size_t i : s.runs) found += rows.rows[i][c_found] == "1";
    const Summary sm = summarize_runs(rows, s.runs, "success_share", "found");
    EXPECT_EQ(sm.n, static_cast<int>(s.runs.size()));
    EXPECT_EQ(sm.n_used, static_cast<int>(s.runs.size()));  // failed runs count as 0, not left out
    EXPECT_EQ(sm.n_failed, static_cast<int>(s.runs.size()) - found);
    EXPECT_DOUBLE_EQ(sm.mean, static_cast<double>(found) / s.runs.size());
    ++checked;
  }
  EXPECT_GT(checked, 0);
  EXPECT_THROW(parse_experiment("metrics = [\"success_shares\"]\n", "x.toml", b), SweepError);
}

TEST_F(RunnerTest, EveryOutputFile) {
  Backend b = fake_backend();
  Experiment e = parse_experiment(kSmall, "small.toml", b);
  Plan plan = make_plan(e, b);
  RunnerStats st;
  CsvTable rows = run_plan(e, plan, b, options("out"), st);
  ReportInfo info;
  info.command = "antsar sweep small.toml";
  info.stats = st;
  auto charts = write_outputs((root_ / "out").string(), e, plan, rows, info);
  // steps: 2 metrics -> 2 charts; cov: 1.
  ASSERT_EQ(charts.size(), 3u);
  EXPECT_EQ(charts[0].file, "steps_phase1_team_steps.svg");
  EXPECT_EQ(charts[1].file, "steps_phase1_ticks.svg");
  EXPECT_EQ(charts[2].file, "cov.svg");
  const fs::path out = root_ / "out";
  for (const char* f : {"runs.csv", "summary.csv", "report.md"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  std::string report = slurp(out / "report.md");
  for (auto& c : charts) {
    ASSERT_TRUE(fs::exists(out / c.file));
    EXPECT_EQ(testing::xml_problem(slurp(out / c.file)), "") << c.file;
    EXPECT_NE(report.find("](" + c.file + ")"), std::string::npos) << c.file;
  }
  EXPECT_NE(report.find("# A small sweep"), std::string::npos);
  EXPECT_NE(report.find("| preset | agents | n | failed | phase1.team_steps | phase1.ticks | paper | phase1.coverage |"),
            std::string::npos);
  EXPECT_NE(report.find("excluded"), std::string::npos);
  EXPECT_NE(report.find("`max_ticks reached before discovery` x "), std::string::npos);

  CsvTable summary;
  ASSERT_TRUE(read_csv_file((out / "summary.csv").string(), summary));
  EXPECT_EQ(summary.header, (CsvRow{"part", "setting", "preset", "agents", "metric", "n", "n_failed",
                                    "mean", "sd", "ci95_lo", "ci95_hi", "min", "max"}));
  EXPECT_EQ(summary.rows.size(), 6u * 3);
  EXPECT_EQ(summary.rows[0][1], "preset=M1, agents=10");
  EXPECT_EQ(summary.rows[0][4], "phase1.team_steps");
  EXPECT_EQ(summary.rows[0][5], "8");
  // The summary's numbers are the stats of runs.csv.
  Summary s0 = summarize_runs(rows, plan.parts[0].settings[0].runs, "phase1.team_steps");
  EXPECT_EQ(summary.rows[0][6], std::to_string(s0.n_failed));
  EXPECT_EQ(summary.rows[0][7], format_number(s0.mean));
}

TEST_F(RunnerTest, MazeOnlyExperiment) {
  Backend b = fake_backend();
  Experiment e = load_experiment("table1", b);
  Plan plan = make_plan(e, b);
  RunnerStats st;
  CsvTable rows = run_plan(e, plan, b, options("t1"), st);
  ReportInfo info;
  info.stats = st;
  write_outputs((root_ / "t1").string(), e, plan, rows, info);
  std::string report = slurp(root_ / "t1" / "report.md");
  EXPECT_NE(report.find("| preset | n | failed | complexity | paper | open_cells |"), std::string::npos);
  EXPECT_NE(report.find("| M5 | 10 | 0 |"), std::string::npos);
  EXPECT_NE(report.find(" | 210 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(root_ / "t1" / "table1_complexity.svg"));
}

}  // namespace
}  // namespace antsar::sweep
