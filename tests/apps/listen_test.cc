// Where a run listens. Every unicast socket of a run is bound to the
// loopback address, not 0.0.0.0 (launcher/dds/bind.h): with star discovery (the
// default) nothing of a run can be reached on another interface of the
// host. Multicast discovery keeps the two group ports of the domain on
// 0.0.0.0 (a socket bound to a unicast address receives no group traffic),
// and nothing else.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <sstream>

#include "process_util.h"
#include "sim_result.h"

namespace antsar {
namespace {

using nlohmann::json;

std::string output_of(const std::string& cmd) {
  std::string out;
  if (FILE* f = popen(cmd.c_str(), "r")) {
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, f)) out.append(buf, n);
    pclose(f);
  }
  return out;
}

struct Socket {
  std::string address;
  int port = 0;
  std::string line;
};

// The UDP sockets of processes `pids`, as `ss -uanpH` (prefixed, e.g. to run
// it inside a namespace) shows them.
std::vector<Socket> sockets_of(const std::set<pid_t>& pids, const std::string& prefix = "") {
  std::vector<Socket> found;
  std::istringstream in(output_of(prefix + "ss -uanpH"));
  for (std::string line; std::getline(in, line);) {
    bool ours = false;
    for (pid_t p : pids) ours = ours || line.find("pid=" + std::to_string(p) + ",") != std::string::npos;
    if (!ours) continue;
    std::istringstream f(line);
    std::string state, rq, sq, local;
    f >> state >> rq >> sq >> local;
    const auto colon = local.rfind(':');
    found.push_back({local.substr(0, colon), std::atoi(local.c_str() + colon + 1), line});
  }
  return found;
}

std::set<pid_t> run_pids(int domain) {
  const auto v = test::processes_with({"antsar-", "--domain " + std::to_string(domain) + " "});
  return {v.begin(), v.end()};
}

// Four agents in M2 through penetrable walls: about 35,000 lockstep ticks,
// some seconds of a run to look at.
const std::vector<std::string> kScenario = {"--preset", "M2", "--agents", "4", "--seed", "3", "--walls", "penetrable"};
constexpr size_t kProcesses = 6;  // the world, the relay and 4 agent processes

