// The fault schedule (launcher/sim/fault_schedule.h): its text form, its
// [[faults]] tables, the agents a kill names, and what antsar sim does
// with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "launcher/sim/engine.h"
#include "launcher/sim/fault_schedule.h"
#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "world/link_table.h"

namespace antsar {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_faults(text);
  } catch (const FaultError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSchedule, EveryKindReadsAndPrintsBackTheSame) {
  const std::string text =
      "kill 3,7 at 120; kill 30% at discovery; kill 5 at closure; kill relay at 200; kill world at 9; "
      "pause world at 200 for 1500ms; pause relay at 3 for 1ms; pause agent 4 at 10 for 800ms; "
      "loss 0.3 from 100 to 400; loss 0.5 delay 50ms jitter 10ms duplicate 0.1 from 1 to 2; "
      "cut x=12 from 5 to 50; cut y=3 from 0 to 1; cut rect=2,3,10,12 from 7 to 9; "
      "loss 1 from 3 to 4 in rect=0,0,5,5; restart 3,7 at 300; restart dead at closure; restart relay at 40; "
      "restart relay at discovery";
  const std::vector<FaultSpec> f = parse_faults(text);
  ASSERT_EQ(f.size(), 18u);
  EXPECT_EQ(format_faults(f), text);
  EXPECT_EQ(f[0].kind, FaultSpec::Kind::KillAgents);
  EXPECT_EQ(f[0].agents, (std::vector<int>{3, 7}));
  EXPECT_EQ(f[0].tick, 120);
  EXPECT_DOUBLE_EQ(f[1].share, 0.3);
  EXPECT_EQ(f[1].when, FaultSpec::When::Discovery);
  EXPECT_EQ(f[2].when, FaultSpec::When::Closure);
  EXPECT_EQ(f[3].kind, FaultSpec::Kind::KillProcess);
  EXPECT_EQ(f[3].process, FaultSpec::Process::Relay);
  EXPECT_EQ(f[7].process, FaultSpec::Process::Agent);
  EXPECT_EQ(f[7].agent, 4);
  EXPECT_EQ(f[7].ms, 800);
  EXPECT_EQ(f[9].delay_ms, 50);
  EXPECT_EQ(f[9].jitter_ms, 10);
  EXPECT_DOUBLE_EQ(f[9].duplicate, 0.1);
  EXPECT_EQ(f[9].until, 2);
  EXPECT_TRUE(f[10].cuts(11, 0, 12, 0));
  EXPECT_FALSE(f[10].cuts(12, 0, 20, 9));
  EXPECT_TRUE(f[12].cuts(2, 3, 1, 3)) << "leaves the rectangle";
  EXPECT_FALSE(f[12].cuts(2, 3, 10, 12)) << "both inside";
  EXPECT_FALSE(f[12].cuts(0, 0, 11, 13)) << "both outside";
  EXPECT_TRUE(f[10].holds(5) && f[10].holds(49) && !f[10].holds(50) && !f[10].holds(4));
  EXPECT_TRUE(f[13].inside(5, 0) && !f[13].inside(6, 0));
  EXPECT_TRUE(f[8].inside(1000, 1000)) << "a window without a region holds everywhere";
  EXPECT_EQ(f[14].kind, FaultSpec::Kind::Restart);
  EXPECT_EQ(f[14].agents, (std::vector<int>{3, 7}));
  EXPECT_TRUE(f[14].due(300, false, false) && !f[14].due(299, false, false));
  EXPECT_TRUE(f[15].agents.empty()) << "restart dead: whoever is dead then";
  EXPECT_TRUE(f[15].due(80, false, true));
  EXPECT_FALSE(f[14].needs_processes()) << "antsar sim restarts agents too";
  EXPECT_EQ(f[16].kind, FaultSpec::Kind::RestartRelay);
  EXPECT_TRUE(f[16].due(40, false, false) && !f[16].due(41, false, false));
  EXPECT_TRUE(f[17].due(7, true, false) && !f[17].due(7, false, true));
  EXPECT_FALSE(f[16].restarts(0)) << "a relay restart brings back no agent";
  EXPECT_FALSE(f[16].needs_processes()) << "antsar sim restores its mission too";
  // Spacing and empty entries do not matter.
  EXPECT_EQ(format_faults(parse_faults("  kill  2  at 5 ;; ")), "kill 2 at 5");
  EXPECT_TRUE(parse_faults("").empty());
}

