#include "launcher/dds/protocol.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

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

OrdersMsg orders_msg(int64_t tick, const Mission& m, const Orders& o, uint64_t reports_rejected,
                     uint64_t reports_missing, bool with_state) {
  OrdersMsg r;
  r.tick = tick;
  r.phase = m.phase();
  r.orders = o;
  r.states.assign(m.states().begin(), m.states().end());
  r.target_agent = m.target_agent();
  r.discovery_tick = m.discovery_tick();
  r.closed_tick = m.closed_tick();
  r.stopped = m.stopped_count();
  r.route = m.closed_route();
  r.route_cost = m.closed_route_cost();
  r.end = m.end_reason();
  r.reports_rejected = reports_rejected;
  r.reports_missing = reports_missing;
  r.repairs = m.repairs();
  if (with_state) r.mission_state = m.checkpoint();
  return r;
}

OrdersSample::OrdersSample(const OrdersMsg& o, uint64_t run, bool with_state)
    : stop_(to_u16(o.orders.stop)), hold_(to_u16(o.orders.hold)), release_(to_u16(o.orders.release)),
      resume_(to_u16(o.orders.resume)), route_(to_u16(o.route)) {
  msg_.run = run;
  msg_.tick = static_cast<int32_t>(o.tick);
  msg_.phase = static_cast<uint8_t>(o.phase);
  msg_.discovered = o.orders.discovered;
  msg_.closed = o.orders.closed;
  dds::borrow(msg_.stop, stop_);
  dds::borrow(msg_.hold, hold_);
  dds::borrow(msg_.release, release_);
  dds::borrow(msg_.resume, resume_);
  for (AgentState s : o.states) states_.push_back(static_cast<uint8_t>(s));
  dds::borrow(msg_.states, states_);
  msg_.target_agent = o.target_agent;
  msg_.discovery_tick = static_cast<int32_t>(o.discovery_tick);
  msg_.closed_tick = static_cast<int32_t>(o.closed_tick);
  msg_.stopped = o.stopped;
  dds::borrow(msg_.route, route_);
  msg_.route_cost = o.route_cost;
  repair_routes_.reserve(o.repairs.size());  // borrowed by repairs_: reserved, never moved
  for (const RouteRepair& r : o.repairs) {
    antsar_RouteRepair x{};
    x.agent = static_cast<uint16_t>(r.agent);
    x.broke = static_cast<int32_t>(r.broke);
    x.repaired = static_cast<int32_t>(r.repaired);
    dds::borrow(x.route, repair_routes_.emplace_back(to_u16(r.route)));
    repairs_.push_back(x);
  }
  dds::borrow(msg_.repairs, repairs_);
  msg_.end = static_cast<uint8_t>(o.end);
  msg_.reports_rejected = o.reports_rejected;
  msg_.reports_missing = o.reports_missing;
  msg_.has_point = o.orders.relay_point.has_value();
  if (o.orders.relay_point) {
    msg_.point_x = static_cast<int16_t>(o.orders.relay_point->x);
    msg_.point_y = static_cast<int16_t>(o.orders.relay_point->y);
  }
  if (with_state) dds::borrow(msg_.mission_state, o.mission_state);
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

bool valid_pheromone_shape(const antsar_Delivery& d, const antsar_Pheromone& m, int64_t tick, int agents,
                           uint32_t cells) {
  const uint32_t total = d.cells._length, n = m.count;
  const bool shape = d.values._length == total && n <= total && m.first <= total - n &&
                     ((m.kind == dds::kPheromoneDeposit && m.receiver == dds::kBroadcast && n == 1) ||
                      (m.kind == dds::kPheromoneCatchUp && m.receiver < agents && n <= cells));
  return m.tick == tick && m.sender < agents && shape;
}

bool valid_pheromone(const antsar_Delivery& d, const antsar_Pheromone& m, int64_t tick, int agents, uint32_t cells) {
  if (!valid_pheromone_shape(d, m, tick, agents, cells)) return false;
  for (uint32_t k = m.first; k < m.first + m.count; ++k)
    if (!valid_entry(PheromoneEntry{d.cells._buffer[k], d.values._buffer[k]}, cells)) return false;
  return true;
}

bool valid_entries(const antsar_Delivery& d, uint32_t cells) {
  if (d.cells._length != d.values._length) return false;
  const uint32_t* c = d.cells._buffer;
  const float* v = d.values._buffer;
  // valid_entry() without a branch per entry: NaN fails both comparisons.
  unsigned bad = 0;
  for (uint32_t k = 0; k < d.cells._length; ++k)
    bad |= static_cast<unsigned>(c[k] >= cells) | static_cast<unsigned>(!(v[k] >= 0.0f)) |
           static_cast<unsigned>(!(v[k] <= std::numeric_limits<float>::max()));
  return bad == 0;
}

void WireEntries::append(std::span<const PheromoneEntry> e) {
  cells.reserve(cells.size() + e.size());
  values.reserve(values.size() + e.size());
  for (const PheromoneEntry& x : e) {
    cells.push_back(x.cell);
    values.push_back(x.value);
  }
}

size_t WireEntries::append(const antsar_Delivery& d, const antsar_Pheromone& m) {
  const size_t at = size();
  cells.insert(cells.end(), d.cells._buffer + m.first, d.cells._buffer + m.first + m.count);
  values.insert(values.end(), d.values._buffer + m.first, d.values._buffer + m.first + m.count);
  return at;
}

size_t WireEntries::append(const WireEntries& from, size_t first, size_t count) {
  assert(&from != this);
  const size_t at = size();
  const auto f = static_cast<std::ptrdiff_t>(first), n = static_cast<std::ptrdiff_t>(count);
  cells.insert(cells.end(), from.cells.begin() + f, from.cells.begin() + f + n);
  values.insert(values.end(), from.values.begin() + f, from.values.begin() + f + n);
  return at;
}

void WireEntries::lend(antsar_Delivery& d) const {
  d.cells._buffer = const_cast<uint32_t*>(cells.data());
  d.values._buffer = const_cast<float*>(values.data());
  d.cells._length = d.cells._maximum = d.values._length = d.values._maximum = static_cast<uint32_t>(size());
  d.cells._release = d.values._release = false;
}

void append_entries(const antsar_Delivery& d, const antsar_Pheromone& m, std::vector<PheromoneEntry>& out) {
  const size_t at = out.size();
  out.resize(at + m.count);
  PheromoneEntry* e = out.data() + at;
  for (uint32_t k = 0; k < m.count; ++k) e[k] = {d.cells._buffer[m.first + k], d.values._buffer[m.first + k]};
}

std::vector<PheromoneEntry> entries_of(const antsar_Delivery& d, const antsar_Pheromone& m) {
  std::vector<PheromoneEntry> v;
  append_entries(d, m, v);
  return v;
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
