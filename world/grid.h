// The maze: a W x H grid of wall / open cells with a base S and a target T.
// Invariants (checked by validate()): the border is wall, S and T are open
// and connected, 5 <= W,H <= 4097.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "world/cell.h"

namespace antsar {

class Grid {
 public:
  using Cells = Eigen::Array<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  static constexpr int kMinSide = 5;
  static constexpr int kMaxSide = 4097;

  Grid() = default;
  // An all-wall grid; base and target default to (1,1) and (W-2,H-2).
  Grid(int width, int height);

  int width() const { return static_cast<int>(cells_.cols()); }
  int height() const { return static_cast<int>(cells_.rows()); }
  int size() const { return width() * height(); }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width() && c.y < height(); }
  // Outside cells count as wall.
  bool open(Cell c) const { return inside(c) && cells_(c.y, c.x) != 0; }
  bool wall(Cell c) const { return !open(c); }
  void set_open(Cell c, bool is_open) { cells_(c.y, c.x) = is_open ? 1 : 0; }
  int index(Cell c) const { return c.y * width() + c.x; }
  Cell cell(int index) const { return {index % width(), index / width()}; }
  int open_count() const;

  Cell base() const { return base_; }
  Cell target() const { return target_; }
  void set_base(Cell c) { base_ = c; }
  void set_target(Cell c) { target_ = c; }

  const Cells& cells() const { return cells_; }

  // Empty string if the invariants hold, else a one-line reason.
  std::string validate() const;

 private:
  Cells cells_;
  Cell base_{1, 1};
  Cell target_{1, 1};
};

}  // namespace antsar
