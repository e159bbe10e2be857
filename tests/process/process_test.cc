// Processes of this host (launcher/process/): the domain a run holds, the
// children a launcher starts, watches and ends (each by its pid), and the
// one interface a run's DDS uses. No DDS here.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "launcher/process/child_process.h"
#include "launcher/process/domain_claim.h"
#include "launcher/process/network.h"

namespace antsar {
namespace {

// This suite takes domains 86 and 87 (tests/lint/domains_check.py holds
// every test to domains of its own).
constexpr int kDomain = 86;

TEST(DomainClaim, ASecondClaimOfAHeldDomainFailsAndNamesTheHolder) {
  auto first = std::make_unique<DomainClaim>();
  std::string holder;
  ASSERT_TRUE(first->claim(kDomain, &holder));
  EXPECT_EQ(first->domain(), kDomain);
  DomainClaim second;
  EXPECT_FALSE(second.claim(kDomain, &holder));
  EXPECT_EQ(holder, std::to_string(getpid()));
  EXPECT_EQ(second.domain(), -1);
  // Given up with its holder: free again.
  first.reset();
  EXPECT_TRUE(second.claim(kDomain, &holder));
}

TEST(DomainClaim, ARequestedDomainThatIsHeldIsAnErrorNamingTheFlag) {
  DomainClaim held;
  std::string holder;
  ASSERT_TRUE(held.claim(kDomain + 1, &holder));
  DomainClaim mine;
  try {
    claim_domain(mine, kDomain + 1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--domain " + std::to_string(kDomain + 1)), std::string::npos) << e.what();
  }
}

// (Not tested here: claim_domain without a request, which may take any
// domain 1..200 for a moment, one the suite's parallel runs may need.)

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("antsar-process-test-" + std::to_string(getpid()) + "-" + name))
      .string();
}

Child start(const std::string& name, const std::vector<std::string>& args, const std::string& log) {
  Child c;
  c.name = name;
  c.pid = spawn(args, log);
  return c;
}

TEST(Children, AChildsOutputGoesToItsLogAndItsEndIsReadable) {
  const std::string log = temp_path("said.log");
  std::filesystem::remove(log);
  Child c = start("sayer", {"/bin/sh", "-c", "echo 'antsar-x: ready'; echo 'antsar-x: done at 7'; exit 3"}, log);
  ASSERT_GT(c.pid, 0);
  ASSERT_TRUE(c.reap(0));
  EXPECT_TRUE(c.ended());
  EXPECT_EQ(describe(c.status), "exit 3");
  EXPECT_EQ(last_said(log, "antsar-x: "), "done at 7");
  EXPECT_EQ(slurp(log), "antsar-x: ready\nantsar-x: done at 7\n");
  EXPECT_EQ(last_said(log, "nobody: "), "");
  EXPECT_EQ(slurp(temp_path("no-such-file")), "");
  std::filesystem::remove(log);
}

TEST(Children, AChildThatCannotStartEndsWithItsOwnExitCode) {
  Child c = start("ghost", {"/nonexistent/antsar-binary"}, "");
  ASSERT_GT(c.pid, 0);
  ASSERT_TRUE(c.reap(0));
  EXPECT_TRUE(WIFEXITED(c.status));
  EXPECT_NE(WEXITSTATUS(c.status), 0);
}

TEST(Children, EndChildrenEndsEveryChildByItsPidEvenOneThatIgnoresSigterm) {
  std::vector<Child> kids;
  kids.push_back(start("sleeper", {"/bin/sleep", "60"}, ""));
  // SIGTERM ignored across exec: the child itself ignores it (no grandchild).
  kids.push_back(start("stubborn", {"/bin/sh", "-c", "trap '' TERM; exec /bin/sleep 60"}, ""));
  kids.push_back(start("finished", {"/bin/true"}, ""));
  for (const Child& c : kids) ASSERT_GT(c.pid, 0);
  // Let the stubborn one install its trap.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto before = std::chrono::steady_clock::now();
  end_children(kids, std::chrono::milliseconds(300));
  EXPECT_LT(std::chrono::steady_clock::now() - before, std::chrono::seconds(5));
  for (const Child& c : kids) {
    EXPECT_TRUE(c.done) << c.name;
    EXPECT_NE(kill(c.pid, 0), 0) << c.name << " still there";  // reaped: the pid is gone
  }
  EXPECT_EQ(describe(kids[0].status), "killed by signal " + std::to_string(SIGTERM));
  EXPECT_EQ(describe(kids[1].status), "killed by signal " + std::to_string(SIGKILL));
  EXPECT_EQ(describe(kids[2].status), "exit 0");
}

TEST(Children, AwaitReadyIsTrueOnceTheFileExistsAndFalseIfTheChildEndsFirst) {
  const volatile sig_atomic_t no_signal = 0;
  const std::string file = temp_path("ready");
  std::filesystem::remove(file);
  std::vector<Child> kids;
  kids.push_back(start("ready", {"/bin/sh", "-c", "sleep 0.1; : > " + file + "; exec /bin/sleep 60"}, ""));
  EXPECT_TRUE(await_ready(kids[0], file, 10000, no_signal));
  kids.push_back(start("quitter", {"/bin/sh", "-c", "exit 1"}, ""));
  EXPECT_FALSE(await_ready(kids[1], temp_path("never"), 10000, no_signal));
  const volatile sig_atomic_t stopped = 1;
  EXPECT_FALSE(await_ready(kids[0], temp_path("never"), 10000, stopped));
  end_children(kids, std::chrono::milliseconds(500));
  std::filesystem::remove(file);
}

TEST(Network, LoopbackIsTheLocalAddressAndAnUnknownInterfaceIsNamedInTheError) {
  EXPECT_EQ(ipv4_of_interface("lo"), "127.0.0.1");
  try {
    ipv4_of_interface("antsar-no-such-if0");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("antsar-no-such-if0"), std::string::npos) << what;
    EXPECT_NE(what.find("lo"), std::string::npos) << what;  // the interfaces that have one
  }
}

}  // namespace
}  // namespace antsar
