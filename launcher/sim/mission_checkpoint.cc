// Mission::checkpoint and Mission::restore (launcher/sim/mission.h): the
// mission's state as CBOR, every field checked on the way back in (the
// bytes come over the wire).
#include <algorithm>
#include <cstring>

#include <nlohmann/json.hpp>

#include "launcher/sim/mission.h"

namespace antsar {

namespace {

using nlohmann::json;

// An optional relay point as [x, y, home distance], or null.
json point_json(const std::optional<AgentReports::Point>& p) {
  if (!p) return nullptr;
  return json::array({p->cell.x, p->cell.y, p->home_distance});
}

std::optional<AgentReports::Point> point_of(const json& j) {
  if (j.is_null()) return std::nullopt;
  return AgentReports::Point{{j.at(0).get<int32_t>(), j.at(1).get<int32_t>()}, j.at(2).get<int>()};
}

// A double's bits, so that a route cost comes back to the last bit.
uint64_t bits(double d) {
  uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

double from_bits(uint64_t u) {
  double d = 0;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

json repair_json(const RouteRepair& r) { return json::array({r.agent, r.broke, r.repaired, r.route}); }

}  // namespace

std::vector<uint8_t> Mission::checkpoint() const {
  const ChainBuilder::State c = chain_.state();
  json points = json::array();
  for (const auto& p : c.point) points.push_back(point_json(p));
  json repairs = json::array();
  for (const RouteRepair& r : repairs_) repairs.push_back(repair_json(r));
  std::vector<uint8_t> states;
  for (AgentState s : states_) states.push_back(static_cast<uint8_t>(s));
  const json j = {
      {"agents", agents_},
      {"open", links_->grid().open_count()},
      {"phase", static_cast<int>(phase_)},
      {"states", json::binary(states)},
      {"dead", dead_},
      {"end", static_cast<int>(end_)},
      {"ticks", {discovery_tick_, closed_tick_, done_tick_, repair_progress_}},
      {"gave_up", repair_gave_up_},
      {"repairs", repairs},
      {"closed_route", closed_route_},
      {"closed_cost", bits(closed_route_cost_)},
      {"chain",
       {{"stopped", c.stopped},
        {"order", c.order},
        {"home", c.home},
        {"anchors", c.anchors},
        {"route", c.route},
        {"point", points},
        {"target", c.target_agent},
        {"last", c.last},
        {"closed", c.closed},
        {"repairing", c.repairing},
        {"cost", bits(c.route_cost)}}}};
  return json::to_cbor(j);
}

namespace {
// A checkpoint holds no floating-point numbers (costs travel as their
// bits): a float where an integer is read would be cast, which for NaN or
// an out-of-range value is undefined behaviour (found by fuzz_checkpoint).
bool no_floats(const json& j) {
  if (j.is_number_float()) return false;
  if (j.is_structured())
    for (const auto& e : j)
      if (!no_floats(e)) return false;
  return true;
}
}  // namespace

bool Mission::restore(std::span<const uint8_t> bytes) {
  try {
    const json j = json::from_cbor(bytes.begin(), bytes.end());
    if (!no_floats(j)) return false;
    if (j.at("agents").get<int>() != agents_ || j.at("open").get<int64_t>() != links_->grid().open_count()) return false;
    const auto n = static_cast<size_t>(agents_);
    const int phase = j.at("phase").get<int>(), end = j.at("end").get<int>();
    if (phase < 0 || phase > static_cast<int>(Phase::Repair) || end < 0 ||
        end > static_cast<int>(MissionEnd::MaxTicksBeforeReturn))
      return false;
    const std::vector<uint8_t> states = j.at("states").get_binary();
    const auto dead = j.at("dead").get<std::vector<bool>>();
    if (states.size() != n || dead.size() != n) return false;
    if (std::any_of(states.begin(), states.end(), [](uint8_t s) { return s > static_cast<uint8_t>(AgentState::Home); }))
      return false;
    const auto ids = [n](const std::vector<int>& v) {
      return std::all_of(v.begin(), v.end(), [n](int a) { return a >= 0 && static_cast<size_t>(a) < n; });
    };
    std::vector<RouteRepair> repairs;
    for (const json& r : j.at("repairs")) {
      repairs.push_back({r.at(0).get<int>(), r.at(1).get<int64_t>(), r.at(2).get<int64_t>(),
                         r.at(3).get<std::vector<int>>()});
      if (!ids({repairs.back().agent}) || !ids(repairs.back().route)) return false;
    }
    const auto closed_route = j.at("closed_route").get<std::vector<int>>();
    if (!ids(closed_route)) return false;
    const json& c = j.at("chain");
    ChainBuilder::State cs;
    cs.stopped = c.at("stopped").get<std::vector<bool>>();
    cs.order = c.at("order").get<std::vector<int>>();
    cs.home = c.at("home").get<std::vector<int>>();
    cs.anchors = c.at("anchors").get<std::vector<int>>();
    cs.route = c.at("route").get<std::vector<int>>();
    for (const json& p : c.at("point")) cs.point.push_back(point_of(p));
    cs.target_agent = c.at("target").get<int>();
    cs.last = c.at("last").get<int>();
    cs.closed = c.at("closed").get<bool>();
    cs.repairing = c.at("repairing").get<bool>();
    cs.route_cost = from_bits(c.at("cost").get<uint64_t>());
    const auto ticks = j.at("ticks").get<std::vector<int64_t>>();
    if (ticks.size() != 4 || (phase == static_cast<int>(Phase::Repair) && repairs.empty())) return false;
    const Grid& grid = links_->grid();
    for (const auto& p : cs.point)
      if (p && (p->cell.x < 0 || p->cell.y < 0 || p->cell.x >= grid.width() || p->cell.y >= grid.height()))
        return false;
    const bool gave_up = j.at("gave_up").get<bool>();
    const double closed_cost = from_bits(j.at("closed_cost").get<uint64_t>());
    ChainBuilder chain(agents_, rules_);
    if (!chain.restore(cs)) return false;
    // Every check passed: take it all.
    phase_ = static_cast<Phase>(phase);
    end_ = static_cast<MissionEnd>(end);
    for (size_t a = 0; a < n; ++a) states_[a] = static_cast<AgentState>(states[a]);
    dead_ = dead;
    discovery_tick_ = ticks[0], closed_tick_ = ticks[1], done_tick_ = ticks[2], repair_progress_ = ticks[3];
    repair_gave_up_ = gave_up;
    repairs_ = std::move(repairs);
    closed_route_ = closed_route;
    closed_route_cost_ = closed_cost;
    chain_ = std::move(chain);
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

}  // namespace antsar
