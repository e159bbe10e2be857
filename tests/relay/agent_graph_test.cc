#include "relay/agent_graph.h"

#include <gtest/gtest.h>

#include "tests/relay/relay_test_util.h"

namespace antsar {
namespace {

using namespace relay_test;

TEST(AgentGraph, EdgesAreTheLinkTableBetweenNodeCells) {
  Rng rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const WallModel walls = trial % 2 ? WallModel::Penetrable : WallModel::Impenetrable;
    Scene s(random_room(rng, 12, 9, 0.2), radio(walls));
    const int n = 1 + static_cast<int>(rng.below(15));
    const auto pos = random_positions(rng, s.grid, n);
    std::vector<bool> alive(static_cast<size_t>(n));
    for (auto&& a : alive) a = rng.below(5) != 0;
    const AgentGraph g(s.links, pos, s.grid.base(), alive);
    ASSERT_EQ(g.agents(), n);
    ASSERT_EQ(g.base(), n);
    ASSERT_EQ(g.nodes(), n + 1);
    auto cell = [&](int v) { return v == n ? s.grid.base() : pos[static_cast<size_t>(v)]; };
    auto live = [&](int v) { return v == n || alive[static_cast<size_t>(v)]; };
    for (int a = 0; a <= n; ++a) {
      const auto edges = g.edges(a);
      for (size_t k = 1; k < edges.size(); ++k) ASSERT_LT(edges[k - 1].to, edges[k].to) << "unsorted";
      for (const Edge& e : edges) ASSERT_NE(e.to, a) << "self loop";
      if (!live(a)) {
        EXPECT_TRUE(edges.empty()) << "dead agent " << a << " has edges";
      }
      for (int b = 0; b <= n; ++b) {
        if (b == a) continue;
        const double expected =
            live(a) && live(b) ? s.links.cost(s.grid.index(cell(a)), s.grid.index(cell(b))) : -1.0;
        if (expected < 0) {
          ASSERT_FALSE(g.linked(a, b)) << a << "-" << b;
        } else {
          ASSERT_EQ(g.cost(a, b), expected) << a << "-" << b;
        }
        ASSERT_EQ(g.cost(a, b), g.cost(b, a)) << "asymmetric " << a << "-" << b;
      }
    }
  }
}

TEST(AgentGraph, SharedCellsLinkAtTheSelfCost) {
  Scene imp(room(8, 8), radio(WallModel::Impenetrable));
  Scene pen(room(8, 8), radio(WallModel::Penetrable));
  const std::vector<Cell> pos = {{3, 3}, {3, 3}, {1, 1}};
  const AgentGraph g(imp.links, pos, {1, 1});
  EXPECT_EQ(g.cost(0, 1), 0.0);
  EXPECT_EQ(g.cost(2, g.base()), 0.0);
  const AgentGraph h(pen.links, pos, {1, 1});
  EXPECT_EQ(h.cost(0, 1), 1.0);  // max(0, d0)
  EXPECT_EQ(h.cost(2, h.base()), 1.0);
}

}  // namespace
}  // namespace antsar
