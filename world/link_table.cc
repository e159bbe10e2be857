#include "world/link_table.h"

#include <algorithm>
#include <cmath>

namespace antsar {

LinkTable::LinkTable(const Grid& grid, const RadioParams& params) : grid_(&grid), params_(params) {
  const int w = grid.width(), h = grid.height();
  offsets_.assign(static_cast<size_t>(grid.size()) + 1, 0);
  // A link needs d <= R (penetrable: d_eff >= max(d, d0) >= d), so every
  // partner lies in the box of radius ceil(R / cell_size) around the cell.
  int r = 0;
  if (params.cell_size > 0 && params.range > 0) {
    const double rr = std::ceil(params.range / params.cell_size);
    r = rr > Grid::kMaxSide ? Grid::kMaxSide : static_cast<int>(rr);
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Cell a{x, y};
      const int ia = grid.index(a);
      if (grid.open(a)) {
        const int y0 = std::max(0, y - r), y1 = std::min(h - 1, y + r);
        const int x0 = std::max(0, x - r), x1 = std::min(w - 1, x + r);
        for (int by = y0; by <= y1; ++by) {  // row-major: sorted by index
          for (int bx = x0; bx <= x1; ++bx) {
            const Cell b{bx, by};
            if (!grid.open(b)) continue;
            if (auto c = link_cost(grid, params, a, b)) {
              links_.push_back({grid.index(b), *c});
            }
          }
        }
      }
      offsets_[static_cast<size_t>(ia) + 1] = static_cast<uint32_t>(links_.size());
    }
  }
}

double LinkTable::cost(int a, int b) const {
  const auto l = links(a);
  auto it = std::lower_bound(l.begin(), l.end(), b, [](const Link& k, int v) { return k.cell < v; });
  if (it == l.end() || it->cell != b) return -1.0;
  return it->cost;
}

}  // namespace antsar
