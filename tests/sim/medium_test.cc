// The radio medium: who hears whom (SPEC section 2), and who is new.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "launcher/sim/medium.h"
#include "world/maze_io.h"
#include "world/presets.h"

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

// The engine's radio serves catch-ups sender by sender and relies on this:
// j is new to i exactly when i is new to j, and a newcomer is in range.
// 150 agents wandering an M3 layout, a fifth of them sitting out at random.
TEST(Medium, NewcomersAreSymmetricAndInRange) {
  const Grid g = make_preset(*find_preset("M3"), 0);
  std::vector<Cell> open;
  for (int c = 0; c < g.size(); ++c)
    if (g.open(g.cell(c))) open.push_back(g.cell(c));
  for (const WallModel walls : {WallModel::Impenetrable, WallModel::Penetrable}) {
    RadioParams r;
    r.walls = walls;
    LinkTable links(g, r);
    const int n = 150;
    Medium m(links, n);
    std::mt19937 rng(5);
    std::vector<Cell> pos(n);
    for (auto& p : pos) p = open[rng() % open.size()];
    int seen = 0;
    for (int update = 0; update < 40; ++update) {
      std::vector<bool> on(n);
      for (int i = 0; i < n; ++i) on[i] = rng() % 5 != 0;
      for (auto& p : pos) {  // a step to an open neighbour, or stay
        const Cell next{p.x + static_cast<int>(rng() % 3) - 1, p.y + static_cast<int>(rng() % 3) - 1};
        if (g.open(next)) p = next;
      }
      m.update(pos, on);
      std::set<std::pair<int, int>> fresh;
      for (int i = 0; i < n; ++i)
        for (int j : m.newcomers(i)) {
          fresh.insert({i, j});
          const auto near = m.neighbours(i);
          EXPECT_TRUE(std::binary_search(near.begin(), near.end(), j)) << i << " " << j;
        }
      for (const auto& [i, j] : fresh) EXPECT_TRUE(fresh.count({j, i})) << "update " << update << ": " << j << " new to " << i << " only";
      seen += static_cast<int>(fresh.size());
    }
    EXPECT_GT(seen, 1000);  // the walk made plenty of newcomers
  }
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
