// antsar-world: the world-server of the emulation (launcher/nodes/world_server.h);
// started by antsar run.
#include <CLI/CLI.hpp>

#include "launcher/nodes/process.h"
#include "launcher/nodes/world_server.h"

using namespace antsar;
using namespace antsar::emu;

int main(int argc, char** argv) {
  // First of all: a SIGUSR1 from the launcher must never end the world.
  listen_for_deaths_signal();
  CLI::App app{"antsar-world: the world-server of an emulation run (maze, beacon, positions, clock); started by antsar run"};
  ProcessOptions opt;
  opt.add_to(app);
  WorldOutputs out;
  app.add_option("--json", out.json, "write the result JSON here");
  app.add_option("--svg", out.svg, "draw the final state here");
  app.add_option("--summary", out.summary, "write the human summary here");
  app.add_option("--agents-per-process", out.per_process, "agents per agent process (ids in blocks of this size)")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--progress", out.progress, "print a progress line about once a second");
  app.add_option("--deaths-file", out.deaths_file,
                 "file where the launcher lists agent processes that ended (read on SIGUSR1)");
  CLI11_PARSE(app, argc, argv);
  try {
    watch_parent(opt.parent_pid);
    const Scenario s = opt.scenario();
    WorldServer w(opt, s, out);
    return w.run();
  } catch (const std::exception& e) {
    return exit_on("antsar-world", e);
  }
}
