#include "agent/energy.h"

namespace antsar {

double Motion::apply(Dir move, const EnergyParams& e) {
  if (move == Dir::Stay) return e.hover;
  double cost;
  if (at_rest) {
    cost = e.start;
  } else if (move == heading) {
    cost = e.forward;
  } else if (move == opposite(heading)) {
    cost = e.backward;
  } else {
    cost = e.turn;
  }
  heading = move;
  at_rest = false;
  return cost;
}

}  // namespace antsar
