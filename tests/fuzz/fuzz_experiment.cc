// libFuzzer target: the experiment parser of antsar sweep
// (launcher/sweep/experiment.h) against the in-process backend. Any input
// either parses or throws SweepError; a parsed experiment can be planned.
#include <cstdint>
#include <string>
#include <string_view>

#include "launcher/sweep/engine_backend.h"
#include "launcher/sweep/experiment.h"
#include "launcher/sweep/plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const antsar::sweep::Backend backend = antsar::sweep::engine_backend();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // Includes resolve against a folder that holds nothing.
    antsar::sweep::Experiment e = antsar::sweep::parse_experiment(text, "fuzz.toml", backend, "/nonexistent-antsar-fuzz");
    (void)antsar::sweep::make_plan(e, backend);
  } catch (const antsar::sweep::SweepError&) {
  }
  return 0;
}
