#include "launcher/sim/scenario.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <cstdio>
#include <sstream>
#include <toml++/toml.h>
#include <unistd.h>

#include "world/maze_io.h"
#include "world/presets.h"
#include "world/text_file.h"

namespace antsar {
namespace {

// What a key holds, which decides the TOML types it takes.
enum class Kind { Text, Real, Integer, Bool, CellValue };

// A key: how to set it from text and how to print it.
struct Key {
  ParamInfo info;
  Kind kind = Kind::Text;
  std::function<std::string(Scenario&, std::string_view)> set;
  std::function<std::string(const Scenario&)> get;
};

std::string fmt_double(double v) {
  std::ostringstream o;
  o.precision(17);
  o << (v == 0.0 ? 0.0 : v);  // -0 is 0 (TOML reads "-0" as the integer 0)
  return o.str();
}

std::optional<double> to_double(std::string_view t) {
  double v = 0;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int64_t> to_int(std::string_view t) {
  int64_t v = 0;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<bool> to_bool(std::string_view t) {
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  return std::nullopt;
}

std::optional<Cell> to_cell(std::string_view t) {
  const auto comma = t.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  auto x = to_int(t.substr(0, comma)), y = to_int(t.substr(comma + 1));
  if (!x || !y || *x < 0 || *y < 0 || *x > 1 << 20 || *y > 1 << 20) return std::nullopt;
  return Cell{static_cast<int32_t>(*x), static_cast<int32_t>(*y)};
}

Key real(const char* key, const char* help, double lo, double hi,
         std::function<double&(Scenario&)> ref) {
  Key k;
  k.info = {key, help};
  k.kind = Kind::Real;
  k.set = [ref, lo, hi, key](Scenario& s, std::string_view t) -> std::string {
    auto v = to_double(t);
    if (!v) return std::string(key) + " must be a number, got '" + std::string(t) + "'";
    if (*v < lo || *v > hi)
      return std::string(key) + " must be in [" + fmt_double(lo) + ", " + fmt_double(hi) + "], got " + std::string(t);
    ref(s) = *v;
    return "";
  };
  k.get = [ref](const Scenario& s) { return fmt_double(ref(const_cast<Scenario&>(s))); };
  return k;
}

template <class Int>
Key integer(const char* key, const char* help, int64_t lo, int64_t hi, std::function<Int&(Scenario&)> ref) {
  Key k;
  k.info = {key, help};
  k.kind = Kind::Integer;
  k.set = [ref, lo, hi, key](Scenario& s, std::string_view t) -> std::string {
    auto v = to_int(t);
    if (!v) return std::string(key) + " must be a whole number, got '" + std::string(t) + "'";
    if (*v < lo || *v > hi)
      return std::string(key) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
             std::string(t);
    ref(s) = static_cast<Int>(*v);
    return "";
  };
  k.get = [ref](const Scenario& s) { return std::to_string(ref(const_cast<Scenario&>(s))); };
  return k;
}

Key boolean(const char* key, const char* help, std::function<bool&(Scenario&)> ref) {
  Key k;
  k.info = {key, help};
  k.kind = Kind::Bool;
  k.set = [ref, key](Scenario& s, std::string_view t) -> std::string {
    auto v = to_bool(t);
    if (!v) return std::string(key) + " must be true or false, got '" + std::string(t) + "'";
    ref(s) = *v;
    return "";
  };
  k.get = [ref](const Scenario& s) { return std::string(ref(const_cast<Scenario&>(s)) ? "true" : "false"); };
  return k;
}

Key cell(const char* key, const char* help, std::function<std::optional<Cell>&(Scenario&)> ref) {
  Key k;
  k.info = {key, help};
  k.kind = Kind::CellValue;
  k.set = [ref, key](Scenario& s, std::string_view t) -> std::string {
    if (t.empty()) {
      ref(s).reset();
      return "";
    }
    auto v = to_cell(t);
    if (!v) return std::string(key) + " must be a cell 'x,y' (or [x, y] in TOML), got '" + std::string(t) + "'";
    ref(s) = *v;
    return "";
  };
  k.get = [ref](const Scenario& s) {
    const auto& c = ref(const_cast<Scenario&>(s));
    return c ? std::to_string(c->x) + "," + std::to_string(c->y) : std::string();
  };
  return k;
}

#define REF(expr) [](Scenario& s) -> auto& { return s.expr; }

const std::vector<Key>& keys() {
  static const std::vector<Key> table = [] {
    std::vector<Key> t;
    {
      Key k;
      k.info = {"preset", "maze preset: M1..M5, B8, B15 (default M1)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        if (!find_preset(std::string(v)))
          return "preset must be one of M1, M2, M3, M4, M5, B8, B15, got '" + std::string(v) + "'";
        s.preset = std::string(v);
        return "";
      };
      k.get = [](const Scenario& s) { return s.preset; };
      t.push_back(k);
    }
    t.push_back(integer<int>("layout", "preset layout 0..9 (default 0)", 0, kLayoutsPerPreset - 1, REF(layout)));
    {
      Key k;
      k.info = {"maze", "maze text file; overrides preset/layout (default none)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        s.maze_file = std::string(v);
        return "";
      };
      k.get = [](const Scenario& s) { return s.maze_file; };
      t.push_back(k);
    }
    t.push_back(real("braid", "share of dead ends removed from a preset (default 0)", 0, 1, REF(braid)));
    t.push_back(cell("base", "base station cell x,y (default the maze's S, (1,1))", REF(base)));
    t.push_back(cell("target", "victim cell x,y (default the maze's T, (W-2,H-2))", REF(target)));
    // Agent ids are 16 bits on the wire; memory limits most teams further (scenario_grid).
    t.push_back(integer<int>("agents", "number of agents (default 100; at most 65535)", 1, 65535, REF(agents)));
    {
      Key k;
      k.info = {"model", "movement model: random, AA, iAA, iAA-B, iAA-R (default iAA)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        auto m = parse_model(v);
        if (!m) return "model must be one of random, AA, iAA, iAA-B, iAA-R, got '" + std::string(v) + "'";
        s.model.model = *m;
        return "";
      };
      k.get = [](const Scenario& s) { return std::string(model_name(s.model.model)); };
      t.push_back(k);
    }
    {
      Key k;
      k.info = {"walls", "wall model for links: impenetrable or penetrable (default impenetrable)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        if (v == "impenetrable") s.radio.walls = WallModel::Impenetrable;
        else if (v == "penetrable") s.radio.walls = WallModel::Penetrable;
        else return "walls must be impenetrable or penetrable, got '" + std::string(v) + "'";
        return "";
      };
      k.get = [](const Scenario& s) {
        return std::string(s.radio.walls == WallModel::Impenetrable ? "impenetrable" : "penetrable");
      };
      t.push_back(k);
    }
    t.push_back(real("range", "radio link range R in metres (default 5)", 0, 1e6, REF(radio.range)));
    t.push_back(real("cell_size", "metres per cell (default 1)", 1e-6, 1e6, REF(radio.cell_size)));
    t.push_back(real("freq_mhz", "radio frequency f in MHz (default 2400)", 1e-6, 1e9, REF(radio.freq_mhz)));
    t.push_back(real("path_loss_n", "distance power loss coefficient N (default 28)", 1e-6, 1e3, REF(radio.n)));
    t.push_back(real("wall_db", "loss per wall cell w in dB (default 4.4349)", 0, 1e3, REF(radio.wall_db)));
    t.push_back(real("d0", "reference distance d0 in metres (default 1)", 1e-9, 1e6, REF(radio.d0)));
    t.push_back(real("beacon_power", "victim beacon power in dBm (default 20)", -1e3, 1e3, REF(radio.beacon_dbm)));
    t.push_back(real("c", "weight offset c (default 20)", 0, 1e9, REF(model.c)));
    t.push_back(real("alpha", "weight exponent alpha (default 2)", 0, 100, REF(model.alpha)));
    t.push_back(real("tau", "pheromone deposit per tick (default 1)", 1e-9, 1e6, REF(model.tau)));
    t.push_back(real("aa_cap", "AA reads min(n, aa_cap); 0 = unbounded (default 5)", 0, 1e12, REF(model.aa_cap)));
    t.push_back(real("cap", "saturation bound for every model; 0 = off (default 0)", 0, 1e12, REF(model.cap)));
    t.push_back(real("evaporation", "rho: every map value *= 1 - rho per tick (default 0)", 0, 1, REF(model.evaporation)));
    t.push_back(integer<int>("r", "iAA-R averaging radius, Chebyshev (default 1)", 0, 64, REF(model.range_r)));
    t.push_back(real("beacon_b", "iAA-B prior scale B (default 20)", 0, 1e9, REF(model.beacon_b)));
    t.push_back(boolean("stay", "stay is a candidate move (default true)", REF(model.allow_stay)));
    t.push_back(boolean("sharing", "agents share pheromone maps in radio range (default true)", REF(sharing)));
    t.push_back(real("energy_hover", "energy of a hover / stay tick (default 0.5)", 0, 1e6, REF(energy.hover)));
    t.push_back(real("energy_forward", "energy of a step ahead (default 1)", 0, 1e6, REF(energy.forward)));
    t.push_back(real("energy_turn", "energy of a 90-degree turn (default 1.5)", 0, 1e6, REF(energy.turn)));
    t.push_back(real("energy_backward", "energy of a step backwards (default 2)", 0, 1e6, REF(energy.backward)));
    t.push_back(real("energy_start", "energy of the first step from rest (default 1)", 0, 1e6, REF(energy.start)));
    {
      Key k;
      k.info = {"stop_after", "last phase to run: search, relay or return (default return)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        if (v != "search" && v != "relay" && v != "return")
          return "stop_after must be search, relay or return, got '" + std::string(v) + "'";
        s.stop_after = std::string(v);
        return "";
      };
      k.get = [](const Scenario& s) { return s.stop_after; };
      t.push_back(k);
    }
    {
      Key k;
      k.info = {"relay_rule", "Phase II stopping rule: home, paper or strict (default home)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        auto r = parse_relay_rule(v);
        if (!r) return "relay_rule must be home, paper or strict, got '" + std::string(v) + "'";
        s.relay.rule = *r;
        return "";
      };
      k.get = [](const Scenario& s) { return std::string(relay_rule_name(s.relay.rule)); };
      t.push_back(k);
    }
    {
      Key k;
      k.info = {"relay_motion", "Phase II motion of the agents still moving: recruit or model (default recruit)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        auto m = parse_relay_motion(v);
        if (!m) return "relay_motion must be recruit or model, got '" + std::string(v) + "'";
        s.relay.motion = *m;
        return "";
      };
      k.get = [](const Scenario& s) { return std::string(relay_motion_name(s.relay.motion)); };
      t.push_back(k);
    }
    t.push_back(integer<uint64_t>("seed", "run seed (default 1)", 0, INT64_MAX, REF(seed)));
    // Map stamps are 32 bits and at most tick + 1: 2^31 - 1 ticks is well inside.
    t.push_back(integer<int64_t>("max_ticks", "ticks before a run fails (default 100000; at most 2147483647)", 1,
                                 INT32_MAX, REF(max_ticks)));
    t.push_back(integer<int64_t>("max_relay_ticks",
                                 "ticks from discovery before an open chain fails; 0 = no limit but max_ticks "
                                 "(default 0)",
                                 0, INT64_MAX, REF(max_relay_ticks)));
    {
      Key k;
      k.info = {"faults", "fault schedule, faults separated by ';': kill 3,7 at 120 | kill 30% at discovery|closure | "
                          "kill relay|world at T | restart 3,7|dead|relay at T|discovery|closure | pause world|relay|agent N at T for MSms | "
                          "loss P [delay MSms] [jitter MSms] [duplicate P] from T1 to T2 | "
                          "cut x=N|y=N|rect=X0,Y0,X1,Y1 from T1 to T2 (default none)"};
      k.set = [](Scenario& s, std::string_view v) -> std::string {
        try {
          s.faults = parse_faults(v);
        } catch (const FaultError& e) {
          return std::string("faults: ") + e.what();
        }
        return "";
      };
      k.get = [](const Scenario& s) { return format_faults(s.faults); };
      t.push_back(k);
    }
    return t;
  }();
  return table;
}
#undef REF

const Key* find_key(std::string_view name) {
  for (const Key& k : keys())
    if (k.info.key == name) return &k;
  return nullptr;
}

// The text form set_param takes, from a TOML value of the key's kind
// (a real also takes an integer, a cell a string "x,y"); nullopt for any
// other type: `agents = 5.0` or `maze = true` is an error, not a guess.
std::optional<std::string> toml_text(const toml::node& n, Kind kind) {
  switch (kind) {
    case Kind::Text:
      if (auto v = n.as_string()) return v->get();
      break;
    case Kind::Real:
      if (auto v = n.as_floating_point()) return fmt_double(v->get());
      [[fallthrough]];
    case Kind::Integer:
      if (auto v = n.as_integer()) return std::to_string(v->get());
      break;
    case Kind::Bool:
      if (auto v = n.as_boolean()) return std::string(v->get() ? "true" : "false");
      break;
    case Kind::CellValue:
      if (auto v = n.as_string()) return v->get();
      if (auto a = n.as_array()) {
        if (a->size() != 2 || !(*a)[0].is_integer() || !(*a)[1].is_integer()) return std::nullopt;
        return std::to_string((*a)[0].as_integer()->get()) + "," + std::to_string((*a)[1].as_integer()->get());
      }
      break;
  }
  return std::nullopt;
}

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::Text: return "a string";
    case Kind::Real: return "a number";
    case Kind::Integer: return "a whole number (a TOML integer)";
    case Kind::Bool: return "true or false";
    case Kind::CellValue: return "a cell [x, y]";
  }
  return "?";
}

std::string where(const std::string& source, const toml::source_region& r) {
  return source + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column) + ": ";
}

// The model's weights, (c + n)^alpha (AA) or (c + n)^-alpha, for every n a
// cell can hold (0 up to max_ticks * tau, or a cap; iAA-B adds up to B),
// must be positive doubles of full precision: otherwise agents see weights
// of 0 or infinity and stop moving, or move by rounding.
std::optional<ScenarioCheck> weights_out_of_range(const Scenario& s) {
  const ModelParams& m = s.model;
  if (m.model == Model::Random || m.alpha == 0.0) return std::nullopt;
  const bool aa = m.model == Model::AA;
  double n_hi = m.tau * static_cast<double>(s.max_ticks);
  if (aa && m.aa_cap > 0.0) n_hi = std::min(n_hi, m.aa_cap);
  if (m.cap > 0.0) n_hi = std::min(n_hi, m.cap);
  if (m.model == Model::IAAB) n_hi += m.beacon_b;
  const std::string rule = aa ? "(c + n)^alpha" : "(c + n)^-alpha";
  if (!(m.c > 0.0))
    return ScenarioCheck{"c", "c = 0 makes the weight " + rule + " " + (aa ? "0" : "infinite") +
           " on every cell an agent has not seen; c must be positive for " + model_name(m.model)};
  constexpr double kLimit = 300;  // a double holds 10^-307 .. 10^308 at full precision
  const double lo = m.alpha * std::log10(m.c), hi = m.alpha * std::log10(m.c + n_hi);
  if (std::max(std::abs(lo), std::abs(hi)) <= kLimit) return std::nullopt;
  auto power = [aa](double e) { return "10^" + std::to_string(static_cast<long long>(std::lround(aa ? e : -e))); };
  return ScenarioCheck{"alpha", "the weights " + rule + " reach " + power(std::abs(lo) > std::abs(hi) ? lo : hi) + " with c = " +
         fmt_double(m.c) + ", alpha = " + fmt_double(m.alpha) + ", n up to " + fmt_double(n_hi) +
         ", beyond what a double holds exactly (10^-300 .. 10^300): lower alpha or c"};
}

}  // namespace

