// The result antsar sim gives for a scenario, to hold an emulation's
// against (the JSON without its "engine" block).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process_util.h"

namespace antsar::test {

inline nlohmann::json sim_result(const std::vector<std::string>& scenario_flags, const std::string& name) {
  const std::string path = testing::TempDir() + name + ".json";
  std::vector<std::string> a = {bin("antsar"), "sim", "--json", path, "--quiet"};
  a.insert(a.end(), scenario_flags.begin(), scenario_flags.end());
  Proc p = start(a, testing::TempDir() + name + ".log");
  wait_for(p, std::chrono::seconds(60));
  nlohmann::json r = nlohmann::json::parse(slurp(path));
  r.erase("engine");
  return r;
}

}  // namespace antsar::test