TEST(FaultSchedule, BadTextIsOneLineNamingTheFault) {
  EXPECT_EQ(error_of("kill 2 at 5; explode 3"), "fault 2: unknown kind 'explode' (kill, restart, pause, loss or cut)");
  EXPECT_EQ(error_of("restart all at 5"), "fault 1: agents must be ids 0..65534 separated by commas, dead, or relay, got 'all'");
  EXPECT_EQ(error_of("restart 2"), "fault 1: ends where at should come");
  EXPECT_EQ(check_faults(parse_faults("restart 1,12 at 3"), 10), "fault 1: agent 12 is not in a team of 10");
  EXPECT_EQ(error_of("cut z=3 from 1 to 2"), "fault 1: a cut is x=N, y=N or rect=X0,Y0,X1,Y1, got 'z=3'");
  EXPECT_EQ(error_of("cut rect=5,1,2,3 from 1 to 2"), "fault 1: rect must be X0,Y0,X1,Y1 with X0 <= X1, Y0 <= Y1, got 'rect=5,1,2,3'");
  EXPECT_EQ(error_of("kill 2 at soon"), "fault 1: at must be a tick 1..2147483647, got 'soon'");
  EXPECT_EQ(error_of("kill 2 at 0"), "fault 1: at must be a tick 1..2147483647, got '0'");
  EXPECT_EQ(error_of("kill 0% at 3"), "fault 1: share must be a percentage in (0, 100], got '0%'");
  EXPECT_EQ(error_of("kill 2,x at 3"), "fault 1: agents must be ids 0..65534 separated by commas, or a share like 30%, got '2,x'");
  EXPECT_EQ(error_of("kill 2 at 3 now"), "fault 1: unexpected 'now' after the fault");
  EXPECT_EQ(error_of("pause world at 3"), "fault 1: ends where for should come");
  EXPECT_EQ(error_of("pause moon at 3 for 5ms"), "fault 1: expected world, relay or agent N, got 'moon'");
  EXPECT_EQ(error_of("pause world at 3 for 0ms"), "fault 1: a pause must last at least 1 ms");
  EXPECT_EQ(error_of("loss 1.5 from 1 to 2"), "fault 1: loss must be a probability 0..1, got '1.5'");
  EXPECT_EQ(error_of("loss 0.5 from 4 to 4"), "fault 1: the window must end after it starts (from 4 to 4)");
  EXPECT_EQ(check_faults(parse_faults("kill 1,12 at 3"), 10), "fault 1: agent 12 is not in a team of 10");
  EXPECT_EQ(check_faults(parse_faults("pause agent 10 at 3 for 5ms"), 10), "fault 1: agent 10 is not in a team of 10");
  EXPECT_EQ(check_faults(parse_faults("kill 9 at 3; pause agent 9 at 3 for 5ms"), 10), "");
}

