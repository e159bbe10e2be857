#include "world/grid.h"

#include <vector>

#include "world/complexity.h"

namespace antsar {

Grid::Grid(int width, int height)
    : cells_(Cells::Zero(height, width)), base_{1, 1}, target_{width - 2, height - 2} {}

int Grid::open_count() const {
  int n = 0;
  for (Eigen::Index i = 0; i < cells_.size(); ++i) n += cells_.data()[i] != 0;
  return n;
}

std::string Grid::validate() const {
  const int w = width(), h = height();
  if (w < kMinSide || h < kMinSide || w > kMaxSide || h > kMaxSide) {
    return "grid is " + std::to_string(w) + "x" + std::to_string(h) + ", outside 5x5 .. 4097x4097";
  }
  for (int x = 0; x < w; ++x) {
    if (open({x, 0}) || open({x, h - 1})) return "open cell on the border";
  }
  for (int y = 0; y < h; ++y) {
    if (open({0, y}) || open({w - 1, y})) return "open cell on the border";
  }
  if (!open(base_)) return "base S is not an open cell";
  if (!open(target_)) return "target T is not an open cell";
  if (base_ == target_) return "base S and target T are the same cell";
  if (shortest_path(*this, base_, target_).empty()) return "target T is not reachable from base S";
  return {};
}

}  // namespace antsar
