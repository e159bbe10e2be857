// The multi-process emulation (antsar run) against the in-process engine,
// and under faults: lockstep without faults must give the same JSON.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "launcher/sim/engine.h"
#include "tests/test_mazes.h"
#include "process_util.h"

namespace antsar {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::bin;

using test::kUMaze;

std::string temp(const std::string& name) { return testing::TempDir() + name; }

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = temp(name);
  std::ofstream(path) << text;
  return path;
}

// Runs `antsar run` with the scenario flags on its own domain; returns the
// exit code and fills the JSON; asserts no process of the run is left.
int run_emulation(const std::vector<std::string>& flags, int domain, json& out, std::string* log_text = nullptr) {
  const std::string json_path = temp("run-" + std::to_string(domain) + ".json");
  // antsar run's own defaults (B8, 50, penetrable) differ from sim's: start
  // from SPEC's so that the flags mean the same to both.
  std::vector<std::string> args = {bin("antsar"), "run", "--domain", std::to_string(domain), "--json", json_path,
                                   "--quiet", "--wall-timeout", "240", "--timeout-ms", "20000", "--preset", "M1",
                                   "--agents", "100", "--walls", "impenetrable"};
  args.insert(args.end(), flags.begin(), flags.end());
  test::Proc p = test::start(args, temp("run-" + std::to_string(domain) + ".log"));
  const int code = test::wait_for(p, std::chrono::seconds(300));
  EXPECT_TRUE(test::none_left(domain)) << "processes of domain " << domain << " left behind";
  const std::string text = test::slurp(json_path);
  if (log_text) *log_text = test::slurp(temp("run-" + std::to_string(domain) + ".log"));
  out = text.empty() ? json() : json::parse(text);
  return code;
}

json run_sim(const std::vector<std::string>& flags) {
  static int calls = 0;
  const std::string json_path = temp("sim-" + std::to_string(getpid()) + "-" + std::to_string(++calls) + ".json");
  std::vector<std::string> args = {bin("antsar"), "sim", "--json", json_path, "--quiet"};
  args.insert(args.end(), flags.begin(), flags.end());
  test::Proc p = test::start(args, json_path + ".log");
  test::wait_for(p, std::chrono::seconds(120));
  return json::parse(test::slurp(json_path));
}

void expect_same(json sim, json run) {
  ASSERT_TRUE(run.contains("emulation"));
  // A run that is the deterministic one says so.
  EXPECT_TRUE(run["emulation"]["deterministic"].get<bool>()) << run["emulation"]["nondeterminism"].dump();
  run.erase("emulation");  // timings and counters of the emulation only
  sim.erase("engine");      // how the in-process engine stored its maps
  EXPECT_EQ(sim.dump(1), run.dump(1));
}

struct Case {
  std::string name;
  std::vector<std::string> flags;
};

class Equivalence : public testing::TestWithParam<std::tuple<Case, int>> {};

TEST_P(Equivalence, LockstepRunEqualsSimFieldForField) {
  const auto& [c, domain] = GetParam();
  std::vector<std::string> flags = c.flags;
  if (c.name.rfind("umaze", 0) == 0) flags.insert(flags.end(), {"--maze", write_file(c.name + ".txt", kUMaze)});
  json run;
  const int code = run_emulation(flags, domain, run);
  const json sim = run_sim(flags);
  ASSERT_FALSE(run.is_null()) << "no result JSON";
  EXPECT_EQ(code, sim["ok"].get<bool>() ? 0 : 1);
  expect_same(sim, run);
  // Phase I's orders reach the agents inside the world's deliveries; from
  // the tick of discovery on (reports due) they come from the relay.
  const int64_t carried = run["emulation"]["orders_carried_ticks"].get<int64_t>();
  EXPECT_GT(carried, 0);
  if (run["found"].get<bool>()) {
    EXPECT_LT(carried, run["ticks"].get<int64_t>());
  }
}

const std::vector<std::string> kM1_10 = {"--preset", "M1", "--agents", "10", "--max-ticks", "1500"};

