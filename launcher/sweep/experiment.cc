#include "launcher/sweep/experiment.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "world/text_file.h"

namespace antsar::sweep {

namespace {

namespace fs = std::filesystem;

std::string place(const std::string& source, const toml::source_region& r) {
  std::ostringstream os;
  os << source;
  if (r.begin.line > 0) os << ':' << r.begin.line << ':' << r.begin.column;
  return os.str();
}

[[noreturn]] void fail(const std::string& source, const toml::source_region& r,
                       const std::string& msg) {
  throw SweepError(place(source, r) + ": " + msg);
}

std::string format_double(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-' || c == '.';
  });
}

// Section sorted by where the keys appear in the file (toml++ tables are
// ordered by name; the grid's order matters for expansion and tables).
std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(const toml::table& t) {
  std::vector<std::pair<const toml::key*, const toml::node*>> out;
  for (auto&& [k, v] : t) out.emplace_back(&k, &v);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.first->source().begin;
    const auto& pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return out;
}

class Parser {
 public:
  Parser(const std::string& source, const Backend& backend, std::string dir)
      : source_(source), backend_(backend), dir_(std::move(dir)) {}

  Experiment parse(std::string_view text, int depth) {
    toml::table root;
    try {
      root = toml::parse(text, source_);
    } catch (const toml::parse_error& e) {
      fail(source_, e.source(), std::string(e.description()));
    }
    Experiment ex;
    ex.source = source_;
    ex.name = default_name();
    if (root.contains("include")) return parse_composite(root, ex, depth);
    Part p = parse_part(root);
    ex.name = p.name;
    ex.title = p.title;
    ex.parts.push_back(std::move(p));
    return ex;
  }

 private:
  std::string default_name() const {
    std::string s = source_;
    if (s.rfind("builtin:", 0) == 0) return s.substr(8);
    return fs::path(s).stem().string();
  }

  std::string string_of(const toml::node& n, const std::string& what) {
    if (!n.is_string()) fail(source_, n.source(), what + " must be a string");
    return n.as_string()->get();
  }
  int int_of(const toml::node& n, const std::string& what, int lo, int hi) {
    if (!n.is_integer()) fail(source_, n.source(), what + " must be an integer");
    int64_t v = n.as_integer()->get();
    if (v < lo || v > hi)
      fail(source_, n.source(),
           what + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
               std::to_string(v));
    return static_cast<int>(v);
  }
  bool bool_of(const toml::node& n, const std::string& what) {
    if (!n.is_boolean()) fail(source_, n.source(), what + " must be true or false");
    return n.as_boolean()->get();
  }
  std::vector<std::string> strings_of(const toml::node& n, const std::string& what,
                                      bool allow_scalar = true) {
    std::vector<std::string> out;
    if (allow_scalar && n.is_string()) {
      out.push_back(n.as_string()->get());
      return out;
    }
    if (!n.is_array()) fail(source_, n.source(), what + " must be an array of strings");
    for (auto&& e : *n.as_array()) out.push_back(string_of(e, what + " entries"));
    return out;
  }

  // The text form of a scenario value: strings as written, numbers, booleans,
  // and [x, y] for a cell ("x,y").
  std::string value_text(const toml::node& n, const std::string& key) {
    if (n.is_string()) return n.as_string()->get();
    if (n.is_integer()) return std::to_string(n.as_integer()->get());
    if (n.is_floating_point()) return format_double(n.as_floating_point()->get());
    if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
    if (n.is_array()) {
      const auto& a = *n.as_array();
      if (a.size() == 2 && a[0].is_integer() && a[1].is_integer())
        return std::to_string(a[0].as_integer()->get()) + "," +
               std::to_string(a[1].as_integer()->get());
    }
    fail(source_, n.source(),
         "value of '" + key + "' must be a string, number, boolean or [x, y] cell");
  }

  void check_key(const toml::key& k, const std::string& section) {
    const std::string key(k.str());
    if (key == "seed")
      fail(source_, k.source(),
           "'seed' cannot be set in [" + section +
               "]: the sweep seeds every run from (experiment, setting, layout, repetition)");
    if (key == "layout")
      fail(source_, k.source(),
           "'layout' cannot be set in [" + section + "]: use the top-level 'layouts'");
    auto known = std::find(backend_.param_keys.begin(), backend_.param_keys.end(), key);
    if (known == backend_.param_keys.end())
      fail(source_, k.source(), "unknown scenario key '" + key + "' in [" + section + "]");
  }