const std::vector<ParamInfo>& scenario_keys() {
  static const std::vector<ParamInfo> infos = [] {
    std::vector<ParamInfo> v;
    for (const Key& k : keys()) v.push_back(k.info);
    return v;
  }();
  return infos;
}

std::string set_param(Scenario& s, std::string_view key, std::string_view value) {
  const Key* k = find_key(key);
  if (!k) return "unknown key '" + std::string(key) + "'";
  return k->set(s, value);
}

std::string get_param(const Scenario& s, std::string_view key) {
  const Key* k = find_key(key);
  return k ? k->get(s) : std::string();
}

namespace {

// [[faults]] tables, each the text form's words as keys:
//   kind = "kill", agents = [3, 7] | share = 0.3, at = 120 | "discovery" | "closure"
//   kind = "kill", process = "relay" | "world", at = 200
//   kind = "restart", agents = [3, 7] | "dead", at = 300 | "discovery" | "closure"
//   kind = "restart", process = "relay", at = 200 | "discovery" | "closure"
//   kind = "pause", process = "world" | "relay" | 4 (an agent), at = 200, ms = 1500
//   kind = "loss", loss = 0.3, delay_ms, jitter_ms, duplicate, from = 100, to = 400
std::vector<FaultSpec> faults_of_tables(const toml::array& tables, const std::string& source) {
  static const std::set<std::string> known = {"kind", "agents", "share", "at", "process", "ms", "loss", "delay_ms",
                                              "jitter_ms", "duplicate", "from", "to", "x", "y", "rect"};
  std::vector<FaultSpec> out;
  for (size_t k = 0; k < tables.size(); ++k) {
    const toml::table& t = *tables[k].as_table();
    const std::string at = where(source, t.source());
    const auto fail = [&](const toml::node& n, const std::string& why) -> std::vector<FaultSpec> {
      throw ScenarioError(where(source, n.source()) + "faults: fault " + std::to_string(k + 1) + ": " + why);
    };
    std::map<std::string, std::string> v;  // key -> its value as a word of the text form
    for (const auto& [name, node] : t) {
      const std::string key(name.str());
      if (!known.count(key)) return fail(node, "unknown key '" + key + "'");
      if (key == "rect") {
        const toml::array* a = node.as_array();
        std::string xy;
        for (size_t i = 0; a && i < a->size(); ++i) {
          if (!(*a)[i].is_integer()) a = nullptr;
          else xy += (i ? "," : "") + std::to_string((*a)[i].as_integer()->get());
        }
        if (!a || a->size() != 4) return fail(node, "rect must be [x0, y0, x1, y1]");
        v[key] = xy;
      } else if (key == "agents" && node.value<std::string>() == "dead") {
        v[key] = "dead";  // restart: every dead agent
      } else if (key == "agents") {
        const toml::array* a = node.as_array();
        if (!a || a->empty()) return fail(node, "agents must be a list of ids, like [3, 7]");
        std::string ids;
        for (const toml::node& id : *a) {
          if (!id.is_integer()) return fail(id, "agents must be a list of ids, like [3, 7]");
          ids += (ids.empty() ? "" : ",") + std::to_string(id.as_integer()->get());
        }
        v[key] = ids;
      } else if (key == "share") {
        const auto x = node.is_number() ? node.value<double>() : std::nullopt;
        if (!x) return fail(node, "share must be a number in (0, 1]");
        char b[32];
        // Shortest text of the percentage, rounded to 1e-9 %: 0.07 -> 7 (not 7.000000000000001).
        const auto r = std::to_chars(b, b + sizeof b, std::round(*x * 100.0 * 1e9) / 1e9);
        v[key] = std::string(b, r.ptr) + "%";
      } else if (const auto text = node.value<std::string>(); text && node.is_string()) {
        v[key] = *text;
      } else if (node.is_integer()) {
        v[key] = std::to_string(node.as_integer()->get());
      } else if (node.is_floating_point()) {
        v[key] = fmt_double(node.as_floating_point()->get());
      } else {
        return fail(node, key + " must be a string or a number");
      }
    }
    const auto get = [&](const std::string& key) { return v.count(key) ? v[key] : std::string(); };
    const std::string kind = get("kind");
    std::string text;
    if (kind == "kill") {
      const std::string who = !get("process").empty() ? get("process") : !get("agents").empty() ? get("agents") : get("share");
      text = "kill " + who + " at " + get("at");
    } else if (kind == "restart") {
      const std::string who = !get("process").empty() ? get("process") : get("agents").empty() ? "dead" : get("agents");
      text = "restart " + who + " at " + get("at");
    } else if (kind == "pause") {
      const std::string p = get("process");
      const bool agent = !p.empty() && p != "world" && p != "relay";
      text = "pause " + std::string(agent ? "agent " : "") + p + " at " + get("at") + " for " + get("ms") + "ms";
    } else if (kind == "loss") {
      text = "loss " + get("loss");
      if (!get("delay_ms").empty()) text += " delay " + get("delay_ms") + "ms";
      if (!get("jitter_ms").empty()) text += " jitter " + get("jitter_ms") + "ms";
      if (!get("duplicate").empty()) text += " duplicate " + get("duplicate");
      text += " from " + get("from") + " to " + get("to");
      if (!get("rect").empty()) text += " in rect=" + get("rect");
    } else if (kind == "cut") {
      const std::string where_ = !get("rect").empty() ? "rect=" + get("rect")
                                 : !get("x").empty()  ? "x=" + get("x")
                                                      : "y=" + get("y");
      text = "cut " + where_ + " from " + get("from") + " to " + get("to");
    } else {
      throw ScenarioError(at + "faults: fault " + std::to_string(k + 1) +
                          ": kind must be kill, restart, pause, loss or cut, got '" + kind + "'");
    }
    try {
      std::vector<FaultSpec> one = parse_faults(text);
      out.insert(out.end(), one.begin(), one.end());
    } catch (const FaultError& e) {
      // The text form's own message, renumbered and placed at the table.
      std::string why = e.what();
      why = why.substr(why.find(": ") + 2);
      throw ScenarioError(at + "faults: fault " + std::to_string(k + 1) + ": " + why);
    }
  }
  return out;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source, Scenario s) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(where(source, e.source()) + std::string(e.description()));
  }
  std::map<std::string, std::string> at;  // key -> "file:line:col: " of its value
  for (const auto& [name, node] : table) {
    const std::string key(name.str());
    const Key* k = find_key(key);
    if (!k) throw ScenarioError(where(source, name.source()) + "unknown key '" + key + "'");
    if (key == "faults" && node.is_array_of_tables()) {  // [[faults]] tables
      s.faults = faults_of_tables(*node.as_array(), source);
      at[key] = where(source, node.source());
      continue;
    }
    auto text_value = toml_text(node, k->kind);
    if (!text_value) {
      std::ostringstream got;
      node.visit([&got](const auto& v) { got << v; });
      throw ScenarioError(where(source, node.source()) + key + " must be " + kind_name(k->kind) + ", got " + got.str());
    }
    std::string err = set_param(s, key, *text_value);
    if (!err.empty()) throw ScenarioError(where(source, node.source()) + err);
    at[key] = where(source, node.source());
  }
  // A cross-field problem is placed at the key it names, if the file set it.
  auto located = [&](const ScenarioCheck& c) {
    const auto it = at.find(c.key);
    return (it != at.end() ? it->second : source + ": ") + c.key + ": " + c.message;
  };
  if (const auto c = check_scenario_key(s)) throw ScenarioError(located(*c));
  // Cells of the maze the file names are checked against the maze now.
  if (at.count("base") || at.count("target")) {
    if (const auto c = check_scenario_cells(s)) throw ScenarioError(located(*c));
  }
  return s;
}

