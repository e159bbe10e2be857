#include "relay/chain_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "relay/depth.h"
#include "tests/relay/relay_test_util.h"

namespace antsar {
namespace {

using namespace relay_test;

// A room 40 x 5: open x = 1..38, y = 1..3, S at (1,2). Impenetrable walls
// and range 5, so inside it two agents link iff they are at most 5 m apart.
Grid hall() {
  Grid g = room(40, 5);
  g.set_base({1, 2});
  return g;
}
constexpr Cell kS{1, 2};
constexpr int kN = 12;
constexpr int kInf_ = kInfiniteDepth;
// The readings without home distances or relay points (the paper's motion).
constexpr RelayRules kStrict{RelayRule::Strict, RelayMotion::Model};
constexpr RelayRules kPaper{RelayRule::Paper, RelayMotion::Model};

// What agents report, set by hand (unset: no way home, no relay point).
class FakeReports : public AgentReports {
 public:
  explicit FakeReports(int n = kN) : home(static_cast<size_t>(n), kUnreachable), point(static_cast<size_t>(n)) {}
  int home_distance(int a) const override {
    ++asked;
    return home[static_cast<size_t>(a)];
  }
  std::optional<Point> relay_point(int a) const override { return point[static_cast<size_t>(a)]; }
  std::vector<int> home;
  std::vector<std::optional<Point>> point;
  mutable int asked = 0;
};
const FakeReports kNone;

std::vector<bool> all_but(std::initializer_list<int> not_moving, std::vector<bool> base = std::vector<bool>(kN, true)) {
  for (int a : not_moving) base[static_cast<size_t>(a)] = false;
  return base;
}

// Call A: agent 0 found T at (33,2); agents 1 and 2 link to it but nothing
// near it reaches S; everyone else is parked next to S.
std::vector<Cell> layout_a() {
  std::vector<Cell> p(kN, Cell{2, 1});
  p[0] = {33, 2};
  p[1] = {31, 2};
  p[2] = {30, 3};
  return p;
}

// Call B: a line of agents from S to agent 0, hand-checked depths:
//   0 (33,2) 7    1 (31,2) 7    2 (29,1) 6    3 (29,2) 6
//   4 (25,2) 5    5 (21,2) 4    6 (17,2) 3    7 (13,2) 2 (not moving)
//   8 (9,2)  1    9 (5,2)  0    10 (2,3) 0    11 (2,1) 0
std::vector<Cell> layout_b() {
  return {{33, 2}, {31, 2}, {29, 1}, {29, 2}, {25, 2}, {21, 2}, {17, 2}, {13, 2}, {9, 2}, {5, 2}, {2, 3}, {2, 1}};
}

// Call C: the stopped agents 0, 3, 4, 5, 6 hold; 7 still not moving at
// (13,2); 10 and 11 moved to (13,3) and (13,1); 1 and 2 wandered off east.
std::vector<Cell> layout_c() {
  auto p = layout_b();
  p[1] = {36, 2};
  p[2] = {37, 3};
  p[10] = {13, 3};
  p[11] = {13, 1};
  return p;
}

std::vector<bool> stopped_set(std::initializer_list<int> ids) {
  std::vector<bool> s(kN, false);
  for (int a : ids) s[static_cast<size_t>(a)] = true;
  return s;
}

void expect_route_over_stopped(const ChainBuilder& cb, const AgentGraph& g) {
  ASSERT_TRUE(cb.closed());
  const auto& r = cb.route();
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front(), cb.target_agent());
  double sum = 0.0;
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_TRUE(cb.stopped()[static_cast<size_t>(r[i])]) << "agent " << r[i] << " on the route is not stopped";
    const int next = i + 1 < r.size() ? r[i + 1] : g.base();
    ASSERT_TRUE(g.linked(r[i], next)) << r[i] << " - " << next;
    sum += g.cost(r[i], next);
  }
  EXPECT_NEAR(sum, cb.route_cost(), 1e-9);
}

