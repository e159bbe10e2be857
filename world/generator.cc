#include "world/generator.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "world/rng.h"

namespace antsar {

namespace {

Cell room_cell(int rx, int ry) { return {2 * rx + 1, 2 * ry + 1}; }

}  // namespace

Grid generate_maze(const GeneratorParams& params) {
  const int w = params.width, h = params.height;
  if (w < Grid::kMinSide || h < Grid::kMinSide || w > Grid::kMaxSide || h > Grid::kMaxSide ||
      w % 2 == 0 || h % 2 == 0) {
    throw std::invalid_argument("generate_maze: width and height must be odd and in 5..4097");
  }
  if (!(params.p >= 0.0 && params.p <= 1.0)) throw std::invalid_argument("generate_maze: p must be in [0, 1]");
  if (!(params.braid >= 0.0 && params.braid <= 1.0)) {
    throw std::invalid_argument("generate_maze: braid must be in [0, 1]");
  }
  Grid grid(w, h);
  const int rw = (w - 1) / 2, rh = (h - 1) / 2;
  Rng rng(params.seed);

  std::vector<uint8_t> visited(static_cast<size_t>(rw) * rh, 0);
  auto rid = [rw](int rx, int ry) { return ry * rw + rx; };
  std::vector<int32_t> active;
  active.reserve(visited.size());

  const int start = static_cast<int>(rng.below(visited.size()));
  visited[static_cast<size_t>(start)] = 1;
  grid.set_open(room_cell(start % rw, start / rw), true);
  active.push_back(start);

  int cand[4];
  while (!active.empty()) {
    size_t pick;
    if (rng.uniform() < params.p) {
      pick = active.size() - 1;
    } else {
      pick = static_cast<size_t>(rng.below(active.size()));
    }
    const int r = active[pick];
    const int rx = r % rw, ry = r / rw;
    int n = 0;
    for (Dir d : kSteps) {
      const Cell nr = step(Cell{rx, ry}, d);
      if (nr.x < 0 || nr.y < 0 || nr.x >= rw || nr.y >= rh) continue;
      if (visited[static_cast<size_t>(rid(nr.x, nr.y))]) continue;
      cand[n++] = rid(nr.x, nr.y);
    }
    if (n == 0) {
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(pick));
      continue;
    }
    const int nr = cand[rng.below(static_cast<uint64_t>(n))];
    const int nx = nr % rw, ny = nr / rw;
    visited[static_cast<size_t>(nr)] = 1;
    grid.set_open({rx + nx + 1, ry + ny + 1}, true);  // the wall between the two rooms
    grid.set_open(room_cell(nx, ny), true);
    active.push_back(nr);
  }

  if (params.braid > 0.0) {
    auto degree = [&](int rx, int ry) {
      const Cell c = room_cell(rx, ry);
      int k = 0;
      for (Dir d : kSteps) k += grid.open(step(c, d));
      return k;
    };
    std::vector<int32_t> dead;
    for (int ry = 0; ry < rh; ++ry) {
      for (int rx = 0; rx < rw; ++rx) {
        if (degree(rx, ry) == 1) dead.push_back(rid(rx, ry));
      }
    }
    // Fisher-Yates shuffle of the row-major dead-end list.
    for (size_t i = dead.size(); i > 1; --i) {
      const size_t j = static_cast<size_t>(rng.below(i));
      std::swap(dead[i - 1], dead[j]);
    }
    const size_t count = static_cast<size_t>(std::llround(params.braid * static_cast<double>(dead.size())));
    for (size_t i = 0; i < count; ++i) {
      const int rx = dead[i] % rw, ry = dead[i] / rw;
      if (degree(rx, ry) != 1) continue;  // already opened by an earlier braid step
      const Cell c = room_cell(rx, ry);
      Cell walls[4];
      int n = 0;
      for (Dir d : kSteps) {
        const Cell nr = step(Cell{rx, ry}, d);
        if (nr.x < 0 || nr.y < 0 || nr.x >= rw || nr.y >= rh) continue;
        const Cell wc = step(c, d);
        if (!grid.open(wc)) walls[n++] = wc;
      }
      if (n > 0) grid.set_open(walls[rng.below(static_cast<uint64_t>(n))], true);
    }
  }

  grid.set_base({1, 1});
  grid.set_target({w - 2, h - 2});
  return grid;
}

}  // namespace antsar
