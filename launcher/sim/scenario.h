// A scenario: every parameter of a run (SPEC's defaults), settable by name
// from a TOML file, the command line or a sweep grid through one table of
// keys, so the three can never disagree.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "launcher/sim/fault_schedule.h"
#include "agent/energy.h"
#include "agent/model.h"
#include "relay/relay_rules.h"
#include "world/cell.h"
#include "world/grid.h"
#include "world/radio.h"

namespace antsar {

struct Scenario {
  // Maze: a preset layout, or a maze file (which wins when set).
  std::string preset = "M1";
  int layout = 0;
  std::string maze_file;
  double braid = 0.0;
  std::optional<Cell> base;    // default: the maze's own (1,1) / S
  std::optional<Cell> target;  // default: the maze's own (W-2,H-2) / T

  int agents = 100;
  ModelParams model;
  EnergyParams energy;
  RadioParams radio;
  bool sharing = true;

  uint64_t seed = 1;
  int64_t max_ticks = 100000;
  // The last phase to run: "search" ends the run at discovery, "relay" when
  // the chain closes, "return" (the default) when every released agent is
  // home. ok then means that phase was reached.
  std::string stop_after = "return";
  // Phase II readings: relay_rule and relay_motion (relay/relay_rules.h).
  RelayRules relay;
  // Ticks from discovery before an open chain fails; 0 = only max_ticks.
  int64_t max_relay_ticks = 0;
  // What goes wrong, and when (launcher/sim/fault_schedule.h); none by default.
  std::vector<FaultSpec> faults;
};

// "file:line:col: message", one line.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParamInfo {
  std::string key;
  std::string help;
};
// Every settable key with a one-line help text (includes the default).
const std::vector<ParamInfo>& scenario_keys();

// Sets `key` from its text form ("M3", "0.5", "true", "3,4" for a cell).
// Returns an empty string on success, else the reason (unknown key, bad
// value, out of range).
std::string set_param(Scenario& s, std::string_view key, std::string_view value);
// The text form of a key's current value ("" for an unset optional).
std::string get_param(const Scenario& s, std::string_view key);

// Loads a TOML scenario: flat keys as in scenario_keys(); unknown keys and
// bad or out-of-range values are rejected with file:line:col.
// A scenario file holds at most this many bytes (every key fits in 4 KB).
inline constexpr size_t kMaxScenarioFileBytes = 1 << 20;
Scenario load_scenario(const std::string& path, Scenario base = {});
Scenario parse_scenario(std::string_view toml_text, const std::string& source, Scenario base = {});

// The TOML text of a scenario: every key, so that parse_scenario() of it
// gives back the same scenario (how antsar run hands it to its processes).
std::string scenario_toml(const Scenario& s);

// A problem found across fields, and the key it is placed at.
struct ScenarioCheck {
  std::string key;
  std::string message;
};
// Cross-field checks that need no maze: the range, a preset that exists,
// the model's weights within what a double holds (nullopt if fine).
std::optional<ScenarioCheck> check_scenario_key(const Scenario& s);
// The same as one line, "key: message" (empty if fine).
std::string check_scenario(const Scenario& s);
// The base and target cells against the maze (open, not the same cell);
// nullopt if fine, or if the maze itself cannot be loaded (its own error
// comes where it is loaded).
std::optional<ScenarioCheck> check_scenario_cells(const Scenario& s);

// What a run of the scenario on maze `g` allocates at most, in bytes, by
// part: an estimate from the sizes alone, made before anything is allocated.
struct ScenarioFootprint {
  double links = 0, pairs = 0, maps = 0, total = 0;
};
ScenarioFootprint scenario_footprint(const Scenario& s, const Grid& g);
// The most a run may take: half this machine's physical memory.
double memory_budget_bytes();

// Builds the maze a scenario names: the maze file or the preset layout, with
// base/target overrides applied and validated, and refuses a scenario whose
// footprint exceeds the memory budget. Throws ScenarioError / MazeError.
Grid scenario_grid(const Scenario& s);

}  // namespace antsar
