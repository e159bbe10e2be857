// Pictures of a maze and of a run's end (like the paper's Fig. 16): walls,
// a heat map of visited cells, agents, base, victim and the relay route.
#pragma once

#include <string>

#include "launcher/sim/result.h"
#include "world/grid.h"

namespace antsar {

std::string maze_svg(const Grid& grid);
std::string run_svg(const Grid& grid, const RunResult& result);

}  // namespace antsar
