// The fault schedule in antsar run (the scenario's `faults`, here given as
// --faults): one test per kind, each asserting the run's outcome, what the
// result says about the fault, and that no process of the run is left.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "process_util.h"
#include "sim_result.h"
#include "tests/test_mazes.h"

namespace antsar {
namespace {

using nlohmann::json;

struct FaultRun {
  int code = -1;
  json result;
  std::string log;
  double seconds = 0;
};

// antsar run of agents on the U maze (penetrable walls) with `faults`, on
// its own domain.
FaultRun run_with(const std::string& faults, int domain, int agents = 10, const std::vector<std::string>& more = {}) {
  const std::string d = std::to_string(domain);
  const std::string maze = testing::TempDir() + "faults-umaze-" + d + ".txt";
  std::ofstream(maze) << test::kUMaze;
  const std::string json_path = testing::TempDir() + "faults-" + d + ".json";
  std::remove(json_path.c_str());
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", d, "--json", json_path, "--quiet",
                                   "--maze", maze, "--agents", std::to_string(agents), "--walls", "penetrable",
                                   "--faults", faults, "--wall-timeout", "120"};
  args.insert(args.end(), more.begin(), more.end());
  const auto start = std::chrono::steady_clock::now();
  test::Proc p = test::start(args, json_path + ".log");
  FaultRun r;
  r.code = test::wait_for(p, std::chrono::seconds(150));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(test::none_left(domain)) << "processes of domain " << domain << " left behind";
  r.log = test::slurp(json_path + ".log");
  test::remove_kept_run_folder(r.log);
  const std::string text = test::slurp(json_path);
  if (!text.empty()) r.result = json::parse(text);
  return r;
}

std::vector<std::string> umaze_flags(int agents, int domain) {
  const std::string maze = testing::TempDir() + "faults-umaze-" + std::to_string(domain) + ".txt";
  return {"--maze", maze, "--agents", std::to_string(agents), "--walls", "penetrable", "--preset", "B8"};
}

TEST(Faults, KillAShareAtDiscoveryDropsExactlyThoseAgents) {
  const FaultRun r = run_with("kill 30% at discovery", 64);
  ASSERT_TRUE(r.result.contains("faults")) << r.log;
  const json& f = r.result["faults"][0];
  EXPECT_EQ(f["fault"], "kill 30% at discovery");
  EXPECT_EQ(f["tick"], r.result["phase1"]["ticks"]);
  ASSERT_EQ(f["agents"].size(), 3u);
  EXPECT_EQ(f["killed"], 3);
  std::vector<int> dead;
  for (const json& d : r.result["emulation"]["dead_agents"]) dead.push_back(d["agent"].get<int>());
  std::sort(dead.begin(), dead.end());
  EXPECT_EQ(json(dead), f["agents"]);
  EXPECT_FALSE(r.result["emulation"]["deterministic"].get<bool>());
  // Up to discovery the run is the fault-free one: the same agent finds T
  // at the same tick after the same steps. (The dead never send their last
  // report, so the energy and maps they had are not in the result.)
  const json sim = test::sim_result(umaze_flags(10, 64), "faults-sim-64");
  for (const char* k : {"ticks", "team_steps", "target_agent", "coverage"})
    EXPECT_EQ(r.result["phase1"][k], sim["phase1"][k]) << k;
  // antsar sim kills the same agents at the same tick.
  std::vector<std::string> flags = umaze_flags(10, 64);
  flags.insert(flags.end(), {"--faults", "kill 30% at discovery"});
  const json sim_f = test::sim_result(flags, "faults-sim-64k");
  EXPECT_EQ(sim_f["faults"][0]["agents"], f["agents"]);
  EXPECT_EQ(sim_f["faults"][0]["tick"], f["tick"]);
}

TEST(Faults, KillAtATickEndsTheAgentAfterThatTick) {
  const FaultRun r = run_with("kill 2,5 at 20", 65);
  ASSERT_TRUE(r.result.contains("emulation")) << r.log;
  EXPECT_EQ(r.result["faults"][0]["tick"], 20);
  EXPECT_EQ(r.result["faults"][0]["killed"], 2);
  for (const json& d : r.result["emulation"]["dead_agents"]) EXPECT_GE(d["tick"].get<int>(), 21);
  EXPECT_EQ(r.result["emulation"]["dead_agents"].size(), 2u);
}

TEST(Faults, AnAgentPausedPastTheDeadlineHoversAndTheRunSaysSo) {
  const FaultRun r = run_with("pause agent 2 at 20 for 900ms", 66, 10, {"--timeout-ms", "300"});
  ASSERT_TRUE(r.result.contains("emulation")) << r.log;
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.result["faults"][0]["tick"], 20);
  EXPECT_GE(r.result["emulation"]["nondeterminism"]["moves_past_deadline"].get<int>(), 1);
  EXPECT_FALSE(r.result["emulation"]["deterministic"].get<bool>());
  EXPECT_TRUE(r.result["emulation"]["dead_agents"].empty()) << "a pause is not a death";
}

