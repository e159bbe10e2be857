#include "launcher/sim/result.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "world/complexity.h"

namespace antsar {
namespace {

// Phase II ticks per step of the S-T maze path (0 while the chain is open).
double ticks_per_path(const RunResult& r) {
  return r.phase2.closed && r.path_length > 0 ? static_cast<double>(r.phase2.ticks) / r.path_length : 0.0;
}

nlohmann::json cell_json(Cell c) { return nlohmann::json::array({c.x, c.y}); }

nlohmann::json scenario_json(const Scenario& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const ParamInfo& k : scenario_keys()) {
    const std::string v = get_param(s, k.key);
    if (k.key == "faults" && v.empty()) continue;  // only a run with faults names them
    j[k.key] = v;
  }
  // Typed where it helps scripts.
  j["agents"] = s.agents;
  j["seed"] = s.seed;
  j["layout"] = s.layout;
  j["max_ticks"] = s.max_ticks;
  j["range"] = s.radio.range;
  j["sharing"] = s.sharing;
  if (s.base) j["base"] = cell_json(*s.base);
  if (s.target) j["target"] = cell_json(*s.target);
  return j;
}

}  // namespace

std::vector<RunResult::FaultRecord> fault_records(const Scenario& s) {
  std::vector<RunResult::FaultRecord> records;
  for (size_t k = 0; k < s.faults.size(); ++k) {
    const FaultSpec& f = s.faults[k];
    records.push_back({format_fault(f), -1, fault_agents(f, s.agents, s.seed, static_cast<int>(k) + 1), 0,
                       f.kind == FaultSpec::Kind::Restart ? 0 : -1,
                       f.kind == FaultSpec::Kind::RestartRelay ? 0 : -1});
  }
  return records;
}

void finish_result(RunResult& r, const Scenario& s, const Grid& grid, std::span<const Cell> positions,
                   std::span<const uint32_t> visits, std::span<const AgentState> states) {
  const double n = std::max(1, s.agents);
  r.messages.sent_per_agent = static_cast<double>(r.messages.sent) / n;
  r.messages.bytes_per_agent = static_cast<double>(r.messages.bytes) / n;
  r.complexity = complexity(grid);
  r.open_cells = grid.open_count();
  const std::vector<Cell> path = shortest_path(grid, grid.base(), grid.target());
  r.path_length = path.empty() ? -1 : static_cast<int>(path.size()) - 1;
  r.scenario = s;
  r.scenario.base = grid.base();
  r.scenario.target = grid.target();
  r.final_positions.assign(positions.begin(), positions.end());
  r.final_states.assign(states.begin(), states.end());
  r.visits.assign(visits.begin(), visits.end());
}

double repair_ticks(const RunResult& r) { return broken_ticks(r.repairs, r.ticks); }

std::vector<std::pair<std::string, double>> flat_metrics(const RunResult& r) {
  return {
      {"found", r.found ? 1.0 : 0.0},
      {"ok", r.ok ? 1.0 : 0.0},
      {"ticks", static_cast<double>(r.ticks)},
      {"phase1.ticks", static_cast<double>(r.phase1.ticks)},
      {"phase1.team_steps", static_cast<double>(r.phase1.team_steps)},
      {"phase1.team_energy", r.phase1.team_energy},
      {"phase1.coverage", r.phase1.coverage},
      {"phase1.mapped_coverage", r.phase1.mapped_coverage},
      {"phase2.closed", r.phase2.closed ? 1.0 : 0.0},
      {"phase2.ticks", static_cast<double>(r.phase2.ticks)},
      {"phase2.hops", static_cast<double>(r.phase2.hops)},
      {"phase2.cost", r.phase2.cost},
      {"phase2.stopped", static_cast<double>(r.phase2.stopped)},
      {"phase2.energy", r.phase2.energy},
      {"return.ticks", static_cast<double>(r.ret.ticks)},
      {"return.energy", r.ret.energy},
      {"return.hover_energy", r.ret.hover_energy},
      {"messages.sent", static_cast<double>(r.messages.sent)},
      {"messages.bytes", static_cast<double>(r.messages.bytes)},
      {"messages.sent_per_agent", r.messages.sent_per_agent},
      {"messages.bytes_per_agent", r.messages.bytes_per_agent},
      {"total_energy", r.total_energy},
      {"complexity", static_cast<double>(r.complexity)},
      {"path_length", static_cast<double>(r.path_length)},
      {"phase2.ticks_per_path", ticks_per_path(r)},
      {"repair.count", static_cast<double>(r.repairs.size())},
      {"repair.ticks", repair_ticks(r)},
  };
}

