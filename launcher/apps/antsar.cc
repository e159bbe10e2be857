// antsar: the command line. Subcommands: maze, sim (in-process), run (DDS emulation), bench-emulation,
// certs (DDS Security files), sweep.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "launcher/sim/engine.h"
#include "launcher/apps/run_command.h"
#include "launcher/sim/scenario_options.h"
#include "launcher/security/certs_command.h"
#include "launcher/sim/svg.h"
#include "launcher/sweep/sweep_command.h"
#include "world/complexity.h"
#include "world/maze_io.h"
#include "world/presets.h"
#include "world/text_file.h"

namespace {

using namespace antsar;

int maze_command(const std::string& preset, int layout, const std::string& file, double braid,
                 const std::string& out, const std::string& svg, bool quiet) {
  Grid g;
  if (!file.empty()) {
    g = load_maze(file);
  } else {
    const Preset* p = find_preset(preset);
    if (!p) throw ScenarioError("--preset: unknown preset '" + preset + "' (M1..M5, B8, B15)");
    g = make_preset(*p, layout, braid);
  }
  if (!quiet) std::cout << format_maze(g);
  std::cout << "size " << g.width() << "x" << g.height() << ", open cells " << g.open_count() << ", complexity "
            << complexity(g) << "\n";
  if (!out.empty()) save_maze(g, out);
  if (!svg.empty()) write_text_file(svg, maze_svg(g));
  return 0;
}

void write_json(const std::string& where, const std::string& json) {
  if (where == "-") {
    std::cout << json << "\n";
  } else {
    write_text_file(where, json + "\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"antsar: drone swarms searching a maze for a victim, then forming a relay chain (ant + Dijkstra)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "antsar 0.1.0");

  // antsar maze
  auto* maze = app.add_subcommand("maze", "Print a preset or file maze and its complexity");
  std::string m_preset = "M1", m_file, m_out, m_svg;
  int m_layout = 0;
  double m_braid = 0;
  bool m_quiet = false;
  maze->add_option("--preset", m_preset, "preset: M1..M5, B8, B15")->capture_default_str();
  maze->add_option("--layout", m_layout, "layout 0..9")->check(CLI::Range(0, kLayoutsPerPreset - 1))->capture_default_str();
  maze->add_option("--maze", m_file, "read a maze text file instead of a preset")->check(CLI::ExistingFile);
  maze->add_option("--braid", m_braid, "share of dead ends removed")->check(CLI::Range(0.0, 1.0));
  maze->add_option("--out", m_out, "write the maze in the text format");
  maze->add_option("--svg", m_svg, "draw the maze as SVG");
  maze->add_flag("--quiet,-q", m_quiet, "do not print the grid");
  maze->callback([&] { maze_command(m_preset, m_layout, m_file, m_braid, m_out, m_svg, m_quiet); });

  // antsar sim
  auto* sim = app.add_subcommand("sim", "Run one scenario in-process (deterministic, no DDS)");
  ScenarioOptions sim_opts(*sim);
  std::string s_json, s_svg;
  int s_threads = 1;
  bool s_quiet = false;
  sim->add_option("--json", s_json, "write the result JSON to FILE, or - for stdout");
  sim->add_option("--svg", s_svg, "draw the final state (heat map, agents, relay route) to FILE");
  sim->add_option("--threads", s_threads, "worker threads (the result does not depend on it)")
      ->check(CLI::Range(1, 256))->capture_default_str();
  sim->add_flag("--quiet,-q", s_quiet, "no summary, no progress");
  int sim_exit = 0;
  sim->callback([&] {
    const Scenario scenario = sim_opts.resolve();
    RunOptions opts;
    opts.threads = s_threads;
    const bool tty = isatty(STDERR_FILENO) && !s_quiet;
    auto last = std::chrono::steady_clock::now();
    if (tty) {
      opts.progress_every = 50;
      opts.progress = [&](const Progress& p) {
        auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::milliseconds(200)) return;
        last = now;
        std::fprintf(stderr, "\r  tick %lld  phase %-6s  searching %d  coverage %.1f%%   ",
                     static_cast<long long>(p.tick), phase_name(p.phase), p.searching, 100 * p.coverage);
      };
    }
    const RunResult r = run_scenario(scenario, opts);
    if (tty) std::fprintf(stderr, "\r%70s\r", "");
    if (!s_quiet && s_json != "-") std::cout << result_summary(r);
    if (!s_json.empty()) write_json(s_json, result_json(r));
    if (!s_svg.empty()) {
      write_text_file(s_svg, run_svg(scenario_grid(scenario), r));
      if (!s_quiet && s_json != "-") std::cout << "picture:  " << s_svg << "\n";
    }
    sim_exit = r.ok ? 0 : 1;
  });

  add_run_command(app, &sim_exit);
  add_bench_command(app, &sim_exit);
  security::add_certs_command(app, &sim_exit);
  add_sweep_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand's own exit status (antsar sweep)
  } catch (const CLI::ParseError& e) {
    // --help / --version exit 0; every other parse error is bad input: 2.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "antsar: error: %s\n", e.what());
    return 2;
  }
  return sim_exit;
}
