// Starting, waiting for and finding processes in emulation tests. Every
// process a test starts is ended by that test, by its pid.
#pragma once

#include <dirent.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "launcher/process/child_process.h"

namespace antsar::test {

inline std::string bin(const std::string& name) { return std::string(ANTSAR_BINARY_DIR) + "/bin/" + name; }

struct Proc {
  pid_t pid = -1;
  std::string log;
};

// The launcher's own spawn() (launcher/process/child_process.h), into a
// fresh log.
inline Proc start(const std::vector<std::string>& args, const std::string& log) {
  Proc p;
  p.log = log;
  std::ofstream(log, std::ios::trunc).close();
  p.pid = spawn(args, log);
  return p;
}

// Waits for p; after `timeout` kills it (SIGKILL, by pid) and returns -1.
inline int wait_for(Proc& p, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(p.pid, &status, WNOHANG) == p.pid) {
      p.pid = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(p.pid, SIGKILL);
  waitpid(p.pid, &status, 0);
  p.pid = -1;
  return -1;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// A process's command line, its arguments joined by spaces ("" for a zombie
// or a process gone).
inline std::string cmdline_of(pid_t pid) {
  std::string cmd = slurp("/proc/" + std::to_string(pid) + "/cmdline");
  for (char& c : cmd)
    if (c == '\0') c = ' ';
  return cmd;
}

// Pids of processes whose command line holds every one of `needles`.
inline std::vector<pid_t> processes_with(const std::vector<std::string>& needles) {
  std::vector<pid_t> found;
  DIR* d = opendir("/proc");
  if (!d) return found;
  while (dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    const std::string cmd = cmdline_of(pid);
    bool all = !cmd.empty();
    for (const auto& n : needles) all = all && cmd.find(n) != std::string::npos;
    // Zombies have an empty cmdline; they are not running.
    if (all) found.push_back(pid);
  }
  closedir(d);
  return found;
}

// The run folder (/tmp/antsar-run-...) of the run of domain `domain`, read
// off the command line of one of its processes ("" if none runs).
inline std::string run_folder_of(int domain) {
  const std::string flag = "--scenario ", file = "/scenario.toml";
  for (pid_t pid : processes_with({"antsar-", "--domain " + std::to_string(domain) + " "})) {
    const std::string cmd = cmdline_of(pid);
    const size_t at = cmd.find(flag), end = cmd.find(file);
    if (at != std::string::npos && end != std::string::npos && end > at) return cmd.substr(at + flag.size(), end - at - flag.size());
  }
  return "";
}

// The run folder a launcher's log says it kept ("run folder kept: DIR"),
// removed; "" if the log names none. (A failed or interrupted run keeps
// its folder for the user; a test removes the one it made.)
inline std::string remove_kept_run_folder(const std::string& log) {
  const std::string kept = "run folder kept: ";
  const size_t at = log.find(kept);
  if (at == std::string::npos) return "";
  const std::string folder = log.substr(at + kept.size(), log.find('\n', at) - at - kept.size());
  if (folder.rfind("/tmp/antsar-run-", 0) != 0) return "";
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
  return folder;
}

// Polls until no process of domain `domain` is left (true) or 10 s passed.
inline bool none_left(int domain) {
  const std::vector<std::string> needles = {"antsar-", "--domain " + std::to_string(domain) + " "};
  for (int i = 0; i < 500; ++i) {
    if (processes_with(needles).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (pid_t p : processes_with(needles)) kill(p, SIGKILL);  // never leave them behind
  return false;
}

}  // namespace antsar::test
