// The radio medium: who hears whom (SPEC section 2), and who is new.
#include <gtest/gtest.h>

#include <algorithm>

#include "launcher/sim/medium.h"
#include "world/maze_io.h"

namespace antsar {
namespace {

// A 13-wide hall with a wall stub in row 2 at x = 6.
const char* kHall =
    "#############\n"
    "#S..........#\n"
    "#.....#.....#\n"
    "#..........T#\n"
    "#############\n";

std::vector<int> heard(const Medium& m, int agent) {
  auto s = m.neighbours(agent);
  return {s.begin(), s.end()};
}

TEST(Medium, HearsExactlyWithinRangeAndNotOneCellBeyond) {
  const Grid g = parse_maze(kHall, "hall");
  RadioParams r;  // R = 5 m, impenetrable
  LinkTable links(g, r);
  Medium m(links, 3);
  // Agent 1 exactly 5 m east of agent 0, agent 2 one cell further.
  const std::vector<Cell> pos = {{1, 1}, {6, 1}, {7, 1}};
  m.update(pos, {true, true, true});
  EXPECT_EQ(heard(m, 0), (std::vector<int>{1}));
  EXPECT_EQ(heard(m, 1), (std::vector<int>{0, 2}));
  EXPECT_EQ(heard(m, 2), (std::vector<int>{1}));
}

TEST(Medium, AWallBlocksImpenetrableLinksButNotPenetrableOnes) {
  const Grid g = parse_maze(kHall, "hall");
  const std::vector<Cell> pos = {{5, 2}, {7, 2}};  // 2 m apart, the wall cell (6,2) between
  RadioParams r;
  LinkTable hard(g, r);
  Medium m(hard, 2);
  m.update(pos, {true, true});
  EXPECT_TRUE(heard(m, 0).empty());
  r.walls = WallModel::Penetrable;  // d_eff = 2 * 10^(4.4349/28) = 2.88 m
  LinkTable soft(g, r);
  Medium ms(soft, 2);
  ms.update(pos, {true, true});
  EXPECT_EQ(heard(ms, 0), (std::vector<int>{1}));
}

TEST(Medium, NewcomersAreThoseNotInRangeAtThePreviousUpdate) {
  const Grid g = parse_maze(kHall, "hall");
  LinkTable links(g, RadioParams{});
  Medium m(links, 3);
  m.update(std::vector<Cell>{{1, 1}, {2, 1}, {11, 3}}, {true, true, true});
  EXPECT_EQ(std::vector<int>(m.newcomers(0).begin(), m.newcomers(0).end()), (std::vector<int>{1}));
  m.update(std::vector<Cell>{{1, 1}, {2, 1}, {11, 3}}, {true, true, true});
  EXPECT_TRUE(m.newcomers(0).empty());  // still in range: not new
  m.update(std::vector<Cell>{{1, 1}, {2, 1}, {4, 1}}, {true, true, true});
  EXPECT_EQ(std::vector<int>(m.newcomers(0).begin(), m.newcomers(0).end()), (std::vector<int>{2}));
  EXPECT_EQ(std::vector<int>(m.newcomers(2).begin(), m.newcomers(2).end()), (std::vector<int>{0, 1}));
  // A non-participant hears nobody and is heard by nobody.
  m.update(std::vector<Cell>{{1, 1}, {2, 1}, {4, 1}}, {true, false, true});
  EXPECT_EQ(heard(m, 0), (std::vector<int>{2}));
  EXPECT_TRUE(heard(m, 1).empty());
}

// Where an agent's deposits-heard come from: the occupied cells it links
// to, its own included; two agents on one cell list it once; a cell out of
// range or an agent not taking part is not listed.
TEST(Medium, OccupiedCellsInRangeAreTheOccupiedCellsLinked) {
  const Grid g = parse_maze(kHall, "hall");
  LinkTable links(g, RadioParams{});
  Medium m(links, 5);
  const std::vector<Cell> pos = {{1, 1}, {6, 1}, {6, 1}, {7, 1}, {3, 3}};
  m.update(pos, {true, true, true, true, false});
  auto sorted = [&](int agent) {
    auto s = m.occupied_in_range(agent);
    std::vector<int> v(s.begin(), s.end());
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(0), (std::vector<int>{g.index({1, 1}), g.index({6, 1})}));  // (7,1) is 6 m away
  EXPECT_EQ(sorted(1), (std::vector<int>{g.index({1, 1}), g.index({6, 1}), g.index({7, 1})}));
  EXPECT_EQ(sorted(2), sorted(1));
  EXPECT_TRUE(m.occupied_in_range(4).empty());
}

}  // namespace
}  // namespace antsar