std::string result_json(const RunResult& r, int indent) {
  nlohmann::json j;
  j["found"] = r.found;
  j["ok"] = r.ok;
  j["reason"] = r.reason;
  j["ticks"] = r.ticks;
  j["phase1"] = {{"ticks", r.phase1.ticks},
                 {"team_steps", r.phase1.team_steps},
                 {"team_energy", r.phase1.team_energy},
                 {"coverage", r.phase1.coverage},
                 {"mapped_coverage", r.phase1.mapped_coverage},
                 {"target_agent", r.phase1.target_agent}};
  nlohmann::json cells = nlohmann::json::array();
  for (Cell c : r.phase2.route_cells) cells.push_back(cell_json(c));
  j["phase2"] = {{"closed", r.phase2.closed}, {"ticks", r.phase2.ticks},   {"hops", r.phase2.hops},
                 {"cost", r.phase2.cost},     {"route", r.phase2.route},   {"route_cells", cells},
                 {"stopped", r.phase2.stopped}, {"energy", r.phase2.energy},
                 {"ticks_per_path", ticks_per_path(r)}};
  j["return"] = {{"ticks", r.ret.ticks},
                 {"energy", r.ret.energy},
                 {"hover_energy", r.ret.hover_energy},
                 {"released", r.ret.released},
                 {"stranded", r.ret.stranded}};
  j["messages"] = {{"sent", r.messages.sent},
                   {"bytes", r.messages.bytes},
                   {"sent_per_agent", r.messages.sent_per_agent},
                   {"bytes_per_agent", r.messages.bytes_per_agent},
                   {"dropped", r.messages.dropped}};
  j["total_energy"] = r.total_energy;
  j["maze"] = {{"complexity", r.complexity}, {"open_cells", r.open_cells}, {"path_length", r.path_length}};
  nlohmann::json agents = nlohmann::json::array();
  for (size_t i = 0; i < r.final_positions.size(); ++i) {
    const bool on_route = std::find(r.phase2.route.begin(), r.phase2.route.end(), static_cast<int>(i)) !=
                          r.phase2.route.end();
    agents.push_back({{"id", i},
                      {"cell", cell_json(r.final_positions[i])},
                      {"state", i < r.final_states.size() ? state_name(r.final_states[i]) : "?"},
                      {"on_route", on_route}});
    if (i < r.final_dead.size() && r.final_dead[i]) agents.back()["dead"] = true;
  }
  j["agents"] = agents;
  j["scenario"] = scenario_json(r.scenario);
  j["scenario"]["max_relay_ticks"] = r.scenario.max_relay_ticks;
  if (!r.engine.map_storage.empty()) {
    nlohmann::json e = {{"map_storage", r.engine.map_storage}};
    if (r.engine.widened_at_tick >= 0) {
      e["widened_at_tick"] = r.engine.widened_at_tick;
      e["widened_because"] = widening_text(r.engine.widened_because);
    }
    j["engine"] = e;
  }
  if (!r.faults.empty()) {
    nlohmann::json f = nlohmann::json::array();
    for (const auto& x : r.faults) {
      nlohmann::json one = {{"fault", x.fault}, {"tick", x.tick}};
      if (x.restarted >= 0) one["agents"] = x.agents, one["restarted"] = x.restarted;
      else if (!x.agents.empty()) one["agents"] = x.agents, one["killed"] = x.killed;
      if (x.relay_restarted >= 0) one["relay_restarted"] = x.relay_restarted;
      f.push_back(one);
    }
    j["faults"] = f;
  }
  if (!r.repairs.empty()) {
    nlohmann::json f = nlohmann::json::array();
    for (const RouteRepair& x : r.repairs)
      f.push_back({{"agent", x.agent}, {"broke", x.broke}, {"repaired", x.repaired},
                   {"ticks", x.repaired >= 0 ? x.repaired - x.broke : -1}, {"route", x.route}});
    j["repairs"] = f;
  }
  if (!r.extra_json.empty()) j["emulation"] = nlohmann::json::parse(r.extra_json);
  return j.dump(indent);
}

