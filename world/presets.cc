#include "world/presets.h"

#include <stdexcept>

#include "world/generator.h"
#include "world/seeds.h"

namespace antsar {

namespace {

// p calibrated by world/tools/calibrate_presets.cc (antsar_calibrate) so that
// the mean complexity over layouts 0..9 is within 10% of the paper's value;
// tests/world/presets_test.cc checks it. Measured means (paper):
// M1 21.3 (22), M2 47.8 (47), M3 77.6 (81), M4 122.4 (129), M5 212.3 (210).
// The mean over 10 layouts is noisy in p; the tool picks p on the trend.
// B8 and B15 have no paper complexity; p = 0.8 is a middle setting.
constexpr Preset kPresets[] = {
    {"M1", 27, 27, 22.0, 0.57},
    {"M2", 39, 39, 47.0, 0.88},
    {"M3", 51, 51, 81.0, 0.935},
    {"M4", 63, 63, 129.0, 0.94},
    {"M5", 75, 75, 210.0, 0.995},
    {"B8", 17, 17, 0.0, 0.80},
    {"B15", 31, 31, 0.0, 0.80},
};

}  // namespace

std::span<const Preset> presets() { return kPresets; }

const Preset* find_preset(const std::string& name) {
  for (const Preset& p : kPresets) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

uint64_t layout_seed(const Preset& preset, int layout) { return layout_seed(preset.name, layout); }

Grid make_preset(const Preset& preset, int layout, double braid) {
  if (layout < 0 || layout >= kLayoutsPerPreset) {
    throw std::out_of_range("make_preset: layout must be in [0, " + std::to_string(kLayoutsPerPreset) + ")");
  }
  GeneratorParams gp;
  gp.width = preset.width;
  gp.height = preset.height;
  gp.p = preset.p;
  gp.braid = braid;
  gp.seed = layout_seed(preset, layout);
  return generate_maze(gp);
}

}  // namespace antsar
