#include "relay/dijkstra.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace antsar {

Route cheapest_path(const AgentGraph& g, int src, int dst, const std::vector<bool>& usable) {
  const int n = g.nodes();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> parent(n, -1);
  std::vector<bool> done(n, false);
  auto ok = [&](int v) { return v == src || v == dst || usable.empty() || usable[v]; };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[src] = 0.0;
  queue.push({0.0, src});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (done[v]) continue;
    done[v] = true;
    if (v == dst) break;
    for (const Edge& e : g.edges(v)) {
      if (!ok(e.to) || done[e.to]) continue;
      const double nd = d + e.cost;
      if (nd < dist[e.to]) {
        dist[e.to] = nd;
        parent[e.to] = v;
        queue.push({nd, e.to});
      }
    }
  }
  Route r;
  if (!done[dst]) return r;
  for (int v = dst; v != -1; v = parent[v]) r.nodes.push_back(v);
  std::reverse(r.nodes.begin(), r.nodes.end());
  r.cost = dist[dst];
  return r;
}

}  // namespace antsar