  void check_value(const toml::node& n, const std::string& key, const std::string& value) {
    if (!backend_.check) return;
    std::string why = backend_.check(key, value);
    if (!why.empty()) fail(source_, n.source(), "bad value for '" + key + "': " + why);
  }

  Params parse_fixed(const toml::node& n) {
    if (!n.is_table()) fail(source_, n.source(), "[fixed] must be a table");
    Params out;
    for (auto [k, v] : in_file_order(*n.as_table())) {
      check_key(*k, "fixed");
      std::string key(k->str());
      std::string text = value_text(*v, key);
      check_value(*v, key, text);
      out.emplace_back(key, text);
    }
    return out;
  }

  GridBlock parse_block(const toml::table& t) {
    GridBlock block;
    for (auto [k, v] : in_file_order(t)) {
      check_key(*k, "grid");
      GridAxis axis;
      axis.key = std::string(k->str());
      // An array lists the values (a cell is [[x, y], ...] or ["x,y", ...]);
      // a scalar is a single value.
      if (v->is_array()) {
        const auto& arr = *v->as_array();
        if (arr.empty()) fail(source_, v->source(), "grid key '" + axis.key + "' has no values");
        for (auto&& e : arr) {
          std::string text = value_text(e, axis.key);
          check_value(e, axis.key, text);
          if (std::find(axis.values.begin(), axis.values.end(), text) != axis.values.end())
            fail(source_, e.source(), "repeated value '" + text + "' for '" + axis.key + "'");
          axis.values.push_back(text);
        }
      } else {
        std::string text = value_text(*v, axis.key);
        check_value(*v, axis.key, text);
        axis.values.push_back(text);
      }
      block.push_back(std::move(axis));
    }
    return block;
  }

  std::vector<std::pair<std::string, std::string>> parse_labels(const toml::node& n) {
    if (!n.is_table()) fail(source_, n.source(), "labels must be a table of \"value\" = \"text\"");
    std::vector<std::pair<std::string, std::string>> out;
    for (auto [k, v] : in_file_order(*n.as_table()))
      out.emplace_back(std::string(k->str()), string_of(*v, "label"));
    return out;
  }

  void check_swept(const Part& p, const toml::node& n, const std::string& key,
                   const std::string& what) {
    auto keys = p.swept_keys();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      fail(source_, n.source(), what + " '" + key + "' is not a key of [grid]");
  }
  void check_metric(const Part& p, const toml::node& n, const std::string& m) {
    if (std::find(p.metrics.begin(), p.metrics.end(), m) == p.metrics.end())
      fail(source_, n.source(), "metric '" + m + "' is not listed in 'metrics'");
  }

  Figure parse_figure(const toml::node& n, const Part& p, int index) {
    if (!n.is_table()) fail(source_, n.source(), "[[figure]] entries must be tables");
    Figure f;
    f.name = p.name + "_fig" + std::to_string(index + 1);
    bool have_y = false;
    for (auto [k, v] : in_file_order(*n.as_table())) {
      std::string key(k->str());
      if (key == "name") {
        f.name = string_of(*v, "figure name");
        if (!valid_name(f.name))
          fail(source_, v->source(), "figure name must be letters, digits, '_', '-' or '.'");
      } else if (key == "title") {
        f.title = string_of(*v, "title");
      } else if (key == "kind") {
        f.kind = string_of(*v, "kind");
        if (f.kind != "lines" && f.kind != "bars")
          fail(source_, v->source(), "figure kind must be \"lines\" or \"bars\", got \"" + f.kind + "\"");
      } else if (key == "x") {
        f.x = string_of(*v, "x");
        check_swept(p, *v, f.x, "x");
      } else if (key == "series") {
        f.series = strings_of(*v, "series");
        for (auto& s : f.series) check_swept(p, *v, s, "series");
      } else if (key == "panel") {
        f.panel = string_of(*v, "panel");
        check_swept(p, *v, f.panel, "panel");
      } else if (key == "y") {
        f.y = strings_of(*v, "y");
        if (f.y.empty()) fail(source_, v->source(), "y needs at least one metric");
        for (auto& m : f.y) check_metric(p, *v, m);
        have_y = true;
      } else if (key == "combine") {
        f.combine = bool_of(*v, "combine");
      } else if (key == "log_y") {
        f.log_y = bool_of(*v, "log_y");
      } else if (key == "x_label") {
        f.x_label = string_of(*v, "x_label");
      } else if (key == "y_label") {
        f.y_label = string_of(*v, "y_label");
      } else if (key == "labels") {
        f.labels = parse_labels(*v);
      } else {
        fail(source_, k->source(), "unknown figure key '" + key + "'");
      }
    }
    if (f.x.empty()) fail(source_, n.source(), "figure needs 'x' (a key of [grid])");
    if (!have_y) fail(source_, n.source(), "figure needs 'y' (metrics)");
    if (f.combine && !f.series.empty())
      fail(source_, n.source(), "a figure with combine = true takes its series from y; drop 'series'");
    for (auto& s : f.series)
      if (s == f.x || s == f.panel)
        fail(source_, n.source(), "series key '" + s + "' is also the figure's x or panel");
    if (!f.panel.empty() && f.panel == f.x)
      fail(source_, n.source(), "panel and x are the same key");
    return f;
  }

