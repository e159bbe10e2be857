// What an agent senses where it stands: the only view of the world its
// decision logic ever gets (it never reads the maze).
#pragma once

#include <cstdint>

#include "world/cell.h"

namespace antsar {

struct Sense {
  Cell pos;               // where the agent stands
  uint8_t open_mask = 0;  // bit (d-1) set if the neighbour in Dir d is open (E,W,N,S)
  double rssi = 0.0;      // beacon strength here, dBm
  bool on_target = false;

  bool open(Dir d) const {
    return d == Dir::Stay || (open_mask >> (static_cast<int>(d) - 1) & 1u);
  }
};

}  // namespace antsar