TEST(ChainBuilder, ClosesAtOnceWhenTheWholeGraphConnects) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  const auto pos = layout_b();  // every agent reaches S
  const AgentGraph g(s.links, pos, kS);
  ChainBuilder cb(kN, kStrict);
  cb.start(0, g, kNone);
  ASSERT_TRUE(cb.closed());
  EXPECT_EQ(cb.target_agent(), 0);
  const Route all = cheapest_path(g, 0, g.base());
  ASSERT_FALSE(all.nodes.empty());
  EXPECT_EQ(cb.route(), std::vector<int>(all.nodes.begin(), all.nodes.end() - 1));
  EXPECT_DOUBLE_EQ(cb.route_cost(), all.cost);
  // Over any agent, including the one that is not moving: via 7, 32 m.
  EXPECT_EQ(cb.route(), (std::vector<int>{0, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_NEAR(cb.route_cost(), 32.0, 1e-9);
  // Nothing more to do.
  EXPECT_TRUE(cb.step(g, all_but({0}), kNone).empty());
  EXPECT_TRUE(cb.closed());
}

TEST(ChainBuilder, TargetAgentLinkedToS) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  std::vector<Cell> pos(kN, Cell{30, 3});
  pos[5] = {4, 3};  // 3.16 m from S
  const AgentGraph g(s.links, pos, kS);
  ChainBuilder cb(kN, kStrict);
  cb.start(5, g, kNone);
  ASSERT_TRUE(cb.closed());
  EXPECT_EQ(cb.route(), std::vector<int>{5});
  EXPECT_NEAR(cb.route_cost(), std::sqrt(10.0), 1e-12);
}

// The depth procedure over three calls with agents moved in between.
TEST(ChainBuilder, BuildsTheChainByDepthOverSeveralSteps) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  ChainBuilder cb(kN, kStrict);

  // Discovery: not connected, nothing closes.
  const auto pa = layout_a();
  const AgentGraph ga(s.links, pa, kS);
  cb.start(0, ga, kNone);
  EXPECT_FALSE(cb.closed());
  EXPECT_EQ(cb.last(), 0);
  EXPECT_EQ(cb.target_agent(), 0);
  EXPECT_EQ(cb.stopped(), stopped_set({0}));

  // Call A: agents 1 and 2 link to L but have infinite depth: never stopped.
  {
    const auto d = depths(ga);
    ASSERT_TRUE(ga.linked(0, 1));
    ASSERT_TRUE(ga.linked(0, 2));
    ASSERT_EQ(d[1], kInf_);
    ASSERT_EQ(d[2], kInf_);
    EXPECT_TRUE(cb.step(ga, all_but({0}), kNone).empty());
    EXPECT_EQ(cb.last(), 0);
    EXPECT_FALSE(cb.closed());
    EXPECT_EQ(cb.stopped(), stopped_set({0}));
  }

  // Call B: smallest depth first (3 and 2 at depth 6 beat the cheaper 1 at
  // depth 7), ties by the cheaper link to L (3 at 4 m beats the lower id 2
  // at 4.12 m); then 4, 5, 6, and it waits at 6, whose only way on (7) is
  // not moving.
  const auto pb = layout_b();
  const AgentGraph gb(s.links, pb, kS);
  ASSERT_EQ(depths(gb), (std::vector<int>{7, 7, 6, 6, 5, 4, 3, 2, 1, 0, 0, 0}));
  EXPECT_EQ(cb.step(gb, all_but({0, 7}), kNone), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(cb.last(), 6);
  EXPECT_FALSE(cb.closed());
  EXPECT_EQ(cb.stopped(), stopped_set({0, 3, 4, 5, 6}));
  // Another call with nothing changed stops nobody.
  EXPECT_TRUE(cb.step(gb, all_but({0, 3, 4, 5, 6, 7}), kNone).empty());
  EXPECT_EQ(cb.last(), 6);

  // Call C: 10 and 11 arrive at equal cost 4.12 m and equal depth 2 from L =
  // 6: the lower id, 10, goes first; then 8 (depth 1), then 9 (depth 0),
  // which links S.
  const auto pc = layout_c();
  const AgentGraph gc(s.links, pc, kS);
  const auto dc = depths(gc);
  ASSERT_EQ(dc[10], 2);
  ASSERT_EQ(dc[11], 2);
  ASSERT_EQ(gc.cost(6, 10), gc.cost(6, 11));
  EXPECT_EQ(cb.step(gc, all_but({0, 3, 4, 5, 6, 7}), kNone), (std::vector<int>{10, 8, 9}));
  ASSERT_TRUE(cb.closed());
  EXPECT_EQ(cb.last(), 9);
  EXPECT_EQ(cb.stopped(), stopped_set({0, 3, 4, 5, 6, 10, 8, 9}));

  // The route runs only over stopped agents: not through 7, although that
  // would be cheaper (8 m instead of 2 * 4.12 m for 6 - ... - 8).
  EXPECT_EQ(cb.route(), (std::vector<int>{0, 3, 4, 5, 6, 10, 8, 9}));
  EXPECT_NEAR(cb.route_cost(), 24.0 + 2.0 * std::sqrt(17.0), 1e-9);
  EXPECT_LT(cheapest_path(gc, 0, gc.base()).cost, cb.route_cost() - 0.1);
  expect_route_over_stopped(cb, gc);

  // Closed: later calls change nothing.
  EXPECT_TRUE(cb.step(gc, all_but({0, 3, 4, 5, 6, 7, 8, 9, 10}), kNone).empty());
  EXPECT_EQ(cb.route(), (std::vector<int>{0, 3, 4, 5, 6, 10, 8, 9}));
}

// Under `paper` the agents of infinite depth of call A are stopped too (the
// paper's Algorithm 2 as written): the nearer first (agent 1, 2 m from L),
// then agent 2 from it; then nothing links to L and the procedure waits.
// `strict` never stops them.
TEST(ChainBuilder, PaperStopsAgentsOfInfiniteDepthStrictDoesNot) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  const auto pa = layout_a();
  const AgentGraph ga(s.links, pa, kS);
  ChainBuilder strict(kN, kStrict), relaxed(kN, kPaper);
  strict.start(0, ga, kNone);
  relaxed.start(0, ga, kNone);
  EXPECT_TRUE(strict.step(ga, all_but({0}), kNone).empty());
  EXPECT_EQ(relaxed.step(ga, all_but({0}), kNone), (std::vector<int>{1, 2}));
  EXPECT_EQ(relaxed.last(), 2);
  EXPECT_EQ(relaxed.stopped(), stopped_set({0, 1, 2}));
  EXPECT_FALSE(relaxed.closed());
  // Where every candidate has a finite depth the two rules agree.
  const auto pb = layout_b();
  const AgentGraph gb(s.links, pb, kS);
  ChainBuilder a(kN, kStrict), b(kN, kPaper);
  a.start(0, ga, kNone);
  b.start(0, ga, kNone);
  const auto moving = all_but({0, 7});
  EXPECT_EQ(a.step(gb, moving, kNone), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(b.step(gb, moving, kNone), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(a.stopped(), b.stopped());
}

TEST(ChainBuilder, DropOfTheLastStoppedFallsBackToThePreviousOne) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  ChainBuilder cb(kN, kStrict);
  cb.start(0, AgentGraph(s.links, layout_a(), kS), kNone);
  const auto pb = layout_b();
  ASSERT_EQ(cb.step(AgentGraph(s.links, pb, kS), all_but({0, 7}), kNone), (std::vector<int>{3, 4, 5, 6}));
  ASSERT_EQ(cb.last(), 6);

  // Dropping an agent that is not stopped changes nothing.
  cb.drop(8);
  EXPECT_EQ(cb.last(), 6);
  EXPECT_EQ(cb.stopped(), stopped_set({0, 3, 4, 5, 6}));

  // Agent 6 dies: L falls back to 5.
  cb.drop(6);
  EXPECT_EQ(cb.last(), 5);
  EXPECT_EQ(cb.stopped(), stopped_set({0, 3, 4, 5}));
  EXPECT_EQ(cb.target_agent(), 0);
  EXPECT_FALSE(cb.closed());

  // Next tick (6 dead and gone from the graph, 7 moving again, 11 at (17,3)):
  // the procedure continues from 5.
  auto pd = pb;
  pd[11] = {17, 3};
  std::vector<bool> alive(kN, true);
  alive[6] = false;
  const AgentGraph gd(s.links, pd, kS, alive);
  ASSERT_EQ(depths(gd)[11], 3);
  EXPECT_EQ(cb.step(gd, all_but({0, 3, 4, 5, 6}), kNone), (std::vector<int>{11, 7, 8, 9}));
  ASSERT_TRUE(cb.closed());
  EXPECT_EQ(cb.route(), (std::vector<int>{0, 3, 4, 5, 11, 7, 8, 9}));
  expect_route_over_stopped(cb, gd);

  // Two drops in a row fall back twice, in stopping order.
  ChainBuilder cb2(kN, kStrict);
  cb2.start(0, AgentGraph(s.links, layout_a(), kS), kNone);
  ASSERT_EQ(cb2.step(AgentGraph(s.links, pb, kS), all_but({0, 7}), kNone), (std::vector<int>{3, 4, 5, 6}));
  cb2.drop(6);
  cb2.drop(5);
  EXPECT_EQ(cb2.last(), 4);
  // A middle one cuts the chain there: 4 is no longer stopped, L is 0.
  EXPECT_EQ(cb2.drop(3), (std::vector<int>{4}));
  EXPECT_EQ(cb2.last(), 0);  // back to T's agent
  EXPECT_EQ(cb2.stopped(), stopped_set({0}));
  EXPECT_TRUE(cb2.drop(4).empty());  // no longer stopped: nothing to do
  EXPECT_EQ(cb2.last(), 0);
}

// A stopped agent in the middle of the chain dies: the chain is cut there
// (the agents stopped after it move again) and grows back across the gap.
TEST(ChainBuilder, DropInTheMiddleStillLetsTheChainClose) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  ChainBuilder cb(kN, kStrict);
  cb.start(0, AgentGraph(s.links, layout_a(), kS), kNone);
  ASSERT_EQ(cb.step(AgentGraph(s.links, layout_b(), kS), all_but({0, 7}), kNone), (std::vector<int>{3, 4, 5, 6}));
  // Agent 4 at (25,2), between 3 (29,2) and 5 (21,2), dies.
  EXPECT_EQ(cb.drop(4), (std::vector<int>{5, 6}));
  EXPECT_EQ(cb.last(), 3);
  // Agent 1 (moving) now stands at (25,2), 4 m from both 3 and 5; 10 and 11
  // arrive next to 6 as in layout C.
  auto pos = layout_c();
  pos[1] = {25, 2};
  std::vector<bool> alive(kN, true);
  alive[4] = false;
  const AgentGraph g(s.links, pos, kS, alive);
  ASSERT_TRUE(g.linked(1, 3));
  ASSERT_TRUE(g.linked(1, 5));
  for (int tick = 0; tick < 10 && !cb.closed(); ++tick) cb.step(g, all_but({0, 3, 4, 7}), kNone);
  EXPECT_TRUE(cb.closed()) << "the chain never closes across the gap left by agent 4";
  if (cb.closed()) expect_route_over_stopped(cb, g);
}

