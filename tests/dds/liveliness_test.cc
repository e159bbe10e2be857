// Dead-writer detection: a SIGKILLed process's AgentStatus instance becomes
// NOT_ALIVE_NO_WRITERS at the reader within 2 s (writer lease 1 s).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/dds/dds_test_util.h"

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::kDomainBase;

constexpr uint16_t kAgentId = 7;

int agent_status_child(dds_domainid_t domain, int ready_fd) {
  Participant p(domain);
  Topic<antsar_AgentStatus> t(p);
  Writer<antsar_AgentStatus> w(p, t);  // topic_qos::agent_status(): 1 s lease
  antsar_AgentStatus s{kAgentId, 0, static_cast<uint32_t>(getpid()), 1, 0, 0, 0, 0};
  w.write(s);
  testing::signal_ready(ready_fd);
  for (;;) pause();  // until SIGKILLed
}

TEST(DdsLiveliness, KilledWriterProcessBecomesNotAliveNoWriters) {
  const dds_domainid_t domain = kDomainBase + 20;
  // fork() before this process creates any Cyclone entity (no DDS threads).
  ASSERT_EQ(testing::thread_count(), 1) << "fork needs a single-threaded parent";
  Child child([domain](int fd) { return agent_status_child(domain, fd); });
  ASSERT_GT(child.pid(), 0);
  ASSERT_TRUE(child.wait_ready(10s));

  Participant p(domain);
  Topic<antsar_AgentStatus> t(p);
  Reader<antsar_AgentStatus> r(p, t);  // transient_local: gets the sample even if late

  bool alive = testing::take_until<antsar_AgentStatus>(
      r, 10000ms, [&](const antsar_AgentStatus& s, const SampleInfo& i) {
        return i.valid && s.id == kAgentId && s.pid == static_cast<uint32_t>(child.pid()) &&
               i.instance_state == InstanceState::kAlive;
      });
  ASSERT_TRUE(alive);
  ASSERT_EQ(r.matched().current, 1u);
  EXPECT_EQ(r.liveliness().alive, 1u);

  const auto killed_at = std::chrono::steady_clock::now();
  const int status = child.kill();  // SIGKILL + waitpid
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  bool dead = testing::take_until<antsar_AgentStatus>(
      r, 2000ms,
      [&](const antsar_AgentStatus& s, const SampleInfo& i) {
        return s.id == kAgentId && i.instance_state == InstanceState::kNoWriters;
      },
      /*include_invalid=*/true);
  const auto took = std::chrono::steady_clock::now() - killed_at;
  EXPECT_TRUE(dead) << "no NOT_ALIVE_NO_WRITERS within 2 s of SIGKILL";
  EXPECT_LT(took, 2s);
  std::printf("dead writer noticed after %.3f s\n", std::chrono::duration<double>(took).count());
  // The instance state and the liveliness-changed status are updated one after
  // the other by Cyclone's lease thread: give the status a moment to follow.
  const auto deadline = std::chrono::steady_clock::now() + 1s;
  while (r.liveliness().alive != 0u && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  EXPECT_EQ(r.liveliness().alive, 0u);
}

TEST(DdsLiveliness, DeletedWriterInSameProcessGivesNoWritersAndInstanceState) {
  Domain d(kDomainBase + 21);
  Participant a(d), b(d);
  Topic<antsar_AgentStatus> ta(a), tb(b);
  Reader<antsar_AgentStatus> r(b, tb);
  antsar_AgentStatus key{3, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(r.instance_state(key), std::nullopt);  // never seen
  {
    Writer<antsar_AgentStatus> w(a, ta);  // agent_status(): autodispose off
    ASSERT_TRUE(w.wait_for_readers(1, 5s));
    antsar_AgentStatus s{3, 0, 1, 2, 3, 4, 5, 6};
    w.write(s);
    ASSERT_TRUE(r.wait_for(5s));
    EXPECT_EQ(r.instance_state(key), InstanceState::kAlive);
  }  // writer deleted: instance unregistered, not disposed
  bool gone = testing::take_until<antsar_AgentStatus>(
      r, 5000ms,
      [&](const antsar_AgentStatus& s, const SampleInfo& i) {
        return s.id == 3 && i.instance_state == InstanceState::kNoWriters;
      },
      true);
  EXPECT_TRUE(gone);
}

TEST(DdsLiveliness, DisposeGivesDisposed) {
  Participant p(kDomainBase + 22);
  Topic<antsar_Move> t(p);
  Writer<antsar_Move> w(p, t);
  Reader<antsar_Move> r(p, t);
  ASSERT_TRUE(w.wait_for_readers(1, 5s));
  antsar_Move m{4, 0, 1, 0, 1.0, 0};
  w.write(m);
  w.dispose(m);
  bool disposed = testing::take_until<antsar_Move>(
      r, 5000ms,
      [](const antsar_Move& s, const SampleInfo& i) {
        return s.id == 4 && i.instance_state == InstanceState::kDisposed;
      },
      true);
  EXPECT_TRUE(disposed);
}

}  // namespace
}  // namespace antsar::dds
