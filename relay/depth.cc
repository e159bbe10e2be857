#include "relay/depth.h"

#include <deque>

namespace antsar {

std::vector<int> depths(const AgentGraph& g) {
  std::vector<int> depth(g.agents(), kInfiniteDepth);
  std::deque<int> queue;
  for (const Edge& e : g.edges(g.base())) {
    depth[e.to] = 0;
    queue.push_back(e.to);
  }
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (const Edge& e : g.edges(v)) {
      if (e.to == g.base() || depth[e.to] != kInfiniteDepth) continue;
      depth[e.to] = depth[v] + 1;
      queue.push_back(e.to);
    }
  }
  return depth;
}

}  // namespace antsar
