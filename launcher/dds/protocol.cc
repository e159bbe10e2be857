#include "launcher/dds/protocol.h"

#include <algorithm>
#include <cmath>

namespace antsar::emu {

std::optional<Senders::Sender> Senders::judge(const dds::Publication& p) {
  if (p.partitions.size() != 1) return std::nullopt;
  const std::optional<int> first = sender_of(p.partitions[0]);
  if (!first) return std::nullopt;
  return Sender{*first, p.participant};
}

bool Senders::claim(const Sender& s) { return owner_.emplace(s.first, s.participant).first->second == s.participant; }

bool Senders::holds(const Sender& s) const {
  const auto it = owner_.find(s.first);
  return it != owner_.end() && it->second == s.participant;
}

void write_orders(dds::CopiedWriter<antsar_Orders>& w, uint64_t run, int64_t tick, const Mission& m, const Orders& o,
                  uint64_t reports_rejected, uint64_t reports_missing, bool with_state) {
  antsar_Orders msg{};
  msg.run = run;
  msg.tick = static_cast<int32_t>(tick);
  msg.phase = static_cast<uint8_t>(m.phase());
  msg.discovered = o.discovered;
  msg.closed = o.closed;
  const auto stop = to_u16(o.stop), hold = to_u16(o.hold), release = to_u16(o.release), resume = to_u16(o.resume);
  dds::borrow(msg.stop, stop);
  dds::borrow(msg.hold, hold);
  dds::borrow(msg.release, release);
  dds::borrow(msg.resume, resume);
  std::vector<uint8_t> states;
  for (AgentState s : m.states()) states.push_back(static_cast<uint8_t>(s));
  dds::borrow(msg.states, states);
  msg.target_agent = m.target_agent();
  msg.discovery_tick = static_cast<int32_t>(m.discovery_tick());
  msg.closed_tick = static_cast<int32_t>(m.closed_tick());
  msg.stopped = m.stopped_count();
  const auto route = to_u16(m.closed_route());
  dds::borrow(msg.route, route);
  msg.route_cost = m.closed_route_cost();
  std::vector<std::vector<uint16_t>> repair_routes;  // borrowed by `repairs`: reserved, never moved
  repair_routes.reserve(m.repairs().size());
  std::vector<antsar_RouteRepair> repairs;
  for (const RouteRepair& r : m.repairs()) {
    antsar_RouteRepair x{};
    x.agent = static_cast<uint16_t>(r.agent);
    x.broke = static_cast<int32_t>(r.broke);
    x.repaired = static_cast<int32_t>(r.repaired);
    dds::borrow(x.route, repair_routes.emplace_back(to_u16(r.route)));
    repairs.push_back(x);
  }
  dds::borrow(msg.repairs, repairs);
  msg.end = static_cast<uint8_t>(m.end_reason());
  msg.reports_rejected = reports_rejected;
  msg.reports_missing = reports_missing;
  msg.has_point = o.relay_point.has_value();
  if (o.relay_point) {
    msg.point_x = static_cast<int16_t>(o.relay_point->x);
    msg.point_y = static_cast<int16_t>(o.relay_point->y);
  }
  const std::vector<uint8_t> state = with_state ? m.checkpoint() : std::vector<uint8_t>{};
  dds::borrow(msg.mission_state, state);
  w.write(msg);
}

OrdersMsg orders_from_idl(const antsar_Orders& m) {
  OrdersMsg o;
  o.tick = m.tick;
  o.phase = static_cast<Phase>(m.phase);
  o.orders.discovered = m.discovered;
  o.orders.closed = m.closed;
  auto ints = [](const auto& seq) {
    std::vector<int> v;
    for (auto x : dds::view(seq)) v.push_back(x);
    return v;
  };
  o.orders.stop = ints(m.stop);
  o.orders.hold = ints(m.hold);
  o.orders.release = ints(m.release);
  o.orders.resume = ints(m.resume);
  for (auto s : dds::view(m.states)) o.states.push_back(static_cast<AgentState>(s));
  o.target_agent = m.target_agent;
  o.discovery_tick = m.discovery_tick;
  o.closed_tick = m.closed_tick;
  o.stopped = m.stopped;
  o.route = ints(m.route);
  o.route_cost = m.route_cost;
  o.end = static_cast<MissionEnd>(m.end);  // valid_orders(): a MissionEnd
  if (m.has_point) o.orders.relay_point = Cell{m.point_x, m.point_y};
  o.reports_rejected = m.reports_rejected;
  o.reports_missing = m.reports_missing;
  for (const auto& r : dds::view(m.repairs)) o.repairs.push_back({r.agent, r.broke, r.repaired, ints(r.route)});
  o.mission_state = dds::to_vector(m.mission_state);
  return o;
}

bool valid_world_tick(const antsar_WorldTick& t, int first, int count, int agents, int width, int height) {
  if (t.agents._length != static_cast<uint32_t>(count) || first < 0 || first + count > agents) return false;
  const auto ids_ok = [agents](const auto& seq) {
    for (uint16_t id : dds::view(seq))
      if (id >= agents) return false;
    return true;
  };
  auto k = static_cast<uint32_t>(first);
  for (const auto& a : dds::view(t.agents)) {
    if (a.id != k++ || a.x < 0 || a.y < 0 || a.x >= width || a.y >= height || a.done > 4 || a.open_mask > 15)
      return false;
    if (!ids_ok(a.neighbours) || !ids_ok(a.newcomers)) return false;
  }
  return true;
}

bool valid_rejoin(const antsar_Rejoin& r, uint64_t run, int first, int count, int width, int height) {
  const auto on_grid = [&](int x, int y) { return x >= 0 && y >= 0 && x < width && y < height; };
  return r.run == run && r.id >= first && r.id < first + count && r.tick >= 1 && on_grid(r.x, r.y) &&
         std::isfinite(r.energy) && r.energy >= 0 && (!r.has_point || on_grid(r.point_x, r.point_y));
}

bool valid_orders(const antsar_Orders& m, uint64_t run, int agents, int width, int height) {
  if (m.run != run || m.states._length != static_cast<uint32_t>(agents) || m.phase > static_cast<uint8_t>(Phase::Repair) ||
      m.end > static_cast<uint8_t>(MissionEnd::MaxTicksBeforeReturn))
    return false;
  for (uint8_t st : dds::view(m.states))
    if (st > static_cast<uint8_t>(AgentState::Home)) return false;
  const auto ids_ok = [agents](const auto& seq) {
    for (uint16_t id : dds::view(seq))
      if (id >= agents) return false;
    return true;
  };
  if (!ids_ok(m.stop) || !ids_ok(m.hold) || !ids_ok(m.release) || !ids_ok(m.resume) || !ids_ok(m.route)) return false;
  for (const auto& r : dds::view(m.repairs))
    if (r.agent >= agents || r.broke < 0 || r.repaired < -1 || !ids_ok(r.route)) return false;
  if (m.target_agent < -1 || m.target_agent >= agents || m.mission_state._length > max_mission_state(agents)) return false;
  return !m.has_point || (m.point_x >= 0 && m.point_y >= 0 && m.point_x < width && m.point_y < height);
}

bool valid_pheromone(const antsar_Pheromone& m, int64_t tick, int agents, uint32_t cells) {
  const bool shape = (m.kind == dds::kPheromoneDeposit && m.receiver == dds::kBroadcast && m.entries._length == 1) ||
                     (m.kind == dds::kPheromoneCatchUp && m.receiver < agents && m.entries._length <= cells);
  if (m.tick != tick || m.sender >= agents || !shape) return false;
  for (const auto& e : dds::view(m.entries))
    if (!valid_entry(PheromoneEntry{e.cell, e.value}, cells)) return false;
  return true;
}

bool home_reports_due(const antsar_WorldTick& t) {
  if (t.phase == static_cast<uint8_t>(Phase::Relay) || t.phase == static_cast<uint8_t>(Phase::Repair)) return true;
  if (t.phase != static_cast<uint8_t>(Phase::Search)) return false;
  for (const auto& a : dds::view(t.agents))
    if (a.alive && a.sharing && a.on_target) return true;
  return false;
}

bool ReportTable::take(const antsar_HomeReports& m, uint64_t run, int64_t tick, int width, int height) {
  const int n = static_cast<int>(home_.size());
  const int64_t cells = static_cast<int64_t>(width) * height;
  if (m.run != run || m.first >= n || m.first % per_ != 0 || m.agents._length > static_cast<uint32_t>(per_))
    return false;
  for (const auto& r : dds::view(m.agents)) {
    const bool point_ok = !r.has_point || (r.point_x >= 0 && r.point_y >= 0 && r.point_x < width &&
                                           r.point_y < height && r.point_distance >= 0 && r.point_distance < cells);
    if (r.id < m.first || r.id >= std::min(n, m.first + per_) || r.home_distance < -1 || r.home_distance >= cells ||
        !point_ok)
      return false;
  }
  if (m.tick > tick) return true;  // valid, but for a tick the relay has not reached (free-run)
  for (const auto& r : dds::view(m.agents)) {
    if (tick_[r.id] > m.tick) continue;
    home_[r.id] = r.home_distance < 0 ? kUnreachable : r.home_distance;
    point_[r.id] = r.has_point ? std::optional<Point>(Point{Cell{r.point_x, r.point_y}, r.point_distance})
                               : std::nullopt;
    tick_[r.id] = m.tick;
  }
  return true;
}

std::vector<uint16_t> to_u16(const std::vector<int>& v) { return {v.begin(), v.end()}; }

}  // namespace antsar::emu
