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
  // Chosen without a branch on the move: moves are random.
  double apply(Dir move, const EnergyParams& e) {
    const int m = static_cast<int>(move), h = static_cast<int>(heading);
    const double costs[5] = {e.hover, e.start, e.forward, e.backward, e.turn};
    int k = 4;                                        // a turn
    k = m == static_cast<int>(opposite(heading)) ? 3 : k;
    k = m == h ? 2 : k;
    k = at_rest ? 1 : k;
    k = move == Dir::Stay ? 0 : k;
    heading = move == Dir::Stay ? heading : move;
    at_rest = at_rest && move == Dir::Stay;
    return costs[k];
  }
};

}  // namespace antsar
