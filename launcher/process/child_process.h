// Starting helper processes that never outlive their parent: the emulation's
// world, relay and agents under `antsar run`, and `antsar run` itself under
// `antsar sweep --engine dds`.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <chrono>

#include <string>
#include <vector>

namespace antsar {

// The folder of the running executable (its siblings are the other binaries).
std::string self_dir();

// Starts args[0] with args, stdout and stderr appended to `log` (or kept if
// empty). The child gets SIGTERM when this process dies (PDEATHSIG survives
// exec). With own_group it runs in a process group of its own, so a
// terminal's ^C reaches only this process, which decides what to do.
pid_t spawn(const std::vector<std::string>& args, const std::string& log, bool own_group = false);

// A child process of a launcher, as it supervises it: its name, pid, agent
// ids (an agent process), how it ended and what it used.
struct Child {
  std::string name;
  pid_t pid = -1;
  int first = -1, last = -1;  // the agent ids of an agent process
  int status = 0;
  bool done = false;
  rusage usage{};
  std::string log;  // where its output goes ("": our stderr)
  std::vector<std::string> args;  // an agent process's command line (a restart starts it again)
  bool replaced = false;          // a restart fault started it again: its end is the fault's, not a failure
  // Reaps it if it has ended (flags: WNOHANG, or 0 to wait); whether it has.
  bool reap(int flags) {
    if (!done && wait4(pid, &status, flags, &usage) == pid) done = true;
    return done;
  }
  // Whether it has ended, looked at without reaping it (the supervision
  // loop reaps and reports it).
  bool ended() const {
    siginfo_t info{};
    return done || (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid);
  }
};

// Waits until `file` exists (the child's participant is up): false if the
// child ended first, `stop` was set (a signal came) or `ms` passed.
bool await_ready(const Child& c, const std::string& file, int ms, const volatile sig_atomic_t& stop);

// SIGTERM to every child still running, `grace` for them to end, then
// SIGKILL to the rest; every child is reaped.
void end_children(std::vector<Child>& kids, std::chrono::milliseconds grace);

// "exit N" or "killed by signal N": a wait status in words.
std::string describe(int status);

// What follows `marker` on the last line of file `path` that holds it (""
// if none): a child's own last word in its log.
std::string last_said(const std::string& path, const std::string& marker);

// The whole of a file ("" if it cannot be read).
std::string slurp(const std::string& path);

}  // namespace antsar
