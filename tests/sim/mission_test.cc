// The run's phase logic (Mission, launcher/sim/mission.h; SPEC sections 3-4)
// in process: hand-placed agents on a small room, hand-set reports, no
// engine. Mission does not check that moves are one step, so agents are
// placed wherever a tick needs them.
#include "launcher/sim/mission.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "world/grid.h"
#include "world/link_table.h"
#include "world/radio.h"

namespace antsar {
namespace {

using S = AgentState;

// A room 12 x 5: open x = 1..10, y = 1..3; S (1,1), T (9,1). Impenetrable
// walls, range 5: two agents link iff they are at most 5 m apart.
constexpr Cell kBase{1, 1};
constexpr Cell kTarget{9, 1};

Grid room() {
  Grid g(12, 5);
  for (int y = 1; y <= 3; ++y)
    for (int x = 1; x <= 10; ++x) g.set_open({x, y}, true);
  g.set_base(kBase);
  g.set_target(kTarget);
  return g;
}

// A grid and its link table (which points at the grid): never copied.
struct Scene {
  Scene() : grid(room()), links(grid, RadioParams{}) {}
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Grid grid;
  LinkTable links;
};

// What the agents report, set by hand (no relay point unless set).
class HandReports : public AgentReports {
 public:
  explicit HandReports(std::vector<int> h) : home(std::move(h)), point(home.size()) {}
  int home_distance(int a) const override { return home.at(static_cast<size_t>(a)); }
  std::optional<Point> relay_point(int a) const override { return point.at(static_cast<size_t>(a)); }
  std::vector<int> home;
  std::vector<std::optional<Point>> point;
};

using Ids = std::vector<int>;
using States = std::vector<AgentState>;

// The layout used by most tests (4 agents):
//   0 "A" on T (9,1), home 8;
//   1 "B" at (7,2), home 7: links A (2.24 m), not S (6.08 m);
//   2 "C" at (1,3), home 2: links S only;
//   3 "R" at (10,3), home 11: links A and B, but its home distance is not
//     below theirs, so the Home rule never stops it.
// Nothing links A to S, so the chain does not close at discovery.
std::vector<Cell> discovery_layout() { return {kTarget, {7, 2}, {1, 3}, {10, 3}}; }
const std::vector<bool> kAll4(4, true);

// The four agents of discovery_layout() with their homes, T found at tick 5
// (A and B stopped, C and R searching).
struct FoundAtFive {
  explicit FoundAtFive(MissionLimits lim = {}) : m(sc.links, kBase, kTarget, 4, lim) { m.after_tick(5, pos, kAll4, rep); }
  Scene sc;
  Mission m;
  HandReports rep{std::vector<int>{8, 7, 2, 11}};
  std::vector<Cell> pos = discovery_layout();
};

TEST(Mission, NoDiscoveryWhileNobodyStandsOnTheTarget) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 4);
  HandReports rep({8, 7, 2, 11});
  const std::vector<Cell> pos = {{8, 1}, {7, 2}, {1, 3}, {10, 3}};
  EXPECT_FALSE(m.wants_reports(pos, kAll4));
  const Orders o = m.after_tick(1, pos, kAll4, rep);
  EXPECT_FALSE(o.discovered);
  EXPECT_FALSE(o.commands());
  EXPECT_EQ(m.phase(), Phase::Search);
  EXPECT_EQ(m.discovery_tick(), -1);
  EXPECT_EQ(m.target_agent(), -1);
  EXPECT_EQ(m.states(), States(4, S::Searching));
  EXPECT_EQ(std::string(m.reason()), "");
}

