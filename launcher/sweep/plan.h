// Grid expansion and seeding: an experiment becomes a list of runs, each
// seeded from (experiment, setting, layout, repetition) by a stable hash,
// never std::hash, so the same definition always yields the same runs.
// Runs whose scenario is identical (across the parts of a composite
// experiment) are planned once and shared.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "launcher/sweep/backend.h"
#include "launcher/sweep/experiment.h"

namespace antsar::sweep {

struct Setting {
  Params swept;    // the part's swept keys (Part::swept_keys order) and values
  Params params;   // fixed + swept, as applied
  std::string key;  // canonical setting key (see setting_key)
  std::vector<size_t> runs;  // indices into Plan::runs (layouts x repetitions)
};

struct PartPlan {
  std::vector<Setting> settings;
};

struct PlannedRun {
  std::string run_id;
  std::string setting_key;
  Kind kind = Kind::Run;
  int layout = 0;
  int repetition = 0;
  uint64_t seed = 0;
  Params params;              // as applied (layout and seed come on top)
  std::vector<size_t> parts;  // the parts that use this run
};

struct Plan {
  std::string experiment;
  std::vector<PlannedRun> runs;  // in a fixed order: parts, settings, layouts, reps
  std::vector<PartPlan> parts;   // parallel to Experiment::parts
};

// "key=value;key=value" of the canonical parameters, prefixed "maze|" for
// maze-only runs.
std::string setting_key(Kind kind, const Params& canonical);
uint64_t run_seed(const std::string& experiment, const std::string& setting_key, int layout,
                  int repetition);
std::string run_id(const std::string& experiment, const std::string& setting_key, int layout,
                   int repetition);

Plan make_plan(const Experiment& e, const Backend& backend);

}  // namespace antsar::sweep