  Reference parse_reference(const toml::node& n, const Part& p) {
    if (!n.is_table()) fail(source_, n.source(), "[reference] must be a table");
    Reference r;
    const toml::node* values = nullptr;
    for (auto [k, v] : in_file_order(*n.as_table())) {
      std::string key(k->str());
      if (key == "key") {
        r.key = string_of(*v, "key");
        check_swept(p, *v, r.key, "reference key");
      } else if (key == "metric") {
        r.metric = string_of(*v, "metric");
        check_metric(p, *v, r.metric);
      } else if (key == "label") {
        r.label = string_of(*v, "label");
      } else if (key == "values") {
        values = v;
      } else {
        fail(source_, k->source(), "unknown reference key '" + key + "'");
      }
    }
    if (r.key.empty() || r.metric.empty() || !values)
      fail(source_, n.source(), "[reference] needs key, metric and values");
    if (!values->is_table()) fail(source_, values->source(), "values must be a table");
    for (auto [k, v] : in_file_order(*values->as_table())) {
      if (!v->is_number()) fail(source_, v->source(), "reference values must be numbers");
      r.values.emplace_back(std::string(k->str()), v->value<double>().value());
    }
    return r;
  }

  std::vector<int> parse_layouts(const toml::node& n) {
    std::vector<int> out;
    if (n.is_integer()) {
      int count = int_of(n, "layouts", 1, 10000);
      if (backend_.check) {
        std::string why = backend_.check("layout", std::to_string(count - 1));
        if (!why.empty()) fail(source_, n.source(), "layouts = " + std::to_string(count) + ": " + why);
      }
      for (int i = 0; i < count; ++i) out.push_back(i);
      return out;
    }
    if (!n.is_array() || n.as_array()->empty())
      fail(source_, n.source(), "layouts must be a count or a non-empty array of layout numbers");
    for (auto&& e : *n.as_array()) {
      int l = int_of(e, "layout", 0, 1 << 30);
      if (std::find(out.begin(), out.end(), l) != out.end())
        fail(source_, e.source(), "repeated layout " + std::to_string(l));
      if (backend_.check) {
        std::string why = backend_.check("layout", std::to_string(l));
        if (!why.empty()) fail(source_, e.source(), "bad layout: " + why);
      }
      out.push_back(l);
    }
    return out;
  }

