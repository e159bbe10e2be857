#include "relay/dijkstra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "relay/agent_graph.h"
#include "tests/relay/relay_test_util.h"

namespace antsar {
namespace {

using namespace relay_test;

// Checks one route against the Floyd-Warshall reference cost.
void check_route(const AgentGraph& g, int src, int dst, const std::vector<bool>& usable, const Route& r,
                 double reference, const std::string& where) {
  if (reference == kInf) {
    EXPECT_TRUE(r.nodes.empty()) << where << ": a route where none exists";
    return;
  }
  ASSERT_FALSE(r.nodes.empty()) << where << ": no route, reference cost " << reference;
  EXPECT_EQ(r.nodes.front(), src) << where;
  EXPECT_EQ(r.nodes.back(), dst) << where;
  EXPECT_NEAR(r.cost, reference, 1e-9) << where;
  double sum = 0.0;
  std::set<int> seen;
  for (size_t i = 0; i < r.nodes.size(); ++i) {
    const int v = r.nodes[i];
    ASSERT_GE(v, 0);
    ASSERT_LT(v, g.nodes());
    EXPECT_TRUE(seen.insert(v).second) << where << ": node " << v << " repeated";
    if (i > 0 && i + 1 < r.nodes.size() && !usable.empty()) {
      EXPECT_TRUE(usable[v]) << where << ": unusable node " << v << " on the route";
    }
    if (i > 0) {
      const double c = g.cost(r.nodes[i - 1], v);
      ASSERT_GE(c, 0.0) << where << ": " << r.nodes[i - 1] << " and " << v << " are not linked";
      sum += c;
    }
  }
  EXPECT_NEAR(sum, r.cost, 1e-12) << where << ": the cost is not the sum of the links";
}

TEST(CheapestPath, MatchesFloydWarshallOnRandomGraphs) {
  Rng rng(77);
  int found = 0, missing = 0;
  for (int trial = 0; trial < 160; ++trial) {
    const WallModel walls = trial % 2 ? WallModel::Penetrable : WallModel::Impenetrable;
    const int w = 6 + static_cast<int>(rng.below(8)), h = 5 + static_cast<int>(rng.below(6));
    Scene s(random_room(rng, w, h, 0.25 * rng.uniform()), radio(walls, 2.0 + 4.0 * rng.uniform()));
    const int n = 1 + static_cast<int>(rng.below(10));
    const auto pos = random_positions(rng, s.grid, n);
    std::vector<bool> alive;
    if (rng.below(3) == 0) {
      for (int i = 0; i < n; ++i) alive.push_back(rng.below(6) != 0);
    }
    const AgentGraph g(s.links, pos, s.grid.base(), alive);
    ASSERT_EQ(g.nodes(), n + 1);
    const auto ref = floyd(g, std::vector<bool>(static_cast<size_t>(g.nodes()), true));
    for (int src = 0; src < g.nodes(); ++src) {
      for (int dst = 0; dst < g.nodes(); ++dst) {
        const Route r = cheapest_path(g, src, dst);
        check_route(g, src, dst, {}, r, ref[src][dst],
                    "trial " + std::to_string(trial) + " " + std::to_string(src) + "->" + std::to_string(dst));
        (ref[src][dst] == kInf ? missing : found)++;
      }
    }
  }
  EXPECT_GT(found, 1000);
  EXPECT_GT(missing, 200);
}

TEST(CheapestPath, RespectsTheUsableMask) {
  Rng rng(78);
  int differs = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const WallModel walls = trial % 2 ? WallModel::Penetrable : WallModel::Impenetrable;
    const int w = 8 + static_cast<int>(rng.below(8)), h = 5 + static_cast<int>(rng.below(6));
    Scene s(random_room(rng, w, h, 0.2 * rng.uniform()), radio(walls, 3.0 + 3.0 * rng.uniform()));
    const int n = 3 + static_cast<int>(rng.below(9));
    const auto pos = random_positions(rng, s.grid, n);
    const AgentGraph g(s.links, pos, s.grid.base());
    std::vector<bool> usable(static_cast<size_t>(g.nodes()));
    for (auto&& u : usable) u = rng.below(2) == 0;
    const auto full = floyd(g, std::vector<bool>(static_cast<size_t>(g.nodes()), true));
    for (int src = 0; src < g.nodes(); ++src) {
      for (int dst = 0; dst < g.nodes(); ++dst) {
        std::vector<bool> allowed = usable;
        allowed[src] = allowed[dst] = true;  // the end points are always usable
        const double ref = floyd(g, allowed)[src][dst];
        const Route r = cheapest_path(g, src, dst, usable);
        check_route(g, src, dst, usable, r, ref,
                    "trial " + std::to_string(trial) + " " + std::to_string(src) + "->" + std::to_string(dst));
        if (ref != full[src][dst]) ++differs;
      }
    }
  }
  EXPECT_GT(differs, 100);  // the mask mattered often
}

TEST(CheapestPath, SourceIsDestination) {
  Scene s(room(8, 8), radio(WallModel::Impenetrable));
  const std::vector<Cell> pos = {{3, 3}, {6, 6}};
  const AgentGraph g(s.links, pos, s.grid.base());
  const Route r = cheapest_path(g, 1, 1);
  ASSERT_EQ(r.nodes, std::vector<int>{1});
  EXPECT_EQ(r.cost, 0.0);
}

TEST(CheapestPath, UnreachableIsEmpty) {
  // Two rooms with a solid wall between them (impenetrable): nobody in the
  // right room reaches S.
  Scene s(grid_from({
              "###########",
              "#....#....#",
              "#....#....#",
              "#....#....#",
              "###########",
          }),
          radio(WallModel::Impenetrable));
  const std::vector<Cell> pos = {{2, 2}, {7, 2}, {9, 3}};
  const AgentGraph g(s.links, pos, {1, 1});
  EXPECT_FALSE(cheapest_path(g, 0, g.base()).nodes.empty());
  EXPECT_TRUE(cheapest_path(g, 1, g.base()).nodes.empty());
  EXPECT_TRUE(cheapest_path(g, 2, 0).nodes.empty());
  EXPECT_EQ(cheapest_path(g, 1, 2).nodes, (std::vector<int>{1, 2}));
  // Masking out the only relay disconnects a reachable pair.
  const std::vector<Cell> line = {{9, 3}, {6, 3}, {3, 3}};
  Scene open(room(11, 5), radio(WallModel::Impenetrable));
  const AgentGraph h(open.links, line, {1, 1});
  EXPECT_FALSE(cheapest_path(h, 0, h.base()).nodes.empty());
  std::vector<bool> usable(4, true);
  usable[1] = false;
  EXPECT_TRUE(cheapest_path(h, 0, h.base(), usable).nodes.empty());
}

TEST(CheapestPath, TiesGoToTheLowerId) {
  // S at (1,1); agent 0 at (5,5) does not reach S (d = 5.66); agents 1 and 2
  // at (5,1) and (1,5) each give a route of cost 4 + 4 = 8.
  Scene s(room(8, 8), radio(WallModel::Impenetrable));
  for (bool swap : {false, true}) {
    const std::vector<Cell> pos = {{5, 5}, swap ? Cell{1, 5} : Cell{5, 1}, swap ? Cell{5, 1} : Cell{1, 5}};
    const AgentGraph g(s.links, pos, {1, 1});
    ASSERT_FALSE(g.linked(0, g.base()));
    ASSERT_FALSE(g.linked(1, 2));
    const Route r = cheapest_path(g, 0, g.base());
    EXPECT_EQ(r.nodes, (std::vector<int>{0, 1, 3}));
    EXPECT_DOUBLE_EQ(r.cost, 8.0);
  }
}

TEST(CheapestPath, PenetrableWallMakesGoingRoundCheaper) {
  // S at (1,2), agent 0 at (5,2) behind the wall cell (3,2): the direct link
  // costs 4 * 10^(4.4349 / 28) = 5.76; agent 1 at (3,1) relays for
  // 2 * sqrt(5) = 4.47 without touching the wall.
  Scene s(grid_from({
              "#######",
              "#.....#",
              "#..#..#",
              "#.....#",
              "#######",
          }),
          radio(WallModel::Penetrable, 10.0));
  const std::vector<Cell> pos = {{5, 2}, {3, 1}};
  const AgentGraph g(s.links, pos, {1, 2});
  ASSERT_NEAR(g.cost(0, g.base()), 4.0 * std::pow(10.0, 4.4349 / 28.0), 1e-9);
  const Route r = cheapest_path(g, 0, g.base());
  EXPECT_EQ(r.nodes, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(r.cost, 2.0 * std::sqrt(5.0), 1e-12);
  // Without the relay, the direct link through the wall is the route.
  const Route direct = cheapest_path(g, 0, g.base(), {true, false, true});
  EXPECT_EQ(direct.nodes, (std::vector<int>{0, 2}));
  EXPECT_NEAR(direct.cost, g.cost(0, g.base()), 1e-12);
}

}  // namespace
}  // namespace antsar