// Starts a run, waits until each of its processes holds at least two
// sockets, returns them, and waits for the run.
std::vector<Socket> sockets_of_a_run(int domain, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {test::bin("antsar"), "run", "--domain", std::to_string(domain), "--quiet",
                                   "--wall-timeout", "100"};
  args.insert(args.end(), kScenario.begin(), kScenario.end());
  args.insert(args.end(), extra.begin(), extra.end());
  test::Proc run = test::start(args, testing::TempDir() + "listen_" + std::to_string(domain) + ".log");
  std::vector<Socket> s;
  for (int i = 0; i < 400; ++i) {
    const std::set<pid_t> pids = run_pids(domain);
    if (pids.size() == kProcesses) {
      s = sockets_of(pids);
      std::map<std::string, int> per;
      for (const Socket& k : s) ++per[k.line.substr(k.line.find("pid="), k.line.find(",fd=") - k.line.find("pid="))];
      bool all = per.size() == kProcesses;
      for (const auto& [pid, n] : per) all = all && n >= 2;
      if (all) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  kill(run.pid, SIGTERM);  // seen: the launcher ends every process
  EXPECT_EQ(test::wait_for(run, std::chrono::seconds(60)), 130);
  EXPECT_TRUE(test::none_left(domain));
  // An interrupted run keeps its folder and names it; this one is ours.
  test::remove_kept_run_folder(test::slurp(testing::TempDir() + "listen_" + std::to_string(domain) + ".log"));
  return s;
}

TEST(Listen, AStarRunListensOnLoopbackOnly) {
  const std::vector<Socket> s = sockets_of_a_run(162, {});
  ASSERT_GE(s.size(), 2 * kProcesses);
  for (const Socket& k : s) EXPECT_EQ(k.address, "127.0.0.1") << k.line;
}

TEST(Listen, AMulticastRunKeepsOnlyTheDomainsGroupPortsOnAnyAddress) {
  const int domain = 163;
  const std::vector<Socket> s = sockets_of_a_run(domain, {"--discovery", "multicast"});
  ASSERT_GE(s.size(), 2 * kProcesses);
  // Ports 7400 + 100 * domain (discovery) and + 1 (data): the shipped
  // configuration's DomainGain of 100.
  const int spdp = 7400 + 100 * domain;
  int any = 0;
  for (const Socket& k : s) {
    if (k.address == "0.0.0.0") {
      ++any;
      EXPECT_TRUE(k.port == spdp || k.port == spdp + 1) << k.line;
    } else {
      EXPECT_EQ(k.address, "127.0.0.1") << k.line;
    }
  }
  EXPECT_EQ(any, static_cast<int>(2 * kProcesses));  // two a process
}

// A network namespace of the test's own with loopback and a veth pair
// (v0 10.201.0.1, v1 10.201.0.2): "another interface of the host" that
// reaches nothing outside it. Removed whatever happens.
class Namespace : public testing::Test {
 protected:
  void SetUp() override {
    name_ = "antsar-test-" + std::to_string(getpid());
    if (geteuid() != 0 || std::system(("ip netns add " + name_ + " 2>/dev/null").c_str()) != 0)
      GTEST_SKIP() << "cannot create a network namespace here (needs root and iproute2)";
    made_ = true;
    for (const char* c : {"ip link set lo up", "ip link add v0 type veth peer name v1", "ip addr add 10.201.0.1/24 dev v0",
                          "ip addr add 10.201.0.2/24 dev v1", "ip link set v0 up", "ip link set v1 up"})
      ASSERT_EQ(std::system((in() + c).c_str()), 0) << c;
  }
  void TearDown() override {
    if (!made_) return;
    for (pid_t p : test::processes_with({"ip", "netns", "exec", name_})) kill(p, SIGKILL);
    std::system(("ip netns del " + name_).c_str());
  }
  std::string in() const { return "ip netns exec " + name_ + " "; }
  std::vector<std::string> in_args() const { return {"/usr/bin/env", "ip", "netns", "exec", name_}; }

  std::string name_;
  bool made_ = false;
};

TEST_F(Namespace, AnOutsiderOnAnotherInterfaceReachesNothingOfARun) {
  const int domain = 164;
  const std::string json_path = testing::TempDir() + "outsider.json";
  std::filesystem::remove(json_path);
  std::vector<std::string> args = in_args();
  for (const std::string& a : {test::bin("antsar"), std::string("run"), std::string("--domain"), std::to_string(domain),
                               std::string("--quiet"), std::string("--json"), json_path, std::string("--wall-timeout"),
                               std::string("100")})
    args.push_back(a);
  args.insert(args.end(), kScenario.begin(), kScenario.end());
  test::Proc run = test::start(args, testing::TempDir() + "outsider.log");
  // Once the world and the relay are up (the ports the rogues ask):
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto rogue = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> a = in_args();
    for (const std::string& x : {test::bin("antsar_rogue"), std::string("--domain"), std::to_string(domain),
                                 std::string("--seconds"), std::string("5")})
      a.push_back(x);
    a.insert(a.end(), extra.begin(), extra.end());
    return test::start(a, testing::TempDir() + name);
  };
  // From v1, asking the run's ports at v0's address: the way in if the
  // run's sockets were on 0.0.0.0. It first knocks at the world's and the
  // relay's unicast ports (participant indexes 0 and 1: 7410 + 100 * domain
  // + 2 * index, and + 1 for data) with a plain datagram, then tries DDS,
  // writing too.
  const int base = 7410 + 100 * domain;
  test::Proc out = rogue({"--interface", "v1", "--peer", "10.201.0.1", "--knock", std::to_string(base), "--knock",
                          std::to_string(base + 1), "--knock", std::to_string(base + 2), "--knock",
                          std::to_string(base + 3)},
                         "outsider.rogue");
  // The control: the same tool on loopback, listening only, hears the run.
  test::Proc ctl = rogue({"--listen-only"}, "control.rogue");
  EXPECT_EQ(test::wait_for(out, std::chrono::seconds(60)), 0);
  EXPECT_EQ(test::wait_for(ctl, std::chrono::seconds(60)), 0);
  const json outsider = json::parse(test::slurp(testing::TempDir() + "outsider.rogue"));
  const json control = json::parse(test::slurp(testing::TempDir() + "control.rogue"));
  EXPECT_EQ(test::wait_for(run, std::chrono::seconds(120)), 1) << test::slurp(testing::TempDir() + "outsider.log");
  EXPECT_TRUE(test::none_left(domain));

  // Phase I orders go to the world alone, Phase II's to everyone.
  EXPECT_GT(control["read_orders"]["heard"].get<int>() + control["read_world_orders"]["heard"].get<int>(), 0)
      << control.dump();
  // No socket of the run takes a packet sent to another interface: the
  // kernel refuses it (it would be "delivered" to a socket on 0.0.0.0).
  ASSERT_EQ(outsider["knock"].size(), 4u) << outsider.dump();
  for (const auto& [port, verdict] : outsider["knock"].items()) EXPECT_EQ(verdict, "refused") << port;
  for (const char* r : {"read_orders", "read_world_orders", "read_ticks", "read_own_pheromone"}) {
    EXPECT_EQ(outsider[r]["heard"], 0) << r << ": " << outsider.dump();
    EXPECT_EQ(outsider[r]["matched_writers"], 0) << r;
  }
  for (const char* w : {"publish_orders", "publish_victim_moves", "flood"}) {
    EXPECT_GT(outsider[w]["written"], 0) << w;
    EXPECT_EQ(outsider[w]["matched_readers"], 0) << w << ": " << outsider.dump();
  }
  // And the run is what it is without anyone else.
  json result = json::parse(test::slurp(json_path));
  result.erase("emulation");
  EXPECT_EQ(test::sim_result(kScenario, "outsider_sim").dump(1), result.dump(1));
}

// Multicast discovery keeps the domain's group ports on 0.0.0.0, so an
// outsider's datagram to them on another interface is delivered to the
// run's processes; with --secure what it says there is unauthenticated and
// refused: it hears nothing, no one hears it, the result stays. (Tried by
// hand without --secure, the same outsider heard nothing either: the run
// answers from sockets on 127.0.0.1. What it sends still reaches the run.)
TEST_F(Namespace, ASecuredMulticastRunRefusesAnOutsiderAtItsGroupPorts) {
  const int domain = 167;
  const std::string certs = testing::TempDir() + "outsider_certs", json_path = testing::TempDir() + "outsider_mc.json";
  std::filesystem::remove_all(certs);
  std::filesystem::remove(json_path);
  ASSERT_EQ(std::system((test::bin("antsar") + " certs -q --agents 2 " + certs).c_str()), 0);
  // Two agents in M1: about 9,600 ticks, some seconds secured.
  const std::vector<std::string> scenario = {"--preset", "M1", "--agents", "2", "--seed", "3", "--walls", "penetrable"};
  std::vector<std::string> args = in_args();
  for (const std::string& a : {test::bin("antsar"), std::string("run"), std::string("--domain"), std::to_string(domain),
                               std::string("--quiet"), std::string("--json"), json_path, std::string("--wall-timeout"),
                               std::string("100"), std::string("--discovery"), std::string("multicast"),
                               std::string("--secure"), certs})
    args.push_back(a);
  args.insert(args.end(), scenario.begin(), scenario.end());
  test::Proc run = test::start(args, testing::TempDir() + "outsider_mc.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  const int group = 7400 + 100 * domain;  // discovery; + 1: data
  std::vector<std::string> a = in_args();
  for (const std::string& x :
       {test::bin("antsar_rogue"), std::string("--domain"), std::to_string(domain), std::string("--seconds"),
        std::string("5"), std::string("--interface"), std::string("v1"), std::string("--peer"),
        "10.201.0.1:" + std::to_string(group), std::string("--knock"), std::to_string(group), std::string("--knock"),
        std::to_string(group + 1)})
    a.push_back(x);
  test::Proc out = test::start(a, testing::TempDir() + "outsider_mc.rogue");
  EXPECT_EQ(test::wait_for(out, std::chrono::seconds(60)), 0);
  EXPECT_EQ(test::wait_for(run, std::chrono::seconds(120)), 1) << test::slurp(testing::TempDir() + "outsider_mc.log");
  EXPECT_TRUE(test::none_left(domain));
  const json outsider = json::parse(test::slurp(testing::TempDir() + "outsider_mc.rogue"));
  // The exposure: the group ports take its datagrams ...
  for (const auto& [port, verdict] : outsider["knock"].items()) EXPECT_EQ(verdict, "delivered") << port;
  // ... and security is what keeps it out.
  for (const char* r : {"read_orders", "read_world_orders", "read_ticks", "read_own_pheromone"})
    EXPECT_EQ(outsider[r]["matched_writers"], 0) << r << ": " << outsider.dump();
  for (const char* w : {"publish_orders", "publish_victim_moves", "flood"}) {
    EXPECT_GT(outsider[w]["written"], 0) << w;
    EXPECT_EQ(outsider[w]["matched_readers"], 0) << w << ": " << outsider.dump();
  }
  json result = json::parse(test::slurp(json_path));
  result.erase("emulation");
  EXPECT_EQ(test::sim_result(scenario, "outsider_mc_sim").dump(1), result.dump(1));
}

}  // namespace
}  // namespace antsar
