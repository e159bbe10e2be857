// The paper's maze presets (Table 1) and their ten fixed layouts each.
// Invariant: preset + layout (+ braid) determine the grid bit for bit; the
// run seed never changes a preset layout.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "world/grid.h"

namespace antsar {

struct Preset {
  const char* name;
  int width;
  int height;
  double paper_complexity;  // 0 where the paper gives none (B8, B15)
  double p;                 // growing-tree p, calibrated (see tests/presets_test)
};

inline constexpr int kLayoutsPerPreset = 10;

std::span<const Preset> presets();
// nullptr if no preset has that name (case-sensitive: "M1".."M5", "B8", "B15").
const Preset* find_preset(const std::string& name);
// The generator seed of a layout: a stable hash of (name, layout)
// (world/seeds.h).
uint64_t layout_seed(const Preset& preset, int layout);
// layout in [0, kLayoutsPerPreset).
Grid make_preset(const Preset& preset, int layout, double braid = 0.0);

}  // namespace antsar
