#include "launcher/sweep/emulation_backend.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "launcher/process/child_process.h"
#include "launcher/sim/route_repair.h"
#include "launcher/sim/scenario.h"
#include "launcher/sweep/engine_backend.h"
#include "world/text_file.h"

namespace antsar::sweep {
namespace {

namespace fs = std::filesystem;

// A metric's value in the result JSON: "phase1.ticks" is j["phase1"]["ticks"];
// the maze figures sit under "maze". NaN if absent.
double metric(const nlohmann::json& j, const std::string& name) {
  if (name == "repair.count" || name == "repair.ticks") {  // from the list (absent: none)
    std::vector<RouteRepair> repairs;
    if (j.contains("repairs"))
      for (const nlohmann::json& x : j["repairs"]) repairs.push_back({-1, x["broke"].get<int64_t>(), x["repaired"].get<int64_t>(), {}});
    if (name == "repair.count") return static_cast<double>(repairs.size());
    return broken_ticks(repairs, j["ticks"].get<int64_t>());
  }
  const nlohmann::json* node = &j;
  std::string path = name == "complexity" || name == "open_cells" || name == "path_length" ? "maze." + name : name;
  std::stringstream parts(path);
  for (std::string key; std::getline(parts, key, '.');) {
    if (!node->is_object() || !node->contains(key)) return std::numeric_limits<double>::quiet_NaN();
    node = &(*node)[key];
  }
  if (node->is_boolean()) return node->get<bool>() ? 1.0 : 0.0;
  if (node->is_number()) return node->get<double>();
  return std::numeric_limits<double>::quiet_NaN();
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs `antsar run` on the scenario; the failure reason, or "" and the JSON.
std::string run_once(const EmulationOptions& o, const Scenario& s, nlohmann::json& result) {
  char tmpl[] = "/tmp/antsar-sweep-XXXXXX";
  const char* made = mkdtemp(tmpl);
  if (!made) return "error: cannot create a run folder in /tmp";
  const std::string dir = made;
  const std::string scenario_file = dir + "/scenario.toml", json_file = dir + "/result.json";
  std::vector<std::string> args = {o.antsar, "run", "--scenario", scenario_file, "--json", json_file, "--quiet"};
  if (o.domain >= 0) args.insert(args.end(), {"--domain", std::to_string(o.domain)});
  std::string reason;
  try {
    write_text_file(scenario_file, scenario_toml(s));
    // Its own process group: a ^C reaches the sweep, which lets this run end.
    const pid_t pid = spawn(args, dir + "/run.log", /*own_group=*/true);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::ifstream in(json_file);
    if (in) result = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!in || result.is_discarded() || !result.is_object()) {
      const std::string why = last_line(dir + "/run.log");
      reason = "error: antsar run ended with status " + std::to_string(status) + " and no result" +
               (why.empty() ? "" : ": " + why);
    }
  } catch (const std::exception& e) {
    reason = std::string("error: ") + e.what();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return reason;
}

}  // namespace

Backend emulation_backend(const EmulationOptions& options) {
  Backend b = engine_backend();
  b.name = "dds";
  // Every fault kind: the emulation acts on those only processes have too.
  b.check = [](const std::string& key, const std::string& value) {
    Scenario s;
    return set_param(s, key, value);
  };
  b.run = [inproc = b.run, keys = b.param_keys, names = b.metric_names, options](
              const Params& params, int layout, uint64_t seed, Kind kind) {
    Scenario s = sweep_scenario(params, layout, seed);
    if (kind == Kind::Maze || !check_scenario(s).empty()) return inproc(params, layout, seed, kind);
    Outcome out;
    // The row's parameters are the resolved scenario, as the result holds it.
    Scenario resolved = s;
    try {
      const Grid g = scenario_grid(s);
      resolved.base = g.base();
      resolved.target = g.target();
    } catch (const std::exception&) {
      return inproc(params, layout, seed, kind);  // fails there, with the reason
    }
    for (auto& k : keys) out.params.push_back(get_param(resolved, k));
    out.metrics.assign(names.size(), std::numeric_limits<double>::quiet_NaN());
    nlohmann::json j;
    const std::string error = run_once(options, s, j);
    if (!error.empty()) {
      out.failed = true;
      out.reason = error;
      return out;
    }
    for (size_t i = 0; i < names.size(); ++i) out.metrics[i] = metric(j, names[i]);
    const std::string reason = j.value("reason", std::string());
    out.failed = !j.value("found", false) || reason != "ok";
    out.reason = reason.empty() ? (out.failed ? "failed" : "ok") : reason;
    return out;
  };
  return b;
}

}  // namespace antsar::sweep
