// The world's truth during a run (WorldState, launcher/sim/world_state.h):
// positions, moves against the maze, what an agent senses, and the cells
// stood on.
#include "launcher/sim/world_state.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "tests/test_mazes.h"
#include "world/maze_io.h"

namespace antsar {
namespace {

// The 7 x 5 maze of tests/test_mazes.h.
const char* kMaze = test::kSmallMaze;
constexpr int kOpen = test::kSmallMazeOpen;
constexpr Cell kBase{1, 1};
constexpr Cell kTarget{5, 3};

// Open-mask bits (agent/sense.h): bit d-1 for Dir d.
constexpr uint8_t kE = 1u << 0, kW = 1u << 1, kN = 1u << 2, kS = 1u << 3;

// A beacon field that tells cells apart: 10 y + x.
Eigen::ArrayXXd beacon_of(const Grid& g) {
  Eigen::ArrayXXd b(g.height(), g.width());
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) b(y, x) = 10.0 * y + x;
  return b;
}

uint32_t visits_at(const WorldState& w, Cell c) { return w.visits()[static_cast<size_t>(w.grid().index(c))]; }

struct World {
  explicit World(int agents) : grid(parse_maze(kMaze, "ws")), beacon(beacon_of(grid)), state(grid, beacon, agents) {}
  Grid grid;
  Eigen::ArrayXXd beacon;
  WorldState state;
};

TEST(WorldState, AllAgentsStartAtTheBase) {
  World w(3);
  ASSERT_EQ(w.grid.open_count(), kOpen);
  ASSERT_EQ(w.grid.base(), kBase);
  ASSERT_EQ(w.grid.target(), kTarget);
  EXPECT_EQ(w.state.agents(), 3);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(w.state.position(a), kBase) << "agent " << a;
  ASSERT_EQ(w.state.positions().size(), 3u);
  for (const Cell c : w.state.positions()) EXPECT_EQ(c, kBase);
  EXPECT_EQ(w.state.team_steps(), 0);
  // Standing at S counts: one visit per agent, one covered cell.
  EXPECT_EQ(visits_at(w.state, kBase), 3u);
  EXPECT_DOUBLE_EQ(w.state.coverage(), 1.0 / kOpen);
}

TEST(WorldState, AMoveIntoAWallIsRefusedAndBecomesAStay) {
  World w(2);
  EXPECT_EQ(w.state.apply(0, Dir::North), Dir::Stay);  // (1,0): border wall
  EXPECT_EQ(w.state.apply(0, Dir::West), Dir::Stay);   // (0,1): border wall
  EXPECT_EQ(w.state.position(0), kBase);
  ASSERT_EQ(w.state.apply(0, Dir::East), Dir::East);  // to (2,1)
  EXPECT_EQ(w.state.apply(0, Dir::East), Dir::Stay);  // (3,1): inner wall
  EXPECT_EQ(w.state.apply(0, Dir::North), Dir::Stay);
  EXPECT_EQ(w.state.position(0), (Cell{2, 1}));
  EXPECT_EQ(w.state.team_steps(), 1);  // refused moves are no steps
  EXPECT_EQ(visits_at(w.state, {2, 1}), 1u);
  EXPECT_EQ(visits_at(w.state, {3, 1}), 0u);
  EXPECT_DOUBLE_EQ(w.state.coverage(), 2.0 / kOpen);
  EXPECT_EQ(w.state.position(1), kBase);  // the other agent did not move
}

TEST(WorldState, StayAndValuesBeyondSouthAreNoMove) {
  World w(1);
  EXPECT_EQ(w.state.apply(0, Dir::Stay), Dir::Stay);
  EXPECT_EQ(w.state.apply(0, static_cast<Dir>(5)), Dir::Stay);
  EXPECT_EQ(w.state.apply(0, static_cast<Dir>(9)), Dir::Stay);  // 9 & 7 = East, but out of range
  EXPECT_EQ(w.state.position(0), kBase);
  EXPECT_EQ(w.state.team_steps(), 0);
  EXPECT_EQ(visits_at(w.state, kBase), 1u);  // a stay is no new visit
}

TEST(WorldState, ALegalMoveMovesOneCellAndCountsATeamStep) {
  World w(2);
  EXPECT_EQ(w.state.apply(0, Dir::South), Dir::South);
  EXPECT_EQ(w.state.position(0), (Cell{1, 2}));
  EXPECT_EQ(w.state.team_steps(), 1);
  EXPECT_EQ(w.state.apply(1, Dir::East), Dir::East);
  EXPECT_EQ(w.state.position(1), (Cell{2, 1}));
  EXPECT_EQ(w.state.team_steps(), 2);
  EXPECT_EQ(w.state.apply(0, Dir::East), Dir::East);  // (1,2) -> (2,2)
  EXPECT_EQ(w.state.apply(1, Dir::West), Dir::West);  // back to S
  EXPECT_EQ(w.state.position(0), (Cell{2, 2}));
  EXPECT_EQ(w.state.position(1), kBase);
  EXPECT_EQ(w.state.team_steps(), 4);
}

TEST(WorldState, SenseGivesTheOpenNeighboursTheBeaconAndTheTarget) {
  World w(1);
  Sense s = w.state.sense(0);
  EXPECT_EQ(s.pos, kBase);
  EXPECT_EQ(s.open_mask, kE | kS);  // (2,1) and (1,2) open
  EXPECT_DOUBLE_EQ(s.rssi, 11.0);
  EXPECT_FALSE(s.on_target);
  EXPECT_TRUE(s.open(Dir::East));
  EXPECT_FALSE(s.open(Dir::West));
  EXPECT_FALSE(s.open(Dir::North));
  EXPECT_TRUE(s.open(Dir::South));
  EXPECT_TRUE(s.open(Dir::Stay));

  // The way to T: E to (2,1), S to (2,2), E, E, E to (5,2), S to (5,3).
  const Dir path[] = {Dir::East, Dir::South, Dir::East, Dir::East, Dir::East, Dir::South};
  const uint8_t masks[] = {
      kW | kS,            // (2,1): (3,1) wall, (2,0) wall
      kE | kW | kN,       // (2,2): (2,3) wall
      kE | kW | kS,       // (3,2): (3,1) wall, (3,3) open
      kE | kW | kN,       // (4,2): (4,1) open, (4,3) wall
      kW | kN | kS,       // (5,2): (6,2) border
      kN,                 // (5,3) = T: only (5,2)
  };
  const Cell cells[] = {{2, 1}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {5, 3}};
  for (int k = 0; k < 6; ++k) {
    ASSERT_EQ(w.state.apply(0, path[k]), path[k]) << "step " << k;
    s = w.state.sense(0);
    EXPECT_EQ(s.pos, cells[k]) << "step " << k;
    EXPECT_EQ(static_cast<int>(s.open_mask), static_cast<int>(masks[k])) << "step " << k;
    EXPECT_DOUBLE_EQ(s.rssi, 10.0 * cells[k].y + cells[k].x) << "step " << k;
    EXPECT_EQ(s.on_target, k == 5) << "step " << k;
  }
}

TEST(WorldState, CoverageAndVisitsCountTheCellsStoodOn) {
  World w(2);
  // Agent 0 walks to T (6 new cells); agent 1 goes S, then back to the base.
  for (Dir d : {Dir::East, Dir::South, Dir::East, Dir::East, Dir::East, Dir::South}) ASSERT_NE(w.state.apply(0, d), Dir::Stay);
  EXPECT_DOUBLE_EQ(w.state.coverage(), 7.0 / kOpen);
  ASSERT_EQ(w.state.apply(1, Dir::South), Dir::South);  // (1,2): new
  EXPECT_DOUBLE_EQ(w.state.coverage(), 8.0 / kOpen);
  ASSERT_EQ(w.state.apply(1, Dir::North), Dir::North);  // S again: not new
  ASSERT_EQ(w.state.apply(1, Dir::East), Dir::East);    // (2,1): agent 0 was there
  EXPECT_DOUBLE_EQ(w.state.coverage(), 8.0 / kOpen);
  EXPECT_EQ(visits_at(w.state, kBase), 3u);  // 2 at the start + agent 1's return
  EXPECT_EQ(visits_at(w.state, {2, 1}), 2u);
  EXPECT_EQ(visits_at(w.state, {1, 2}), 1u);
  EXPECT_EQ(visits_at(w.state, {2, 2}), 1u);
  EXPECT_EQ(visits_at(w.state, kTarget), 1u);
  EXPECT_EQ(visits_at(w.state, {1, 3}), 0u);
  EXPECT_EQ(visits_at(w.state, {3, 1}), 0u);  // a wall
  EXPECT_EQ(w.state.team_steps(), 9);
  uint64_t total = 0;
  for (uint32_t v : w.state.visits()) total += v;
  EXPECT_EQ(total, 2u + 9u);  // the start plus one per step
  EXPECT_EQ(w.state.visits().size(), static_cast<size_t>(w.grid.size()));
}

}  // namespace
}  // namespace antsar