TEST(Mission, DiscoveryIsDeclaredOnTheTickAnAgentStandsOnTheTarget) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 4);
  HandReports rep({8, 7, 2, 11});
  const auto pos = discovery_layout();
  EXPECT_TRUE(m.wants_reports(pos, kAll4));
  const Orders o = m.after_tick(5, pos, kAll4, rep);
  EXPECT_TRUE(o.discovered);
  EXPECT_FALSE(o.closed);
  // T's agent stops, then B (linked to L = A, home 7 < 8); R (home 11) is
  // not a candidate and C does not link to B.
  EXPECT_EQ(o.stop, (Ids{0, 1}));
  EXPECT_TRUE(o.hold.empty());
  EXPECT_TRUE(o.release.empty());
  EXPECT_TRUE(o.resume.empty());
  EXPECT_FALSE(o.relay_point.has_value());  // nobody reported one
  EXPECT_EQ(m.phase(), Phase::Relay);
  EXPECT_EQ(m.discovery_tick(), 5);
  EXPECT_EQ(m.target_agent(), 0);
  EXPECT_EQ(m.chain().last(), 1);
  EXPECT_EQ(m.stopped_count(), 2);
  EXPECT_EQ(m.states(), (States{S::Stopped, S::Stopped, S::Searching, S::Searching}));
  EXPECT_EQ(m.closed_tick(), -1);
  EXPECT_TRUE(m.closed_route().empty());
  EXPECT_TRUE(m.wants_reports(pos, kAll4));  // Phase II asks every tick
}

TEST(Mission, ADeadAgentOnTheTargetDoesNotDiscoverItAndTheLowestLiveIdDoes) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 3);
  HandReports rep({8, 8, 8});
  const std::vector<bool> alive = {false, true, true};
  const std::vector<Cell> only_dead = {kTarget, {2, 1}, {3, 1}};
  EXPECT_FALSE(m.wants_reports(only_dead, alive));
  Orders o = m.after_tick(3, only_dead, alive, rep);
  EXPECT_FALSE(o.discovered);
  EXPECT_TRUE(o.stop.empty());
  EXPECT_EQ(m.phase(), Phase::Search);
  // All three on T: 0 is dead, so 1 (the lowest live id) is T's agent; 2
  // links to it but its home distance is not below 1's.
  const std::vector<Cell> all_on_t(3, kTarget);
  o = m.after_tick(4, all_on_t, alive, rep);
  EXPECT_TRUE(o.discovered);
  EXPECT_EQ(m.discovery_tick(), 4);
  EXPECT_EQ(m.target_agent(), 1);
  EXPECT_EQ(o.stop, (Ids{1}));
  EXPECT_EQ(m.states()[1], S::Stopped);
  EXPECT_EQ(m.states()[2], S::Searching);
  EXPECT_FALSE(m.chain().stopped()[0]);
  EXPECT_EQ(m.phase(), Phase::Relay);
}

TEST(Mission, ARunLimitedToSearchEndsOkAtDiscovery) {
  Scene sc;
  MissionLimits lim;
  lim.last = Phase::Search;
  Mission m(sc.links, kBase, kTarget, 4, lim);
  HandReports rep({8, 7, 2, 11});
  const std::vector<Cell> away = {{8, 1}, {7, 2}, {1, 3}, {10, 3}};
  for (int64_t t = 1; t <= 3; ++t) {
    m.after_tick(t, away, kAll4, rep);
    ASSERT_EQ(m.phase(), Phase::Search) << "tick " << t;
  }
  const Orders o = m.after_tick(4, discovery_layout(), kAll4, rep);
  EXPECT_TRUE(o.discovered);
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "ok");
  EXPECT_EQ(m.discovery_tick(), 4);
  EXPECT_EQ(m.done_tick(), 4);
  EXPECT_EQ(m.target_agent(), 0);
  EXPECT_EQ(m.closed_tick(), -1);
  // Once done, later ticks change nothing.
  const Orders later = m.after_tick(5, discovery_layout(), kAll4, rep);
  EXPECT_FALSE(later.discovered);
  EXPECT_FALSE(later.commands());
  EXPECT_EQ(m.done_tick(), 4);
}