  Part parse_part(const toml::table& root) {
    Part p;
    p.source = source_;
    p.name = default_name();
    const toml::node* figures = nullptr;
    const toml::node* reference = nullptr;
    const toml::node* metrics = nullptr;
    bool have_grid = false;
    for (auto [k, v] : in_file_order(root)) {
      std::string key(k->str());
      if (key == "name") {
        p.name = string_of(*v, "name");
        if (!valid_name(p.name))
          fail(source_, v->source(), "name must be letters, digits, '_', '-' or '.'");
      } else if (key == "title") {
        p.title = string_of(*v, "title");
      } else if (key == "description") {
        p.description = string_of(*v, "description");
      } else if (key == "kind") {
        std::string kind = string_of(*v, "kind");
        if (kind == "run") p.kind = Kind::Run;
        else if (kind == "maze") p.kind = Kind::Maze;
        else fail(source_, v->source(), "kind must be \"run\" or \"maze\", got \"" + kind + "\"");
      } else if (key == "layouts") {
        p.layouts = parse_layouts(*v);
      } else if (key == "repetitions") {
        p.repetitions = int_of(*v, "repetitions", 1, 1000000);
      } else if (key == "metrics") {
        metrics = v;
      } else if (key == "success") {
        p.success = string_of(*v, "success");
        if (p.success != "ok" &&
            std::find(backend_.metric_names.begin(), backend_.metric_names.end(), p.success) ==
                backend_.metric_names.end())
          fail(source_, v->source(),
               "success must be \"ok\" or a metric that is non-zero on success (e.g. \"found\"), got \"" +
                   p.success + "\"");
      } else if (key == "fixed") {
        p.fixed = parse_fixed(*v);
      } else if (key == "grid") {
        have_grid = true;
        if (v->is_table()) {
          p.grid.push_back(parse_block(*v->as_table()));
        } else if (v->is_array_of_tables()) {
          for (auto&& b : *v->as_array()) p.grid.push_back(parse_block(*b.as_table()));
        } else {
          fail(source_, v->source(), "grid must be a table [grid] or tables [[grid]]");
        }
      } else if (key == "figure") {
        figures = v;
      } else if (key == "reference") {
        reference = v;
      } else {
        std::string hint;
        if (std::find(backend_.param_keys.begin(), backend_.param_keys.end(), key) !=
            backend_.param_keys.end())
          hint = " (scenario keys go in [fixed] or [grid])";
        fail(source_, k->source(), "unknown key '" + key + "'" + hint);
      }
    }
    if (!metrics) fail(source_, root.source(), "missing 'metrics' (names of the metrics to summarise)");
    p.metrics = strings_of(*metrics, "metrics");
    if (p.metrics.empty()) fail(source_, metrics->source(), "metrics is empty");
    {
      const toml::array* arr = metrics->as_array();
      for (size_t i = 0; i < p.metrics.size(); ++i) {
        const toml::node& at = arr ? (*arr)[i] : *metrics;
        if (p.metrics[i] != kSuccessShare &&
            std::find(backend_.metric_names.begin(), backend_.metric_names.end(), p.metrics[i]) ==
                backend_.metric_names.end())
          fail(source_, at.source(), "unknown metric '" + p.metrics[i] + "'");
        if (std::find(p.metrics.begin(), p.metrics.begin() + i, p.metrics[i]) !=
            p.metrics.begin() + i)
          fail(source_, at.source(), "repeated metric '" + p.metrics[i] + "'");
      }
    }
    if (!have_grid) p.grid.push_back({});
    if (p.kind == Kind::Maze) p.repetitions = 1;
    // A key swept in some block must not be fixed; a key must not be
    // swept twice in one block.
    for (auto& block : p.grid) {
      std::set<std::string> seen;
      for (auto& axis : block) {
        if (!seen.insert(axis.key).second)
          fail(source_, root.source(), "key '" + axis.key + "' appears twice in one [[grid]] block");
        for (auto& [fk, fv] : p.fixed)
          if (fk == axis.key)
            fail(source_, root["fixed"].node()->source(),
                 "key '" + fk + "' is both fixed and swept in [grid]");
      }
    }
    if (figures) {
      if (!figures->is_array_of_tables())
        fail(source_, figures->source(), "figures are written [[figure]]");
      int i = 0;
      std::set<std::string> names;
      for (auto&& f : *figures->as_array()) {
        p.figures.push_back(parse_figure(f, p, i++));
        if (!names.insert(p.figures.back().name).second)
          fail(source_, f.source(), "repeated figure name '" + p.figures.back().name + "'");
      }
    }
    if (reference) p.reference = parse_reference(*reference, p);
    return p;
  }

  Experiment parse_composite(const toml::table& root, Experiment ex, int depth) {
    if (depth > 4) fail(source_, root.source(), "includes nested too deeply");
    std::optional<int> layouts, reps;
    const toml::node* include = nullptr;
    for (auto [k, v] : in_file_order(root)) {
      std::string key(k->str());
      if (key == "name") {
        ex.name = string_of(*v, "name");
        if (!valid_name(ex.name))
          fail(source_, v->source(), "name must be letters, digits, '_', '-' or '.'");
      } else if (key == "title") {
        ex.title = string_of(*v, "title");
      } else if (key == "description") {
        // shown nowhere else; accepted for documentation
      } else if (key == "include") {
        include = v;
      } else if (key == "layouts") {
        layouts = int_of(*v, "layouts", 1, 10000);
      } else if (key == "repetitions") {
        reps = int_of(*v, "repetitions", 1, 1000000);
      } else {
        fail(source_, k->source(),
             "unknown key '" + key + "' in a composite experiment (one with 'include')");
      }
    }
    auto names = strings_of(*include, "include");
    if (names.empty()) fail(source_, include->source(), "include is empty");
    std::set<std::string> part_names;
    const toml::array* arr = include->as_array();
    for (size_t i = 0; i < names.size(); ++i) {
      const toml::node& at = arr ? (*arr)[i] : *include;
      Experiment sub;
      try {
        if (const Builtin* b = find_builtin(names[i])) {
          Parser sp("builtin:" + names[i], backend_, "");
          sub = sp.parse(b->toml, depth + 1);
        } else {
          fs::path path = fs::path(names[i]);
          if (path.is_relative() && !dir_.empty()) path = fs::path(dir_) / path;
          const TextFile f = read_text_file(path.string(), kMaxExperimentFileBytes);
          if (!f.error.empty() && !fs::exists(path))
            fail(source_, at.source(), "include '" + names[i] + "' is neither a built-in experiment nor a readable file");
          if (!f.error.empty()) fail(source_, at.source(), "include '" + names[i] + "': " + f.error);
          Parser sp(path.string(), backend_, path.parent_path().string());
          sub = sp.parse(f.text, depth + 1);
        }
      } catch (const SweepError& e) {
        if (std::string(e.what()).rfind(place(source_, at.source()), 0) == 0) throw;
        throw SweepError(std::string(e.what()) + " (included from " + place(source_, at.source()) + ")");
      }
      for (auto& part : sub.parts) {
        if (!part_names.insert(part.name).second)
          fail(source_, at.source(), "part '" + part.name + "' is included twice");
        ex.parts.push_back(std::move(part));
      }
    }
    for (auto& part : ex.parts) {
      if (layouts) {
        part.layouts.clear();
        for (int l = 0; l < *layouts; ++l) part.layouts.push_back(l);
      }
      if (reps && part.kind == Kind::Run) part.repetitions = *reps;
    }
    return ex;
  }