std::vector<std::string> with(std::vector<std::string> base, std::vector<std::string> more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, Equivalence,
    testing::Values(
        // The models run the same controller and the same exchange code in
        // both engines (tests/sim/exchange_test.cc holds every model's
        // in-process exchange to full payloads): over DDS, the default
        // model, and iAA-B, whose beacon prior crosses the wire in Setup.
        std::make_tuple(Case{"m1_iAA", with(kM1_10, {"--model", "iAA"})}, 182),
        std::make_tuple(Case{"m1_iAAB", with(kM1_10, {"--model", "iAA-B"})}, 183),
        std::make_tuple(Case{"m1_penetrable", with(kM1_10, {"--walls", "penetrable", "--seed", "3"})}, 185),
        std::make_tuple(Case{"umaze_penetrable", {"--agents", "8", "--walls", "penetrable"}}, 186),
        std::make_tuple(Case{"umaze_depth_procedure", {"--agents", "20", "--seed", "1"}}, 187),
        std::make_tuple(Case{"umaze_paper_model",
                             {"--agents", "20", "--seed", "1", "--relay-rule", "paper", "--relay-motion", "model"}},
                        188),
        std::make_tuple(Case{"umaze_strict_model",
                             {"--agents", "20", "--seed", "2", "--relay-rule", "strict", "--relay-motion", "model"}},
                        170),
        // Recruiting (the default) over M1 with few agents: the chain runs
        // out of agents, and the run says so at once.
        std::make_tuple(Case{"m1_recruit_not_enough", with(kM1_10, {"--seed", "3", "--max-ticks", "5000"})}, 171)),
    [](const auto& info) { return std::get<0>(info.param).name; });

TEST(Emulation, DepthProcedureScenarioReallyUsesIt) {
  json run;
  const int code =
      run_emulation({"--maze", write_file("umaze_d.txt", kUMaze), "--agents", "20", "--seed", "1"}, 157, run);
  ASSERT_EQ(code, 0);
  EXPECT_TRUE(run["ok"].get<bool>());
  EXPECT_GT(run["phase2"]["ticks"].get<int>(), 0);
  EXPECT_GE(run["phase2"]["hops"].get<int>(), 9);
  EXPECT_EQ(run["emulation"]["processes"], 20);
  EXPECT_EQ(run["emulation"]["hovers"], 0);
}

TEST(Emulation, AgentsPerProcessGiveTheSameResult) {
  const std::vector<std::string> flags = {"--preset", "M1", "--agents", "12", "--max-ticks", "1500", "--model", "iAA-R"};
  json run;
  run_emulation(with(flags, {"--agents-per-process", "4"}), 159, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(run["emulation"]["processes"], 3);
  expect_same(run_sim(flags), run);
}

TEST(Emulation, KilledAgentMidSearchIsDroppedAndTheRunGoesOn) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_k.txt", kUMaze), "--agents", "8", "--walls",
                                  "penetrable", "--crash", "3@20", "--max-ticks", "20000"},
                                 190, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(run["found"].get<bool>());
  ASSERT_EQ(run["emulation"]["dead_agents"].size(), 1u);
  EXPECT_FALSE(run["emulation"]["deterministic"].get<bool>());
  EXPECT_EQ(run["emulation"]["nondeterminism"]["agents_dead"], 1);
  const json& dead = run["emulation"]["dead_agents"][0];
  EXPECT_EQ(dead["agent"], 3);
  EXPECT_GE(dead["tick"].get<int>(), 20);
  EXPECT_LT(dead["noticed_after_ms"].get<double>(), 2000.0);
  EXPECT_GT(run["phase1"]["ticks"].get<int>(), 20);
  for (const auto& a : run["phase2"]["route"]) EXPECT_NE(a, 3);
}