TEST(Mission, MaxTicksBeforeDiscoveryEndsTheRunWithItsReason) {
  Scene sc;
  MissionLimits lim;
  lim.max_ticks = 3;
  Mission m(sc.links, kBase, kTarget, 4, lim);
  HandReports rep({8, 7, 2, 11});
  const std::vector<Cell> away = {{8, 1}, {7, 2}, {1, 3}, {10, 3}};
  m.after_tick(1, away, kAll4, rep);
  m.after_tick(2, away, kAll4, rep);
  EXPECT_EQ(m.phase(), Phase::Search);
  EXPECT_EQ(std::string(m.reason()), "");
  m.after_tick(3, away, kAll4, rep);
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "max_ticks reached before discovery");
  EXPECT_EQ(m.done_tick(), 3);
  // An agent reaching T after the end is not a discovery.
  const Orders o = m.after_tick(4, discovery_layout(), kAll4, rep);
  EXPECT_FALSE(o.discovered);
  EXPECT_TRUE(o.stop.empty());
  EXPECT_EQ(m.discovery_tick(), -1);
  EXPECT_EQ(m.done_tick(), 3);
}

TEST(Mission, MaxTicksDuringPhaseTwoEndsBeforeTheChainClosed) {
  MissionLimits lim;
  lim.max_ticks = 6;
  FoundAtFive f(lim);
  Mission& m = f.m;
  HandReports& rep = f.rep;
  ASSERT_EQ(m.phase(), Phase::Relay);
  m.after_tick(6, discovery_layout(), kAll4, rep);  // C never comes close
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "max_ticks reached before the chain closed");
  EXPECT_EQ(m.done_tick(), 6);
}

// After T's agent died the search starts over; the victim was found, so a
// run that ends there ends before the chain closed, not before discovery.
TEST(Mission, MaxTicksInASearchThatStartedOverEndsBeforeTheChainClosed) {
  MissionLimits lim;
  lim.max_ticks = 7;
  FoundAtFive f(lim);
  Mission& m = f.m;
  m.after_tick(6, f.pos, {false, true, true, true}, f.rep);
  ASSERT_EQ(m.phase(), Phase::Search);
  std::vector<Cell> away = f.pos;
  away[0] = {8, 1};  // nobody alive on T
  m.after_tick(7, away, {false, true, true, true}, f.rep);
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(m.end_reason(), MissionEnd::MaxTicksBeforeClosure);
  EXPECT_EQ(m.discovery_tick(), 5);
}

TEST(Mission, MaxRelayTicksCountsFromDiscovery) {
  MissionLimits lim;
  lim.max_relay_ticks = 3;
  FoundAtFive f(lim);
  Mission& m = f.m;
  HandReports& rep = f.rep;
  m.after_tick(6, discovery_layout(), kAll4, rep);
  m.after_tick(7, discovery_layout(), kAll4, rep);
  EXPECT_EQ(m.phase(), Phase::Relay);
  m.after_tick(8, discovery_layout(), kAll4, rep);
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "max_relay_ticks reached before the chain closed");
  EXPECT_EQ(m.done_tick(), 8);
}

TEST(Mission, PhaseTwoWithNoSearchingAgentLeftEndsTheRun) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 3);
  HandReports rep({8, 7, 2});
  const std::vector<Cell> pos = {kTarget, {7, 2}, {1, 3}};
  m.after_tick(5, pos, {true, true, true}, rep);
  ASSERT_EQ(m.phase(), Phase::Relay);  // C still searches
  const Orders o = m.after_tick(6, pos, {true, true, false}, rep);  // and dies
  EXPECT_TRUE(o.stop.empty());
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "not enough agents to close the chain");
  EXPECT_EQ(m.done_tick(), 6);
  EXPECT_EQ(m.closed_tick(), -1);
  EXPECT_TRUE(m.closed_route().empty());
}

TEST(Mission, EveryAgentStoppedAtDiscoveryEndsTheRunAtOnce) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 2);
  HandReports rep({8, 7});
  const Orders o = m.after_tick(5, std::vector<Cell>{kTarget, {7, 2}}, {true, true}, rep);
  EXPECT_EQ(o.stop, (Ids{0, 1}));
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "not enough agents to close the chain");
  EXPECT_EQ(m.done_tick(), 5);
}

