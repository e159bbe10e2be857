#include "launcher/sweep/sweep_command.h"

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "launcher/process/child_process.h"
#include "launcher/sweep/emulation_backend.h"
#include "launcher/sweep/engine_backend.h"
#include "launcher/sweep/experiment.h"
#include "launcher/sweep/plan.h"
#include "launcher/sweep/report.h"
#include "launcher/sweep/runner.h"

namespace antsar::sweep {

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void on_sigint(int) {
  // First ^C: stop taking new runs, finish the ones in flight, write the
  // outputs. A second ^C kills (the default action is restored).
  g_cancel.store(true);
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace

int sweep_main(const SweepArgs& a, std::ostream& out, std::ostream& err) {
  if (a.list) {
    out << "Built-in experiments (antsar sweep NAME; --show NAME prints the TOML):\n";
    int width = 0;
    for (auto& b : builtins()) width = std::max(width, static_cast<int>(std::strlen(b.name)));
    for (auto& b : builtins()) {
      char line[300];
      std::snprintf(line, sizeof line, "  %-*s %s\n", width, b.name, b.title);
      out << line;
    }
    return 0;
  }
  if (!a.show.empty()) {
    const Builtin* b = find_builtin(a.show);
    if (!b) {
      err << "antsar sweep: no built-in experiment '" << a.show << "' (see --list)\n";
      return 2;
    }
    out << b->toml;
    return 0;
  }
  if (a.experiment.empty()) {
    err << "antsar sweep: give an EXPERIMENT (a TOML file or a built-in name; --list shows them)\n";
    return 2;
  }
  if (a.engine != "inproc" && a.engine != "dds") {
    err << "antsar sweep: unknown engine '" << a.engine << "' (inproc or dds)\n";
    return 2;
  }
  if (a.domain >= 0 && a.engine != "dds") {
    err << "antsar sweep: --domain needs --engine dds\n";
    return 2;
  }

  Backend backend = a.engine == "dds" ? emulation_backend({self_dir() + "/antsar", a.domain}) : engine_backend();
  Experiment e;
  Plan plan;
  try {
    e = load_experiment(a.experiment, backend);
    Overrides o;
    o.layouts = a.layouts;
    o.repetitions = a.reps;
    for (auto& kv : a.set) {
      auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw SweepError("--set " + kv + ": expected KEY=VALUE");
      o.set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    }
    apply_overrides(e, o, backend);
    plan = make_plan(e, backend);
  } catch (const std::exception& ex) {
    err << "antsar sweep: " << ex.what() << "\n";
    return 2;
  }

  const std::string dir = a.out.empty() ? "sweep-" + e.name : a.out;
  // An emulated run is a whole team of processes: one at a time.
  const int jobs = a.engine == "dds" ? 1 : a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  size_t shared = 0, listed = 0;
  for (auto& pp : plan.parts)
    for (auto& s : pp.settings) listed += s.runs.size();
  shared = listed - plan.runs.size();
  if (a.dry_run || !a.quiet) {
    out << "sweep " << e.name << ": " << e.parts.size() << " part(s), " << plan.runs.size()
        << " runs";
    if (shared) out << " (" << shared << " shared between parts)";
    out << ", " << jobs << " jobs, output in " << dir << "/\n";
  }
  if (a.dry_run) {
    for (size_t i = 0; i < e.parts.size(); ++i) {
      const Part& p = e.parts[i];
      size_t runs = 0;
      for (auto& s : plan.parts[i].settings) runs += s.runs.size();
      out << "  " << p.name << ": " << plan.parts[i].settings.size() << " settings x "
          << p.layouts.size() << " layouts x " << p.repetitions << " reps = " << runs << " runs\n";
    }
    return 0;
  }

  RunnerOptions ro;
  ro.out_dir = dir;
  ro.jobs = jobs;
  ro.resume = !a.fresh;
  ro.progress = a.quiet ? 0 : -1;
  ro.log = &err;
  g_cancel.store(false);
  ro.cancel = &g_cancel;
  auto previous = std::signal(SIGINT, on_sigint);
  RunnerStats stats;
  CsvTable rows;
  try {
    rows = run_plan(e, plan, backend, ro, stats);
  } catch (const std::exception& ex) {
    std::signal(SIGINT, previous);
    err << "antsar sweep: " << ex.what() << "\n";
    return 1;
  }
  std::signal(SIGINT, previous);

  ReportInfo info;
  info.command = a.command;
  info.jobs = jobs;
  info.engine = a.engine;
  info.stats = stats;
  try {
    auto charts = write_outputs(dir, e, plan, rows, info);
    if (!a.quiet) {
      out << "sweep " << e.name << ": " << stats.executed << " runs in "
          << format_duration(stats.seconds);
      if (stats.executed && stats.seconds > 0)
        out << " (" << short_number(stats.executed / stats.seconds) << " runs/s)";
      out << ", " << stats.reused << " reused, " << stats.failed << " failed; wrote " << dir
          << "/runs.csv, summary.csv, report.md and " << charts.size() << " chart(s)\n";
    }
  } catch (const std::exception& ex) {
    err << "antsar sweep: " << ex.what() << "\n";
    return 1;
  }
  if (!stats.complete) {
    err << "antsar sweep: interrupted; " << (stats.planned - stats.reused - stats.executed)
        << " runs left; run the same command again to resume\n";
    return 130;
  }
  return 0;
}

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto layouts = std::make_shared<int>(0);
  auto reps = std::make_shared<int>(0);
  CLI::App* sub = app.add_subcommand(
      "sweep", "Run an experiment (a grid of randomised runs) and write tables and charts");
  sub->add_option("EXPERIMENT", args->experiment,
                  "A TOML experiment file or a built-in name (see --list)");
  sub->add_flag("--list", args->list, "List the built-in experiments");
  sub->add_option("--show", args->show, "Print a built-in experiment's TOML definition");
  sub->add_option("--layouts", *layouts, "Use layouts 0..N-1 in every part")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--reps", *reps, "Repetitions per setting and layout")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--out", args->out, "Output folder (default sweep-<name>)");
  sub->add_option("--jobs,-j", args->jobs, "Parallel runs (default: hardware threads)")
      ->check(CLI::Range(1, 4096));
  sub->add_option("--engine", args->engine,
                  "Engine: inproc (default) or dds (every run an `antsar run` emulation, one at a time)");
  sub->add_option("--domain", args->domain, "With --engine dds: the DDS domain id of every run")
      ->check(CLI::Range(0, 232));
  sub->add_option("--set", args->set, "Fix a scenario key for every run: KEY=VALUE (repeatable)")
      ->allow_extra_args(false);
  sub->add_flag("--fresh", args->fresh, "Ignore runs already in the output folder");
  sub->add_flag("--dry-run", args->dry_run, "Show the plan (parts, settings, runs) and stop");
  sub->add_flag("--quiet,-q", args->quiet, "No progress bar or summary line");
  sub->callback([args, layouts, reps]() {
    SweepArgs a = *args;
    if (*layouts > 0) a.layouts = *layouts;
    if (*reps > 0) a.reps = *reps;
    a.command = "antsar sweep";
    if (!a.experiment.empty()) a.command += " " + a.experiment;
    if (a.layouts) a.command += " --layouts " + std::to_string(*a.layouts);
    if (a.reps) a.command += " --reps " + std::to_string(*a.reps);
    for (auto& s : a.set) a.command += " --set " + s;
    int rc = sweep_main(a, std::cout, std::cerr);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace antsar::sweep

namespace antsar {
void add_sweep_command(CLI::App& app) { sweep::add_sweep_command(app); }
}  // namespace antsar
