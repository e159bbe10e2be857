// What the sweep needs from whatever runs a scenario: the parameter and
// metric columns, a validity check for key=value, the canonical form of a
// parameter set (for seeding and de-duplication) and one run.
// The in-process engine provides one (engine_backend.h); tests use fakes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace antsar::sweep {

// (scenario key, value in its text form), in a meaningful order.
using Param = std::pair<std::string, std::string>;
using Params = std::vector<Param>;

// A full simulation, or only building the maze (complexity, open cells).
enum class Kind { Run, Maze };

struct Outcome {
  bool failed = false;
  std::string reason = "ok";         // "ok" or why the run failed
  std::vector<std::string> params;   // one text per Backend::param_keys
  std::vector<double> metrics;       // one per Backend::metric_names; NaN = n/a
};

struct Backend {
  std::string name;
  std::vector<std::string> param_keys;    // every scenario key (columns of runs.csv)
  std::vector<std::string> metric_names;  // every metric (columns of runs.csv)
  // "" if `key = value` is a valid parameter, else the reason.
  std::function<std::string(const std::string& key, const std::string& value)> check;
  // The parameters that differ from the defaults once `params` are applied,
  // in a fixed key order, values normalised; excludes the layout and seed.
  std::function<Params(const Params& params)> canonical;
  // One run (must be deterministic in its arguments, thread-safe).
  std::function<Outcome(const Params& params, int layout, uint64_t seed, Kind kind)> run;
};

}  // namespace antsar::sweep
