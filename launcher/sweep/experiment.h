// An experiment definition: a parameter grid over scenario keys, layouts,
// repetitions, the metrics to summarise and the figures to draw. Read from a
// TOML file or one of the built-in definitions (the same TOML text, so both
// go through one parser). Invalid definitions are rejected with
// "file:line:col: message".
//
// Schema (every key optional unless marked):
//   name = "models"             # default: the file's stem
//   title = "..."  description = "..."
//   kind = "run" | "maze"       # "maze": build the maze only (complexity)
//   layouts = 10 | [0, 3, 7]    # a count (layouts 0..n-1) or a list
//   repetitions = 30            # runs per (setting, layout); 1 for "maze"
//   metrics = ["phase1.team_steps", ...]   (required; Backend::metric_names,
//                               # or "success_share": the share of a setting's
//                               # runs that count as successful, 0..1)
//   success = "ok" | "found" | ...  # when a run counts as successful for the
//                               # statistics: "ok" (the run's status: the whole
//                               # mission), or a metric that must be non-zero
//                               # (e.g. "found" for Phase I figures)
//   [fixed]   key = value       # scenario keys held for every setting
//   [grid]    key = [v1, v2]    # swept scenario keys (cartesian product);
//   [[grid]]  ...               #   or several blocks, whose union is swept
//   [[figure]] name, title, kind = "lines"|"bars", x = "key",
//              series = ["key", ...], panel = "key", y = ["metric", ...],
//              combine = false (y metrics as the series of one chart),
//              log_y = false, x_label, y_label, labels = { "value" = "text" }
//   [reference] key, metric, label, values = { "value" = number }
//              (a column of published numbers beside the table, e.g. Table 1)
// A composite experiment has instead: name, title, include = ["table1", ...]
// (built-in names or paths relative to the file), and optional layouts /
// repetitions that override every part's.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "launcher/sweep/backend.h"

namespace antsar::sweep {

// The pseudo-metric "share of runs that succeeded" (every run counts: 1 or 0).
inline constexpr const char* kSuccessShare = "success_share";

// "file:line:col: message" (or "source: message" where there is no place).
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};
// One block of the grid: the cartesian product of its axes (first axis
// outermost, in file order).
using GridBlock = std::vector<GridAxis>;

struct Figure {
  std::string name;                  // file stem of the chart(s)
  std::string title;
  std::string kind = "lines";        // "lines" or "bars"
  std::string x;                     // a swept key
  std::vector<std::string> series;   // swept keys; their combination is a series
  std::string panel;                 // a swept key: one chart per value ("" = none)
  std::vector<std::string> y;        // metrics; one chart each unless combine
  bool combine = false;
  bool log_y = false;
  std::string x_label, y_label;
  std::vector<std::pair<std::string, std::string>> labels;  // value -> display text
};

struct Reference {
  std::string key;     // a swept key
  std::string metric;  // one of the metrics
  std::string label = "reference";
  std::vector<std::pair<std::string, double>> values;  // key value -> number
};

struct Part {
  std::string name;
  std::string title;
  std::string description;
  std::string source;  // where it was read from
  Kind kind = Kind::Run;
  std::vector<int> layouts{0};
  int repetitions = 1;
  std::vector<std::string> metrics;
  std::string success = "ok";
  Params fixed;
  std::vector<GridBlock> grid;
  std::vector<Figure> figures;
  std::optional<Reference> reference;

  // The swept keys over all blocks, in order of first appearance.
  std::vector<std::string> swept_keys() const;
};

struct Experiment {
  std::string name;
  std::string title;
  std::string source;
  std::vector<Part> parts;  // one for a simple experiment
};

// Parses an experiment. `source` names it in messages (a path, or
// "builtin:NAME"); `dir` resolves includes of files (empty: the cwd).
Experiment parse_experiment(std::string_view toml_text, const std::string& source,
                            const Backend& backend, const std::string& dir = "");

// NAME is a built-in definition, else a path to a TOML file.
// An experiment file (and each file it includes) holds at most this many bytes.
inline constexpr size_t kMaxExperimentFileBytes = 1 << 20;
Experiment load_experiment(const std::string& name_or_path, const Backend& backend);

struct Builtin {
  const char* name;
  const char* title;
  const char* toml;
};
const std::vector<Builtin>& builtins();
const Builtin* find_builtin(std::string_view name);

// Command-line overrides, applied to every part.
struct Overrides {
  std::optional<int> layouts;      // layouts 0..n-1
  std::optional<int> repetitions;  // ignored by maze parts
  Params set;                      // fixed keys (must not be swept)
};
// Throws SweepError on a bad override.
void apply_overrides(Experiment& e, const Overrides& o, const Backend& backend);

}  // namespace antsar::sweep
