# launcher/sweep/: antsar sweep, the experiment runner (issue 4): grid
# expansion, seeding, CSV, stats, charts, report, the runner with a
# pluggable backend (the in-process engine, or antsar run as a child
# process per run) and the CLI subcommand.
find_package(Threads REQUIRED)
add_library(antsar_sweep
  experiment.cc
  builtin.cc
  plan.cc
  csv.cc
  stats.cc
  svg_chart.cc
  report.cc
  atomic_file.cc
  runner.cc
  engine_backend.cc
  emulation_backend.cc
  sweep_command.cc)
target_include_directories(antsar_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(antsar_sweep
  PUBLIC antsar_sim antsar_process CLI11::CLI11
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads)
