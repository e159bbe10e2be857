// antsar-relay: the relay process of the emulation (launcher/nodes/relay_node.h);
// started by antsar run.
#include <CLI/CLI.hpp>

#include "launcher/nodes/process.h"
#include "launcher/nodes/relay_node.h"

int main(int argc, char** argv) {
  using namespace antsar::emu;
  CLI::App app{"antsar-relay: runs Phase II (depth-guided chain, Dijkstra) of an emulation run; started by antsar run"};
  ProcessOptions opt;
  opt.add_to(app);
  int per_process = 1;
  app.add_option("--agents-per-process", per_process, "agents per agent process (ids in blocks of this size)")
      ->check(CLI::Range(1, 100000));
  int resume = 0;
  app.add_option("--resume", resume,
                 "this relay is the run's Nth restart (restart relay): take up from the state the world kept")
      ->check(CLI::Range(1, 1000000));
  CLI11_PARSE(app, argc, argv);
  try {
    watch_parent(opt.parent_pid);
    return RelayNode(opt, per_process, resume).run();
  } catch (const std::exception& e) {
    return exit_on("antsar-relay", e);
  }
}