TEST(Mission, TheChainClosesThroughStoppedAgentsAndReleasesTheOthers) {
  FoundAtFive f;
  Mission& m = f.m;
  HandReports& rep = f.rep;
  std::vector<Cell>& pos = f.pos;
  ASSERT_EQ(m.states(), (States{S::Stopped, S::Stopped, S::Searching, S::Searching}));

  // Tick 6: C at (5,1), home 4, links B (2.24 m) and S (4 m): stopped, and
  // L links S. Over the stopped agents the cheapest route is A -> C -> S
  // (4 + 4 = 8 m; via B 8.47 m), so B, stopped but off the route, is
  // released with R.
  pos[2] = {5, 1};
  rep.home[2] = 4;
  Orders o = m.after_tick(6, pos, kAll4, rep);
  EXPECT_FALSE(o.discovered);
  EXPECT_TRUE(o.closed);
  EXPECT_EQ(o.stop, (Ids{2}));
  EXPECT_EQ(o.hold, (Ids{0, 2}));
  EXPECT_EQ(o.release, (Ids{1, 3}));
  EXPECT_FALSE(o.relay_point.has_value());
  EXPECT_EQ(m.closed_tick(), 6);
  EXPECT_EQ(m.closed_route(), (Ids{0, 2}));
  EXPECT_NEAR(m.closed_route_cost(), 8.0, 1e-12);
  EXPECT_EQ(m.phase(), Phase::Return);
  EXPECT_EQ(m.states(), (States{S::Holding, S::Returning, S::Holding, S::Returning}));
  EXPECT_FALSE(m.wants_reports(pos, kAll4));

  // Tick 7: B reaches S (home), R still flies.
  pos[1] = kBase;
  pos[3] = {6, 3};
  o = m.after_tick(7, pos, kAll4, rep);
  EXPECT_FALSE(o.commands());
  EXPECT_EQ(m.states(), (States{S::Holding, S::Home, S::Holding, S::Returning}));
  EXPECT_EQ(m.phase(), Phase::Return);

  // Tick 8: R home too: the run ends ok.
  pos[3] = kBase;
  m.after_tick(8, pos, kAll4, rep);
  EXPECT_EQ(m.states(), (States{S::Holding, S::Home, S::Holding, S::Home}));
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "ok");
  EXPECT_EQ(m.done_tick(), 8);
  EXPECT_EQ(m.discovery_tick(), 5);
  EXPECT_EQ(m.closed_tick(), 6);
}

TEST(Mission, ARunLimitedToRelayEndsOkWhenTheChainCloses) {
  Scene sc;
  MissionLimits lim;
  lim.last = Phase::Relay;
  Mission m(sc.links, kBase, kTarget, 4, lim);
  HandReports rep({8, 7, 2, 11});
  auto pos = discovery_layout();
  m.after_tick(5, pos, kAll4, rep);
  EXPECT_EQ(m.phase(), Phase::Relay);
  pos[2] = {5, 1};
  rep.home[2] = 4;
  const Orders o = m.after_tick(6, pos, kAll4, rep);
  EXPECT_TRUE(o.closed);
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "ok");
  EXPECT_EQ(m.done_tick(), 6);
  EXPECT_EQ(m.closed_route(), (Ids{0, 2}));
}

TEST(Mission, AReleasedAgentStandingOnTheBaseIsHomeAtOnce) {
  FoundAtFive f;
  Mission& m = f.m;
  HandReports& rep = f.rep;
  std::vector<Cell>& pos = f.pos;
  pos[2] = {5, 1};
  rep.home[2] = 4;
  pos[3] = kBase;  // R is at S when released
  m.after_tick(6, pos, kAll4, rep);
  EXPECT_EQ(m.states(), (States{S::Holding, S::Returning, S::Holding, S::Home}));
  EXPECT_EQ(m.phase(), Phase::Return);  // B still flies
}

