// The sweep backend over the in-process engine (launcher/engine.h): scenario
// keys from scenario_keys(), metrics from flat_metrics(), one run_scenario
// call per run with threads = 1 (the sweep parallelises over runs).
#pragma once

#include "launcher/sweep/backend.h"

namespace antsar::sweep {

Backend engine_backend();

}  // namespace antsar::sweep
