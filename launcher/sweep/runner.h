// Runs a plan on a pool of worker threads, one run per task, writing each
// finished run to DIR/runs.csv at once (so an interrupted sweep loses at most
// the runs in flight). A resumed sweep reads the rows already there, skips
// those runs and appends the rest; at the end runs.csv is rewritten in plan
// order, so an interrupted + resumed sweep gives the same bytes as an
// uninterrupted one.
#pragma once

#include <atomic>
#include <cstddef>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "launcher/sweep/backend.h"
#include "launcher/sweep/csv.h"
#include "launcher/sweep/experiment.h"
#include "launcher/sweep/plan.h"

namespace antsar::sweep {

struct RunnerOptions {
  std::string out_dir;
  int jobs = 1;
  bool resume = true;   // false: start afresh (an existing runs.csv is replaced)
  // Run at most this many new runs, then stop as if interrupted (tests).
  size_t stop_after = std::numeric_limits<size_t>::max();
  int progress = -1;    // -1: a bar if stderr is a terminal, else a line every few s; 0: none
  std::ostream* log = nullptr;  // progress and notes (default std::cerr)
  const std::atomic<bool>* cancel = nullptr;  // set to stop taking new runs
};

struct RunnerStats {
  size_t planned = 0;    // runs in the plan
  size_t reused = 0;     // found in runs.csv already
  size_t executed = 0;   // run now
  size_t failed = 0;     // failed runs in the plan (reused or new)
  size_t unplanned = 0;  // rows in runs.csv that this plan does not contain (kept)
  double seconds = 0.0;  // wall time of the runs executed now
  bool complete = false; // every planned run has a row
};

// Fixed columns, then the backend's parameters, then its metrics.
std::vector<std::string> runs_header(const Backend& backend);

// The rows of the planned runs, parallel to plan.runs (an empty row where a
// run has not been made, e.g. after --cancel); the header is runs_header().
CsvTable run_plan(const Experiment& e, const Plan& plan, const Backend& backend,
                  const RunnerOptions& options, RunnerStats& stats);

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace antsar::sweep
