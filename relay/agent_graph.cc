#include "relay/agent_graph.h"

#include <algorithm>

namespace antsar {

AgentGraph::AgentGraph(const LinkTable& links, std::span<const Cell> positions, Cell base,
                       const std::vector<bool>& alive)
    : adj_(positions.size() + 1) {
  const Grid& grid = links.grid();
  const int n = static_cast<int>(positions.size());
  // Bucket the nodes (agents and S) by cell: head[cell] -> first node,
  // next[node] -> following node in the same cell.
  std::vector<int> head(grid.size(), -1), next(n + 1, -1);
  auto add_node = [&](int node, Cell c) {
    if (!grid.inside(c)) return;
    const int idx = grid.index(c);
    next[node] = head[idx];
    head[idx] = node;
  };
  for (int i = n - 1; i >= 0; --i) {
    if (alive.empty() || alive[i]) add_node(i, positions[i]);
  }
  add_node(n, base);
  auto cell_of = [&](int node) { return node == n ? base : positions[node]; };
  for (int a = 0; a <= n; ++a) {
    if (a < n && !alive.empty() && !alive[a]) continue;
    const Cell c = cell_of(a);
    if (!grid.open(c)) continue;
    for (const LinkTable::Link& l : links.links(grid.index(c))) {
      for (int b = head[l.cell]; b >= 0; b = next[b]) {
        if (b != a) adj_[a].push_back({b, l.cost});
      }
    }
    std::sort(adj_[a].begin(), adj_[a].end(), [](const Edge& x, const Edge& y) { return x.to < y.to; });
  }
}

double AgentGraph::cost(int a, int b) const {
  const auto& e = adj_[a];
  auto it = std::lower_bound(e.begin(), e.end(), b, [](const Edge& x, int id) { return x.to < id; });
  return it != e.end() && it->to == b ? it->cost : -1.0;
}

}  // namespace antsar