  std::string source_;
  const Backend& backend_;
  std::string dir_;
};

}  // namespace

std::vector<std::string> Part::swept_keys() const {
  std::vector<std::string> out;
  for (auto& block : grid)
    for (auto& axis : block)
      if (std::find(out.begin(), out.end(), axis.key) == out.end()) out.push_back(axis.key);
  return out;
}

Experiment parse_experiment(std::string_view toml_text, const std::string& source,
                            const Backend& backend, const std::string& dir) {
  Parser p(source, backend, dir);
  return p.parse(toml_text, 0);
}

Experiment load_experiment(const std::string& name_or_path, const Backend& backend) {
  if (const Builtin* b = find_builtin(name_or_path))
    return parse_experiment(b->toml, "builtin:" + std::string(b->name), backend);
  const TextFile f = read_text_file(name_or_path, kMaxExperimentFileBytes);
  if (!f.error.empty()) {
    if (!fs::exists(name_or_path))
      throw SweepError(name_or_path +
                       ": no such built-in experiment or readable file (antsar sweep --list shows "
                       "the built-ins)");
    throw SweepError(f.error);
  }
  return parse_experiment(f.text, name_or_path, backend, fs::path(name_or_path).parent_path().string());
}

void apply_overrides(Experiment& e, const Overrides& o, const Backend& backend) {
  if (o.layouts && (*o.layouts < 1 || *o.layouts > 10000))
    throw SweepError("--layouts must be in [1, 10000]");
  if (o.layouts && backend.check) {
    std::string why = backend.check("layout", std::to_string(*o.layouts - 1));
    if (!why.empty()) throw SweepError("--layouts " + std::to_string(*o.layouts) + ": " + why);
  }
  if (o.repetitions && (*o.repetitions < 1 || *o.repetitions > 1000000))
    throw SweepError("--reps must be in [1, 1000000]");
  for (auto& [k, v] : o.set) {
    if (k == "seed" || k == "layout")
      throw SweepError("--set " + k + ": set by the sweep itself (use --layouts for layouts)");
    if (std::find(backend.param_keys.begin(), backend.param_keys.end(), k) ==
        backend.param_keys.end())
      throw SweepError("--set " + k + "=" + v + ": unknown scenario key '" + k + "'");
    if (backend.check) {
      std::string why = backend.check(k, v);
      if (!why.empty()) throw SweepError("--set " + k + "=" + v + ": " + why);
    }
  }
  for (auto& part : e.parts) {
    if (o.layouts) {
      part.layouts.clear();
      for (int l = 0; l < *o.layouts; ++l) part.layouts.push_back(l);
    }
    if (o.repetitions && part.kind == Kind::Run) part.repetitions = *o.repetitions;
    for (const Param& kv : o.set) {
      const std::string& k = kv.first;
      const std::string& v = kv.second;
      auto swept = part.swept_keys();
      if (std::find(swept.begin(), swept.end(), k) != swept.end())
        throw SweepError("--set " + k + ": '" + k + "' is swept by part '" + part.name + "'");
      auto it = std::find_if(part.fixed.begin(), part.fixed.end(),
                             [&](const Param& p) { return p.first == k; });
      if (it != part.fixed.end()) it->second = v;
      else part.fixed.emplace_back(k, v);
    }
  }
}

}  // namespace antsar::sweep
