// libFuzzer target: the scenario parser (launcher/sim/scenario.h) and the
// checks made before a run starts. Any input either parses or throws
// ScenarioError / MazeError; a scenario that parses survives its checks and
// round-trips through scenario_toml() unchanged.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "launcher/sim/scenario.h"
#include "world/maze_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  antsar::Scenario s;
  try {
    s = antsar::parse_scenario(text, "fuzz.toml");
  } catch (const antsar::ScenarioError&) {
    return 0;
  } catch (const antsar::MazeError&) {
    return 0;
  }
  (void)antsar::check_scenario(s);
  try {
    (void)antsar::check_scenario_cells(s);
  } catch (const antsar::MazeError&) {
  }
  const std::string once = antsar::scenario_toml(s);
  if (antsar::scenario_toml(antsar::parse_scenario(once, "again.toml")) != once) std::abort();
  return 0;
}