// T's agent dies: nothing stays stopped and later steps do nothing (the
// mission restarts the search); no chain without T's agent.
TEST(ChainBuilder, DropOfTheTargetAgentDoesNotCrashLaterSteps) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  ChainBuilder cb(kN, kStrict);
  cb.start(0, AgentGraph(s.links, layout_a(), kS), kNone);
  ASSERT_EQ(cb.step(AgentGraph(s.links, layout_b(), kS), all_but({0, 7}), kNone), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(cb.drop(0), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(cb.last(), -1);
  EXPECT_EQ(cb.target_agent(), -1);
  std::vector<bool> alive(kN, true);
  alive[0] = false;
  const AgentGraph g(s.links, layout_b(), kS, alive);
  cb.step(g, all_but({0, 3, 4, 5, 6}), kNone);  // 7, 8, 9 bring L to S: crashes in close()
  EXPECT_FALSE(cb.closed());
}

// Property check on random runs: agents random-walk in a room; after every
// call, each agent stopped was the best candidate at that moment by the
// rule, the repetition ended for the right reason, and a closed chain's
// route is the cheapest over the stopped agents.
TEST(ChainBuilder, FollowsTheRuleOnRandomRuns) {
  Rng rng(4242);
  int closed_runs = 0, closed_at_start = 0, stops = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const WallModel walls = trial % 2 ? WallModel::Penetrable : WallModel::Impenetrable;
    Scene s(random_room(rng, 26, 9, 0.12), radio(walls, 4.0));
    const int n = 20 + static_cast<int>(rng.below(10));
    // As in a run: the team spreads from S; T's agent is somewhere in the
    // far half of the room.
    std::vector<Cell> pos(static_cast<size_t>(n), s.grid.base());
    const int target = static_cast<int>(rng.below(static_cast<uint64_t>(n)));
    const auto cells = open_cells(s.grid);
    do {
      pos[static_cast<size_t>(target)] = cells[rng.below(cells.size())];
    } while (pos[static_cast<size_t>(target)].x < 13);
    for (int a = 0; a < n; ++a) {
      if (a == target) continue;
      for (int k = 0; k < 10; ++k) {  // a short random walk from S
        const Cell next = step(pos[static_cast<size_t>(a)], static_cast<Dir>(rng.below(5)));
        if (s.grid.open(next)) pos[static_cast<size_t>(a)] = next;
      }
    }
    ChainBuilder cb(n, kStrict);
    cb.start(target, AgentGraph(s.links, pos, s.grid.base()), kNone);
    if (cb.closed()) ++closed_at_start;
    for (int tick = 0; tick < 300 && !cb.closed(); ++tick) {
      // Moving agents take a random step (or stay); stopped ones hold.
      for (int a = 0; a < n; ++a) {
        if (cb.stopped()[static_cast<size_t>(a)]) continue;
        const Dir d = static_cast<Dir>(rng.below(5));
        const Cell next = step(pos[static_cast<size_t>(a)], d);
        if (s.grid.open(next)) pos[static_cast<size_t>(a)] = next;
      }
      const AgentGraph g(s.links, pos, s.grid.base());
      std::vector<bool> moving(static_cast<size_t>(n));
      for (int a = 0; a < n; ++a) moving[static_cast<size_t>(a)] = !cb.stopped()[static_cast<size_t>(a)];
      const auto depth = depths(g);
      std::vector<bool> stopped = cb.stopped();
      int l = cb.last();
      const auto newly = cb.step(g, moving, kNone);
      stops += static_cast<int>(newly.size());
      auto eligible = [&](int b) {
        return b != g.base() && moving[static_cast<size_t>(b)] && !stopped[static_cast<size_t>(b)] &&
               depth[static_cast<size_t>(b)] != kInf_;
      };
      for (int a : newly) {
        ASSERT_FALSE(g.linked(l, g.base())) << "stopped " << a << " after L linked S";
        ASSERT_TRUE(g.linked(l, a)) << a << " does not link L = " << l;
        ASSERT_TRUE(eligible(a)) << a << " was not eligible";
        const auto key = std::make_tuple(depth[static_cast<size_t>(a)], g.cost(l, a), a);
        for (const Edge& e : g.edges(l)) {
          if (!eligible(e.to)) continue;
          ASSERT_LE(key, std::make_tuple(depth[static_cast<size_t>(e.to)], e.cost, e.to))
              << "trial " << trial << ": stopped " << a << " but " << e.to << " ranks first";
        }
        stopped[static_cast<size_t>(a)] = true;
        l = a;
      }
      EXPECT_EQ(cb.last(), l);
      EXPECT_EQ(cb.stopped(), stopped);
      if (cb.closed()) {
        ASSERT_TRUE(g.linked(l, g.base()));
        expect_route_over_stopped(cb, g);
        std::vector<bool> allowed(stopped);
        allowed.push_back(true);  // S
        EXPECT_NEAR(cb.route_cost(), floyd(g, allowed)[static_cast<size_t>(target)][static_cast<size_t>(g.base())],
                    1e-9);
      } else {
        ASSERT_FALSE(g.linked(l, g.base()));
        for (const Edge& e : g.edges(l)) ASSERT_FALSE(eligible(e.to)) << "waiting with candidate " << e.to;
      }
    }
    if (cb.closed()) ++closed_runs;
  }
  // Most runs built their chain by the procedure, not at once.
  EXPECT_GT(closed_runs - closed_at_start, 10) << closed_at_start << " closed at start";
  EXPECT_GT(stops, 50);
}

}  // namespace
}  // namespace antsar

