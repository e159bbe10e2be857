#include "launcher/sweep/engine_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "launcher/sim/engine.h"
#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "launcher/sweep/experiment.h"
#include "world/complexity.h"

namespace antsar::sweep {

namespace {

Scenario apply(const Params& params) {
  Scenario s;
  for (auto& [k, v] : params) {
    std::string why = set_param(s, k, v);
    if (!why.empty()) throw SweepError(k + "=" + v + ": " + why);
  }
  return s;
}

std::vector<std::string> metric_names() {
  std::vector<std::string> out;
  for (auto& [name, value] : flat_metrics(RunResult{})) out.push_back(name);
  // Sweep-only extra: the maze's open cells (a field of RunResult).
  if (std::find(out.begin(), out.end(), "open_cells") == out.end()) out.push_back("open_cells");
  return out;
}

}  // namespace

Scenario sweep_scenario(const Params& params, int layout, uint64_t seed) {
  Scenario s = apply(params);
  s.layout = layout;
  s.seed = seed;
  return s;
}

Backend engine_backend() {
  Backend b;
  b.name = "inproc";
  for (auto& info : scenario_keys()) b.param_keys.push_back(info.key);
  b.metric_names = metric_names();
  b.check = [](const std::string& key, const std::string& value) {
    Scenario s;
    std::string err = set_param(s, key, value);
    for (const FaultSpec& f : s.faults)
      if (err.empty() && f.needs_processes())
        err = "faults: '" + format_fault(f) + "' acts on processes or DDS messages: --engine dds only";
    return err;
  };
  b.canonical = [keys = b.param_keys](const Params& params) {
    Scenario s = apply(params);
    // A base or target equal to the maze's own S / T is the default: the
    // same scenario, so the same seed (and a run shared between parts).
    if (s.base || s.target) {
      try {
        Scenario own = s;
        own.base.reset();
        own.target.reset();
        const Grid g = scenario_grid(own);
        if (s.base && *s.base == g.base()) s.base.reset();
        if (s.target && *s.target == g.target()) s.target.reset();
      } catch (const std::exception&) {
        // an unbuildable maze fails in its runs, with the reason
      }
    }
    const Scenario d;
    Params out;
    for (auto& k : keys) {
      if (k == "seed" || k == "layout") continue;
      std::string v = get_param(s, k);
      if (v != get_param(d, k)) out.emplace_back(k, v);
    }
    return out;
  };
  b.run = [keys = b.param_keys, names = b.metric_names](const Params& params, int layout,
                                                        uint64_t seed, Kind kind) {
    Outcome out;
    Scenario s = sweep_scenario(params, layout, seed);
    auto fill_params = [&](const Scenario& sc) {
      out.params.clear();
      for (auto& k : keys) out.params.push_back(get_param(sc, k));
    };
    fill_params(s);
    out.metrics.assign(names.size(), std::numeric_limits<double>::quiet_NaN());
    if (std::string why = check_scenario(s); !why.empty()) {
      out.failed = true;
      out.reason = "error: " + why;
      return out;
    }
    if (kind == Kind::Maze) {
      Grid g = scenario_grid(s);
      for (size_t i = 0; i < names.size(); ++i) {
        if (names[i] == "complexity") out.metrics[i] = complexity(g);
        if (names[i] == "open_cells") out.metrics[i] = g.open_count();
      }
      out.failed = false;
      out.reason = "ok";
      return out;
    }
    RunOptions ro;
    ro.threads = 1;
    RunResult r = run_scenario(s, ro);
    fill_params(r.scenario);
    auto flat = flat_metrics(r);
    for (size_t i = 0; i < names.size(); ++i) {
      if (i < flat.size() && flat[i].first == names[i]) {
        out.metrics[i] = flat[i].second;
        continue;
      }
      for (auto& [n, v] : flat)
        if (n == names[i]) out.metrics[i] = v;
      if (names[i] == "open_cells") out.metrics[i] = r.open_cells;
    }
    out.failed = !r.found || r.reason != "ok";
    out.reason = r.reason.empty() ? (out.failed ? "failed" : "ok") : r.reason;
    return out;
  };
  return b;
}

}  // namespace antsar::sweep
