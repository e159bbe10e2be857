// Shared helpers for the antsar::dds tests. Every test uses its own
// domain id (kDomainBase + a per-test number) so that parallel ctest runs
// (each test is its own process) never hear each other.
#pragma once

#include <dirent.h>
#include <signal.h>
#include <sys/select.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <thread>

#include "launcher/dds/dds.h"
#include "launcher/dds/topics.h"
#include "test_types.h"  // generated from tests/dds/test_types.idl

namespace antsar::dds {
// The tests' own topic: reliable, keep_all, volatile.
template <>
struct TopicTraits<antsar_test_Ping> {
  static constexpr bool defined = true;
  static const dds_topic_descriptor_t* descriptor() { return &antsar_test_Ping_desc; }
  static const char* name() { return "antsar_test_Ping"; }
  static Qos qos() { return Qos().reliable(DDS_SECS(1)).keep_all().volatile_durability(); }
};
}  // namespace antsar::dds

namespace antsar::dds::testing {

// Each test takes domains of its own, kDomainBase + N or a number of its
// own, since ctest runs tests side by side: tests/lint/domains_check.py
// (ctest Domains.*) fails when two tests write the same one.
inline constexpr dds_domainid_t kDomainBase = 100;

using namespace std::chrono_literals;

// Takes from r until pred(sample, info) has been true once or timeout.
template <class T>
bool take_until(Reader<T>& r, std::chrono::milliseconds timeout,
                const std::function<bool(const T&, const SampleInfo&)>& pred,
                bool include_invalid = false) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool hit = false;
  while (!hit) {
    auto f = [&](const T& s, const SampleInfo& i) {
      if (!hit && pred(s, i)) hit = true;
    };
    if (include_invalid)
      r.take_all(f);
    else
      r.take(f);
    if (hit) break;
    if (!r.wait_until(deadline)) {
      // one last look
      if (include_invalid)
        r.take_all(f);
      else
        r.take(f);
      break;
    }
  }
  return hit;
}

}  // namespace antsar::dds::testing


namespace antsar::dds::testing {

// Number of threads of this process (Cyclone's threads are gone once all
// its entities are deleted; fork() without exec is only safe then).
inline int thread_count() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') ++n;
    closedir(d);
  }
  return n;
}

// A forked child running body(ready_fd) and then _exit()ing with its
// result. body writes one byte to ready_fd when it is ready. The parent
// side SIGKILLs and reaps the child in its destructor unless reaped.
class Child {
 public:
  template <class F>
  explicit Child(F&& body) {
    int fds[2];
    if (pipe(fds) != 0) return;
    std::fflush(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      int rc = 111;
      try {
        rc = body(fds[1]);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child: %s\n", e.what());
        rc = 112;
      } catch (...) {
        rc = 113;
      }
      _exit(rc);
    }
    close(fds[1]);
    ready_fd_ = fds[0];
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    kill();
    if (ready_fd_ >= 0) close(ready_fd_);
  }

  pid_t pid() const { return pid_; }
  // Waits for the child's ready byte; false on timeout or child exit.
  bool wait_ready(std::chrono::milliseconds timeout) {
    fd_set s;
    FD_ZERO(&s);
    FD_SET(ready_fd_, &s);
    timeval tv{static_cast<time_t>(timeout.count() / 1000),
               static_cast<suseconds_t>((timeout.count() % 1000) * 1000)};
    if (select(ready_fd_ + 1, &s, nullptr, nullptr, &tv) <= 0) return false;
    char c;
    return read(ready_fd_, &c, 1) == 1;
  }
  // SIGKILLs (if still running) and reaps the child; returns its wait status.
  int kill() {
    if (pid_ <= 0) return status_;
    ::kill(pid_, SIGKILL);
    while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status_;
  }
  // Reaps a child that exits by itself; returns its wait status.
  int wait() {
    if (pid_ <= 0) return status_;
    while (waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int ready_fd_ = -1;
  int status_ = 0;
};

inline void signal_ready(int fd) {
  const char c = 'R';
  (void)!write(fd, &c, 1);
}

}  // namespace antsar::dds::testing