namespace antsar {
namespace {

using namespace relay_test;

constexpr RelayRules kHome{RelayRule::Home, RelayMotion::Model};
constexpr RelayRules kHomeRecruit{RelayRule::Home, RelayMotion::Recruit};
constexpr RelayRules kPaperRecruit{RelayRule::Paper, RelayMotion::Recruit};

// Call A's agents 1 and 2 (infinite depth, both linked to T's agent 0):
// `home` may stop agents of infinite depth, but only those closer to S than
// L by their own home distance. Agent 2's map knows only a detour (40 steps
// against L's 32): refused, also once L is agent 1 (30 steps).
TEST(ChainBuilderHome, RefusesACandidateFartherFromSThanL) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  const AgentGraph ga(s.links, layout_a(), kS);
  FakeReports r;
  r.home[0] = 32;
  r.home[1] = 30;
  r.home[2] = 40;
  ChainBuilder home(kN, kHome), paper(kN, kPaper);
  home.start(0, ga, r);
  paper.start(0, ga, r);
  ASSERT_TRUE(ga.linked(1, 2));
  EXPECT_EQ(home.step(ga, all_but({0}), r), std::vector<int>{1});
  EXPECT_EQ(home.last(), 1);
  EXPECT_EQ(paper.step(ga, all_but({0}), r), (std::vector<int>{1, 2}));
  // Agent 2 learns a way home of 29 steps: now closer than L (30).
  r.home[2] = 29;
  EXPECT_EQ(home.step(ga, all_but({0, 1}), r), std::vector<int>{2});
  // An agent whose map knows no way home is never a candidate.
  ChainBuilder lost(kN, kHome);
  r.home[1] = r.home[2] = kUnreachable;
  lost.start(0, ga, r);
  EXPECT_TRUE(lost.step(ga, all_but({0}), r).empty());
}

// Ranking under `home`: smallest depth, then smallest home distance (not the
// cheaper link, as `strict` and `paper` do), then the lower id.
TEST(ChainBuilderHome, RanksByDepthThenHomeDistanceThenId) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  FakeReports r;
  r.home = {32, 31, 26, 28, 22, 18, 14, 10, 8, 4, 12, 12};
  ChainBuilder home(kN, kHome), strict(kN, kStrict);
  home.start(0, AgentGraph(s.links, layout_a(), kS), r);
  strict.start(0, AgentGraph(s.links, layout_a(), kS), r);
  const AgentGraph gb(s.links, layout_b(), kS);
  // 2 and 3 share depth 6: strict takes 3 (4 m from L, 2 is 4.12 m);
  // home takes 2 (26 steps home against 28).
  EXPECT_EQ(strict.step(gb, all_but({0, 7}), r), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(home.step(gb, all_but({0, 7}), r), (std::vector<int>{2, 4, 5, 6}));
  // Layout C: 10 and 11 tie on depth 2 and on link cost; equal home
  // distances go to the lower id, a smaller one wins.
  const AgentGraph gc(s.links, layout_c(), kS);
  ChainBuilder tie = home;
  EXPECT_EQ(tie.step(gc, all_but({0, 2, 4, 5, 6, 7}), r).front(), 10);
  r.home[11] = 11;
  EXPECT_EQ(home.step(gc, all_but({0, 2, 4, 5, 6, 7}), r).front(), 11);
}

// Under `recruit`, L's relay point is the one it reported when stopped; a
// candidate must be no farther from S than that point (so relays are
// stopped at the point, not on their way to it), under any rule.
TEST(ChainBuilderRecruit, CandidatesNoFartherFromSThanTheRelayPoint) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  const AgentGraph ga(s.links, layout_a(), kS);
  FakeReports r;
  r.home[0] = 32;
  r.point[0] = AgentReports::Point{{29, 2}, 28};
  r.home[2] = 30;  // closer than L (32), farther than L's point (28)
  const auto only_2 = all_but({0, 1});
  ChainBuilder home(kN, kHome), recruit(kN, kHomeRecruit), paper(kN, kPaperRecruit);
  for (ChainBuilder* cb : {&home, &recruit, &paper}) cb->start(0, ga, r);
  EXPECT_EQ(recruit.relay_point(), (std::optional<Cell>{Cell{29, 2}}));
  EXPECT_EQ(home.relay_point(), std::nullopt);  // the paper's motion names none
  EXPECT_EQ(home.step(ga, only_2, r), std::vector<int>{2});
  EXPECT_TRUE(recruit.step(ga, only_2, r).empty());
  EXPECT_TRUE(paper.step(ga, only_2, r).empty());
  // At the point (28 steps home) it is stopped, and its own point is in force.
  r.home[2] = 28;
  r.point[2] = AgentReports::Point{{26, 2}, 24};
  EXPECT_EQ(recruit.step(ga, only_2, r), std::vector<int>{2});
  EXPECT_EQ(recruit.relay_point(), (std::optional<Cell>{Cell{26, 2}}));
  EXPECT_EQ(paper.step(ga, only_2, r), std::vector<int>{2});
  // A cut chain falls back to the point of the agent that is L again.
  recruit.drop(2);
  EXPECT_EQ(recruit.relay_point(), (std::optional<Cell>{Cell{29, 2}}));
}

