#include "world/link_table.h"

#include <algorithm>
#include <cmath>

namespace antsar {

// link_cost is symmetric (the same distance, the same supercover both
// ways), so each pair is judged once, from its lower index, and entered in
// both rows: row-major generation leaves every row sorted, the links from
// lower cells first, then the cell itself, then the higher ones.
LinkTable::LinkTable(const Grid& grid, const RadioParams& params) : grid_(&grid), params_(params) {
  const int w = grid.width(), h = grid.height();
  // A link needs d <= R (penetrable: d_eff >= max(d, d0) >= d), so every
  // partner lies in the box of radius ceil(R / cell_size) around the cell.
  int r = 0;
  if (params.cell_size > 0 && params.range > 0) {
    const double rr = std::ceil(params.range / params.cell_size);
    r = rr > Grid::kMaxSide ? Grid::kMaxSide : static_cast<int>(rr);
  }
  struct Pair {
    int32_t a, b;
    double cost;
  };
  std::vector<Pair> pairs;  // a <= b, in the order rows are filled
  std::vector<uint32_t> degree(static_cast<size_t>(grid.size()), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Cell a{x, y};
      if (!grid.open(a)) continue;
      const int ia = grid.index(a);
      const int x0 = std::max(0, x - r), x1 = std::min(w - 1, x + r);
      for (int by = y; by <= std::min(h - 1, y + r); ++by) {
        for (int bx = by == y ? x : x0; bx <= x1; ++bx) {  // index(b) >= index(a)
          const Cell b{bx, by};
          if (!grid.open(b)) continue;
          if (auto c = link_cost(grid, params, a, b)) {
            const int ib = grid.index(b);
            pairs.push_back({ia, ib, *c});
            ++degree[ia];
            if (ib != ia) ++degree[ib];
          }
        }
      }
    }
  }
  offsets_.assign(static_cast<size_t>(grid.size()) + 1, 0);
  for (int c = 0; c < grid.size(); ++c) offsets_[c + 1] = offsets_[c] + degree[c];
  links_.resize(offsets_.back());
  std::vector<uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const Pair& p : pairs) {
    links_[fill[p.a]++] = {p.b, p.cost};
    if (p.b != p.a) links_[fill[p.b]++] = {p.a, p.cost};
  }
}

LinkTable LinkTable::without(const std::function<bool(int a, int b)>& cut) const {
  LinkTable t;
  t.grid_ = grid_;
  t.params_ = params_;
  t.offsets_.assign(offsets_.size(), 0);
  const int cells = static_cast<int>(offsets_.size()) - 1;
  for (int c = 0; c < cells; ++c) {
    for (const Link& l : links(c))
      if (l.cell == c || !cut(std::min(c, l.cell), std::max(c, l.cell))) t.links_.push_back(l);
    t.offsets_[c + 1] = static_cast<uint32_t>(t.links_.size());
  }
  return t;
}

double LinkTable::cost(int a, int b) const {
  const auto l = links(a);
  auto it = std::lower_bound(l.begin(), l.end(), b, [](const Link& k, int v) { return k.cell < v; });
  if (it == l.end() || it->cell != b) return -1.0;
  return it->cost;
}

}  // namespace antsar
