// antsar run --secure: DDS Security for every process. A secured run gives
// the unsecured run's result; a stranger without a certificate hears
// nothing and is heard by no one; an agent's certificate cannot publish
// orders or another process's moves; bad certificates stop the run before
// it starts, naming the process, the file and the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "launcher/security/pki.h"
#include "launcher/security/policy.h"
#include "process_util.h"

namespace antsar {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Six agents in M1 through penetrable walls: about 5,000 lockstep ticks,
// long enough for a stranger to try its tricks while the run goes on.
const std::vector<std::string> kScenario = {"--preset", "M1", "--agents", "6", "--seed", "3", "--walls", "penetrable"};

std::string certs(const std::string& name) {
  const std::string d = testing::TempDir() + "sec_" + name;
  fs::remove_all(d);
  security::CertsOptions o;
  o.agents = 6;
  security::write_certs(d, o, static_cast<int64_t>(std::time(nullptr)));
  return d;
}

struct Outcome {
  int code = -1;
  std::string log;
  json result;  // without its emulation block
  json emulation;
};

// antsar run on `domain` with `extra` flags; while it runs, `during` (if
// given) is started and waited for.
Outcome run(int domain, const std::vector<std::string>& extra, const std::string& name,
            const std::vector<std::string>& during = {}, std::string* during_out = nullptr) {
  const std::string json_path = testing::TempDir() + name + ".json", log = testing::TempDir() + name + ".log";
  fs::remove(json_path);
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", std::to_string(domain), "--json",
                                   json_path, "--quiet", "--wall-timeout", "150",
                                   // A flood the world drops still costs it time: under the load of a
                                   // whole test suite a tick can pass the default 5 s deadline, and a
                                   // hover is a different run.
                                   "--timeout-ms", "30000"};
  args.insert(args.end(), kScenario.begin(), kScenario.end());
  args.insert(args.end(), extra.begin(), extra.end());
  test::Proc p = test::start(args, log);
  if (!during.empty()) {
    test::Proc d = test::start(during, testing::TempDir() + name + ".rogue");
    EXPECT_EQ(test::wait_for(d, std::chrono::seconds(120)), 0);
    if (during_out) *during_out = test::slurp(testing::TempDir() + name + ".rogue");
  }
  Outcome o;
  o.code = test::wait_for(p, std::chrono::seconds(170));
  o.log = test::slurp(log);
  EXPECT_TRUE(test::none_left(domain));
  if (fs::exists(json_path)) {
    o.result = json::parse(test::slurp(json_path));
    o.emulation = o.result["emulation"];
    o.result.erase("emulation");
  }
  return o;
}

// The reference: the same scenario, unsecured (each test on a domain of
// its own: ctest runs them side by side).
json unsecured(int domain) {
  Outcome o = run(domain, {}, "sec_plain_" + std::to_string(domain));
  EXPECT_LE(o.code, 1) << o.log;
  return o.result;
}

TEST(Secure, ASecuredRunGivesTheUnsecuredResult) {
  const std::string dir = certs("equal");
  Outcome o = run(154, {"--secure", dir}, "sec_equal");
  ASSERT_LE(o.code, 1) << o.log;
  const json plain = unsecured(153);
  ASSERT_FALSE(plain.is_null());
  EXPECT_EQ(o.result.dump(1), plain.dump(1));
  EXPECT_EQ(o.emulation["foreign_samples_dropped"], 0);
}

TEST(Secure, AStrangerWithoutACertificateHearsNothingAndIsHeardByNoOne) {
  const std::string dir = certs("stranger");
  std::string said;
  Outcome o = run(155, {"--secure", dir}, "sec_stranger",
                  {test::bin("antsar_rogue"), "--domain", "155", "--seconds", "6"}, &said);
  ASSERT_LE(o.code, 1) << o.log;
  EXPECT_EQ(o.result.dump(1), unsecured(160).dump(1));
  const json r = json::parse(said);
  for (const char* reader : {"read_own_pheromone", "read_victim_pheromone", "read_ticks", "read_orders", "read_world_orders"}) {
    EXPECT_EQ(r[reader]["heard"], 0) << reader << ": " << r.dump();
    EXPECT_EQ(r[reader]["matched_writers"], 0) << reader;
  }
  for (const char* writer : {"publish_orders", "publish_victim_moves", "publish_moves_for_victim_as_own", "flood"}) {
    EXPECT_GT(r[writer]["written"], 0) << writer;  // it did try
    EXPECT_EQ(r[writer]["matched_readers"], 0) << writer << ": " << r.dump();
  }
  EXPECT_EQ(o.emulation["foreign_samples_dropped"], 0);
}