TEST(Faults, APausedWorldGoesOnAndIsHonestAboutIt) {
  const FaultRun r = run_with("pause world at 20 for 800ms", 67);
  ASSERT_TRUE(r.result.contains("emulation")) << r.log;
  EXPECT_EQ(r.code, 0);
  EXPECT_GE(r.seconds, 0.8);
  if (r.result["emulation"]["deterministic"].get<bool>()) {
    json run = r.result;
    run.erase("emulation");
    run.erase("faults");
    run["scenario"].erase("faults");
    EXPECT_EQ(run.dump(1), test::sim_result(umaze_flags(10, 67), "faults-sim-67").dump(1));
  }
}

TEST(Faults, AKilledRelayEndsTheRunAtOnce) {
  const FaultRun r = run_with("kill relay at 20", 68);
  EXPECT_EQ(r.code, 1);
  ASSERT_TRUE(r.result.is_object()) << r.log;
  EXPECT_EQ(r.result["reason"], "relay died");
  EXPECT_LT(r.seconds, 30.0);
}

// A relay that stops answering (paused, not dead: no one sees it end)
// ends the run at the orders deadline (20 s here), once: in Phase I the
// world waits for a tick's orders before it forwards the deliveries, and
// does not wait a second time after them.
TEST(Faults, ASilentRelayEndsTheRunAtOneOrdersDeadline) {
  const FaultRun r = run_with("pause relay at 20 for 120000ms", 81, 10, {"--timeout-ms", "1000"});
  EXPECT_EQ(r.code, 1);
  ASSERT_TRUE(r.result.is_object()) << r.log;
  EXPECT_EQ(r.result["reason"].get<std::string>().rfind("the relay sent no orders for tick ", 0), 0u) << r.result["reason"];
  EXPECT_GE(r.seconds, 20.0);
  EXPECT_LT(r.seconds, 36.0) << "waited more than one deadline";
}

TEST(Faults, AKilledWorldEndsTheRunAtOnce) {
  const FaultRun r = run_with("kill world at 20", 69);
  EXPECT_EQ(r.code, 1);
  ASSERT_TRUE(r.result.is_object()) << r.log;
  EXPECT_EQ(r.result["reason"], "world died");
  EXPECT_NE(r.log.find("the world-server died"), std::string::npos) << r.log;
  EXPECT_LT(r.seconds, 30.0);
}

TEST(Faults, ALossWindowActsOnlyWhileItHolds) {
  const FaultRun r = run_with("loss 0.5 from 5 to 60", 70);
  ASSERT_TRUE(r.result.contains("emulation")) << r.log;
  EXPECT_EQ(r.code, 0);
  EXPECT_GT(r.result["emulation"]["nondeterminism"]["faults_acted"].get<int>(), 0);
  EXPECT_FALSE(r.result["emulation"]["deterministic"].get<bool>());
  // A window after the run's end never holds: the run is the fault-free one.
  const FaultRun later = run_with("loss 0.5 from 100000 to 100001", 70);
  ASSERT_TRUE(later.result.contains("emulation")) << later.log;
  EXPECT_TRUE(later.result["emulation"]["deterministic"].get<bool>()) << later.result["emulation"]["nondeterminism"];
  EXPECT_EQ(later.result["faults"][0]["tick"], -1);
  EXPECT_EQ(later.result["ticks"], test::sim_result(umaze_flags(10, 70), "faults-sim-70")["ticks"]);
}

// A loss window with a region acts only on receivers standing in it: none
// ever stands on the U maze's wall corner, every agent stands in the
// whole maze.
TEST(Faults, ALossRegionActsOnlyInsideIt) {
  const FaultRun corner = run_with("loss 1 from 1 to 100000 in rect=0,0,0,0", 72);
  ASSERT_TRUE(corner.result.contains("emulation")) << corner.log;
  EXPECT_EQ(corner.result["emulation"]["nondeterminism"]["faults_acted"], 0);
  EXPECT_TRUE(corner.result["emulation"]["deterministic"].get<bool>());
  const FaultRun all = run_with("loss 0.5 from 1 to 100000 in rect=0,0,22,4", 72);
  ASSERT_TRUE(all.result.contains("emulation")) << all.log;
  EXPECT_GT(all.result["emulation"]["nondeterminism"]["faults_acted"].get<int>(), 0);
}

