// A backend for the sweep tests that need no engine: a handful of scenario
// keys with range checks, and runs whose metrics are a deterministic
// function of (parameters, layout, seed).
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "launcher/sweep/backend.h"
#include "world/rng.h"

namespace antsar::sweep::testing {

inline Backend fake_backend(std::map<std::string, int>* calls = nullptr) {
  Backend b;
  b.name = "fake";
  b.param_keys = {"preset", "layout", "agents", "model", "walls", "target", "seed", "max_ticks", "stop_after",
                  "relay_rule", "relay_motion", "max_relay_ticks", "faults", "sharing"};
  b.metric_names = {"found",           "ok",
                    "phase1.ticks",    "phase1.team_steps",
                    "phase1.team_energy", "phase1.coverage", "phase1.mapped_coverage",
                    "phase2.closed",   "phase2.ticks",    "phase2.hops",     "phase2.cost",
                    "phase2.stopped",  "phase2.ticks_per_path", "path_length",
                    "complexity",      "open_cells",      "messages.sent_per_agent", "repair.count",
                    "repair.ticks"};
  static const std::map<std::string, std::string> defaults = {
      {"preset", "M1"}, {"layout", "0"},         {"agents", "100"},      {"model", "iAA"},
      {"walls", "impenetrable"}, {"target", ""}, {"seed", "1"}, {"max_ticks", "100000"},
      {"stop_after", "return"}, {"relay_rule", "home"}, {"relay_motion", "recruit"}, {"max_relay_ticks", "0"},
      {"faults", ""}, {"sharing", "true"}};
  b.check = [](const std::string& k, const std::string& v) -> std::string {
    if (!defaults.count(k)) return "unknown key";
    if (k == "preset" && v != "M1" && v != "M2" && v != "M3" && v != "M4" && v != "M5" &&
        v != "B8" && v != "B15")
      return "unknown preset '" + v + "'";
    if (k == "agents" || k == "max_ticks" || k == "layout") {
      try {
        size_t pos;
        long n = std::stol(v, &pos);
        if (pos != v.size()) return "not an integer: '" + v + "'";
        if (n < (k == "layout" ? 0 : 1)) return "out of range";
        if (k == "layout" && n > 9) return "out of range [0, 9]";
      } catch (...) {
        return "not an integer: '" + v + "'";
      }
    }
    if (k == "model" && v != "random" && v != "AA" && v != "iAA" && v != "iAA-B" && v != "iAA-R")
      return "unknown model '" + v + "'";
    if (k == "walls" && v != "impenetrable" && v != "penetrable") return "unknown wall model";
    return "";
  };
  b.canonical = [](const Params& params) {
    std::map<std::string, std::string> m = defaults;
    for (auto& [k, v] : params) m[k] = v;
    Params out;
    for (auto& [k, v] : m)
      if (k != "seed" && k != "layout" && v != defaults.at(k)) out.emplace_back(k, v);
    return out;
  };
  b.run = [keys = b.param_keys, names = b.metric_names, calls](
              const Params& params, int layout, uint64_t seed, Kind kind) {
    std::map<std::string, std::string> m = defaults;
    for (auto& [k, v] : params) m[k] = v;
    m["layout"] = std::to_string(layout);
    m["seed"] = std::to_string(seed);
    Outcome out;
    for (auto& k : keys) out.params.push_back(m[k]);
    out.metrics.assign(names.size(), std::numeric_limits<double>::quiet_NaN());
    auto set = [&](const std::string& name, double v) {
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) out.metrics[i] = v;
    };
    if (calls) (*calls)[std::to_string(seed)]++;  // not thread-safe: tests use 1 job with calls
    if (kind == Kind::Maze) {
      set("complexity", static_cast<double>(hash_name((m["preset"] + "/" + m["layout"]).c_str()) % 50));
      set("open_cells", 300);
      return out;
    }
    const long max_ticks = std::stol(m["max_ticks"]);
    const long ticks = 50 + static_cast<long>(seed % 200);
    set("ok", 0);
    set("phase2.closed", 0);
    if (ticks > max_ticks) {
      out.failed = true;
      out.reason = "max_ticks reached before discovery";
      set("found", 0);
      set("phase1.ticks", static_cast<double>(max_ticks));
      return out;
    }
    set("found", 1);
    set("phase1.ticks", static_cast<double>(ticks));
    set("phase1.team_steps", ticks * std::stod(m["agents"]) * 0.8);
    set("phase1.team_energy", ticks * std::stod(m["agents"]) * 0.88);
    set("phase1.coverage", 0.1 + (seed % 97) / 200.0);
    set("phase1.mapped_coverage", 0.15 + (seed % 97) / 200.0);
    if (seed % 3 == 0) {  // a third never close the chain
      out.failed = true;
      out.reason = "max_ticks reached before the chain closed";
      return out;
    }
    set("ok", 1);
    set("phase2.closed", 1);
    set("phase2.ticks", static_cast<double>(seed % 13));
    set("phase2.hops", static_cast<double>(seed % 5 + 1));
    set("phase2.cost", (seed % 5 + 1) * 4.25);
    return out;
  };
  return b;
}

}  // namespace antsar::sweep::testing
