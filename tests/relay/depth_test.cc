#include "relay/depth.h"

#include <gtest/gtest.h>

#include "tests/relay/relay_test_util.h"

namespace antsar {
namespace {

using namespace relay_test;
constexpr int kInf_ = kInfiniteDepth;

// A corridor 1 cell high: y = 1, x = 1..30, S at (1,1); range 5, so agents
// link iff they are at most 5 cells apart along it.
Grid corridor() {
  Grid g(32, 3);
  for (int x = 1; x <= 30; ++x) g.set_open({x, 1}, true);
  g.set_base({1, 1});
  g.set_target({30, 1});
  return g;
}

TEST(Depths, AgentsInALineAlongACorridor) {
  Scene s(corridor(), radio(WallModel::Impenetrable));
  // Ids deliberately out of order along the corridor.
  const std::vector<Cell> pos = {
      {4, 1},   // 0: 3 m from S                     -> 0
      {12, 1},  // 1: 4 m from agent 3               -> 2
      {21, 1},  // 2: 5 m from agent 4               -> 4
      {8, 1},   // 3: 7 m from S, 4 m from agent 0   -> 1
      {16, 1},  // 4: 4 m from agent 1               -> 3
      {27, 1},  // 5: 6 m from agent 2, nobody else  -> inf
      {6, 1},   // 6: exactly 5 m from S (inclusive) -> 0
      {30, 1},  // 7: links only agent 5             -> inf
  };
  const AgentGraph g(s.links, pos, s.grid.base());
  EXPECT_EQ(depths(g), (std::vector<int>{0, 2, 4, 1, 3, kInf_, 0, kInf_}));

  // Agent 4 dies: everything past it is cut off.
  std::vector<bool> alive(8, true);
  alive[4] = false;
  const AgentGraph cut(s.links, pos, s.grid.base(), alive);
  EXPECT_EQ(depths(cut), (std::vector<int>{0, 2, kInf_, 1, kInf_, kInf_, 0, kInf_}));

  // Agent 3 dies instead: agent 1 has no way round it (6 m to agent 6).
  alive.assign(8, true);
  alive[3] = false;
  const AgentGraph cut3(s.links, pos, s.grid.base(), alive);
  EXPECT_EQ(depths(cut3), (std::vector<int>{0, kInf_, kInf_, kInf_, kInf_, kInf_, 0, kInf_}));
}

TEST(Depths, AgentOnTheBaseCellAndSharedCells) {
  Scene s(corridor(), radio(WallModel::Impenetrable));
  const std::vector<Cell> pos = {{1, 1}, {9, 1}, {9, 1}, {14, 1}};
  const AgentGraph g(s.links, pos, s.grid.base());
  // 1 and 2 share a cell 8 m from S and 8 m from agent 0: cut off.
  EXPECT_EQ(depths(g), (std::vector<int>{0, kInf_, kInf_, kInf_}));
  const std::vector<Cell> pos2 = {{1, 1}, {6, 1}, {6, 1}, {11, 1}};
  const AgentGraph h(s.links, pos2, s.grid.base());
  EXPECT_EQ(depths(h), (std::vector<int>{0, 0, 0, 1}));
}

TEST(Depths, WallsDecideUnderEachWallModel) {
  // S at (1,1); agent 0 at (1,3) is 2 m from S behind the wall (1,2).
  auto grid = [] {
    return grid_from({
        "#######",
        "#.....#",
        "#####.#",
        "#.....#",
        "#######",
    });
  };
  const std::vector<Cell> pos = {{1, 3}, {5, 1}, {5, 3}};
  {
    Scene s(grid(), radio(WallModel::Impenetrable));
    const AgentGraph g(s.links, pos, {1, 1});
    ASSERT_FALSE(g.linked(0, g.base()));
    ASSERT_FALSE(g.linked(0, 1));
    ASSERT_TRUE(g.linked(0, 2));
    ASSERT_TRUE(g.linked(2, 1));
    ASSERT_TRUE(g.linked(1, g.base()));
    // Round the bend: 1 links S, 2 links 1, 0 links 2.
    EXPECT_EQ(depths(g), (std::vector<int>{2, 0, 1}));
  }
  {
    Scene s(grid(), radio(WallModel::Penetrable));
    const AgentGraph g(s.links, pos, {1, 1});
    ASSERT_TRUE(g.linked(0, g.base()));  // 2 * 10^(4.4349/28) = 2.88 m
    EXPECT_EQ(depths(g)[0], 0);
  }
}

// The definition as a fixed point: 0 if linked to S, else 1 + min over the
// neighbours, iterated until nothing changes.
std::vector<int> reference_depths(const AgentGraph& g) {
  std::vector<int> d(static_cast<size_t>(g.agents()), kInf_);
  for (bool changed = true; changed;) {
    changed = false;
    for (int a = 0; a < g.agents(); ++a) {
      int best = kInf_;
      if (g.linked(a, g.base())) best = 0;
      for (int b = 0; b < g.agents(); ++b)
        if (b != a && g.linked(a, b) && d[b] != kInf_) best = std::min(best, d[b] + 1);
      if (best < d[a]) {
        d[a] = best;
        changed = true;
      }
    }
  }
  return d;
}

TEST(Depths, MatchTheDefinitionOnRandomGraphs) {
  Rng rng(31);
  int finite = 0, infinite = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const WallModel walls = trial % 2 ? WallModel::Penetrable : WallModel::Impenetrable;
    const int w = 8 + static_cast<int>(rng.below(16)), h = 5 + static_cast<int>(rng.below(10));
    Scene s(random_room(rng, w, h, 0.3 * rng.uniform()), radio(walls, 2.0 + 4.0 * rng.uniform()));
    const int n = 1 + static_cast<int>(rng.below(25));
    const auto pos = random_positions(rng, s.grid, n);
    std::vector<bool> alive(static_cast<size_t>(n));
    for (auto&& a : alive) a = rng.below(8) != 0;
    const AgentGraph g(s.links, pos, s.grid.base(), alive);
    const auto got = depths(g);
    ASSERT_EQ(got, reference_depths(g)) << "trial " << trial;
    for (int a = 0; a < n; ++a) {
      (got[a] == kInf_ ? infinite : finite)++;
      if (!alive[a]) {
        EXPECT_EQ(got[a], kInf_) << "dead agent " << a << " has a depth";
      }
    }
  }
  EXPECT_GT(finite, 300);
  EXPECT_GT(infinite, 300);
}

}  // namespace
}  // namespace antsar