TEST(Mission, TheChainClosesAtDiscoveryWhenTheTeamAlreadyLinksTToS) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 3);
  HandReports rep({8, 4, 11});
  // B, still searching, at (5,1): A -> B -> S is 4 + 4 m over any agent.
  const std::vector<Cell> pos = {kTarget, {5, 1}, {10, 3}};
  const std::vector<bool> alive(3, true);
  const Orders o = m.after_tick(5, pos, alive, rep);
  EXPECT_TRUE(o.discovered);
  EXPECT_TRUE(o.closed);
  EXPECT_EQ(o.stop, (Ids{0}));  // B holds without being stopped first
  EXPECT_EQ(o.hold, (Ids{0, 1}));
  EXPECT_EQ(o.release, (Ids{2}));
  EXPECT_EQ(m.discovery_tick(), 5);
  EXPECT_EQ(m.closed_tick(), 5);
  EXPECT_EQ(m.closed_route(), (Ids{0, 1}));
  EXPECT_NEAR(m.closed_route_cost(), 8.0, 1e-12);
  EXPECT_EQ(m.states(), (States{S::Holding, S::Holding, S::Returning}));
  EXPECT_EQ(m.phase(), Phase::Return);
}

TEST(Mission, ADeadAgentIsNeverStoppedHeldReleasedOrOnTheRoute) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 3);
  HandReports rep({8, 4, 2});
  // Agent 1 is dead at (5,1), where alive it would link A to S at once.
  std::vector<Cell> pos = {kTarget, {5, 1}, {1, 3}};
  const std::vector<bool> alive = {true, false, true};
  Orders o = m.after_tick(5, pos, alive, rep);
  EXPECT_TRUE(o.discovered);
  EXPECT_FALSE(o.closed);
  EXPECT_EQ(o.stop, (Ids{0}));
  EXPECT_EQ(m.phase(), Phase::Relay);
  // Tick 6: agent 2 at (5,2), home 5: links A (4.12 m) and S (4.12 m).
  pos[2] = {5, 2};
  rep.home[2] = 5;
  o = m.after_tick(6, pos, alive, rep);
  EXPECT_TRUE(o.closed);
  EXPECT_EQ(o.stop, (Ids{2}));
  EXPECT_EQ(o.hold, (Ids{0, 2}));
  EXPECT_TRUE(o.release.empty());
  EXPECT_EQ(m.closed_route(), (Ids{0, 2}));
  EXPECT_NEAR(m.closed_route_cost(), 2 * std::sqrt(17.0), 1e-12);
  EXPECT_FALSE(m.chain().stopped()[1]);
  EXPECT_NE(m.states()[1], S::Stopped);
  EXPECT_NE(m.states()[1], S::Holding);
  // Nobody alive is left flying: done.
  EXPECT_EQ(m.phase(), Phase::Done);
  EXPECT_EQ(std::string(m.reason()), "ok");
  EXPECT_EQ(m.done_tick(), 6);
}

TEST(Mission, WhenTsAgentDiesTheStoppedAgentsResumeAndTheSearchStartsOver) {
  FoundAtFive f;
  Mission& m = f.m;
  HandReports& rep = f.rep;
  std::vector<Cell>& pos = f.pos;
  ASSERT_EQ(m.stopped_count(), 2);
  Orders o = m.after_tick(6, pos, {false, true, true, true}, rep);
  EXPECT_EQ(o.resume, (Ids{1}));
  EXPECT_TRUE(o.stop.empty());
  EXPECT_EQ(m.phase(), Phase::Search);
  EXPECT_EQ(m.target_agent(), -1);
  EXPECT_EQ(m.stopped_count(), 0);
  EXPECT_EQ(m.states()[1], S::Searching);
  // R reaches T: T's agent again, but not a second discovery.
  pos[3] = kTarget;
  rep.home[3] = 8;
  o = m.after_tick(7, pos, {false, true, true, true}, rep);
  EXPECT_FALSE(o.discovered);
  EXPECT_EQ(m.discovery_tick(), 5);
  EXPECT_EQ(m.target_agent(), 3);
  EXPECT_EQ(o.stop, (Ids{3, 1}));  // B links R (2.24 m), home 7 < 8
  EXPECT_EQ(m.phase(), Phase::Relay);
}

