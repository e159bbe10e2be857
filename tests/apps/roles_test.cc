// antsar run --roles: one run split over launchers (here two on one host,
// on loopback: the first thing a user of a cluster tries).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "process_util.h"
#include "sim_result.h"

namespace antsar {
namespace {

using nlohmann::json;

const std::vector<std::string> kScenario = {"--preset", "M1", "--agents", "6", "--seed", "3", "--walls", "penetrable"};

std::vector<std::string> launcher(int domain, const std::vector<std::string>& extra,
                                  const std::vector<std::string>& scenario = kScenario) {
  std::vector<std::string> a = {test::bin("antsar"), "run", "--domain", std::to_string(domain), "--quiet",
                                "--wall-timeout", "120"};
  a.insert(a.end(), scenario.begin(), scenario.end());
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Runs the scenario as two launchers on `domain` (with `extra` flags in
// both) and checks the result is antsar sim's; returns its emulation block.
json two_launchers(int domain, const std::vector<std::string>& extra, const std::string& tag,
                   const std::vector<std::string>& scenario = kScenario) {
  const std::string json_path = testing::TempDir() + tag + ".json";
  std::filesystem::remove(json_path);
  auto with = [&](std::vector<std::string> f) {
    f.insert(f.end(), extra.begin(), extra.end());
    return launcher(domain, f, scenario);
  };
  // The agents first: the world's launcher must not need them up already.
  test::Proc agents = test::start(with({"--roles", "agents=0-2,relay", "--run-id", "4242"}),
                                  testing::TempDir() + tag + "_agents.log");
  test::Proc world = test::start(with({"--roles", "world,agents=3-5", "--run-id", "4242", "--json", json_path}),
                                 testing::TempDir() + tag + "_world.log");
  EXPECT_EQ(test::wait_for(world, std::chrono::seconds(150)), 1) << test::slurp(testing::TempDir() + tag + "_world.log");
  EXPECT_EQ(test::wait_for(agents, std::chrono::seconds(30)), 0) << test::slurp(testing::TempDir() + tag + "_agents.log");
  EXPECT_NE(test::slurp(testing::TempDir() + tag + "_agents.log")
                .find("antsar run: --roles agents=0-2,relay: 4 process(es) ended, 0 of them not cleanly"),
            std::string::npos)
      << test::slurp(testing::TempDir() + tag + "_agents.log");
  EXPECT_TRUE(test::none_left(domain));
  json run = json::parse(test::slurp(json_path));
  const json emulation = run["emulation"];
  run.erase("emulation");
  EXPECT_EQ(test::sim_result(scenario, tag + "_sim").dump(1), run.dump(1));
  return emulation;
}

TEST(Roles, TwoLaunchersOnOneHostGiveTheRunOfOne) { two_launchers(148, {}, "roles"); }

// A relay restart when the relay's launcher is not the world's: that
// launcher starts the new relay, the world hears of the end by the relay's
// liveliness, and the run is still antsar sim's.
TEST(Roles, ARelayRestartedByAnotherLauncherTakesUpAsInAntsarSim) {
  std::vector<std::string> scenario = kScenario;
  scenario.insert(scenario.end(), {"--faults", "restart relay at 30"});
  const json e = two_launchers(89, {}, "roles_relay_restart", scenario);
  ASSERT_EQ(e["relay_restarts"].size(), 1u) << e;
  EXPECT_EQ(e["relay_restarts"][0]["after_tick"], 30);
  EXPECT_GE(e["relay_restarts"][0]["back_after_ms"].get<double>(), 0.0);
}

// Each launcher secures what it starts, from the same certs folder.
TEST(Roles, TwoSecuredLaunchersGiveTheRunOfOne) {
  const std::string certs = testing::TempDir() + "roles_certs";
  std::filesystem::remove_all(certs);
  ASSERT_EQ(std::system((test::bin("antsar") + " certs -q --agents 6 " + certs).c_str()), 0);
  two_launchers(99, {"--secure", certs, "--timeout-ms", "30000"}, "roles_secure");
}

TEST(Roles, AHostThatNeverComesIsNamedByItsAgentIds) {
  const int domain = 149;
  test::Proc world = test::start(
      launcher(domain, {"--roles", "world,relay,agents=0-3", "--run-id", "7", "--startup-ms", "2000"}),
      testing::TempDir() + "roles_missing.log");
  EXPECT_EQ(test::wait_for(world, std::chrono::seconds(60)), 1);
  const std::string log = test::slurp(testing::TempDir() + "roles_missing.log");
  EXPECT_NE(log.find("antsar run: the run never started: only 4 of 6 agents ready within --startup-ms (missing: 4-5)"),
            std::string::npos)
      << log;
  EXPECT_TRUE(test::none_left(domain));
  EXPECT_FALSE(test::remove_kept_run_folder(log).empty()) << log;  // with the logs it names
}

TEST(Roles, BadRolesAreRefusedBeforeAnythingStarts) {
  const auto refusal = [](const std::vector<std::string>& extra) {
    test::Proc p = test::start(launcher(169, extra), testing::TempDir() + "roles_bad.log");
    EXPECT_EQ(test::wait_for(p, std::chrono::seconds(30)), 2);
    return test::slurp(testing::TempDir() + "roles_bad.log");
  };
  EXPECT_NE(refusal({"--roles", "world,pilot", "--run-id", "1"}).find("--roles: unknown role 'pilot'"), std::string::npos);
  EXPECT_NE(refusal({"--roles", "agents=2-9", "--run-id", "1"}).find("no agent 9 in a team of 6"), std::string::npos);
  EXPECT_NE(refusal({"--roles", "agents=1-2", "--run-id", "1", "--agents-per-process", "2"})
                .find("not whole agent processes of 2 agents"),
            std::string::npos);
  EXPECT_NE(refusal({"--roles", "world"}).find("needs the same --domain and --run-id in every one"), std::string::npos);
  EXPECT_TRUE(test::none_left(169));
}

}  // namespace
}  // namespace antsar
