// Home distances, relay points and the recruiting motion: what every agent
// computes from its own map for the relay (SPEC section 4).
#include "agent/home_field.h"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "agent/controller.h"
#include "agent/home_path.h"
#include "agent/relay_point.h"
#include "tests/agent/agent_test_util.h"
#include "world/rng.h"

namespace antsar {
namespace {

// The agent tests' BFS reference, with "no way" as the field says it.
int reference_hops(const PheromoneMap& m, int w, int h, Cell from, Cell base) {
  const int hops = agent_test::reference_hops(m, w, h, from, base);
  return hops < 0 ? kNoWayHome : hops;
}

void know(PheromoneMap& m, int w, std::initializer_list<Cell> cells) {
  for (Cell c : cells) m.deposit(c.y * w + c.x, 1.0f, 1);
}

// The field answers what a BFS from the agent answers, as its map grows
// and (evaporation) shrinks, from known and unknown cells, for every start.
TEST(HomeField, EqualsABreadthFirstSearchFromTheAgentAsTheMapChanges) {
  Rng rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 6 + static_cast<int>(rng.below(12)), h = 4 + static_cast<int>(rng.below(10));
    PheromoneMap m(w * h);
    HomeField field;
    const Cell base{static_cast<int>(rng.below(static_cast<uint64_t>(w))), static_cast<int>(rng.below(static_cast<uint64_t>(h)))};
    for (int round = 0; round < 30; ++round) {
      // Grow the map, now and then lose a cell to evaporation.
      for (int k = 0; k < 4; ++k) m.merge(static_cast<int>(rng.below(static_cast<uint64_t>(w * h))), 1.0f, 3);
      if (round % 7 == 6) {  // evaporation takes one known cell to nothing
        const int c = static_cast<int>(rng.below(static_cast<uint64_t>(w * h)));
        if (m.known(c)) {
          m.scale(1e-30f);
          for (int i = 0; i < w * h; ++i)
            if (i != c && m.known(i)) m.merge(i, 1.0f, 4);
          m.scale(1e-20f);  // c underflows to 0, the others stay known
          ASSERT_FALSE(m.known(c));
        }
      }
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const Cell from{x, y};
          ASSERT_EQ(field.distance(m, w, from, base), reference_hops(m, w, h, from, base))
              << "trial " << trial << " round " << round << " from " << x << "," << y;
        }
      // home_path agrees on the length.
      const Cell from{static_cast<int>(rng.below(static_cast<uint64_t>(w))), static_cast<int>(rng.below(static_cast<uint64_t>(h)))};
      const auto path = home_path(m, w, from, base);
      const int d = field.distance(m, w, from, base);
      if (path.empty()) EXPECT_EQ(d, kNoWayHome);
      else EXPECT_EQ(d, static_cast<int>(path.size()) - 1);
    }
  }
}

TEST(HomeField, EvaporationToNothingChangesTheKnownVersion) {
  PheromoneMap m(4);
  m.deposit(1, 1e-30f, 2);
  const uint64_t v = m.known_version();
  m.scale(0.5f);  // still known
  EXPECT_EQ(m.known_version(), v);
  for (int k = 0; k < 200 && m.known(1); ++k) m.scale(1e-10f);
  ASSERT_FALSE(m.known(1));
  EXPECT_NE(m.known_version(), v);
}

// A straight known corridor: L at (9,1), S at (1,1), range 5: the farthest
// cell along the way home that L links to is 5 m away, (4,1), 3 steps
// from S.
TEST(RelayPoint, FarthestLinkedCellAlongTheWayHome) {
  const int w = 12, h = 4;
  PheromoneMap m(w * h);
  for (int x = 1; x <= 9; ++x) know(m, w, {{x, 1}});
  const auto home = home_path(m, w, {9, 1}, {1, 1});
  ASSERT_EQ(home.size(), 9u);
  RadioParams radio;
  const auto p = relay_point(m, w, home, radio);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->cell, (Cell{4, 1}));
  EXPECT_EQ(p->home_distance, 3);
  radio.range = 2.5;
  EXPECT_EQ(relay_point(m, w, home, radio)->cell, (Cell{7, 1}));
  EXPECT_FALSE(relay_point(m, w, {}, radio));
}

