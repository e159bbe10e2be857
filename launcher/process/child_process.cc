#include "launcher/process/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace antsar {

std::string self_dir() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : p.parent_path().string();
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log, bool own_group) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (own_group) setpgid(0, 0);
    if (!log.empty()) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
    }
    execv(argv[0], argv.data());
    std::fprintf(stderr, "antsar: cannot start %s\n", argv[0]);
    _exit(127);
  }
  return pid;
}

using Clock = std::chrono::steady_clock;

bool await_ready(const Child& c, const std::string& file, int ms, const volatile sig_atomic_t& stop) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(ms);
  while (!std::filesystem::exists(file)) {
    if (c.ended() || stop || Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void end_children(std::vector<Child>& kids, std::chrono::milliseconds grace) {
  for (auto& c : kids)
    if (!c.done) kill(c.pid, SIGTERM);
  const auto deadline = Clock::now() + grace;
  auto reap = [&] {
    bool all = true;
    for (auto& c : kids) all = c.reap(WNOHANG) && all;
    return all;
  };
  while (!reap() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (auto& c : kids)
    if (!c.done) kill(c.pid, SIGKILL);
  for (auto& c : kids) c.reap(0);
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  return "?";
}

std::string last_said(const std::string& path, const std::string& marker) {
  std::ifstream log(path);
  std::string said;
  for (std::string line; std::getline(log, line);)
    if (const auto at = line.find(marker); at != std::string::npos) said = line.substr(at + marker.size());
  return said;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

}  // namespace antsar