// Six of twenty agents SIGKILLed at once from outside, by pid, in five
// runs: the launcher sees each process end and tells the world, so every
// one is dropped (a lost liveliness alone once left one or two waited for
// forever, at 0.1 ticks/s) and every run ends. Domain 175.
TEST(Emulation, ThirtyPercentKilledAtOnceAreAllDroppedEveryTime) {
  const int domain = 175;
  for (int trial = 0; trial < 5; ++trial) {
    const std::string json_path = temp("kill30-" + std::to_string(trial) + ".json");
    const std::string logs = temp("kill30-logs-" + std::to_string(trial));
    fs::remove_all(logs);
    test::Proc p = test::start({bin("antsar"), "run", "--domain", std::to_string(domain), "--preset", "M1",
                                "--agents", "20", "--seed", std::to_string(trial + 1), "--quiet", "--json", json_path,
                                "--wall-timeout", "90", "--log-dir", logs},
                               temp("kill30.log"));
    const std::vector<std::string> agents = {"antsar-agent", "--domain " + std::to_string(domain) + " "};
    // Into the search: the world has matched everyone (its log says so),
    // and a run of these lasts over a second from there (a fixed sleep
    // after start-up once came after the end of a fast run).
    for (int i = 0; i < 1500 && test::slurp(logs + "/world.log").find("matched in") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::vector<pid_t> pids = test::processes_with(agents);
    ASSERT_EQ(pids.size(), 20u) << "trial " << trial;
    std::vector<int> killed;
    for (int k = 0; k < 6; ++k) {
      const pid_t victim = pids[static_cast<size_t>(3 * k + trial % 3)];
      const std::string cmd = test::cmdline_of(victim);
      const size_t at = cmd.find("--ids ");
      ASSERT_NE(at, std::string::npos) << cmd;
      killed.push_back(std::stoi(cmd.substr(at + 6)));
      kill(victim, SIGKILL);
    }
    const int code = test::wait_for(p, std::chrono::seconds(100));
    EXPECT_TRUE(code == 0 || code == 1) << "trial " << trial << ": exit " << code;
    EXPECT_TRUE(test::none_left(domain));
    const std::string text = test::slurp(json_path);
    ASSERT_FALSE(text.empty()) << "trial " << trial;
    const json run = json::parse(text);
    std::vector<int> dropped;
    for (const auto& d : run["emulation"]["dead_agents"]) dropped.push_back(d["agent"].get<int>());
    std::sort(killed.begin(), killed.end());
    std::sort(dropped.begin(), dropped.end());
    EXPECT_EQ(dropped, killed) << "trial " << trial;
    EXPECT_GT(run["emulation"]["ticks_per_second"].get<double>(), 20.0) << "trial " << trial;
    fs::remove_all(logs);
  }
}

TEST(Emulation, KilledAgentWhileTheChainFormsDoesNotStopIt) {
  const std::string maze = write_file("umaze_c.txt", kUMaze);
  // The paper's motion keeps the chain forming for a while (recruiting
  // closes this one in 5 ticks).
  const std::vector<std::string> flags = {"--maze", maze, "--agents", "20", "--seed", "1", "--relay-motion", "model"};
  const json sim = run_sim(flags);
  ASSERT_TRUE(sim["ok"].get<bool>());
  const int disc = sim["phase1"]["ticks"].get<int>();
  ASSERT_GT(sim["phase2"]["ticks"].get<int>(), 5);
  // An agent the in-process run stops as a relay, killed just after discovery.
  const int target = sim["phase1"]["target_agent"].get<int>();
  int victim = -1;
  for (const auto& a : sim["phase2"]["route"])
    if (a != target) victim = a.get<int>();
  ASSERT_GE(victim, 0);
  json run;
  const int code = run_emulation(
      with(flags, {"--crash", std::to_string(victim) + "@" + std::to_string(disc + 2), "--max-ticks", "30000"}), 191,
      run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0) << run.dump();
  EXPECT_TRUE(run["phase2"]["closed"].get<bool>());
  ASSERT_EQ(run["emulation"]["dead_agents"].size(), 1u);
  EXPECT_LT(run["emulation"]["dead_agents"][0]["noticed_after_ms"].get<double>(), 2000.0);
  for (const auto& a : run["phase2"]["route"]) EXPECT_NE(a.get<int>(), victim);
}

TEST(Emulation, TwentyPercentLossStillFindsAndCloses) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_l.txt", kUMaze), "--agents", "20", "--loss", "0.2",
                                  "--max-ticks", "30000"},
                                 192, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(run["found"].get<bool>());
  EXPECT_TRUE(run["phase2"]["closed"].get<bool>());
  EXPECT_TRUE(run["ok"].get<bool>());
  EXPECT_FALSE(run["emulation"]["deterministic"].get<bool>());
  EXPECT_GT(run["emulation"]["nondeterminism"]["faults_acted"].get<int>(), 0);
  // Loss means fewer accepted samples than the same run without loss sends.
  EXPECT_LT(run["emulation"]["pheromone_samples_accepted"].get<double>(),
            run["messages"]["sent"].get<double>() * 20);
}

