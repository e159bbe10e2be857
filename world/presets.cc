#include "world/presets.h"

#include <stdexcept>

#include "world/generator.h"
#include "world/rng.h"

namespace antsar {

namespace {

// p calibrated by world/tools/calibrate_presets.cc (antsar_calibrate) so that
// the mean complexity over layouts 0..9 is within 10% of the paper's value;
// tests/world/presets_test.cc checks it.
constexpr Preset kPresets[] = {
    {"M1", 27, 27, 22.0, 0.53},
    {"M2", 39, 39, 47.0, 0.80},
    {"M3", 51, 51, 81.0, 0.95},
    {"M4", 63, 63, 129.0, 0.94},
    {"M5", 75, 75, 210.0, 0.99},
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

uint64_t layout_seed(const Preset& preset, int layout) {
  return mix_seed(hash_name(preset.name), static_cast<uint64_t>(layout));
}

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