TEST(FaultSchedule, AShareNamesTheSameSeededAgentsEverywhere) {
  const FaultSpec f = parse_faults("kill 30% at discovery")[0];
  const std::vector<int> a = fault_agents(f, 20, 7, 1);
  EXPECT_EQ(a.size(), 6u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(a, fault_agents(f, 20, 7, 1)) << "the same seed and index, the same agents";
  EXPECT_NE(a, fault_agents(f, 20, 8, 1)) << "another seed";
  EXPECT_NE(a, fault_agents(f, 20, 7, 2)) << "another fault of the schedule";
  for (int id : a) EXPECT_LT(id, 20);
  EXPECT_EQ(fault_agents(parse_faults("kill 100% at 3")[0], 5, 1, 1), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(fault_agents(parse_faults("kill 7,2,7 at 3")[0], 5, 1, 1), (std::vector<int>{2})) << "ids outside dropped";
  // A reference draw: a change to the draw changes every study with faults.
  EXPECT_EQ(fault_agents(parse_faults("kill 10% at 3")[0], 30, 1, 1), (std::vector<int>{5, 20, 22}));
}

TEST(FaultSchedule, DueAtItsTickOrAtTheOrdersThatSaySo) {
  const auto f = parse_faults("kill 2 at 5; kill 2 at discovery; kill 2 at closure; loss 0.1 from 1 to 9");
  EXPECT_TRUE(f[0].due(5, false, false));
  EXPECT_FALSE(f[0].due(6, false, false));
  EXPECT_TRUE(f[1].due(70, true, false));
  EXPECT_FALSE(f[1].due(70, false, true));
  EXPECT_TRUE(f[2].due(90, false, true));
  EXPECT_FALSE(f[3].due(1, true, true)) << "a window is never due: it holds";
}

TEST(FaultSchedule, ScenarioTablesGiveTheTextFormAndRoundTrip) {
  const Scenario s = parse_scenario(
      "agents = 10\n"
      "[[faults]]\nkind = \"kill\"\nagents = [3, 7]\nat = 120\n"
      "[[faults]]\nkind = \"kill\"\nshare = 0.3\nat = \"discovery\"\n"
      "[[faults]]\nkind = \"kill\"\nshare = 0.07\nat = 3\n"
      "[[faults]]\nkind = \"pause\"\nprocess = 4\nat = 10\nms = 800\n"
      "[[faults]]\nkind = \"pause\"\nprocess = \"world\"\nat = 10\nms = 80\n"
      "[[faults]]\nkind = \"loss\"\nloss = 0.5\ndelay_ms = 50\nfrom = 1\nto = 2\n"
      "[[faults]]\nkind = \"cut\"\nrect = [1, 2, 3, 4]\nfrom = 1\nto = 2\n"
      "[[faults]]\nkind = \"cut\"\nx = 9\nfrom = 1\nto = 2\n"
      "[[faults]]\nkind = \"loss\"\nloss = 1\nfrom = 1\nto = 2\nrect = [0, 0, 4, 4]\n"
      "[[faults]]\nkind = \"restart\"\nagents = [3]\nat = 150\n"
      "[[faults]]\nkind = \"restart\"\nagents = \"dead\"\nat = \"closure\"\n"
      "[[faults]]\nkind = \"restart\"\nprocess = \"relay\"\nat = 30\n",
      "t.toml");
  EXPECT_EQ(get_param(s, "faults"),
            "kill 3,7 at 120; kill 30% at discovery; kill 7% at 3; pause agent 4 at 10 for 800ms; pause world at 10 for 80ms; "
            "loss 0.5 delay 50ms from 1 to 2; cut rect=1,2,3,4 from 1 to 2; cut x=9 from 1 to 2; "
            "loss 1 from 1 to 2 in rect=0,0,4,4; restart 3 at 150; restart dead at closure; restart relay at 30");
  const Scenario back = parse_scenario(scenario_toml(s), "back.toml");
  EXPECT_EQ(get_param(back, "faults"), get_param(s, "faults"));
}

TEST(FaultSchedule, TableErrorsAreLocated) {
  const auto error = [](const std::string& toml) {
    try {
      parse_scenario(toml, "f.toml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("[[faults]]\nkind = \"kill\"\nagents = [1]\nat = 5\nwhen = 3\n"),
            "f.toml:5:8: faults: fault 1: unknown key 'when'");
  EXPECT_EQ(error("[[faults]]\nkind = \"melt\"\n"),
            "f.toml:1:1: faults: fault 1: kind must be kill, restart, pause, loss or cut, got 'melt'");
  EXPECT_EQ(error("agents = 4\n[[faults]]\nkind = \"kill\"\nagents = [9]\nat = 5\n"),
            "f.toml:2:1: faults: fault 1: agent 9 is not in a team of 4");
}

RunResult sim(const std::string& faults, int agents = 30) {
  Scenario s;
  s.preset = "M1";
  s.agents = agents;
  s.seed = 4;
  s.faults = parse_faults(faults);
  return run_scenario(s, RunOptions{});
}

TEST(FaultSchedule, SimKillsAgentsAtATickAndTheyStayWhereTheyFell) {
  const RunResult clean = sim("");
  const RunResult r = sim("kill 3,7 at 40");
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(r.faults[0].tick, 40);
  EXPECT_EQ(r.faults[0].killed, 2);
  EXPECT_NE(result_json(r), result_json(clean));
  // Where they stood after tick 40: a run stopped at tick 40 says.
  Scenario s;
  s.preset = "M1";
  s.agents = 30;
  s.seed = 4;
  s.max_ticks = 40;
  const RunResult at40 = run_scenario(s, RunOptions{});
  EXPECT_EQ(r.final_positions[3], at40.final_positions[3]);
  EXPECT_EQ(r.final_positions[7], at40.final_positions[7]);
  for (int a : r.phase2.route) EXPECT_TRUE(a != 3 && a != 7);
  EXPECT_EQ(result_json(r), result_json(sim("kill 3,7 at 40"))) << "deterministic";
}

TEST(FaultSchedule, SimKillsAtDiscoveryAndAtClosure) {
  const RunResult clean = sim("");
  ASSERT_TRUE(clean.phase2.closed);
  const RunResult d = sim("kill 50% at discovery");
  ASSERT_EQ(d.faults.size(), 1u);
  EXPECT_EQ(d.faults[0].tick, clean.phase1.ticks) << "the search is the same up to discovery";
  EXPECT_EQ(d.faults[0].agents.size(), 15u);
  EXPECT_EQ(d.faults[0].killed, 15);
  const RunResult c = sim("kill " + std::to_string(clean.phase2.route.front()) + " at closure");
  EXPECT_EQ(c.faults[0].tick, clean.phase1.ticks + clean.phase2.ticks);
  EXPECT_EQ(c.faults[0].killed, 1);
}

// A restarted agent comes back where it fell, with an empty map that it
// fills again from its peers' catch-ups, and takes part in the mission.
TEST(FaultSchedule, SimRestartsDeadAgentsWhereTheyFellWithAnEmptyMap) {
  const RunResult killed = sim("kill 3,7 at 40");
  const RunResult r = sim("kill 3,7 at 40; restart 7,9 at 60");
  ASSERT_EQ(r.faults.size(), 2u);
  EXPECT_EQ(r.faults[1].tick, 60);
  EXPECT_EQ(r.faults[1].agents, (std::vector<int>{7, 9}));
  EXPECT_EQ(r.faults[1].restarted, 1) << "9 was alive: only 7 comes back";
  // The result says who is dead at the end: 3 (never restarted), not 7.
  const nlohmann::json agents = nlohmann::json::parse(result_json(r))["agents"];
  EXPECT_EQ(agents[3].value("dead", false), true);
  EXPECT_FALSE(agents[7].contains("dead"));
  EXPECT_FALSE(agents[9].contains("dead"));
  EXPECT_FALSE(nlohmann::json::parse(result_json(sim("")))["agents"][3].contains("dead")) << "only dead agents say so";
  EXPECT_NE(result_json(r), result_json(killed)) << "agent 7 searches again";
  EXPECT_EQ(r.final_positions[3], killed.final_positions[3]) << "3 stays dead where it fell";
  EXPECT_EQ(result_json(r), result_json(sim("kill 3,7 at 40; restart 7,9 at 60"))) << "deterministic";
  const nlohmann::json j = nlohmann::json::parse(result_json(r));
  EXPECT_EQ(j["faults"][1]["restarted"], 1);
  // "restart dead" brings back whoever is dead, and names them.
  const RunResult all = sim("kill 3,7 at 40; restart dead at 60");
  EXPECT_EQ(all.faults[1].agents, (std::vector<int>{3, 7}));
  EXPECT_EQ(all.faults[1].restarted, 2);
  EXPECT_TRUE(all.ok) << all.reason;
  // A restart before anyone died does nothing.
  EXPECT_EQ(sim("restart dead at 10").faults[0].restarted, 0);
}

TEST(FaultSchedule, SimEndsWhenEveryAgentIsGone) {
  const RunResult r = sim("kill 100% at 25");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "every agent is gone");
  EXPECT_EQ(r.ticks, 25);
}

// A partition across M1's middle for the whole search: no radio link
// crosses x = 13, for sharing and for the relay alike.
TEST(FaultSchedule, ACutPartsTheRadioInSim) {
  const RunResult clean = sim("");
  const RunResult cut = sim("cut x=13 from 0 to 100000");
  EXPECT_NE(cut.messages.sent, clean.messages.sent);
  EXPECT_EQ(result_json(cut), result_json(sim("cut x=13 from 0 to 100000"))) << "deterministic";
  if (cut.phase2.closed) {
    for (size_t k = 1; k < cut.phase2.route_cells.size(); ++k)
      EXPECT_EQ(cut.phase2.route_cells[k - 1].x < 13, cut.phase2.route_cells[k].x < 13) << "a route link across the cut";
  }
  ASSERT_EQ(cut.faults.size(), 1u);
  EXPECT_EQ(cut.faults[0].tick, 1) << "the first tick of a window from 0";
  // A window that never holds changes nothing but the fault's own record.
  const RunResult never = sim("cut x=13 from 90000 to 90001");
  EXPECT_EQ(never.faults[0].tick, -1);
  nlohmann::json a = nlohmann::json::parse(result_json(never)), b = nlohmann::json::parse(result_json(clean));
  a.erase("faults");
  a["scenario"].erase("faults");
  EXPECT_EQ(a.dump(1), b.dump(1));
}

TEST(FaultSchedule, ALinkTableWithoutACutIsSymmetricAndKeepsSelfLinks) {
  Scenario s;
  const Grid g = scenario_grid(s);
  const LinkTable all(g, s.radio);
  const FaultSpec f = parse_faults("cut x=10 from 0 to 1")[0];
  const LinkTable part = all.without([&](int a, int b) {
    return f.cuts(a % g.width(), a / g.width(), b % g.width(), b / g.width());
  });
  int removed = 0;
  for (int c = 0; c < g.size(); ++c) {
    for (const LinkTable::Link& l : all.links(c)) {
      const bool across = (c % g.width() < 10) != (l.cell % g.width() < 10);
      EXPECT_EQ(part.cost(c, l.cell) >= 0, !across);
      EXPECT_EQ(part.cost(c, l.cell), part.cost(l.cell, c));
      removed += across;
    }
    if (g.open(Cell{c % g.width(), c / g.width()})) {
      EXPECT_GE(part.cost(c, c), 0.0) << "self link of " << c;
    }
  }
  EXPECT_GT(removed, 0);
}

TEST(FaultSchedule, SimRefusesFaultsOnlyProcessesHave) {
  for (const char* f : {"pause world at 3 for 5ms", "kill relay at 4", "loss 0.5 from 1 to 9"}) {
    try {
      sim(f);
      ADD_FAILURE() << f << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("antsar run only"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace antsar