std::string result_summary(const RunResult& r) {
  std::ostringstream o;
  const Scenario& s = r.scenario;
  o << "scenario: " << (s.maze_file.empty() ? s.preset + " layout " + std::to_string(s.layout) : s.maze_file)
    << ", " << s.agents << " agents, " << model_name(s.model.model) << ", "
    << (s.radio.walls == WallModel::Impenetrable ? "impenetrable" : "penetrable") << " walls, relay "
    << relay_rule_name(s.relay.rule) << "/" << relay_motion_name(s.relay.motion) << ", seed " << s.seed << "\n";
  o << "result:   " << (r.ok ? "ok" : "FAILED: " + r.reason) << " after " << r.ticks << " ticks\n";
  if (r.found) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "search:   victim found at tick %lld by agent %d; team steps %lld, team energy %.1f, "
                  "coverage %.1f%%, mapped %.1f%%\n",
                  static_cast<long long>(r.phase1.ticks), r.phase1.target_agent,
                  static_cast<long long>(r.phase1.team_steps), r.phase1.team_energy, 100 * r.phase1.coverage,
                  100 * r.phase1.mapped_coverage);
    o << buf;
  }
  if (r.found && !r.phase2.closed) {
    const auto count = [&](AgentState st) { return std::count(r.final_states.begin(), r.final_states.end(), st); };
    char buf[256];
    std::snprintf(buf, sizeof buf, "relay:    chain open after %lld ticks: %d agents stopped, %d still moving\n",
                  static_cast<long long>(r.ticks - r.phase1.ticks), r.phase2.stopped,
                  static_cast<int>(count(AgentState::Searching)));
    o << buf;
  }
  if (r.phase2.closed) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "relay:    chain closed %lld ticks after discovery: %d hops, cost %.2f m, route",
                  static_cast<long long>(r.phase2.ticks), r.phase2.hops, r.phase2.cost);
    o << buf;
    for (int a : r.phase2.route) o << ' ' << a;
    o << " -> S\n";
    std::snprintf(buf, sizeof buf, "return:   %d agents home in %lld ticks, energy %.1f\n", r.ret.released,
                  static_cast<long long>(r.ret.ticks), r.ret.energy);
    o << buf;
  }
  for (const RouteRepair& x : r.repairs) {
    o << "repair:   route agent " << x.agent << " lost at tick " << x.broke << ": ";
    if (x.repaired < 0) o << "never repaired\n";
    else {
      o << "repaired in " << x.repaired - x.broke << " ticks, route";
      for (int a : x.route) o << ' ' << a;
      o << " -> S\n";
    }
  }
  for (const auto& f : r.faults) {
    o << "fault:    " << f.fault << ": ";
    if (f.tick < 0) o << "never came";
    else o << "at tick " << f.tick;
    if (f.restarted >= 0) o << ", " << f.restarted << " agent(s) restarted";
    else if (!f.agents.empty()) o << ", " << f.killed << " of its " << f.agents.size() << " agents killed";
    if (f.relay_restarted > 0) o << ", the relay restarted from its last state";
    o << "\n";
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "messages: %lld sent (%.1f per agent), %lld bytes\n",
                static_cast<long long>(r.messages.sent), r.messages.sent_per_agent,
                static_cast<long long>(r.messages.bytes));
  o << buf;
  return o.str();
}

}  // namespace antsar