// A radio cut is data both engines apply the same way: the lockstep run
// equals antsar sim's field for field, and says it is deterministic.
TEST(Faults, ARadioCutGivesAntsarSimsResult) {
  const std::string faults = "cut x=13 from 20 to 400; cut rect=1,1,6,6 from 500 to 700";
  const std::vector<std::string> flags = {"--preset", "M1", "--agents", "12", "--walls", "impenetrable", "--max-ticks",
                                          "1500", "--faults", faults};
  const std::string json_path = testing::TempDir() + "faults-71.json";
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", "71", "--json", json_path, "--quiet",
                                   "--wall-timeout", "120"};
  args.insert(args.end(), flags.begin(), flags.end());
  test::Proc p = test::start(args, json_path + ".log");
  test::wait_for(p, std::chrono::seconds(150));
  EXPECT_TRUE(test::none_left(71));
  const std::string text = test::slurp(json_path);
  ASSERT_FALSE(text.empty()) << test::slurp(json_path + ".log");
  json run = json::parse(text);
  EXPECT_TRUE(run["emulation"]["deterministic"].get<bool>()) << run["emulation"]["nondeterminism"];
  run.erase("emulation");
  const json sim = test::sim_result(flags, "faults-sim-71");
  EXPECT_EQ(run.dump(1), sim.dump(1));
  // And the cut changed the run.
  std::vector<std::string> plain(flags.begin(), flags.end() - 2);
  EXPECT_NE(sim["messages"], test::sim_result(plain, "faults-sim-71-plain")["messages"]);
}

// Route repair over DDS: the second route agent from T dies the tick after
// the chain closed; the relay process calls the agents that are home out
// again (resume orders), asks everyone for reports and stops a
// replacement, as antsar sim does.
TEST(Faults, ADeadRouteAgentIsReplacedAsInAntsarSim) {
  const int domain = 74;
  const std::string maze = testing::TempDir() + "faults-umaze-74.txt";
  std::ofstream(maze) << test::kUMaze;
  std::vector<std::string> flags = {"--maze", maze, "--agents", "24", "--walls", "impenetrable", "--preset", "B8"};
  const json base = test::sim_result(flags, "repair-sim-74");
  const int closed = base["phase1"]["ticks"].get<int>() + base["phase2"]["ticks"].get<int>();
  const std::string fault = "kill " + std::to_string(base["phase2"]["route"][1].get<int>()) + " at " +
                            std::to_string(closed + 1);
  flags.insert(flags.end(), {"--faults", fault});
  const json sim = test::sim_result(flags, "repair-sim-74k");
  ASSERT_TRUE(sim.contains("repairs")) << sim.dump();
  ASSERT_GE(sim["repairs"][0]["repaired"].get<int>(), 0) << sim["repairs"];
  // One agent a process: a kill ends the process of the agent it names.
  const FaultRun r = run_with(fault, domain, 24, {"--walls", "impenetrable"});
  ASSERT_EQ(r.code, 0) << r.log;
  EXPECT_EQ(r.result["reason"], "ok");
  EXPECT_EQ(r.result["repairs"], sim["repairs"]);
  EXPECT_EQ(r.result["phase2"]["route"], sim["phase2"]["route"]);
  EXPECT_FALSE(r.result["emulation"]["deterministic"].get<bool>()) << "an agent died";
}

// A restart over DDS: the launcher starts the killed agent's process
// again, the new process waits in standby until the world admits it at the
// fault's tick, and the agent goes on with an empty map where it fell, as
// in antsar sim: the same moves, the same ticks, the same mission. (The
// dead never report, so the messages and energy they had are not in the
// result.) A restart of an agent that is alive does nothing.
TEST(Faults, ARestartedAgentRejoinsAsInAntsarSim) {
  const int domain = 77;
  const std::string faults = "kill 2,5 at 20; restart 2,7 at 40";
  const FaultRun r = run_with(faults, domain);
  ASSERT_EQ(r.code, 0) << r.log;
  std::vector<std::string> flags = umaze_flags(10, domain);
  flags.insert(flags.end(), {"--faults", faults});
  const json sim = test::sim_result(flags, "restart-sim-77");
  ASSERT_EQ(sim["faults"][1]["restarted"], 1) << sim["faults"];
  EXPECT_EQ(r.result["faults"], sim["faults"]);
  for (const char* k : {"ticks", "reason", "agents", "phase2"}) EXPECT_EQ(r.result[k], sim[k]) << k;
  for (const char* k : {"ticks", "team_steps", "target_agent", "coverage"})
    EXPECT_EQ(r.result["phase1"][k], sim["phase1"][k]) << k;
  EXPECT_EQ(r.result["emulation"]["restarted_agents"], json::parse(R"([{"agent": 2, "tick": 40}])"));
  EXPECT_FALSE(r.result["emulation"]["deterministic"].get<bool>()) << "agents died";
}

