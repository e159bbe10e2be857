// A grid cell coordinate. x grows to the right, y grows down, (0,0) is the
// top-left corner. Cells are small value types: compare, hash, index.
#pragma once

#include <cstdint>
#include <functional>

namespace antsar {

struct Cell {
  int32_t x = 0;
  int32_t y = 0;
  friend constexpr bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
  friend constexpr bool operator!=(Cell a, Cell b) { return !(a == b); }
};

// The four moves plus "stay", in the fixed order used everywhere a
// deterministic iteration over moves is needed.
enum class Dir : uint8_t { Stay = 0, East = 1, West = 2, North = 3, South = 4 };

inline constexpr Dir kSteps[4] = {Dir::East, Dir::West, Dir::North, Dir::South};

constexpr Cell step(Cell c, Dir d) {
  // By table, not by branch: moves are random. Values beyond South stay.
  constexpr int8_t dx[8] = {0, 1, -1, 0, 0, 0, 0, 0};
  constexpr int8_t dy[8] = {0, 0, 0, -1, 1, 0, 0, 0};
  const int k = static_cast<int>(d) & 7;
  return {c.x + dx[k], c.y + dy[k]};
}

// The direction that turns a into b when they are 4-neighbours; Stay if equal
// or not adjacent.
constexpr Dir dir_between(Cell a, Cell b) {
  if (b.x == a.x + 1 && b.y == a.y) return Dir::East;
  if (b.x == a.x - 1 && b.y == a.y) return Dir::West;
  if (b.y == a.y - 1 && b.x == a.x) return Dir::North;
  if (b.y == a.y + 1 && b.x == a.x) return Dir::South;
  return Dir::Stay;
}

constexpr Dir opposite(Dir d) {
  switch (d) {
    case Dir::East: return Dir::West;
    case Dir::West: return Dir::East;
    case Dir::North: return Dir::South;
    case Dir::South: return Dir::North;
    case Dir::Stay: break;
  }
  return Dir::Stay;
}

const char* dir_name(Dir d);

// The cell's Morton (Z-order) code: the bits of x and y interleaved, so
// cells close in the maze are mostly close in this order. x, y in 0..65535.
constexpr uint32_t morton_code(Cell c) {
  auto spread = [](uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(static_cast<uint32_t>(c.x)) | (spread(static_cast<uint32_t>(c.y)) << 1);
}

}  // namespace antsar
