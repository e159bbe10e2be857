// The text maze format: one row per line, '#' wall, '.' open, 'S' base,
// 'T' target. Loading rejects, naming line and column, ragged rows, unknown
// characters, a missing or repeated S or T, an open border cell, S and T not
// connected, and grids outside 5x5 .. 4097x4097.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "world/grid.h"

namespace antsar {

// what() is one line: "<source>:<line>:<col>: <reason>" (line/col 1-based;
// col omitted where it does not apply).
class MazeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Grid parse_maze(std::string_view text, const std::string& source_name);
// The largest maze file read: the largest grid's rows with CR LF line ends.
inline constexpr size_t kMaxMazeFileBytes = static_cast<size_t>(Grid::kMaxSide) * (Grid::kMaxSide + 2);
Grid load_maze(const std::string& path);  // throws MazeError (also if unreadable or larger)
std::string format_maze(const Grid& grid);  // '\n' after every row
void save_maze(const Grid& grid, const std::string& path);  // throws std::runtime_error

}  // namespace antsar