Scenario load_scenario(const std::string& path, Scenario base) {
  const TextFile f = read_text_file(path, kMaxScenarioFileBytes);
  if (!f.error.empty()) throw ScenarioError(f.error);
  return parse_scenario(f.text, path, std::move(base));
}

namespace {

// v as a TOML basic string: quotes, backslashes and control characters
// escaped. (toml++ writes a value holding a line break as a multi-line
// string, whose first line break a reader then drops.)
std::string toml_basic_string(const std::string& v) {
  std::string q = "\"";
  for (const char ch : v) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      q += '\\';
      q += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04X", c);
      q += u;
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

}  // namespace

std::string scenario_toml(const Scenario& s) {
  static const std::set<std::string> strings = {"preset", "maze", "model", "walls", "stop_after", "relay_rule",
                                                "relay_motion", "faults"};
  std::string out;
  for (const ParamInfo& k : scenario_keys()) {
    const std::string v = get_param(s, k.key);
    if (k.key == "base" || k.key == "target") {
      if (v.empty()) continue;
      out += k.key + " = [" + v + "]\n";
    } else if (strings.count(k.key)) {
      if (v.empty()) continue;
      out += k.key + " = " + toml_basic_string(v) + "\n";
    } else {
      out += k.key + " = " + v + "\n";
    }
  }
  return out;
}

std::optional<ScenarioCheck> check_scenario_key(const Scenario& s) {
  if (s.maze_file.empty() && !find_preset(s.preset)) return ScenarioCheck{"preset", "unknown preset '" + s.preset + "'"};
  if (s.radio.range <= 0) return ScenarioCheck{"range", "must be positive, got " + fmt_double(s.radio.range)};
  if (auto c = weights_out_of_range(s)) return c;
  if (const std::string f = check_faults(s.faults, s.agents); !f.empty()) return ScenarioCheck{"faults", f};
  return std::nullopt;
}

std::string check_scenario(const Scenario& s) {
  const auto c = check_scenario_key(s);
  return c ? c->key + ": " + c->message : std::string();
}

std::optional<ScenarioCheck> check_scenario_cells(const Scenario& s) {
  try {
    (void)scenario_grid(s);
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    if (colon != std::string::npos) return ScenarioCheck{what.substr(0, colon), what.substr(colon + 2)};
    return ScenarioCheck{"maze", what};
  } catch (const MazeError&) {
    // A maze file's own errors are placed in that file, where the maze is loaded.
  }
  return std::nullopt;
}

ScenarioFootprint scenario_footprint(const Scenario& s, const Grid& g) {
  ScenarioFootprint f;
  const double cells = static_cast<double>(g.size()), agents = s.agents;
  // Links: every open cell to the open cells of its box of radius
  // ceil(R / cell size), clipped by the grid: 16 bytes in the table and 4 in
  // the medium's copy.
  const double r = std::ceil(s.radio.range / s.radio.cell_size);
  const double box = std::min(2 * r + 1, static_cast<double>(g.width())) * std::min(2 * r + 1, static_cast<double>(g.height()));
  f.links = static_cast<double>(g.open_count()) * std::min(box, static_cast<double>(g.open_count())) * 20;
  // Per pair of agents: the exchange record (4), the medium's bitsets (1/4)
  // and, when the relay plans, the team's radio graph (16 when everyone is
  // in range of everyone).
  f.pairs = agents * agents * 20.25;
  f.maps = agents * cells * 12;     // value, stamp and inbox per cell, 32-bit at worst
  f.total = f.links + f.pairs + f.maps + cells * 64;  // and the world's tables per cell
  return f;
}

double memory_budget_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  const double phys = pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 8.0 * (1 << 30);
  return phys * 0.5;
}