// T's agent dies (the search starts over) and is restarted where it fell,
// on T: the next tick asks for reports, as the discovery it makes needs them.
TEST(Mission, ARestartedAgentOnTheTargetIsAskedForReports) {
  FoundAtFive f;
  Mission& m = f.m;
  m.after_tick(6, f.pos, {false, true, true, true}, f.rep);
  ASSERT_EQ(m.phase(), Phase::Search);
  EXPECT_FALSE(m.wants_reports(f.pos, {false, true, true, true})) << "nobody alive on T";
  EXPECT_TRUE(m.wants_reports(f.pos, kAll4)) << "A is back, on T";
  const Orders o = m.after_tick(7, f.pos, kAll4, f.rep);
  EXPECT_EQ(m.target_agent(), 0);
  EXPECT_EQ(m.phase(), Phase::Relay);
  EXPECT_FALSE(o.discovered) << "not a second discovery";
}

TEST(Mission, ADeadChainAgentFreesTheAgentsStoppedAfterIt) {
  FoundAtFive f;
  Mission& m = f.m;
  HandReports& rep = f.rep;
  std::vector<Cell>& pos = f.pos;
  // Tick 6: R at (7,3), home 6, links L = B (1 m): stopped; it does not
  // link S, so the chain stays open: 0, 1, 3.
  pos[3] = {7, 3};
  rep.home[3] = 6;
  Orders o = m.after_tick(6, pos, kAll4, rep);
  EXPECT_EQ(o.stop, (Ids{3}));
  EXPECT_EQ(m.chain().order(), (Ids{0, 1, 3}));
  EXPECT_EQ(m.chain().last(), 3);
  // Tick 7: B dies. R, stopped after it, resumes the search and L falls
  // back to A. C, now at (5,1) (home 4, depth 0), is the best candidate
  // linked to A and links S: the route is A -> C, and R is released.
  pos[2] = {5, 1};
  rep.home[2] = 4;
  const std::vector<bool> b_dead = {true, false, true, true};
  o = m.after_tick(7, pos, b_dead, rep);
  EXPECT_EQ(o.resume, (Ids{3}));
  EXPECT_EQ(o.stop, (Ids{2}));
  EXPECT_TRUE(o.closed);
  EXPECT_EQ(m.closed_route(), (Ids{0, 2}));
  EXPECT_NEAR(m.closed_route_cost(), 8.0, 1e-12);
  EXPECT_EQ(o.hold, (Ids{0, 2}));
  EXPECT_EQ(o.release, (Ids{3}));  // not the dead B
  EXPECT_FALSE(m.chain().stopped()[1]);
  EXPECT_EQ(m.states()[0], S::Holding);
  EXPECT_EQ(m.states()[2], S::Holding);
  EXPECT_EQ(m.states()[3], S::Returning);
}

