// Energy per tick (SPEC section 3): hover 0.5, a step in the current heading
// 1, a 90-degree turn 1.5, a step backwards 2; the first step from rest 1.
#pragma once

#include "world/cell.h"

namespace antsar {

struct EnergyParams {
  double hover = 0.5;
  double forward = 1.0;
  double turn = 1.5;
  double backward = 2.0;
  double start = 1.0;
};

// The motion state energy depends on: a heading, and whether the agent has
// ever stepped (agents start at rest, heading east).
struct Motion {
  Dir heading = Dir::East;
  bool at_rest = true;

  // Cost of doing `move` (Stay = hover) and the motion state after it.
  double apply(Dir move, const EnergyParams& e);
};

}  // namespace antsar
