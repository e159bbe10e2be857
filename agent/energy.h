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
  // Chosen by arithmetic, not by branch or select (which the compiler
  // makes a branch): moves are random.
  double apply(Dir move, const EnergyParams& e) {
    const int m = static_cast<int>(move), h = static_cast<int>(heading);
    const double costs[5] = {e.hover, e.start, e.forward, e.backward, e.turn};
    const int stay = move == Dir::Stay;
    // The heading is never Stay: its opposite is ((h - 1) ^ 1) + 1 (east-west, north-south).
    const int forward = m == h, backward = m == ((h - 1) ^ 1) + 1;  // never both
    int k = 4 - 2 * forward - backward;  // forward 2, backward 3, a turn 4
    k -= (k - 1) * static_cast<int>(at_rest);  // from rest: 1
    k *= 1 - stay;                             // a hover: 0
    heading = static_cast<Dir>(h + (m - h) * (1 - stay));
    at_rest = at_rest && stay;
    return costs[k];
  }
};

}  // namespace antsar
