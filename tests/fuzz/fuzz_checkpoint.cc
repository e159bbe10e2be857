// libFuzzer target: the mission state a restarted relay takes up from
// (RelayCheckpoint.mission_state, Mission::restore in
// launcher/sim/mission.h), the one sample that is parsed (CBOR) rather
// than checked field by field. The input is raw bytes, or a real
// checkpoint with some bytes changed; a state restore() takes must then
// drive the mission for a few ticks under AddressSanitizer without
// reaching outside its arrays. Its own target: a parse that throws costs
// far more than the other sample checks, which would lose their share of
// the budget (493,000 executions in 8 s alone, 44,000 with this beside).
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "launcher/sim/mission.h"
#include "world/grid.h"
#include "world/link_table.h"

namespace {

using namespace antsar;

// What a relay hears from agents that report nothing.
struct NoReports : AgentReports {
  int home_distance(int) const override { return kUnreachable; }
  std::optional<Point> relay_point(int) const override { return std::nullopt; }
};

// A RelayCheckpoint's bytes (Mission::restore): raw bytes, or a real
// checkpoint with some bytes changed. A state restore() takes must then
// drive the mission for a few ticks without reaching outside its arrays.
void mission_state(FuzzedDataProvider& in) {
  const int team = in.ConsumeIntegralInRange(1, 40);
  const int w = in.ConsumeIntegralInRange(1, 30), h = in.ConsumeIntegralInRange(1, 30);
  // A small team on a small grid: each input stays cheap.
  const int agents = std::min(team, 8), width = std::min(w, 6), height = std::min(h, 6);
  // One open grid and its link table per size, made once (a link table
  // judges every pair of cells: the cost of the whole input otherwise).
  struct Maze {
    Grid grid;
    std::optional<LinkTable> links;  // made once the grid has its place (it keeps a reference)
  };
  static std::map<std::pair<int, int>, std::unique_ptr<Maze>> mazes;
  std::unique_ptr<Maze>& maze = mazes[{width, height}];
  if (!maze) {
    Grid grid(width, height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) grid.set_open({x, y}, true);
    grid.set_base({0, 0});
    grid.set_target({width - 1, height - 1});
    maze = std::make_unique<Maze>(Maze{grid, std::nullopt});
    maze->links.emplace(maze->grid, RadioParams{});
  }
  const Grid& grid = maze->grid;
  Mission m(*maze->links, grid.base(), grid.target(), agents);
  std::vector<uint8_t> bytes;
  if (in.ConsumeBool()) {
    bytes = m.checkpoint();
    for (size_t k = in.ConsumeIntegralInRange<size_t>(0, 8); k > 0 && !bytes.empty(); --k)
      bytes[in.ConsumeIntegralInRange<size_t>(0, bytes.size() - 1)] = in.ConsumeIntegral<uint8_t>();
  } else {
    bytes = in.ConsumeBytes<uint8_t>(in.ConsumeIntegralInRange<size_t>(0, 4096));
  }
  if (!m.restore(bytes)) return;
  std::vector<Cell> pos(agents);
  std::vector<bool> alive(agents);
  const NoReports reports;
  for (int64_t tick = 1; tick <= 3; ++tick) {
    for (int a = 0; a < agents; ++a) {
      pos[a] = {in.ConsumeIntegralInRange(0, width - 1), in.ConsumeIntegralInRange(0, height - 1)};
      alive[a] = in.ConsumeBool();
    }
    (void)m.wants_reports(pos, alive);
    (void)m.after_tick(tick, pos, alive, reports);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  mission_state(in);
  return 0;
}
