#include "agent/home_path.h"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "tests/agent/agent_test_util.h"
#include "world/rng.h"

namespace antsar {
namespace {

using agent_test::reference_hops;

PheromoneMap map_of(int w, int h, const std::vector<Cell>& known) {
  PheromoneMap m(w * h);
  for (Cell c : known) m.deposit(c.y * w + c.x, 1.0f, 1);
  return m;
}

void expect_valid(const std::vector<Cell>& path, const PheromoneMap& m, int w, Cell from, Cell base) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), base);
  for (size_t i = 1; i < path.size(); ++i) {
    ASSERT_NE(dir_between(path[i - 1], path[i]), Dir::Stay) << "step " << i << " is not 4-adjacent";
    if (i + 1 < path.size()) {
      ASSERT_TRUE(m.known(path[i].y * w + path[i].x)) << path[i].x << "," << path[i].y << " is not known";
    }
  }
}

TEST(HomePath, ShortestOverKnownCellsOnly) {
  // 7 x 5: the straight row y=1 from (5,1) to (1,1) is unknown in the middle;
  // the known detour goes down to y=3 and back.
  const int w = 7, h = 5;
  std::vector<Cell> known = {{5, 1}, {5, 2}, {5, 3}, {4, 3}, {3, 3}, {2, 3}, {1, 3}, {1, 2}, {2, 1}};
  const PheromoneMap m = map_of(w, h, known);
  const auto path = home_path(m, w, {5, 1}, {1, 1});
  expect_valid(path, m, w, {5, 1}, {1, 1});
  EXPECT_EQ(path.size(), 9u);  // 8 steps, not the 4 of the unknown straight row
  // Learning the middle of the row shortens it to the straight line.
  PheromoneMap m2 = m;
  m2.deposit(1 * w + 3, 1.0f, 2);
  m2.deposit(1 * w + 4, 1.0f, 2);
  const auto straight = home_path(m2, w, {5, 1}, {1, 1});
  expect_valid(straight, m2, w, {5, 1}, {1, 1});
  EXPECT_EQ(straight.size(), 5u);
}

TEST(HomePath, EndPointsNeedNotBeKnown) {
  const int w = 6, h = 3;
  const PheromoneMap m = map_of(w, h, {{2, 1}, {3, 1}});
  const auto path = home_path(m, w, {4, 1}, {1, 1});
  expect_valid(path, m, w, {4, 1}, {1, 1});
  EXPECT_EQ(path.size(), 4u);
}

TEST(HomePath, EmptyWhenKnownCellsDoNotConnect) {
  const int w = 8, h = 6;
  // Two known pieces separated by an unknown column x = 4.
  std::vector<Cell> known;
  for (int y = 1; y <= 4; ++y) {
    for (int x : {1, 2, 3, 5, 6}) known.push_back({x, y});
  }
  const PheromoneMap m = map_of(w, h, known);
  EXPECT_TRUE(home_path(m, w, {6, 4}, {1, 1}).empty());
  EXPECT_TRUE(home_path(m, w, {1, 1}, {6, 4}).empty());
  // Nothing known at all.
  EXPECT_TRUE(home_path(PheromoneMap(w * h), w, {6, 4}, {1, 1}).empty());
  // Adjacent end points need nothing known.
  EXPECT_EQ(home_path(PheromoneMap(w * h), w, {2, 1}, {1, 1}).size(), 2u);
}

TEST(HomePath, FromBaseIsJustBase) {
  const int w = 5, h = 5;
  const auto path = home_path(map_of(w, h, {{1, 1}}), w, {1, 1}, {1, 1});
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0], (Cell{1, 1}));
}

TEST(HomePath, MatchesReferenceBfsOnRandomMaps) {
  Rng rng(2024);
  int reachable = 0, unreachable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 4 + static_cast<int>(rng.below(10)), h = 4 + static_cast<int>(rng.below(8));
    const double density = 0.3 + 0.5 * rng.uniform();
    PheromoneMap m(w * h);
    for (int c = 0; c < w * h; ++c)
      if (rng.uniform() < density) m.deposit(c, 1.0f, 1);
    const Cell from{static_cast<int>(rng.below(static_cast<uint64_t>(w))),
                    static_cast<int>(rng.below(static_cast<uint64_t>(h)))};
    const Cell base{static_cast<int>(rng.below(static_cast<uint64_t>(w))),
                    static_cast<int>(rng.below(static_cast<uint64_t>(h)))};
    const int hops = reference_hops(m, w, h, from, base);
    const auto path = home_path(m, w, from, base);
    if (hops < 0) {
      EXPECT_TRUE(path.empty()) << "trial " << trial;
      ++unreachable;
    } else {
      expect_valid(path, m, w, from, base);
      EXPECT_EQ(static_cast<int>(path.size()), hops + 1) << "trial " << trial;
      ++reachable;
    }
    ASSERT_EQ(home_path(m, w, from, base), path) << "not deterministic";
  }
  // Both outcomes were exercised.
  EXPECT_GT(reachable, 50);
  EXPECT_GT(unreachable, 20);
}

}  // namespace
}  // namespace antsar