// Around a corner L judges walls from its map: knowing only the way itself
// (column x=4 up to (4,1), then west to S at (1,1)), every diagonal
// crosses a cell it does not know, so the point is the corner (4,1), 3
// steps from S. Knowing the whole 4 x 4 block it sees S itself, 4.24 m
// away, with either wall model.
TEST(RelayPoint, CellsTheAgentDoesNotKnowCountAsWalls) {
  const int w = 7, h = 7;
  PheromoneMap path_only(w * h);
  know(path_only, w, {{4, 4}, {4, 3}, {4, 2}, {4, 1}, {3, 1}, {2, 1}, {1, 1}});
  const auto home = home_path(path_only, w, {4, 4}, {1, 1});
  ASSERT_EQ(home.size(), 7u);
  RadioParams radio;
  auto p = relay_point(path_only, w, home, radio);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->cell, (Cell{4, 1}));
  EXPECT_EQ(p->home_distance, 3);

  PheromoneMap block(w * h);
  for (int y = 1; y <= 4; ++y)
    for (int x = 1; x <= 4; ++x) know(block, w, {{x, y}});
  const auto home2 = home_path(block, w, {4, 4}, {1, 1});
  p = relay_point(block, w, home2, radio);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->cell, (Cell{1, 1}));
  EXPECT_EQ(p->home_distance, 0);
  radio.walls = WallModel::Penetrable;
  EXPECT_EQ(relay_point(block, w, home2, radio)->cell, (Cell{1, 1}));
}

// A 9 x 3 corridor, row 1 open from x=1 to x=7, S at (1,1).
AgentConfig corridor_config(int id = 0) {
  AgentConfig c;
  c.id = id;
  c.agents = 2;
  c.width = 9;
  c.height = 3;
  c.base = {1, 1};
  c.run_seed = 5;
  return c;
}

Sense corridor_sense(Cell at) {
  Sense s;
  s.pos = at;
  if (at.x < 7) s.open_mask |= 1u;  // E
  if (at.x > 1) s.open_mask |= 2u;  // W
  return s;
}

// An agent that knows the named relay point flies to it along its known
// cells, one step per tick, and stays there; its home distance follows it.
TEST(RecruitMotion, AnAgentThatKnowsThePointFliesThereAndStays) {
  AgentController a(corridor_config());
  std::vector<PheromoneEntry> known;
  for (int x = 1; x <= 7; ++x) known.push_back({static_cast<uint32_t>(9 + x), 1.0f});
  a.receive(known, 1);
  a.set_relay_point(Cell{5, 1});
  Cell at{1, 1};
  EXPECT_EQ(a.home_distance(), 0);
  for (uint32_t tick = 2; tick < 12; ++tick) {
    const Dir d = a.decide(corridor_sense(at));
    const Cell next = step(at, d);
    EXPECT_EQ(next.x, std::min(at.x + 1, 5)) << "tick " << tick;
    at = next;
    a.moved(d, at, tick);
    EXPECT_EQ(a.home_distance(), at.x - 1);
  }
  EXPECT_EQ(at, (Cell{5, 1}));
  // A new point replans: back west to (3,1).
  a.set_relay_point(Cell{3, 1});
  EXPECT_EQ(a.decide(corridor_sense(at)), Dir::West);
}

// The way to the point is planned over the cells the map knows, and planned
// again when the map learns more: a shortcut learned on the way is taken.
TEST(RecruitMotion, APlanIsRedoneWhenTheMapLearnsAShorterWay) {
  // 7 x 5 room, the agent at (1,1) knows the long way round to (5,1): down
  // to row 3, across, and up.
  AgentConfig c = corridor_config();
  c.width = 7;
  c.height = 5;
  AgentController a(c);
  std::vector<PheromoneEntry> detour;
  for (Cell p : {Cell{1, 2}, Cell{1, 3}, Cell{2, 3}, Cell{3, 3}, Cell{4, 3}, Cell{5, 3}, Cell{5, 2}, Cell{5, 1}})
    detour.push_back({static_cast<uint32_t>(p.y * 7 + p.x), 1.0f});
  a.receive(detour, 1);
  a.set_relay_point(Cell{5, 1});
  Sense here;
  here.pos = {1, 1};
  here.open_mask = 0xF;
  EXPECT_EQ(a.decide(here), Dir::South);
  // It learns the straight row 1; the next decision takes it.
  std::vector<PheromoneEntry> row;
  for (int x = 2; x <= 4; ++x) row.push_back({static_cast<uint32_t>(7 + x), 1.0f});
  a.receive(row, 2);
  EXPECT_EQ(a.decide(here), Dir::East);
}

// An agent whose map does not know the point keeps the Phase I model: the
// same moves, draw for draw, as an agent with no point named.
TEST(RecruitMotion, AnAgentThatDoesNotKnowThePointKeepsItsModel) {
  AgentController told(corridor_config()), untold(corridor_config());
  told.set_relay_point(Cell{7, 1});
  Cell a{1, 1}, b{1, 1};
  for (uint32_t tick = 1; tick < 40 && !told.map().known(7 + 9); ++tick) {
    const Dir da = told.decide(corridor_sense(a)), db = untold.decide(corridor_sense(b));
    ASSERT_EQ(da, db) << "tick " << tick;
    a = step(a, da);
    b = step(b, db);
    told.moved(da, a, tick);
    untold.moved(db, b, tick);
  }
}

}  // namespace
}  // namespace antsar