// An agent standing on L's point passes the point limit whatever its own
// map says of the way home from there (it only knows a detour), but not
// the home limit: it must still be closer to S than L.
TEST(ChainBuilderRecruit, AnAgentOnThePointPassesThePointLimit) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  auto pos = layout_a();
  pos[2] = {29, 2};  // on agent 0's point
  const AgentGraph g(s.links, pos, kS);
  FakeReports r;
  r.home[0] = 32;
  r.point[0] = AgentReports::Point{{29, 2}, 28};
  r.home[2] = 31;  // more than the point's 28, less than L's 32
  const auto only_2 = all_but({0, 1});
  ChainBuilder cb(kN, kHomeRecruit);
  cb.start(0, g, r);
  EXPECT_TRUE(cb.step(g, only_2, r).empty()) << "without positions nobody is known to stand on the point";
  EXPECT_EQ(cb.step(g, only_2, r, pos), std::vector<int>{2});
  ChainBuilder far(kN, kHomeRecruit);
  r.home[2] = 32;  // not closer to S than L
  far.start(0, g, r);
  EXPECT_TRUE(far.step(g, only_2, r, pos).empty());
}

// Route repair: the chain of call B closes over the whole graph (route 0 3
// 4 5 6 7 8 9). Agent 5 dies: 0, 3, 4 keep their order and 4 is L; 6, 7, 8, 9
// are anchors. An agent flying home that links L and an anchor is stopped
// and the new route runs through it.
TEST(ChainBuilderRepair, ADeadRouteAgentIsReplacedFromTheBreak) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  auto pos = layout_b();
  ChainBuilder cb(kN, kStrict);
  cb.start(0, AgentGraph(s.links, pos, kS), kNone);
  ASSERT_EQ(cb.route(), (std::vector<int>{0, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_FALSE(cb.reopen(1)) << "agent 1 is not on the route";
  EXPECT_TRUE(cb.closed());
  ASSERT_TRUE(cb.reopen(5));
  EXPECT_FALSE(cb.closed());
  EXPECT_TRUE(cb.repairing());
  EXPECT_EQ(cb.last(), 4);
  EXPECT_EQ(cb.target_agent(), 0);
  EXPECT_EQ(cb.stopped(), stopped_set({0, 3, 4, 6, 7, 8, 9}));
  EXPECT_TRUE(cb.route().empty());
  std::vector<bool> alive(kN, true);
  alive[5] = false;
  // Nobody flying home links L: the route stays broken.
  std::vector<bool> flying(kN, false);
  flying[10] = flying[11] = true;
  EXPECT_TRUE(cb.step(AgentGraph(s.links, pos, kS, alive), flying, kNone).empty());
  EXPECT_FALSE(cb.closed());
  // 11 flies by where 5 stood: 4 m from L (4) and from the anchor 6.
  pos[11] = {21, 2};
  const AgentGraph g(s.links, pos, kS, alive);
  EXPECT_EQ(cb.step(g, flying, kNone), std::vector<int>{11});
  ASSERT_TRUE(cb.closed());
  EXPECT_FALSE(cb.repairing());
  EXPECT_EQ(cb.route(), (std::vector<int>{0, 3, 4, 11, 6, 7, 8, 9}));
  expect_route_over_stopped(cb, g);
}

// An anchor L links to may itself be cut off from S (anchor 8 died too):
// stopping goes on from L until a route over the stopped agents reaches S.
TEST(ChainBuilderRepair, AnAnchorCutOffFromSDoesNotEndTheRepair) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  auto pos = layout_b();
  ChainBuilder cb(kN, kStrict);
  cb.start(0, AgentGraph(s.links, pos, kS), kNone);
  ASSERT_TRUE(cb.reopen(5));
  EXPECT_TRUE(cb.drop(8).empty());  // anchors 6, 7 are now cut off from 9 and S
  std::vector<bool> alive(kN, true);
  alive[5] = alive[8] = false;
  // Flying home, 4 m or so apart from L (4 at (25,2)) to the anchor 9 at (5,2).
  pos[11] = {21, 2};
  pos[10] = {17, 3};
  pos[2] = {13, 3};
  pos[1] = {9, 2};
  std::vector<bool> flying(kN, false);
  flying[1] = flying[2] = flying[10] = flying[11] = true;
  const AgentGraph g(s.links, pos, kS, alive);
  EXPECT_EQ(cb.step(g, flying, kNone), (std::vector<int>{11, 10, 2, 1}));
  ASSERT_TRUE(cb.closed());
  EXPECT_EQ(cb.route().back(), 9);
  expect_route_over_stopped(cb, g);
}

// In a repair an anchor that dies only leaves the stopped set, a T-side
// agent cuts the chain as in Phase II, and T's own agent cannot be replaced.
TEST(ChainBuilderRepair, DeathsDuringARepair) {
  Scene s(hall(), radio(WallModel::Impenetrable));
  const auto pos = layout_b();
  ChainBuilder cb(kN, kStrict);
  cb.start(0, AgentGraph(s.links, pos, kS), kNone);
  ASSERT_TRUE(cb.reopen(6));
  EXPECT_TRUE(cb.drop(8).empty());
  EXPECT_EQ(cb.stopped(), stopped_set({0, 3, 4, 5, 7, 9}));
  EXPECT_EQ(cb.drop(3), (std::vector<int>{4, 5}));
  EXPECT_EQ(cb.last(), 0);
  EXPECT_EQ(cb.stopped(), stopped_set({0, 7, 9}));
  EXPECT_EQ(cb.drop(0), std::vector<int>{});
  EXPECT_EQ(cb.last(), -1);
  EXPECT_EQ(cb.target_agent(), 0) << "still the agent that found T";

  ChainBuilder lost(kN, kStrict);
  lost.start(0, AgentGraph(s.links, pos, kS), kNone);
  ASSERT_TRUE(lost.reopen(0));
  EXPECT_EQ(lost.last(), -1);
  EXPECT_EQ(lost.target_agent(), 0) << "still the agent that found T";
  std::vector<bool> alive(kN, true);
  alive[0] = false;
  EXPECT_TRUE(lost.step(AgentGraph(s.links, pos, kS, alive), all_but({0}), kNone).empty());
  EXPECT_FALSE(lost.closed());
}

}  // namespace
}  // namespace antsar
