// `antsar run`: the multi-process emulation. Starts one antsar-world, one
// antsar-relay and the agent processes on this machine (one DDS participant
// each, on the project's loopback-only Cyclone configuration and a domain of
// the run's own), supervises them, injects faults, collects the result.
// Ctrl-C / SIGTERM end every child; children die with the launcher.
#pragma once

#include <CLI/CLI.hpp>

namespace antsar {

// Registers the subcommand; its exit status goes to *exit_code.
void add_run_command(CLI::App& app, int* exit_code);
// `antsar bench-emulation`: the emulation's scale figures as a table.
void add_bench_command(CLI::App& app, int* exit_code);

}  // namespace antsar
