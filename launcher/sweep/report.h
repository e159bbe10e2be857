// The outputs of a sweep besides runs.csv: summary.csv (per part, setting
// and metric: n, n_failed, mean, sd, 95% CI, min, max), one SVG chart per
// figure (and per metric / panel), and report.md with every table and chart.
#pragma once

#include <string>
#include <vector>

#include "launcher/sweep/csv.h"
#include "launcher/sweep/experiment.h"
#include "launcher/sweep/plan.h"
#include "launcher/sweep/runner.h"
#include "launcher/sweep/stats.h"

namespace antsar::sweep {

// Statistics of `metric` over the given runs (rows parallel to plan.runs).
// A run is successful if its status is "ok", or, when `success` names a
// metric, if that metric is non-zero; the others count as failed. For
// kSuccessShare every run is a value, 1 if it succeeded and 0 if not.
Summary summarize_runs(const CsvTable& rows, const std::vector<size_t>& runs,
                       const std::string& metric, const std::string& success = "ok");

struct ChartFile {
  size_t part;
  std::string file;   // name inside the output folder
  std::string title;
};

struct ReportInfo {
  std::string command;      // the command line, for the report
  int jobs = 1;
  std::string engine = "inproc";
  RunnerStats stats;
};

// Writes summary.csv, the charts and report.md into `dir`; returns the charts.
std::vector<ChartFile> write_outputs(const std::string& dir, const Experiment& e, const Plan& plan,
                                     const CsvTable& rows, const ReportInfo& info);

// Numbers for tables: about four significant digits, no exponent below 1e7.
std::string short_number(double v);

}  // namespace antsar::sweep
