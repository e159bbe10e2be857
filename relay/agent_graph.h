// The radio graph of a team: nodes 0..N-1 are agents, node N is the base
// station S; an edge joins two nodes whose cells link (world/link_table.h),
// weighted by the link cost. Invariant: adjacency lists are sorted by node id
// and symmetric; no self loops.
#pragma once

#include <span>
#include <vector>

#include "world/cell.h"
#include "world/link_table.h"

namespace antsar {

struct Edge {
  int to;
  double cost;
};

class AgentGraph {
 public:
  // positions[i] is agent i's cell; alive[i] false drops agent i (no edges).
  AgentGraph(const LinkTable& links, std::span<const Cell> positions, Cell base,
             const std::vector<bool>& alive = {});

  int agents() const { return static_cast<int>(adj_.size()) - 1; }
  int base() const { return agents(); }  // node id of S
  int nodes() const { return static_cast<int>(adj_.size()); }
  std::span<const Edge> edges(int node) const { return adj_[node]; }
  // Cost of the edge a-b, or a negative number if none.
  double cost(int a, int b) const;
  bool linked(int a, int b) const { return cost(a, b) >= 0.0; }

 private:
  std::vector<std::vector<Edge>> adj_;
};

}  // namespace antsar
