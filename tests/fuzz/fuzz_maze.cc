// libFuzzer target: the text maze loader (world/maze_io.h).
// Any input either parses or throws MazeError (one located line); a maze
// that parses prints back to text that parses to the same maze.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "world/maze_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  antsar::Grid g;
  try {
    g = antsar::parse_maze(text, "fuzz.maze");
  } catch (const antsar::MazeError&) {
    return 0;
  }
  const std::string once = antsar::format_maze(g);
  if (antsar::format_maze(antsar::parse_maze(once, "again.maze")) != once) std::abort();
  return 0;
}
