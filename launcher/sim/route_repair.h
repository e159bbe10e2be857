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

// Ticks the route spent broken, summed over `repairs`; one never repaired
// counts to `run_ticks`, the run's end.
inline double broken_ticks(const std::vector<RouteRepair>& repairs, int64_t run_ticks) {
  double t = 0;
  for (const RouteRepair& x : repairs) t += static_cast<double>((x.repaired >= 0 ? x.repaired : run_ticks) - x.broke);
  return t;
}

}  // namespace antsar
