#include "world/maze_io.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

#include "world/complexity.h"
#include "world/text_file.h"

namespace antsar {

namespace {

[[noreturn]] void fail(const std::string& src, int line, int col, const std::string& reason) {
  std::string msg = src;
  if (line > 0) {
    msg += ":" + std::to_string(line);
    if (col > 0) msg += ":" + std::to_string(col);
  }
  msg += ": " + reason;
  throw MazeError(msg);
}

}  // namespace

Grid parse_maze(std::string_view text, const std::string& src) {
  // Split into lines; a single trailing newline does not start a new row, and
  // a '\r' before each '\n' (CRLF) is dropped.
  std::vector<std::string_view> lines;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  if (lines.empty()) fail(src, 0, 0, "empty maze");
  if (lines.size() > static_cast<size_t>(Grid::kMaxSide)) {
    fail(src, Grid::kMaxSide + 1, 0, "more than " + std::to_string(Grid::kMaxSide) + " rows");
  }
  const int w = static_cast<int>(std::min(lines[0].size(), static_cast<size_t>(Grid::kMaxSide) + 1));
  if (w > Grid::kMaxSide) fail(src, 1, Grid::kMaxSide + 1, "more than " + std::to_string(Grid::kMaxSide) + " columns");
  const int h = static_cast<int>(lines.size());

  Grid grid;
  bool have_s = false, have_t = false;
  Cell s{}, t{};
  Grid::Cells cells(h, std::max(w, 0));
  for (int y = 0; y < h; ++y) {
    const std::string_view line = lines[static_cast<size_t>(y)];
    const int len = static_cast<int>(line.size());
    if (len != w) {
      fail(src, y + 1, std::min(len, w) + 1,
           "ragged row: " + std::to_string(len) + " columns, expected " + std::to_string(w));
    }
    for (int x = 0; x < w; ++x) {
      const char ch = line[static_cast<size_t>(x)];
      uint8_t v = 1;
      switch (ch) {
        case '#': v = 0; break;
        case '.': break;
        case 'S':
          if (have_s) fail(src, y + 1, x + 1, "repeated base 'S' (first at " + std::to_string(s.y + 1) + ":" + std::to_string(s.x + 1) + ")");
          have_s = true;
          s = {x, y};
          break;
        case 'T':
          if (have_t) fail(src, y + 1, x + 1, "repeated target 'T' (first at " + std::to_string(t.y + 1) + ":" + std::to_string(t.x + 1) + ")");
          have_t = true;
          t = {x, y};
          break;
        default: {
          const unsigned char uc = static_cast<unsigned char>(ch);
          std::string shown;
          if (uc >= 0x20 && uc < 0x7f) {
            shown = std::string("'") + ch + "'";
          } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "0x%02x", uc);
            shown = buf;
          }
          fail(src, y + 1, x + 1, "unknown character " + shown + " (expected '#', '.', 'S' or 'T')");
        }
      }
      cells(y, x) = v;
    }
  }
  if (w < Grid::kMinSide || h < Grid::kMinSide) {
    fail(src, 0, 0, "maze is " + std::to_string(w) + "x" + std::to_string(h) + ", smaller than 5x5");
  }
  if (!have_s) fail(src, 0, 0, "missing base 'S'");
  if (!have_t) fail(src, 0, 0, "missing target 'T'");
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
      if (border && cells(y, x) != 0) fail(src, y + 1, x + 1, "open cell on the border");
    }
  }
  grid = Grid(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) grid.set_open({x, y}, cells(y, x) != 0);
  }
  grid.set_base(s);
  grid.set_target(t);
  if (shortest_path(grid, s, t).empty()) {
    fail(src, t.y + 1, t.x + 1,
         "target 'T' is not connected to base 'S' at " + std::to_string(s.y + 1) + ":" + std::to_string(s.x + 1));
  }
  return grid;
}

Grid load_maze(const std::string& path) {
  const TextFile f = read_text_file(path, kMaxMazeFileBytes);
  if (!f.error.empty()) throw MazeError(f.error);
  return parse_maze(f.text, path);
}

std::string format_maze(const Grid& grid) {
  std::string out;
  out.reserve(static_cast<size_t>(grid.width() + 1) * static_cast<size_t>(grid.height()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Cell c{x, y};
      if (c == grid.base()) {
        out += 'S';
      } else if (c == grid.target()) {
        out += 'T';
      } else {
        out += grid.open(c) ? '.' : '#';
      }
    }
    out += '\n';
  }
  return out;
}

void save_maze(const Grid& grid, const std::string& path) {
  write_text_file(path, format_maze(grid));
}

}  // namespace antsar