namespace {
std::string gigabytes(double b) {
  std::ostringstream o;
  o.precision(3);
  if (b < 1e9) o << b / 1e6 << " MB"; else o << b / 1e9 << " GB";
  return o.str();
}
}  // namespace

Grid scenario_grid(const Scenario& s) {
  Grid g;
  if (!s.maze_file.empty()) {
    g = load_maze(s.maze_file);
  } else {
    const Preset* p = find_preset(s.preset);
    if (!p) throw ScenarioError("preset: unknown preset '" + s.preset + "'");
    g = make_preset(*p, s.layout, s.braid);
  }
  if (s.base) g.set_base(*s.base);
  if (s.target) g.set_target(*s.target);
  auto describe = [](Cell c) { return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")"; };
  if (s.base && !g.open(*s.base)) throw ScenarioError("base: cell " + describe(*s.base) + " is not an open cell of the maze");
  if (s.target && !g.open(*s.target))
    throw ScenarioError("target: cell " + describe(*s.target) + " is not an open cell of the maze");
  if ((s.base || s.target) && g.base() == g.target())
    throw ScenarioError(std::string(s.target ? "target" : "base") + ": cell " + describe(g.base()) +
                        " is both the base and the target");
  // What a run would allocate, checked before anything is: a scenario this
  // machine cannot hold is refused, not left to fail in bad_alloc or swap.
  const ScenarioFootprint f = scenario_footprint(s, g);
  if (const double budget = memory_budget_bytes(); f.total > budget) {
    const bool links = f.links >= f.pairs + f.maps;
    const std::string key = links ? (s.maze_file.empty() ? "range" : "maze") : "agents";
    throw ScenarioError(key + ": " + std::to_string(s.agents) + " agents on a " + std::to_string(g.width()) + "x" +
                        std::to_string(g.height()) + " maze with range " + fmt_double(s.radio.range) +
                        " m need about " + gigabytes(f.total) + " (radio links " + gigabytes(f.links) +
                        ", pairs of agents " + gigabytes(f.pairs) + ", maps " + gigabytes(f.maps) +
                        "), more than the limit of " + gigabytes(budget) + " (half this machine's memory)");
  }
  std::string err = g.validate();
  if (!err.empty()) throw ScenarioError("maze: " + err);
  return g;
}

}  // namespace antsar
