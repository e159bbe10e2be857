// Regenerates the growing-tree p of each maze preset: for every preset with a
// paper complexity, scans p over [lo, hi] in steps of `step` and reports the p
// whose mean complexity over layouts 0..9 (seeds from layout_seed) is closest
// to the paper's value, next to the mean of the p currently in presets.cc.
//
// usage: antsar_calibrate [step=0.01] [lo=0.0] [hi=1.0]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "world/complexity.h"
#include "world/generator.h"
#include "world/presets.h"

namespace {

double mean_complexity(const antsar::Preset& preset, double p, int* min_out = nullptr, int* max_out = nullptr) {
  double sum = 0;
  int mn = 1 << 30, mx = -1;
  for (int layout = 0; layout < antsar::kLayoutsPerPreset; ++layout) {
    antsar::GeneratorParams gp;
    gp.width = preset.width;
    gp.height = preset.height;
    gp.p = p;
    gp.seed = antsar::layout_seed(preset, layout);
    const int c = antsar::complexity(antsar::generate_maze(gp));
    sum += c;
    mn = std::min(mn, c);
    mx = std::max(mx, c);
  }
  if (min_out) *min_out = mn;
  if (max_out) *max_out = mx;
  return sum / antsar::kLayoutsPerPreset;
}

}  // namespace

int main(int argc, char** argv) {
  const double step = argc > 1 ? std::atof(argv[1]) : 0.01;
  const double lo = argc > 2 ? std::atof(argv[2]) : 0.0;
  const double hi = argc > 3 ? std::atof(argv[3]) : 1.0;
  if (!(step > 0) || lo < 0 || hi > 1 || lo > hi) {
    std::fprintf(stderr, "usage: %s [step>0] [lo>=0] [hi<=1]\n", argv[0]);
    return 2;
  }
  std::printf("%-6s %-7s %7s | %8s %9s %7s | %8s %9s %7s %9s\n", "preset", "grid", "paper", "cur_p", "cur_mean",
              "cur_err", "best_p", "best_mean", "err", "min..max");
  bool all_ok = true;
  for (const antsar::Preset& preset : antsar::presets()) {
    if (preset.paper_complexity <= 0) continue;
    const double cur = mean_complexity(preset, preset.p);
    double best_p = lo, best_mean = 0, best_err = INFINITY;
    const int n = static_cast<int>(std::floor((hi - lo) / step + 1e-9));
    for (int k = 0; k <= n; ++k) {
      const double p = std::min(hi, lo + k * step);
      const double m = mean_complexity(preset, p);
      const double err = std::fabs(m - preset.paper_complexity) / preset.paper_complexity;
      if (err < best_err) {
        best_err = err;
        best_p = p;
        best_mean = m;
      }
    }
    int mn = 0, mx = 0;
    mean_complexity(preset, best_p, &mn, &mx);
    const double cur_err = (cur - preset.paper_complexity) / preset.paper_complexity;
    all_ok = all_ok && std::fabs(cur_err) <= 0.10;
    char grid[16];
    std::snprintf(grid, sizeof grid, "%dx%d", preset.width, preset.height);
    std::printf("%-6s %-7s %7.1f | %8.3f %9.2f %+6.1f%% | %8.3f %9.2f %+6.1f%% %4d..%-4d\n", preset.name, grid,
                preset.paper_complexity, preset.p, cur, 100 * cur_err, best_p, best_mean,
                100 * (best_mean - preset.paper_complexity) / preset.paper_complexity, mn, mx);
  }
  std::printf(all_ok ? "current p values: all within 10%%\n" : "current p values: NOT all within 10%%\n");
  return all_ok ? 0 : 1;
}
