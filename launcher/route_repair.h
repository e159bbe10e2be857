// One repair of the relay route (beyond the paper): a route agent died after
// the chain closed. Mission keeps them; results list them.
#pragma once

#include <cstdint>
#include <vector>

namespace antsar {

struct RouteRepair {
  int agent = -1;          // the route agent that died
  int64_t broke = -1;      // the tick its death was seen
  int64_t repaired = -1;   // the tick the route linked up again (-1: never)
  std::vector<int> route;  // the new route, victim to base (empty while broken)
};

}  // namespace antsar
