// The sweep backend over the in-process engine (launcher/sim/engine.h): scenario
// keys from scenario_keys(), metrics from flat_metrics(), one run_scenario
// call per run with threads = 1 (the sweep parallelises over runs).
#pragma once

#include "launcher/sim/scenario.h"
#include "launcher/sweep/backend.h"

namespace antsar::sweep {

Backend engine_backend();

// The scenario of one run: the defaults, then `params`, layout and seed.
// Throws SweepError naming a bad key=value.
Scenario sweep_scenario(const Params& params, int layout, uint64_t seed);

}  // namespace antsar::sweep