TEST(Secure, AnAgentCertificateCannotPublishOrdersOrAnotherProcesssMoves) {
  const std::string dir = certs("insider");
  std::string said;
  // agent-0's own identity, in a second participant beside agent 0's.
  Outcome o = run(156, {"--secure", dir}, "sec_insider",
                  {test::bin("antsar_rogue"), "--domain", "156", "--seconds", "40", "--enough", "2000", "--secure",
                   dir, "--identity", "agent-0", "--as", "0", "--victim", "1"},
                  &said);
  ASSERT_LE(o.code, 1) << o.log;
  const json r = json::parse(said);
  ASSERT_EQ(r["participant"]["created"], true) << r.dump();
  // Refused by its own permissions, before a byte is sent.
  for (const char* what : {"publish_orders", "publish_victim_moves", "read_victim_pheromone", "read_ticks", "read_world_orders"}) {
    EXPECT_EQ(r[what]["created"], false) << what << ": " << r.dump();
    EXPECT_EQ(r[what]["refused_by_security"], true) << what;
  }
  // Allowed to agent 0 (its partition, the orders every agent reads), and
  // matched; but the world takes nothing from a second participant in
  // agent 0's partition, nor agent 1's moves from it: dropped, counted.
  EXPECT_EQ(r["flood"]["created"], true);
  EXPECT_GT(r["flood"]["written"], 100);
  EXPECT_EQ(r["read_orders"]["created"], true);
  EXPECT_EQ(r["flood"]["matched_readers"], 1) << r.dump();
  EXPECT_GE(r["flood"]["written_while_matched"], 2000) << r.dump();
  EXPECT_GT(o.emulation["foreign_samples_dropped"].get<int>(), 0) << o.emulation.dump();
  // The flood the world drops still costs CPU: on a loaded machine an agent
  // can miss a tick's deadline. The run then must not pass for the
  // deterministic one; when it says it is, it is the unsecured result.
  const bool same = o.result.dump(1) == unsecured(161).dump(1);
  EXPECT_TRUE(same || !o.emulation["deterministic"].get<bool>())
      << "a result unlike the unsecured one that says it is deterministic: " << o.emulation["nondeterminism"].dump();
}

// Replaces agent-2's certificate in dir with `c`.
void replace_agent2(const std::string& dir, const security::Credential& c) {
  const security::IdentityFiles f = security::files_of(dir, "agent-2");
  std::ofstream(f.cert, std::ios::trunc) << c.cert_pem;
  std::ofstream(f.key, std::ios::trunc) << c.key_pem;
}

TEST(Secure, AnExpiredCertificateStopsTheRunBeforeItStarts) {
  const std::string dir = certs("expired");
  const security::IdentityFiles f = security::files_of(dir, "agent-2");
  const security::Credential ca{test::slurp(f.ca), test::slurp(dir + "/ca.key.pem")};
  const int64_t now = static_cast<int64_t>(std::time(nullptr));
  replace_agent2(dir, security::make_identity(ca, "agent-2", {now - 3 * 86400, now - 86400}));
  Outcome o = run(157, {"--secure", dir}, "sec_expired");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.log.find("--secure: the agent process 2-2 cannot join: " + f.cert + ": certificate expired on "),
            std::string::npos)
      << o.log;
  EXPECT_TRUE(o.result.is_null());
}

TEST(Secure, AProcessRefusesItsOwnBadIdentityWithTheFileAndTheReason) {
  // The process's own check (a host that runs only some roles has no
  // launcher to check for it): a certificate of another CA.
  const std::string dir = certs("process");
  const int64_t now = static_cast<int64_t>(std::time(nullptr));
  const security::Credential stranger = security::make_ca("stranger", security::validity_for_days(5, now));
  replace_agent2(dir, security::make_identity(stranger, "agent-2", security::validity_for_days(5, now)));
  const std::string scenario = testing::TempDir() + "sec_process.toml";
  std::ofstream(scenario) << "preset = \"M1\"\nagents = 6\n";
  test::Proc p = test::start({test::bin("antsar-agent"), "--scenario", scenario, "--domain", "158", "--run", "1",
                              "--ids", "2-2", "--secure", dir},
                             testing::TempDir() + "sec_process.log");
  EXPECT_EQ(test::wait_for(p, std::chrono::seconds(30)), security::kRefusedExit);
  const security::IdentityFiles f = security::files_of(dir, "agent-2");
  EXPECT_EQ(test::slurp(testing::TempDir() + "sec_process.log"),
            "antsar-agent: refused: " + f.cert + ": certificate not signed by the CA in " + f.ca + "\n");
}

TEST(Secure, WhatCycloneRefusesStopsTheRunWithTheProcessNamed) {
  // A governance document properly signed but not one Cyclone can use
  // (no rule for the run's domain): only Cyclone can tell.
  const std::string dir = certs("governance");
  const security::Credential ca{test::slurp(dir + "/ca.cert.pem"), test::slurp(dir + "/ca.key.pem")};
  std::string g = security::governance_xml();
  g.replace(g.find("<max>230</max>"), 14, "<max>100</max>");
  std::ofstream(dir + "/governance.p7s", std::ios::trunc) << security::sign_document(g, ca);
  Outcome o = run(159, {"--secure", dir}, "sec_governance");
  EXPECT_EQ(o.code, 2) << o.log;
  EXPECT_NE(o.log.find("antsar run: error: the world refused to start"), std::string::npos) << o.log;
  EXPECT_NE(o.log.find("Cyclone refused the secured participant"), std::string::npos) << o.log;
  EXPECT_TRUE(o.result.is_null());
  EXPECT_FALSE(test::remove_kept_run_folder(o.log).empty()) << o.log;  // with the world's log, named for the user
}

TEST(Secure, BenchEmulationMeasuresSecuredRuns) {
  const std::string out = testing::TempDir() + "sec_bench.txt";
  test::Proc p = test::start({test::bin("antsar"), "bench-emulation", "--secure", "--agents", "3", "--ticks", "15",
                              "--repeat", "1", "--domain", "168"},
                             out);
  ASSERT_EQ(test::wait_for(p, std::chrono::seconds(120)), 0) << test::slurp(out);
  EXPECT_TRUE(test::none_left(168));
  const std::string text = test::slurp(out);
  EXPECT_NE(text.find("DDS Security on"), std::string::npos) << text;
  EXPECT_NE(text.find("\n      3      3 "), std::string::npos) << text;  // the row of 3 agents
}

}  // namespace
}  // namespace antsar
