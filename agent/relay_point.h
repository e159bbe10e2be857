// The relay point an agent names when it becomes the last stopped agent L
// (SPEC section 4, relay_motion = recruit): the cell farthest along its own
// way home to which it links, judging walls from its own map (a cell it does
// not know counts as a wall; the base counts as open). Agents that know the
// point fly to it, so the next relay is stopped there and hops stay long.
#pragma once

#include <optional>
#include <span>

#include "agent/pheromone_map.h"
#include "world/cell.h"
#include "world/radio.h"

namespace antsar {

struct RelayPoint {
  Cell cell;
  int home_distance = 0;  // steps from the point to the base along the way home
  friend bool operator==(const RelayPoint&, const RelayPoint&) = default;
};

// `home` is the agent's way home: home[0] its own cell, home.back() the base
// (home_path()). Empty if `home` is empty.
std::optional<RelayPoint> relay_point(const PheromoneMap& map, int width, std::span<const Cell> home,
                                      const RadioParams& radio);

}  // namespace antsar
