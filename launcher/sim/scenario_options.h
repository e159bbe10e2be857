// Command-line options for every scenario key (generated from the key table),
// shared by `antsar sim` and `antsar run`: defaults < --scenario FILE < flags.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <string>

#include "launcher/sim/scenario.h"

namespace antsar {

class ScenarioOptions {
 public:
  // Adds --scenario and one --<key> option per scenario key to `cmd`;
  // `defaults` is what a key not given anywhere takes.
  explicit ScenarioOptions(CLI::App& cmd, Scenario defaults = {});
  // The resolved scenario; throws ScenarioError naming the file or flag.
  Scenario resolve() const;

 private:
  Scenario defaults_;
  std::string scenario_file_;
  std::map<std::string, std::string> values_;  // key -> text given on the command line
};

}  // namespace antsar
