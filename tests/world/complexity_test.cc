#include "world/complexity.h"

#include <gtest/gtest.h>

#include "tests/world/test_util.h"

namespace antsar {
namespace {

using testing::grid_from;

TEST(ShortestPath, StraightCorridorHasNoTurns) {
  const Grid g = grid_from({"#######", "#S...T#", "#######", "#######", "#######"});
  const auto path = shortest_path(g, g.base(), g.target());
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(path.front(), (Cell{1, 1}));
  EXPECT_EQ(path.back(), (Cell{5, 1}));
  EXPECT_EQ(count_turns(path), 0);
  EXPECT_EQ(complexity(g), 0);
}

TEST(ShortestPath, TieBreakExpandsEastFirst) {
  // Open 3x3 block: many shortest paths from (1,1) to (3,3). BFS expanding
  // E, W, N, S reaches (3,3) first from (3,2), which was reached from (3,1):
  // the path goes east along the top row, then south (one turn).
  const Grid g = grid_from({"#####", "#S..#", "#...#", "#..T#", "#####"});
  const auto path = shortest_path(g, g.base(), g.target());
  const std::vector<Cell> expected = {{1, 1}, {2, 1}, {3, 1}, {3, 2}, {3, 3}};
  EXPECT_EQ(path, expected);
  EXPECT_EQ(complexity(g), 1);
  // Reverse direction: from (3,3) the first expanded neighbour is W (2,3).
  const std::vector<Cell> back = {{3, 3}, {2, 3}, {1, 3}, {1, 2}, {1, 1}};
  EXPECT_EQ(shortest_path(g, {3, 3}, {1, 1}), back);
}

TEST(ShortestPath, ZigZag) {
  const Grid g = grid_from({
      "#######",  //
      "#S.####",  //
      "##..###",  //
      "###..##",  //
      "####.T#",  //
      "#######",
  });
  const auto path = shortest_path(g, g.base(), g.target());
  ASSERT_EQ(path.size(), 8u);  // E S E S E S E
  EXPECT_EQ(count_turns(path), 6);
  EXPECT_EQ(complexity(g), 6);
}

TEST(ShortestPath, DisconnectedAndWalls) {
  const Grid g = grid_from({"#######", "#S.#.T#", "#######", "#######", "#######"});
  EXPECT_TRUE(shortest_path(g, g.base(), g.target()).empty());
  EXPECT_EQ(complexity(g), -1);
  EXPECT_TRUE(shortest_path(g, {1, 1}, {3, 1}).empty());  // wall endpoint
  EXPECT_EQ(shortest_path(g, {1, 1}, {1, 1}), (std::vector<Cell>{Cell{1, 1}}));
}

TEST(CountTurns, ExplicitPaths) {
  EXPECT_EQ(count_turns({}), 0);
  EXPECT_EQ(count_turns({{1, 1}}), 0);
  EXPECT_EQ(count_turns({{1, 1}, {2, 1}}), 0);
  EXPECT_EQ(count_turns({{1, 1}, {2, 1}, {2, 2}}), 1);
  EXPECT_EQ(count_turns({{1, 1}, {2, 1}, {2, 2}, {2, 3}, {3, 3}, {4, 3}, {4, 2}}), 3);
}

}  // namespace
}  // namespace antsar
