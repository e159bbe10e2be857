// libFuzzer target: the checks every emulation process makes on the DDS
// samples it takes (launcher/dds/protocol.h). The input is decoded
// into one sample of a kind it picks (a pheromone message, a world tick,
// the agents' home reports, the relay's orders) for a team and grid it
// also picks; the sample's sequences point into the input's own storage,
// as a received sample's do. What a check accepts is then used as the
// processes use it, indexing per-agent and per-cell arrays of exactly the
// sizes they have, so AddressSanitizer catches any sample that passes a
// check and still reaches outside them.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "launcher/dds/protocol.h"

namespace {

using namespace antsar;

std::vector<uint16_t> ids(FuzzedDataProvider& in, int agents) {
  std::vector<uint16_t> v(in.ConsumeIntegralInRange<size_t>(0, 8));
  // Mostly ids of the team, sometimes anything.
  for (auto& id : v) id = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint16_t>(0, agents) : in.ConsumeIntegral<uint16_t>();
  return v;
}

void pheromone(FuzzedDataProvider& in, int agents, int cells) {
  antsar_Pheromone m{};
  m.sender = in.ConsumeIntegralInRange<uint16_t>(0, agents);
  m.receiver = in.ConsumeBool() ? dds::kBroadcast : in.ConsumeIntegral<uint16_t>();
  m.kind = in.ConsumeIntegralInRange<uint8_t>(0, 2);
  m.tick = in.ConsumeIntegralInRange<int32_t>(0, 2);
  // The delivery's two arrays, of their own lengths (the check must refuse
  // unequal ones), and the message's range of them, mostly within.
  antsar_Delivery d{};
  std::vector<uint32_t> c(in.ConsumeIntegralInRange<size_t>(0, 16));
  for (auto& x : c) x = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint32_t>(0, cells) : in.ConsumeIntegral<uint32_t>();
  std::vector<float> v(in.ConsumeBool() ? c.size() : in.ConsumeIntegralInRange<size_t>(0, 16));
  for (auto& x : v) x = in.ConsumeFloatingPoint<float>();
  dds::borrow(d.cells, c);
  dds::borrow(d.values, v);
  const bool within = in.ConsumeBool();
  m.first = within ? in.ConsumeIntegralInRange<uint32_t>(0, static_cast<uint32_t>(c.size())) : in.ConsumeIntegral<uint32_t>();
  m.count = within ? in.ConsumeIntegralInRange<uint32_t>(0, static_cast<uint32_t>(c.size()) - std::min<uint32_t>(m.first, static_cast<uint32_t>(c.size())))
                   : in.ConsumeIntegral<uint32_t>();
  const bool valid = emu::valid_pheromone(d, m, 1, agents, static_cast<uint32_t>(cells));
  // The whole-array check stands for the message's own entry check.
  if (emu::valid_entries(d, static_cast<uint32_t>(cells)) &&
      emu::valid_pheromone_shape(d, m, 1, agents, static_cast<uint32_t>(cells)) != valid)
    std::abort();
  if (!valid) return;
  std::vector<float> map(cells, 0.0f);
  std::vector<int> heard(agents, 0);
  ++heard.at(m.sender);
  if (m.kind == dds::kPheromoneCatchUp) ++heard.at(m.receiver);
  for (const PheromoneEntry& x : emu::entries_of(d, m)) {  // ASan: a range off the arrays
    if (!(x.value >= 0.0f) || std::isinf(x.value)) std::abort();
    map[x.cell] = std::max(map[x.cell], x.value);  // ASan: a cell off the grid
  }
}

void world_tick(FuzzedDataProvider& in, int agents, int width, int height) {
  const int count = in.ConsumeIntegralInRange(1, agents);
  const int first = in.ConsumeIntegralInRange(0, agents);
  antsar_WorldTick t{};
  t.run = 1;
  t.tick = 1;
  t.phase = in.ConsumeIntegralInRange<uint8_t>(0, 4);
  std::vector<antsar_AgentTick> a(in.ConsumeIntegralInRange<size_t>(0, count + 1));
  std::vector<std::vector<uint16_t>> lists;
  lists.reserve(2 * a.size());
  for (size_t k = 0; k < a.size(); ++k) {
    antsar_AgentTick& x = a[k];
    x.id = in.ConsumeBool() ? static_cast<uint16_t>(first + k) : in.ConsumeIntegral<uint16_t>();
    x.x = in.ConsumeIntegralInRange<int16_t>(-1, static_cast<int16_t>(width));
    x.y = in.ConsumeIntegralInRange<int16_t>(-1, static_cast<int16_t>(height));
    x.done = in.ConsumeIntegralInRange<uint8_t>(0, 5);
    x.open_mask = in.ConsumeIntegralInRange<uint8_t>(0, 16);
    x.alive = in.ConsumeBool();
    x.sharing = in.ConsumeBool();
    x.on_target = in.ConsumeBool();
    dds::borrow(x.neighbours, lists.emplace_back(ids(in, agents)));
    dds::borrow(x.newcomers, lists.emplace_back(ids(in, agents)));
  }
  dds::borrow(t.agents, a);
  (void)emu::home_reports_due(t);
  if (!emu::valid_world_tick(t, first, count, agents, width, height)) return;
  std::vector<int> cell(static_cast<size_t>(width) * height, 0), seen(agents, 0);
  static const int kMoves[5] = {0, 1, 2, 3, 4};
  for (const auto& x : dds::view(t.agents)) {
    ++seen.at(x.id);
    ++cell[static_cast<size_t>(x.y) * width + x.x];  // ASan: off the grid
    if (kMoves[x.done] != x.done || x.open_mask > 15) std::abort();
    for (uint16_t n : dds::view(x.neighbours)) ++seen.at(n);
    for (uint16_t n : dds::view(x.newcomers)) ++seen.at(n);
  }
}

void home_reports(FuzzedDataProvider& in, int agents, int width, int height) {
  const int per = in.ConsumeIntegralInRange(1, agents);
  antsar_HomeReports m{};
  m.run = in.ConsumeIntegralInRange<uint64_t>(0, 1);
  m.tick = in.ConsumeIntegralInRange<int32_t>(-1, 3);
  m.first = in.ConsumeIntegralInRange<uint16_t>(0, agents);
  std::vector<antsar_HomeReport> r(in.ConsumeIntegralInRange<size_t>(0, per + 1));
  for (auto& x : r) {
    x.id = in.ConsumeIntegralInRange<uint16_t>(0, agents);
    x.home_distance = in.ConsumeIntegral<int32_t>();
    x.has_point = in.ConsumeBool();
    x.point_x = in.ConsumeIntegralInRange<int16_t>(-1, static_cast<int16_t>(width));
    x.point_y = in.ConsumeIntegralInRange<int16_t>(-1, static_cast<int16_t>(height));
    x.point_distance = in.ConsumeIntegral<int32_t>();
  }
  dds::borrow(m.agents, r);
  emu::ReportTable table(agents, per);
  if (!table.take(m, 1, 2, width, height)) return;
  const int64_t cells = static_cast<int64_t>(width) * height;
  for (int a = 0; a < agents; ++a) {
    const int d = table.home_distance(a);
    if (d != kUnreachable && (d < 0 || d >= cells)) std::abort();
    if (const auto p = table.relay_point(a)) {
      if (p->cell.x < 0 || p->cell.y < 0 || p->cell.x >= width || p->cell.y >= height) std::abort();
    }
  }
}

void orders(FuzzedDataProvider& in, int agents, int width, int height) {
  antsar_Orders m{};
  m.run = in.ConsumeIntegralInRange<uint64_t>(0, 1);
  m.tick = 1;
  m.phase = in.ConsumeIntegralInRange<uint8_t>(0, 5);
  m.discovered = in.ConsumeBool();
  m.closed = in.ConsumeBool();
  std::vector<uint16_t> stop = ids(in, agents), hold = ids(in, agents), release = ids(in, agents),
                        resume = ids(in, agents), route = ids(in, agents);
  std::vector<uint8_t> states(in.ConsumeBool() ? agents : in.ConsumeIntegralInRange(0, agents + 1));
  for (auto& s : states) s = in.ConsumeIntegralInRange<uint8_t>(0, 5);
  dds::borrow(m.stop, stop);
  dds::borrow(m.hold, hold);
  dds::borrow(m.release, release);
  dds::borrow(m.resume, resume);
  dds::borrow(m.route, route);
  dds::borrow(m.states, states);
  m.target_agent = in.ConsumeIntegralInRange<int32_t>(-2, agents);
  m.has_point = in.ConsumeBool();
  m.point_x = in.ConsumeIntegralInRange<int16_t>(-1, static_cast<int16_t>(width));
  m.point_y = in.ConsumeIntegralInRange<int16_t>(-1, static_cast<int16_t>(height));
  m.end = in.ConsumeIntegralInRange<uint8_t>(0, 10);
  std::vector<std::vector<uint16_t>> repair_routes(in.ConsumeIntegralInRange(0, 3));
  std::vector<antsar_RouteRepair> repairs(repair_routes.size());
  for (size_t k = 0; k < repairs.size(); ++k) {
    repairs[k].agent = in.ConsumeIntegralInRange<uint16_t>(0, static_cast<uint16_t>(agents));
    repairs[k].broke = in.ConsumeIntegralInRange<int32_t>(-1, 100);
    repairs[k].repaired = in.ConsumeIntegralInRange<int32_t>(-2, 100);
    repair_routes[k] = ids(in, agents);
    dds::borrow(repairs[k].route, repair_routes[k]);
  }
  dds::borrow(m.repairs, repairs);
  if (!emu::valid_orders(m, 1, agents, width, height)) return;
  const emu::OrdersMsg o = emu::orders_from_idl(m);
  std::vector<int> per_agent(agents, 0);
  std::vector<int> cell(static_cast<size_t>(width) * height, 0);
  for (const auto* v : {&o.orders.stop, &o.orders.hold, &o.orders.release, &o.orders.resume, &o.route})
    for (int id : *v) ++per_agent[id];  // ASan: an id outside the team
  if (o.target_agent >= 0) ++per_agent[o.target_agent];
  for (const RouteRepair& r : o.repairs) {
    ++per_agent[r.agent];
    for (int id : r.route) ++per_agent[id];
    if (r.broke < 0 || r.repaired < -1) std::abort();
  }
  if (o.orders.relay_point) ++cell[static_cast<size_t>(o.orders.relay_point->y) * width + o.orders.relay_point->x];
  if (o.states.size() != static_cast<size_t>(agents) || o.phase > Phase::Repair) std::abort();
  for (AgentState s : o.states)
    if (s > AgentState::Home) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const int agents = in.ConsumeIntegralInRange(1, 40);
  const int width = in.ConsumeIntegralInRange(1, 30), height = in.ConsumeIntegralInRange(1, 30);
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0: pheromone(in, agents, width * height); break;
    case 1: world_tick(in, agents, width, height); break;
    case 2: home_reports(in, agents, width, height); break;
    default: orders(in, agents, width, height); break;
  }
  return 0;
}
