#include "world/cell.h"

namespace antsar {

const char* dir_name(Dir d) {
  switch (d) {
    case Dir::Stay: return "stay";
    case Dir::East: return "east";
    case Dir::West: return "west";
    case Dir::North: return "north";
    case Dir::South: return "south";
  }
  return "?";
}

}  // namespace antsar
