// Depth (SPEC section 4): 0 for an agent that links to S, else 1 + the
// smallest depth among its neighbours; kInfiniteDepth if it cannot reach S.
#pragma once

#include <climits>
#include <vector>

#include "relay/agent_graph.h"

namespace antsar {

inline constexpr int kInfiniteDepth = INT_MAX;

// One entry per agent (S itself is not included).
std::vector<int> depths(const AgentGraph& g);

}  // namespace antsar
