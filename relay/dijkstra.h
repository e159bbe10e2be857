// Cheapest paths on the agent graph.
#pragma once

#include <span>
#include <vector>

#include "relay/agent_graph.h"

namespace antsar {

struct Route {
  std::vector<int> nodes;  // from src to dst inclusive; empty if unreachable
  double cost = 0.0;       // sum of edge costs
};

// Dijkstra from src to dst using only nodes with usable[node] true (src and
// dst are always usable; an empty vector allows every node). Ties are broken
// deterministically: nodes leave the queue in (distance, id) order and a
// path is only replaced by a strictly cheaper one.
Route cheapest_path(const AgentGraph& g, int src, int dst, const std::vector<bool>& usable = {});

}  // namespace antsar
