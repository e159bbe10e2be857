// Engine throughput: agent-steps per second of the in-process engine.
// Run: build/bin/antsar_bench [--benchmark_filter=...]; the context lines
// name the instruction set the map kernels run on.
#include <benchmark/benchmark.h>

#include "agent/pheromone_map.h"
#include "launcher/sim/engine.h"
#include "world/link_table.h"

namespace {

using namespace antsar;

// One run of `ticks` ticks (max_ticks stops it; with until_discovery the
// run ends when the victim is found), counted as ticks x agents.
void run_ticks(benchmark::State& state, const char* preset, Model model, int agents, bool sharing, int64_t ticks,
               bool until_discovery = false, bool wide_maps = false) {
  Scenario s;
  s.preset = preset;
  s.model.model = model;
  s.agents = agents;
  s.sharing = sharing;
  s.max_ticks = ticks;
  if (until_discovery) s.stop_after = "search";
  RunOptions o;
  o.wide_maps = wide_maps;
  int64_t steps = 0;
  for (auto _ : state) {
    RunResult r = run_scenario(s, o);
    benchmark::DoNotOptimize(r.ticks);
    steps += r.ticks * agents;
  }
  state.counters["agent_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_iAA_M3_100_sharing(benchmark::State& st) { run_ticks(st, "M3", Model::IAA, 100, true, 3000); }
void BM_iAA_M3_100_nosharing(benchmark::State& st) { run_ticks(st, "M3", Model::IAA, 100, false, 3000); }
void BM_iAAR_M3_100_sharing(benchmark::State& st) { run_ticks(st, "M3", Model::IAAR, 100, true, 3000); }
void BM_iAA_M5_600_sharing(benchmark::State& st) { run_ticks(st, "M5", Model::IAA, 600, true, 1000); }
// The four rows of the engine-speed issue: M3 with 100 agents until the
// victim is found (seed 1: tick 4,189), M5 with 600 agents for the first
// 1000 ticks (above), M3 with 600 agents for 400 ticks, M3 with 100 agents
// and sharing off for 3000 ticks (above).
void BM_iAA_M3_100_sharing_discovery(benchmark::State& st) {
  run_ticks(st, "M3", Model::IAA, 100, true, 100000, /*until_discovery=*/true);
}
void BM_iAA_M3_600_sharing(benchmark::State& st) { run_ticks(st, "M3", Model::IAA, 600, true, 400); }
// The exact 32-bit fallback (what evaporation, fractional tau or runs past
// tick 32,767 use) on the dense case.
void BM_iAA_M5_600_sharing_wide(benchmark::State& st) {
  run_ticks(st, "M5", Model::IAA, 600, true, 1000, false, /*wide_maps=*/true);
}

void BM_LinkTable_M5(benchmark::State& state) {
  const Grid g = scenario_grid([] { Scenario s; s.preset = "M5"; return s; }());
  for (auto _ : state) {
    LinkTable t(g, RadioParams{});
    benchmark::DoNotOptimize(t.links(g.index(g.base())).size());
  }
}
BENCHMARK(BM_LinkTable_M5)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_iAA_M3_100_sharing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_iAA_M3_100_nosharing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_iAAR_M3_100_sharing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_iAA_M5_600_sharing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_iAA_M3_100_sharing_discovery)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_iAA_M3_600_sharing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_iAA_M5_600_sharing_wide)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("map_kernels", antsar::tile_kernel_isa());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
