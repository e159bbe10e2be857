#include "launcher/sim/scenario_options.h"

#include <algorithm>

namespace antsar {

ScenarioOptions::ScenarioOptions(CLI::App& cmd, Scenario defaults) : defaults_(std::move(defaults)) {
  cmd.add_option("--scenario", scenario_file_, "TOML scenario file (flags given here override it)")
      ->check(CLI::ExistingFile);
  for (const ParamInfo& k : scenario_keys()) {
    std::string dashed = k.key;
    std::replace(dashed.begin(), dashed.end(), '_', '-');
    std::string names = "--" + dashed;
    if (dashed != k.key) names += ",--" + k.key;
    std::string* slot = &values_[k.key];
    cmd.add_option_function<std::string>(names, [slot](const std::string& v) { *slot = v.empty() ? "\x01" : v; },
                                         k.help)
        ->type_name(k.key == "base" || k.key == "target" ? "X,Y" : "VALUE")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  }
}

Scenario ScenarioOptions::resolve() const {
  Scenario s = defaults_;
  if (!scenario_file_.empty()) s = load_scenario(scenario_file_, s);
  for (const auto& [key, text] : values_) {
    if (text.empty()) continue;
    const std::string value = text == "\x01" ? std::string() : text;
    std::string err = set_param(s, key, value);
    std::string flag = key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    if (!err.empty()) throw ScenarioError("--" + flag + ": " + err);
  }
  // A cross-field problem names the flag when the key came from one.
  if (const auto c = check_scenario_key(s)) {
    const auto it = values_.find(c->key);
    std::string flag = c->key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw ScenarioError((it != values_.end() && !it->second.empty() ? "--" + flag : c->key) + ": " + c->message);
  }
  return s;
}

}  // namespace antsar
