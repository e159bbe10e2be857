// antsar-agent: an agent process of the emulation (launcher/nodes/agent_node.h);
// started by antsar run.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "launcher/dds/faults.h"
#include "launcher/nodes/agent_node.h"
#include "launcher/nodes/process.h"

using namespace antsar;
using namespace antsar::emu;

namespace {

// Reads --ids (N or FIRST-LAST) of a team of `agents`; nonzero if it is
// not such a range.
int parse_ids(const std::string& text, int agents, int& first, int& count) {
  const auto dash = text.find('-');
  try {
    first = std::stoi(text.substr(0, dash));
    const int last = dash == std::string::npos ? first : std::stoi(text.substr(dash + 1));
    count = last - first + 1;
  } catch (const std::exception&) {
    return 1;
  }
  return first < 0 || count < 1 || first + count > agents;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"antsar-agent: hosts agents of an emulation run, each with its own logic, map and RNG; started by antsar run"};
  ProcessOptions opt;
  opt.add_to(app);
  std::string ids = "0";
  int64_t crash_at = -1, stall_at = -1;
  Faults faults;
  app.add_option("--ids", ids, "agent ids hosted here: N or FIRST-LAST")->capture_default_str();
  app.add_option("--loss", faults.loss, "pheromone message loss probability")->check(CLI::Range(0.0, 1.0));
  app.add_option("--delay", faults.delay_ms, "pheromone message delay, ms")->check(CLI::Range(0, 600000));
  app.add_option("--jitter", faults.jitter_ms, "pheromone delay jitter, ms")->check(CLI::Range(0, 600000));
  app.add_option("--duplicate", faults.duplicate, "pheromone duplicate probability")->check(CLI::Range(0.0, 1.0));
  app.add_option("--fault-seed", faults.seed, "seed of the fault decisions");
  app.add_option("--crash-at-tick", crash_at, "SIGKILL this process at that tick (fault injection)");
  app.add_option("--stall-at-tick", stall_at, "stay silent past the lockstep deadline once, at that tick");
  bool rejoin = false;
  app.add_flag("--rejoin", rejoin,
               "a restarted process (a restart fault): its agents are dead until the world admits them again");
  CLI11_PARSE(app, argc, argv);
  try {
    watch_parent(opt.parent_pid);
    const Scenario s = opt.scenario();
    int first = 0, count = 0;
    if (parse_ids(ids, s.agents, first, count)) {
      std::fprintf(stderr, "antsar-agent: error: --ids %s: not a range of agent ids below %d\n", ids.c_str(), s.agents);
      return 2;
    }
    faults.add_windows(s.faults);
    AgentNode node(opt, s, first, count, faults, crash_at, stall_at, rejoin);
    return node.run();
  } catch (const std::exception& e) {
    return exit_on("antsar-agent", e);
  }
}
