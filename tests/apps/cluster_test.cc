// One run across three "hosts": network namespaces of the test's own, each
// with a veth into a bridge (10.202.0.1-3). The world and the relay run in
// the first, half of the agents in each of the others, in lockstep; the
// result must be antsar sim's, with multicast discovery on the veths and
// with star discovery (unicast peers, multicast off). Everything the test
// makes it removes, whatever happens; without root or iproute2 it is
// skipped, saying why.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "process_util.h"
#include "sim_result.h"

namespace antsar {
namespace {

using nlohmann::json;

const std::vector<std::string> kScenario = {"--preset", "M1", "--agents", "6", "--seed", "3", "--walls", "penetrable"};

class Cluster : public testing::Test {
 protected:
  void SetUp() override {
    base_ = "antsar-cl" + std::to_string(getpid());
    remove_orphans();
    if (geteuid() != 0 || std::system(("ip netns add " + ns("br") + " 2>/dev/null").c_str()) != 0)
      GTEST_SKIP() << "cannot create network namespaces here (needs root and iproute2)";
    made_.push_back(ns("br"));
    ASSERT_EQ(sh(ns("br"), "ip link set lo up && ip link add br0 type bridge && ip link set br0 up"), 0);
    for (int h = 1; h <= 3; ++h) {
      const std::string host = ns(std::to_string(h)), v = "v" + std::to_string(h), b = "b" + std::to_string(h);
      ASSERT_EQ(std::system(("ip netns add " + host).c_str()), 0);
      made_.push_back(host);
      ASSERT_EQ(sh(ns("br"), "ip link add " + b + " type veth peer name " + v + " netns " + host + " && ip link set " + b +
                                 " master br0 && ip link set " + b + " up"),
                0);
      ASSERT_EQ(sh(host, "ip link set lo up && ip addr add 10.202.0." + std::to_string(h) + "/24 dev " + v +
                             " && ip link set " + v + " up"),
                0);
    }
  }
  // Namespaces an earlier test process left when it was killed before its
  // TearDown (their names end in that process's pid, now gone).
  static void remove_orphans() {
    FILE* f = popen("ip netns list 2>/dev/null", "r");
    if (!f) return;
    char line[256];
    std::vector<std::string> stale;
    while (fgets(line, sizeof line, f)) {
      const std::string name = std::string(line).substr(0, std::string(line).find_first_of(" \n"));
      if (name.rfind("antsar-cl", 0) != 0) continue;
      const int pid = std::atoi(name.c_str() + 9);
      if (pid > 0 && kill(pid, 0) != 0) stale.push_back(name);
    }
    pclose(f);
    for (const auto& n : stale) std::system(("ip netns del " + n + " 2>/dev/null").c_str());
  }
  void TearDown() override {
    for (const std::string& n : made_) std::system(("ip netns del " + n + " 2>/dev/null").c_str());
  }
  std::string ns(const std::string& which) const { return base_ + "-" + which; }
  static int sh(const std::string& in, const std::string& cmd) {
    return std::system(("ip netns exec " + in + " sh -c '" + cmd + "'").c_str());
  }
  // antsar run inside host h (1..3) with these flags.
  test::Proc launch(int h, const std::vector<std::string>& flags, const std::string& log) {
    std::vector<std::string> a = {"/usr/bin/env", "ip", "netns", "exec", ns(std::to_string(h)), test::bin("antsar"),
                                  "run", "--quiet", "--wall-timeout", "150", "--interface", "v" + std::to_string(h)};
    a.insert(a.end(), kScenario.begin(), kScenario.end());
    a.insert(a.end(), flags.begin(), flags.end());
    return test::start(a, testing::TempDir() + log);
  }
  // The run over the three hosts; its result JSON without the emulation block.
  json run_across(int domain, const std::vector<std::string>& discovery) {
    const std::string json_path = testing::TempDir() + "cluster_" + std::to_string(domain) + ".json";
    std::filesystem::remove(json_path);
    const std::vector<std::string> same = {"--domain", std::to_string(domain), "--run-id", "31337"};
    auto with = [&](std::vector<std::string> f) {
      f.insert(f.end(), same.begin(), same.end());
      f.insert(f.end(), discovery.begin(), discovery.end());
      return f;
    };
    const std::string tag = std::to_string(domain);
    test::Proc world = launch(1, with({"--roles", "world,relay", "--json", json_path}), "cluster_w" + tag + ".log");
    test::Proc a = launch(2, with({"--roles", "agents=0-2"}), "cluster_a" + tag + ".log");
    test::Proc b = launch(3, with({"--roles", "agents=3-5"}), "cluster_b" + tag + ".log");
    EXPECT_EQ(test::wait_for(world, std::chrono::seconds(170)), 1)
        << test::slurp(testing::TempDir() + "cluster_w" + tag + ".log");
    EXPECT_EQ(test::wait_for(a, std::chrono::seconds(30)), 0) << test::slurp(testing::TempDir() + "cluster_a" + tag + ".log");
    EXPECT_EQ(test::wait_for(b, std::chrono::seconds(30)), 0) << test::slurp(testing::TempDir() + "cluster_b" + tag + ".log");
    EXPECT_TRUE(test::none_left(domain));
    // Each host's launcher said it left loopback.
    EXPECT_NE(test::slurp(testing::TempDir() + "cluster_a" + tag + ".log")
                  .find("antsar run: DDS on interface v2 (10.202.0.2), not loopback"),
              std::string::npos);
    if (!std::filesystem::exists(json_path)) return nullptr;
    json r = json::parse(test::slurp(json_path));
    r.erase("emulation");
    return r;
  }
  std::string base_;
  std::vector<std::string> made_;
};

TEST_F(Cluster, ThreeHostsWithMulticastDiscoveryGiveTheSimResult) {
  EXPECT_EQ(run_across(165, {"--discovery", "multicast"}).dump(1), test::sim_result(kScenario, "cluster_sim_multicast").dump(1));
}

TEST_F(Cluster, ThreeHostsWithUnicastPeersGiveTheSimResult) {
  // Multicast off; every process asks the world's and the relay's ports on
  // host 1 (star discovery, as on a network without multicast).
  EXPECT_EQ(run_across(166, {"--discovery", "star", "--peers", "10.202.0.1"}).dump(1), test::sim_result(kScenario, "cluster_sim_star").dump(1));
}

TEST(Interface, AWrongInterfaceIsRefusedBeforeAnythingStarts) {
  test::Proc p = test::start({test::bin("antsar"), "run", "--agents", "3", "--interface", "nosuch0", "--domain", "154"},
                             testing::TempDir() + "interface_bad.log");
  EXPECT_EQ(test::wait_for(p, std::chrono::seconds(30)), 2);
  EXPECT_NE(test::slurp(testing::TempDir() + "interface_bad.log")
                .find("--interface nosuch0: no such network interface with an IPv4 address here (there are: "),
            std::string::npos);
  EXPECT_TRUE(test::none_left(154));
}

}  // namespace
}  // namespace antsar