TEST(Mission, WhileTheChainIsOpenOrdersCarryLsRelayPoint) {
  Scene sc;
  Mission m(sc.links, kBase, kTarget, 4);  // default rules: home + recruit
  HandReports rep({8, 7, 2, 11});
  rep.point[0] = AgentReports::Point{{7, 2}, 7};  // where B stands
  rep.point[1] = AgentReports::Point{{4, 2}, 3};
  auto pos = discovery_layout();
  Orders o = m.after_tick(5, pos, kAll4, rep);
  EXPECT_EQ(o.stop, (Ids{0, 1}));
  ASSERT_TRUE(o.relay_point.has_value());
  EXPECT_EQ(*o.relay_point, (Cell{4, 2}));  // B's, the last stopped
  // Tick 6: C at (5,1), home 4: linked to B, but under recruit its home
  // distance must be at most the point's (3), and it is not on the point.
  pos[2] = {5, 1};
  rep.home[2] = 4;
  o = m.after_tick(6, pos, kAll4, rep);
  EXPECT_TRUE(o.stop.empty());
  EXPECT_FALSE(o.closed);
  ASSERT_TRUE(o.relay_point.has_value());
  EXPECT_EQ(*o.relay_point, (Cell{4, 2}));
  // Tick 7: C on the point (4,2), home 5 (< B's 7): stopped; it links S
  // (3.16 m) and not A (5.10 m), so the route runs A -> B -> C.
  pos[2] = {4, 2};
  rep.home[2] = 5;
  o = m.after_tick(7, pos, kAll4, rep);
  EXPECT_EQ(o.stop, (Ids{2}));
  EXPECT_TRUE(o.closed);
  EXPECT_FALSE(o.relay_point.has_value());
  EXPECT_EQ(m.closed_route(), (Ids{0, 1, 2}));
  EXPECT_NEAR(m.closed_route_cost(), std::sqrt(5.0) + 3.0 + std::sqrt(10.0), 1e-12);
  EXPECT_EQ(o.hold, (Ids{0, 1, 2}));
  EXPECT_EQ(o.release, (Ids{3}));
}

TEST(Mission, ARouteAgentDyingAfterClosureOpensARepairAndCallsOutTheAgentsAtHome) {
  FoundAtFive f;
  Mission& m = f.m;
  HandReports& rep = f.rep;
  std::vector<Cell>& pos = f.pos;
  pos[2] = {5, 1};
  rep.home[2] = 4;
  m.after_tick(6, pos, kAll4, rep);
  ASSERT_EQ(m.closed_route(), (Ids{0, 2}));
  // Tick 7: C (route, next to S) dies; B reaches S.
  pos[1] = kBase;
  const std::vector<bool> c_dead = {true, true, false, true};
  Orders o = m.after_tick(7, pos, c_dead, rep);
  EXPECT_EQ(m.phase(), Phase::Repair);
  ASSERT_EQ(m.repairs().size(), 1u);
  EXPECT_EQ(m.repairs()[0].agent, 2);
  EXPECT_EQ(m.repairs()[0].broke, 7);
  EXPECT_EQ(m.repairs()[0].repaired, -1);
  EXPECT_TRUE(o.resume.empty());  // reports are asked for from the next tick
  EXPECT_EQ(m.states()[1], S::Home);
  EXPECT_TRUE(m.wants_reports(pos, c_dead));
  // Tick 8: the agent at home is called out again; R (home 11, not below
  // A's 8) is not stopped.
  pos[3] = {8, 3};
  o = m.after_tick(8, pos, c_dead, rep);
  EXPECT_EQ(o.resume, (Ids{1}));
  EXPECT_TRUE(o.hold.empty());
  EXPECT_EQ(m.states()[1], S::Searching);
  EXPECT_EQ(m.phase(), Phase::Repair);
  EXPECT_EQ(m.closed_route(), (Ids{0, 2}));  // the route as it first closed
}

TEST(Mission, PhaseNamesAndLastPhase) {
  EXPECT_EQ(std::string(phase_name(Phase::Search)), "search");
  EXPECT_EQ(std::string(phase_name(Phase::Relay)), "relay");
  EXPECT_EQ(std::string(phase_name(Phase::Return)), "return");
  EXPECT_EQ(std::string(phase_name(Phase::Done)), "done");
  EXPECT_EQ(std::string(phase_name(Phase::Repair)), "repair");
  EXPECT_EQ(last_phase("search"), Phase::Search);
  EXPECT_EQ(last_phase("relay"), Phase::Relay);
  EXPECT_EQ(last_phase("return"), Phase::Return);
  EXPECT_EQ(last_phase("anything"), Phase::Return);
}

}  // namespace
}  // namespace antsar