TEST(Emulation, DelayJitterAndDuplicatesStillFinish) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_j.txt", kUMaze), "--agents", "8", "--walls",
                                  "penetrable", "--delay", "5", "--jitter", "3", "--duplicate", "0.3"},
                                 193, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(run["ok"].get<bool>());
}

// One copy: the reliable streams alone, their repair Cyclone's.
TEST(Emulation, DdsLevelLossIsSurvivedByReliableTopics) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_x.txt", kUMaze), "--agents", "6", "--walls",
                                  "penetrable", "--dds-loss", "50", "--dds-copies", "1", "--log-dir",
                                  temp("logs-194")},
                                 194, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  // --log-dir keeps every process's log there.
  for (const char* f : {"world.log", "relay.log", "agents-0.log", "agents-5.log"})
    EXPECT_TRUE(fs::exists(temp("logs-194") + "/" + f)) << f;
  // Reliable topics retransmit: the result is still the fault-free one.
  expect_same(run_sim({"--maze", temp("umaze_x.txt"), "--agents", "6", "--walls", "penetrable"}), run);
  EXPECT_EQ(run["emulation"]["dds_copies"], 1);
  EXPECT_EQ(run["emulation"]["resends"]["world"], 0) << "without copies nothing is written again";
  EXPECT_EQ(run["emulation"]["resends"]["agents"], 0);
}

// At 300 per mille most lockstep samples come by a best-effort copy
// (dds::CopiedReader), which must hand each on once and in its writer's
// order: a view overtaken by the next one, or a copy taken twice, would
// make the run differ from antsar sim's (and say so). The moves and
// batches are best-effort through and through: the world's asks are their
// only repair.
TEST(Emulation, HeavyDdsLossWithCopiesIsStillTheSimsRun) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_c.txt", kUMaze), "--agents", "8", "--walls",
                                  "penetrable", "--dds-loss", "300"},
                                 80, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_EQ(run["emulation"]["dds_copies"], 4) << "at 300 per mille four copies by default (0.3^4 <= 1%)";
  expect_same(run_sim({"--maze", temp("umaze_c.txt"), "--agents", "8", "--walls", "penetrable"}), run);
  // A sample lost with its copies: the world, still waiting, writes its
  // own samples again and the process that had them answers with its own
  // (dds::Resend, CopiedWriter::again). Over hundreds of ticks at 300 per
  // mille both happen (2.7% of samples lose all three copies).
  EXPECT_GT(run["emulation"]["resends"]["world"].get<int>(), 0);
  EXPECT_GT(run["emulation"]["resends"]["agents"].get<int>(), 0);
}

// Packed processes under loss: each writes a move per agent it hosts, on
// a best-effort stream whose reader takes them in any order, each once
// (CopyOrder with gaps); a lost first move with its later ones come must
// still be asked for and taken.
TEST(Emulation, HeavyDdsLossInPackedProcessesIsStillTheSimsRun) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_cp.txt", kUMaze), "--agents", "8",
                                  "--agents-per-process", "4", "--walls", "penetrable", "--dds-loss", "300"},
                                 82, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_EQ(run["emulation"]["processes"], 2);
  expect_same(run_sim({"--maze", temp("umaze_cp.txt"), "--agents", "8", "--walls", "penetrable"}), run);
  EXPECT_GT(run["emulation"]["resends"]["agents"].get<int>(), 0);
}

