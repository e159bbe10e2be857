// Route repair (beyond the paper; Mission, launcher/sim/mission.h): a route agent
// that dies after the chain closed is replaced from the agents flying home
// or called out from S, and a break nobody can mend ends the run with its
// reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "launcher/sim/engine.h"
#include "launcher/sim/fault_schedule.h"
#include "launcher/sim/result.h"
#include "tests/sim/engine_test_util.h"
#include "world/link_table.h"

namespace antsar {
namespace {

Scenario umaze() { return engine_test::umaze_scenario("repair_umaze.txt"); }

// The same run with route agent `agent` killed the tick after the chain
// closed.
RunResult killed_after_closure(const RunResult& base, int agent) {
  Scenario s = umaze();
  s.faults = parse_faults("kill " + std::to_string(agent) + " at " +
                          std::to_string(base.phase1.ticks + base.phase2.ticks + 1));
  return run_scenario(s);
}

TEST(RouteRepair, TheAgentNextToSIsReplacedAndEveryoneStillGoesHome) {
  const RunResult base = run_scenario(umaze());
  ASSERT_TRUE(base.ok) << base.reason;
  ASSERT_GE(base.phase2.route.size(), 9u);
  EXPECT_TRUE(base.repairs.empty());
  const int last = base.phase2.route.back();
  const RunResult r = killed_after_closure(base, last);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.repairs.size(), 1u);
  const RouteRepair& x = r.repairs[0];
  EXPECT_EQ(x.agent, last);
  // Killed at the end of closure + 1; its death is seen the tick after.
  EXPECT_EQ(x.broke, base.phase1.ticks + base.phase2.ticks + 2);
  ASSERT_GE(x.repaired, x.broke + 1) << "the replacements are asked for from the tick after the break";
  EXPECT_EQ(repair_ticks(r), static_cast<double>(x.repaired - x.broke));
  // The new route keeps the old one up to the break and ends next to S,
  // every hop a link, without the dead agent.
  ASSERT_GE(x.route.size(), base.phase2.route.size());
  EXPECT_TRUE(std::equal(base.phase2.route.begin(), base.phase2.route.end() - 1, x.route.begin()));
  EXPECT_EQ(std::count(x.route.begin(), x.route.end(), last), 0);
  const Grid g = scenario_grid(r.scenario);
  const LinkTable links(g, r.scenario.radio);
  for (size_t k = 0; k < x.route.size(); ++k) {
    const Cell a = r.final_positions[static_cast<size_t>(x.route[k])];
    const Cell b = k + 1 < x.route.size() ? r.final_positions[static_cast<size_t>(x.route[k + 1])] : g.base();
    EXPECT_GE(links.cost(g.index(a), g.index(b)), 0.0) << "hop " << k << " of the repaired route does not link";
    EXPECT_EQ(r.final_states[static_cast<size_t>(x.route[k])], AgentState::Holding);
  }
  // Phase II itself is the fault-free one; the result keeps its route.
  EXPECT_EQ(r.phase2.route, base.phase2.route);
  EXPECT_EQ(r.phase2.ticks, base.phase2.ticks);
  for (size_t a = 0; a < r.final_states.size(); ++a) {
    const bool on_route = std::count(x.route.begin(), x.route.end(), static_cast<int>(a)) > 0;
    if (static_cast<int>(a) != last && !on_route) {
      EXPECT_EQ(r.final_states[a], AgentState::Home) << "agent " << a;
    }
  }
  const std::string json = result_json(r);
  EXPECT_NE(json.find("\"repairs\""), std::string::npos);
  EXPECT_NE(result_summary(r).find("repair:   route agent " + std::to_string(last)), std::string::npos);
}

// A break next to T, far from every agent still flying: the agents that are
// home are called out again, one stands in, and the others go home again.
TEST(RouteRepair, AgentsHomeAreCalledOutToMendABreakNearT) {
  const RunResult base = run_scenario(umaze());
  ASSERT_TRUE(base.ok) << base.reason;
  const int second = base.phase2.route[1];
  const RunResult r = killed_after_closure(base, second);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.repairs.size(), 1u);
  const RouteRepair& x = r.repairs[0];
  ASSERT_GE(x.repaired, 0);
  EXPECT_EQ(x.route.front(), base.phase2.route.front());
  EXPECT_EQ(std::count(x.route.begin(), x.route.end(), second), 0);
  // Agents called out fly again: the return costs more than without a break.
  EXPECT_GT(r.ret.energy, base.ret.energy);
  EXPECT_GT(r.ticks, base.ticks);
  for (size_t a = 0; a < r.final_states.size(); ++a) {
    const bool on_route = std::count(x.route.begin(), x.route.end(), static_cast<int>(a)) > 0;
    if (static_cast<int>(a) != second) {
      EXPECT_EQ(r.final_states[a], on_route ? AgentState::Holding : AgentState::Home) << "agent " << a;
    }
  }
}

TEST(RouteRepair, ABreakNobodyCanMendEndsTheRunWithItsReason) {
  const RunResult base = run_scenario(umaze());
  ASSERT_TRUE(base.ok) << base.reason;
  // T's own agent: no agent flying home can stand on T for it.
  const RunResult r = killed_after_closure(base, base.phase2.route.front());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "the route broke and could not be repaired");
  ASSERT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(r.repairs[0].repaired, -1);
  EXPECT_TRUE(r.repairs[0].route.empty());
  EXPECT_EQ(repair_ticks(r), static_cast<double>(r.ticks - r.repairs[0].broke));
  // It ends when the last released agent is home, as a fault-free run does.
  EXPECT_LE(r.ticks, base.ticks);
  EXPECT_NE(result_summary(r).find("never repaired"), std::string::npos);
}

TEST(RouteRepair, AFaultFreeRunHasNoRepairsInItsJson) {
  const RunResult base = run_scenario(umaze());
  EXPECT_EQ(result_json(base).find("repairs"), std::string::npos);
  EXPECT_EQ(repair_ticks(base), 0.0);
}

}  // namespace
}  // namespace antsar
