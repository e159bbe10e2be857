// Regenerates the growing-tree p of each maze preset: for every preset with a
// paper complexity, scans p over [lo, hi] in steps of `step` and reports the p
// whose mean complexity over layouts 0..9 (seeds from layout_seed) is closest
// to the paper's value, next to the mean of the p currently in presets.cc.
//
// usage: antsar_calibrate [--step 0.005] [--lo 0.0] [--hi 1.0] [--window 0.03] [--scan]
//   --scan also prints the mean complexity of every scanned p per preset.
// Exit status 0 iff every current p is within 10% of the paper.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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
  double step = 0.005, lo = 0.0, hi = 1.0, window = 0.03;
  bool scan = false, bad = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scan") {
      scan = true;
    } else if ((a == "--step" || a == "--lo" || a == "--hi" || a == "--window") && i + 1 < argc) {
      const double v = std::atof(argv[++i]);
      (a == "--step" ? step : a == "--lo" ? lo : a == "--hi" ? hi : window) = v;
    } else {
      bad = true;
    }
  }
  if (bad || !(step > 0) || lo < 0 || hi > 1 || lo > hi) {
    std::fprintf(stderr, "usage: %s [--step S>0] [--lo L>=0] [--hi H<=1] [--window W] [--scan]\n", argv[0]);
    return 2;
  }
  std::printf("%-6s %-7s %7s | %8s %9s %7s | %8s %9s %7s %9s\n", "preset", "grid", "paper", "cur_p", "cur_mean",
              "cur_err", "best_p", "best_mean", "err", "min..max");
  bool all_ok = true;
  for (const antsar::Preset& preset : antsar::presets()) {
    if (preset.paper_complexity <= 0) continue;
    const double cur = mean_complexity(preset, preset.p);
    // The mean over 10 layouts is noisy in p, so among the p whose own mean
    // is within 10% the pick minimises |own mean - paper| + |trend - paper|,
    // the trend being the average of the means over p +- window: a p on the
    // trend, not on a noise spike. If no p is within 10%, the closest one.
    const int n = static_cast<int>(std::floor((hi - lo) / step + 1e-9));
    std::vector<double> ps, means;
    for (int k = 0; k <= n; ++k) {
      const double p = std::min(hi, lo + k * step);
      ps.push_back(p);
      means.push_back(mean_complexity(preset, p));
      if (scan) std::printf("  %s p=%.3f mean=%.1f\n", preset.name, p, means.back());
    }
    const int w = std::max(1, static_cast<int>(std::lround(window / step)));
    double best_p = lo, best_mean = 0, best_score = INFINITY;
    bool best_ok = false;
    for (size_t k = 0; k < ps.size(); ++k) {
      double sum = 0;
      int cnt = 0;
      for (int j = -w; j <= w; ++j) {
        const long i = static_cast<long>(k) + j;
        if (i < 0 || i >= static_cast<long>(ps.size())) continue;
        sum += means[static_cast<size_t>(i)];
        ++cnt;
      }
      const double err = std::fabs(means[k] - preset.paper_complexity) / preset.paper_complexity;
      const bool ok = err <= 0.10;
      const double score = ok ? std::fabs(sum / cnt - preset.paper_complexity) + std::fabs(means[k] - preset.paper_complexity) : err;
      if ((ok && !best_ok) || (ok == best_ok && score < best_score)) {
        best_ok = ok;
        best_score = score;
        best_p = ps[k];
        best_mean = means[k];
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