TEST(Emulation, FreeRunClockFinishes) {
  json run;
  const int code = run_emulation({"--maze", write_file("umaze_f.txt", kUMaze), "--agents", "6", "--walls",
                                  "penetrable", "--clock", "free", "--tick-ms", "20"},
                                 195, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(run["found"].get<bool>());
  EXPECT_EQ(run["emulation"]["clock"], "free");
  EXPECT_FALSE(run["emulation"]["deterministic"].get<bool>()) << "a free-running clock is never the sim's run";
  EXPECT_EQ(run["emulation"]["orders_carried_ticks"], 0) << "a free run's orders all come from the relay";
}

TEST(Emulation, AnAgentThatMissesTheDeadlineHoversAndTheRunGoesOn) {
  json run;
  // Agent 2 stays silent past a 300 ms deadline at tick 30: it hovers there.
  const int code = run_emulation({"--maze", write_file("umaze_h.txt", kUMaze), "--agents", "8", "--walls",
                                  "penetrable", "--timeout-ms", "300", "--stall", "2@30", "--max-ticks", "20000"},
                                 179, run);
  ASSERT_FALSE(run.is_null());
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(run["ok"].get<bool>());
  EXPECT_GE(run["emulation"]["hovers"].get<int>(), 1);
  EXPECT_TRUE(run["emulation"]["dead_agents"].empty());
  EXPECT_FALSE(run["emulation"]["deterministic"].get<bool>());
  EXPECT_GE(run["emulation"]["nondeterminism"]["moves_past_deadline"].get<int>(), 1);
}

// A process paused (SIGSTOP) in mid-run and resumed: the run never passes
// for the deterministic one unless it is. Pausing an agent process past
// the 300 ms deadline makes the world go on without its move, which the
// result must say; pausing the world is allowed to change nothing, but if
// the result claims to be the deterministic run, it must equal antsar sim's.
void pause_mid_run(const std::string& process, int domain, json& run) {
  const std::vector<std::string> flags = {"--preset", "M3", "--agents", "6", "--max-ticks", "6000", "--walls",
                                          "penetrable"};
  const std::string json_path = temp("pause-" + std::to_string(domain) + ".json");
  std::remove(json_path.c_str());  // a result of an earlier run must not pass for this one's
  const std::string log_path = temp("pause-" + std::to_string(domain) + ".log");
  std::vector<std::string> args = {bin("antsar"), "run", "--domain", std::to_string(domain), "--json", json_path,
                                   "--quiet", "--timeout-ms", "300"};
  args.insert(args.end(), flags.begin(), flags.end());
  test::Proc p = test::start(args, log_path);
  const std::vector<std::string> needles = {process, "--domain " + std::to_string(domain) + " "};
  std::vector<pid_t> target;
  for (int i = 0; i < 500 && target.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    target = test::processes_with(needles);
  }
  ASSERT_FALSE(target.empty()) << process;  // the world, or the first agent process seen
  const std::string run_folder = test::run_folder_of(domain);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // into the run
  kill(target[0], SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  kill(target[0], SIGCONT);
  // The run ends by itself, soon: a process that was paused catches up
  // (before it did not, and every later tick waited out the deadline).
  const auto resumed = std::chrono::steady_clock::now();
  const int code = test::wait_for(p, std::chrono::seconds(120));
  const double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - resumed).count();
  EXPECT_NE(code, -1) << "the run did not end within 120 s";
  EXPECT_LT(after, 60.0) << "the run went on " << after << " s after the pause";
  EXPECT_TRUE(test::none_left(domain));
  // A paused process can end the run as broken (its folder kept); a run
  // killed at the timeout leaves its folder too.
  if (test::remove_kept_run_folder(test::slurp(log_path)).empty() &&
      code == -1 && run_folder.rfind("/tmp/antsar-run-", 0) == 0)
    fs::remove_all(run_folder);
  const std::string text = test::slurp(json_path);
  ASSERT_FALSE(text.empty()) << "no result";
  run = json::parse(text);
  if (run["emulation"]["deterministic"].get<bool>()) expect_same(run_sim(flags), run);
}

TEST(Emulation, AnAgentPausedPastTheDeadlineMakesTheRunNotDeterministic) {
  json run;
  pause_mid_run("antsar-agent", 62, run);
  ASSERT_TRUE(run.contains("emulation"));
  EXPECT_FALSE(run["emulation"]["deterministic"].get<bool>());
  EXPECT_GE(run["emulation"]["nondeterminism"]["moves_past_deadline"].get<int>(), 1);
}

TEST(Emulation, APausedWorldNeverPassesForTheDeterministicRunUnlessItIsOne) {
  json run;
  pause_mid_run("antsar-world", 63, run);
  ASSERT_TRUE(run.contains("emulation"));
}

// Starts `antsar run` with 6 agents on M3 (a run long enough to act on)
// on `domain`, and waits until its world, relay and agents all run.
test::Proc start_long_run(int domain, const std::string& log, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {bin("antsar"), "run", "--domain", std::to_string(domain), "--agents", "6",
                                   "--preset", "M3", "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  test::Proc p = test::start(args, log);
  const std::vector<std::string> needles = {"antsar-", "--domain " + std::to_string(domain) + " "};
  for (int i = 0; i < 500 && test::processes_with(needles).size() < 8; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return p;
}

TEST(Emulation, KillingTheLauncherTakesEveryChildWithIt) {
  const int domain = 196;
  test::Proc p = start_long_run(domain, temp("orphan.log"));
  const std::vector<std::string> needles = {"antsar-", "--domain " + std::to_string(domain) + " "};
  EXPECT_EQ(test::processes_with(needles).size(), 8u);
  const std::string folder = test::run_folder_of(domain);
  EXPECT_EQ(folder.rfind("/tmp/antsar-run-", 0), 0u) << folder;
  kill(p.pid, SIGKILL);
  test::wait_for(p, std::chrono::seconds(10));
  EXPECT_TRUE(test::none_left(domain));
  // A launcher killed outright cannot tidy up: its run folder is this test's.
  if (folder.rfind("/tmp/antsar-run-", 0) == 0) fs::remove_all(folder);
}

TEST(Emulation, SigtermEndsTheRunAndEveryChild) {
  const int domain = 197;
  test::Proc p = start_long_run(domain, temp("sigterm.log"));
  const std::string folder = test::run_folder_of(domain);
  kill(p.pid, SIGTERM);
  EXPECT_EQ(test::wait_for(p, std::chrono::seconds(20)), 130);
  EXPECT_TRUE(test::none_left(domain));
  // An interrupted run keeps its folder (the logs) and says where.
  EXPECT_EQ(folder.rfind("/tmp/antsar-run-", 0), 0u) << folder;
  EXPECT_NE(test::slurp(temp("sigterm.log")).find("run folder kept: " + folder), std::string::npos);
  EXPECT_TRUE(fs::exists(folder + "/world.log"));
  if (folder.rfind("/tmp/antsar-run-", 0) == 0) fs::remove_all(folder);
}

// Two runs on one domain would hear each other: the second is refused at
// once, naming the first's pid, and the first goes on untouched (the
// first is then ended by its pid). Domain 177.
TEST(Emulation, ASecondRunOnADomainInUseIsRefused) {
  const int domain = 177;
  test::Proc first = start_long_run(domain, temp("clash-first.log"));
  const std::string folder = test::run_folder_of(domain);
  test::Proc second = test::start({bin("antsar"), "run", "--domain", std::to_string(domain), "--agents", "6",
                                   "--preset", "M3", "--quiet"},
                                  temp("clash-second.log"));
  EXPECT_EQ(test::wait_for(second, std::chrono::seconds(20)), 2);
  EXPECT_EQ(test::slurp(temp("clash-second.log")),
            "antsar: error: --domain 177: another antsar run on this host is using it (pid " +
                std::to_string(first.pid) + "); two runs on one domain would hear each other\n");
  kill(first.pid, SIGTERM);
  EXPECT_EQ(test::wait_for(first, std::chrono::seconds(20)), 130);
  EXPECT_TRUE(test::none_left(domain));
  if (folder.rfind("/tmp/antsar-run-", 0) == 0) fs::remove_all(folder);
}

// Nothing closes the chain without the relay: when it dies the run ends at
// once with the reason "relay died" (it used to wait for the world's
// deadline and fail as an ordinary run). Domain 176.
TEST(Emulation, ADeadRelayEndsTheRunAtOnce) {
  const int domain = 176;
  const std::string json_path = temp("relay-died.json");
  test::Proc p = start_long_run(domain, temp("relay-died.log"), {"--json", json_path});
  const std::string folder = test::run_folder_of(domain);
  const std::vector<pid_t> relay = test::processes_with({"antsar-relay", "--domain " + std::to_string(domain) + " "});
  ASSERT_EQ(relay.size(), 1u);
  const auto killed = std::chrono::steady_clock::now();
  kill(relay[0], SIGKILL);
  EXPECT_EQ(test::wait_for(p, std::chrono::seconds(20)), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - killed, std::chrono::seconds(5));
  EXPECT_TRUE(test::none_left(domain));
  const std::string log = test::slurp(temp("relay-died.log"));
  EXPECT_NE(log.find("antsar run: the relay died (killed by signal 9); the run ends: relay died"), std::string::npos)
      << log;
  const json result = json::parse(test::slurp(json_path));
  EXPECT_EQ(result["reason"], "relay died");
  EXPECT_EQ(result["ok"], false);
  EXPECT_NE(log.find("run folder kept: " + folder), std::string::npos) << log;
  if (folder.rfind("/tmp/antsar-run-", 0) == 0) fs::remove_all(folder);
}

TEST(Emulation, BadInputIsAOneLineErrorAndNoProcess) {
  json run;
  std::string log;
  const int code = run_emulation({"--maze", "/nonexistent.txt"}, 198, run, &log);
  EXPECT_EQ(code, 2);
  EXPECT_NE(log.find("antsar: error:"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
}

// A fault aimed at an agent or a tick the run does not have is refused
// before any process or folder exists (it used to fail after the world and
// relay had started, as "stoi"). Domain 178.
TEST(Emulation, FaultsOutsideTheRunAreRefusedBeforeAnythingStarts) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--agents", "3", "--crash", "5@5"}, "antsar: error: --crash 5@5: no agent 5 in a team of 3 (ids 0..2)\n"},
      {{"--max-ticks", "100", "--stall", "1@999999"},
       "antsar: error: --stall 1@999999: tick 999999 is past max_ticks 100\n"},
  };
  for (const auto& [flags, message] : cases) {
    json run;
    std::string log;
    EXPECT_EQ(run_emulation(flags, 178, run, &log), 2);
    EXPECT_EQ(log, message);  // the whole output: nothing was started
  }
  json run;
  std::string log;
  EXPECT_EQ(run_emulation({"--crash", "99999999999@5"}, 178, run, &log), 2);  // CLI: not a whole number in range
  EXPECT_NE(log.find("expected AGENT@TICK"), std::string::npos) << log;
}

// `antsar sweep --engine dds` runs every run as an `antsar run` emulation;
// since lockstep runs equal in-process ones field for field, the same
// experiment must give the same runs.csv, byte for byte, failed runs
// included.
// 100 agent processes with star discovery (the default): every process
// matched, and the run field for field the in-process engine's (60 ticks,
// to keep it short). Domain 152.
TEST(Emulation, HundredProcessesWithStarDiscoveryEqualTheEngine) {
  const std::vector<std::string> flags = {"--preset", "M1", "--agents", "100", "--walls", "penetrable", "--max-ticks", "60"};
  json run;
  ASSERT_LE(run_emulation(flags, 152, run), 1);  // 1: max_ticks reached, an ordinary result
  ASSERT_TRUE(run.contains("emulation"));
  EXPECT_EQ(run["emulation"]["processes"].get<int>(), 100);
  EXPECT_EQ(run["emulation"]["hovers"].get<int>(), 0);
  expect_same(run_sim(flags), run);
}

// With star discovery the agent processes ask the world and the relay,
// which start first; one that starts late (here 3 s after the others) is
// still matched before tick 0, and the run is the deterministic one.
// Domain 172.
TEST(Emulation, AnAgentProcessThatStartsLateIsStillMatchedBeforeTickZero) {
  const std::string maze = write_file("late_maze.txt", kUMaze);
  const std::vector<std::string> flags = {"--maze", maze, "--agents", "10", "--walls", "impenetrable"};
  json run;
  std::vector<std::string> late = flags;
  late.insert(late.end(), {"--late-start", "4@3000"});
  ASSERT_EQ(run_emulation(late, 172, run), 0);
  expect_same(run_sim(flags), run);
}

// One that never comes in time ends the run with the world's reason, not
// the relay's (which waits for the agents too). Domain 173.
TEST(Emulation, AnAgentProcessThatComesTooLateEndsTheRunWithAClearError) {
  const std::string maze = write_file("too_late_maze.txt", kUMaze);
  json run;
  std::string log;
  EXPECT_EQ(run_emulation({"--maze", maze, "--agents", "6", "--late-start", "2@6000", "--startup-ms", "1500"}, 173,
                          run, &log),
            1);
  EXPECT_NE(log.find("antsar run: the run never started: only 5 of 6 agents ready within --startup-ms (missing: 2); "
                     "see /tmp/antsar-run-"),
            std::string::npos)
      << log;
  // The logs of a failed run are kept, and named.
  EXPECT_FALSE(test::remove_kept_run_folder(log).empty()) << log;
}

// bench-emulation: a row of medians per team size, with the load beside it.
// Domain 174.
TEST(Emulation, BenchEmulationPrintsMediansOfItsRunsAndTheLoad) {
  const std::string out = temp("bench-emulation.txt");
  test::Proc p = test::start({bin("antsar"), "bench-emulation", "--agents", "3", "--ticks", "15", "--repeat", "2",
                              "--domain", "174"},
                             out);
  ASSERT_EQ(test::wait_for(p, std::chrono::seconds(120)), 0) << test::slurp(out);
  EXPECT_TRUE(test::none_left(174));
  std::istringstream lines(test::slurp(out));
  std::string line, header, row;
  while (std::getline(lines, line)) {
    if (line.find("median of 2 run(s) per row") != std::string::npos) header = line;
    if (line.rfind("      3      3 ", 0) == 0) row = line;
  }
  EXPECT_FALSE(header.empty()) << test::slurp(out);
  ASSERT_FALSE(row.empty()) << test::slurp(out);
  std::istringstream fields(row);
  int agents, procs, hovers;
  double discovery, ticks, cpu, rss, msgs, neighbours, samples, wire, load;
  std::string range;
  fields >> agents >> procs >> discovery >> ticks >> range >> cpu >> rss >> msgs >> neighbours >> samples >> wire >>
      hovers >> load;
  ASSERT_TRUE(fields) << row;
  EXPECT_GT(wire, 0);  // bytes on loopback per agent per tick
  EXPECT_GT(discovery, 0);
  EXPECT_GT(ticks, 0);
  EXPECT_EQ(hovers, 0);
  EXPECT_GE(load, 0);
  const double lo = std::stod(range.substr(0, range.find('-'))), hi = std::stod(range.substr(range.find('-') + 1));
  EXPECT_LE(lo, ticks);
  EXPECT_GE(hi, ticks);
}

TEST(SweepOverDds, RunsCsvEqualsTheInProcessSweep) {
  const int domain = 189;
  const std::string maze = write_file("sweep-umaze.txt", kUMaze);
  const std::string exp = write_file("sweep-dds.toml", "name = \"dds_slice\"\n"
                                                       "layouts = 1\n"
                                                       "repetitions = 3\n"
                                                       "metrics = [\"phase1.team_steps\", \"phase2.cost\"]\n"
                                                       "success = \"ok\"\n"
                                                       "[fixed]\n"
                                                       "maze = \"" + maze + "\"\n"
                                                       "walls = \"penetrable\"\n"
                                                       "max_ticks = 330\n"
                                                       "[grid]\n"
                                                       "agents = [2, 8]\n");
  const std::string inproc_dir = temp("sweep-inproc"), dds_dir = temp("sweep-dds");
  std::filesystem::remove_all(inproc_dir);
  std::filesystem::remove_all(dds_dir);
  test::Proc a = test::start({bin("antsar"), "sweep", exp, "--out", inproc_dir, "--quiet"}, temp("sweep-inproc.log"));
  ASSERT_EQ(test::wait_for(a, std::chrono::seconds(60)), 0) << test::slurp(temp("sweep-inproc.log"));
  test::Proc b = test::start({bin("antsar"), "sweep", exp, "--out", dds_dir, "--quiet", "--engine", "dds", "--domain",
                              std::to_string(domain)},
                             temp("sweep-dds.log"));
  ASSERT_EQ(test::wait_for(b, std::chrono::seconds(300)), 0) << test::slurp(temp("sweep-dds.log"));
  EXPECT_TRUE(test::none_left(domain)) << "processes of domain " << domain << " left behind";
  const std::string inproc = test::slurp(inproc_dir + "/runs.csv"), dds = test::slurp(dds_dir + "/runs.csv");
  EXPECT_EQ(std::count(inproc.begin(), inproc.end(), '\n'), 7) << inproc;  // header and 6 runs
  EXPECT_NE(inproc.find(",ok,"), std::string::npos);
  EXPECT_NE(inproc.find(",failed,max_ticks reached"), std::string::npos);
  EXPECT_EQ(dds, inproc);
}

TEST(SweepOverDds, DomainWithoutDdsIsAUsageError) {
  test::Proc p = test::start({bin("antsar"), "sweep", "benchmark", "--domain", "5", "--dry-run"},
                             temp("sweep-domain.log"));
  EXPECT_EQ(test::wait_for(p, std::chrono::seconds(30)), 2);
  EXPECT_NE(test::slurp(temp("sweep-domain.log")).find("--domain needs --engine dds"), std::string::npos);
}

}  // namespace
}  // namespace antsar