// A relay restart (restart relay): the relay SIGKILLs itself after its
// orders of the fault's tick, the launcher starts a new one, the world hands
// it the state the old one last sent, and the run goes on as if nothing had
// happened: the result is antsar sim's (whose mission restores itself from
// its own checkpoint at the same ticks), field for field.
TEST(Faults, ARestartedRelayTakesUpWhereTheOldOneStoppedAsInAntsarSim) {
  const int domain = 78;
  const std::string faults = "restart relay at 20; restart relay at discovery; restart relay at closure";
  const FaultRun r = run_with(faults, domain);
  ASSERT_EQ(r.code, 0) << r.log;
  std::vector<std::string> flags = umaze_flags(10, domain);
  flags.insert(flags.end(), {"--faults", faults});
  const json sim = test::sim_result(flags, "relay-restart-sim-78");
  ASSERT_EQ(sim["reason"], "ok") << "the chain closes: all three faults act";
  json run = r.result;
  const json restarts = run["emulation"]["relay_restarts"];
  run.erase("emulation");
  EXPECT_EQ(run.dump(1), sim.dump(1));
  // On the U maze the chain closes at discovery: one restart for both.
  ASSERT_EQ(sim["phase2"]["ticks"], 0);
  ASSERT_EQ(restarts.size(), 2u) << restarts;
  EXPECT_EQ(restarts[0]["after_tick"], 20);
  EXPECT_EQ(restarts[1]["after_tick"], sim["phase1"]["ticks"]);
  for (const json& x : restarts) {
    EXPECT_GE(x["back_after_ms"].get<double>(), 0.0) << "the new relay said ready";
    EXPECT_LT(x["back_after_ms"].get<double>(), 5000.0);
  }
  for (const json& f : sim["faults"]) EXPECT_EQ(f["relay_restarted"], 1) << f;
  EXPECT_FALSE(r.result["emulation"]["deterministic"].get<bool>()) << "a fault acted";
}

// A relay killed from outside, at whatever point of its tick, is restarted
// while the schedule allows a restart (here one, for a tick the run never
// reaches), and the run is still antsar sim's: the new relay takes up after
// the last orders the world had, and gets the tick and the reports it must
// answer from their writers' history.
TEST(Faults, ARelayKilledFromOutsideIsRestartedWhileTheScheduleAllowsIt) {
  const int domain = 79;
  const std::vector<std::string> flags = {"--preset", "M1", "--agents", "20", "--walls", "penetrable", "--faults",
                                          "restart relay at 99999"};
  const std::string json_path = testing::TempDir() + "faults-79.json";
  std::remove(json_path.c_str());
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", "79", "--json", json_path, "--quiet",
                                   "--wall-timeout", "120"};
  args.insert(args.end(), flags.begin(), flags.end());
  test::Proc p = test::start(args, json_path + ".log");
  const std::vector<std::string> relay = {"antsar-relay", "--domain 79 "};
  for (int i = 0; i < 500 && test::processes_with(relay).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // into the run (about 4 s of ticks)
  const std::vector<pid_t> pids = test::processes_with(relay);
  ASSERT_EQ(pids.size(), 1u);
  kill(pids[0], SIGKILL);
  EXPECT_EQ(test::wait_for(p, std::chrono::seconds(150)), 0) << test::slurp(json_path + ".log");
  EXPECT_TRUE(test::none_left(domain));
  const std::string text = test::slurp(json_path);
  ASSERT_FALSE(text.empty()) << test::slurp(json_path + ".log");
  json run = json::parse(text);
  ASSERT_EQ(run["emulation"]["relay_restarts"].size(), 1u) << run["emulation"];
  EXPECT_EQ(run["faults"][0]["relay_restarted"], 0) << "the fault's own tick never came";
  run.erase("emulation");
  EXPECT_EQ(run.dump(1), test::sim_result(flags, "relay-killed-sim-79").dump(1));
}

}  // namespace
}  // namespace antsar
