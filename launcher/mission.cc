#include "launcher/mission.h"

#include <algorithm>
#include <utility>

#include "relay/agent_graph.h"

namespace antsar {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Search: return "search";
    case Phase::Relay: return "relay";
    case Phase::Return: return "return";
    case Phase::Done: return "done";
  }
  return "?";
}

Phase last_phase(const std::string& stop_after) {
  if (stop_after == "search") return Phase::Search;
  if (stop_after == "relay") return Phase::Relay;
  return Phase::Return;
}

bool obey(AgentController& agent, const Orders& orders, Cell here) {
  agent.set_relay_point(orders.relay_point);
  if (!orders.commands()) return true;
  const int id = agent.id();
  auto has = [id](const std::vector<int>& v) { return std::find(v.begin(), v.end(), id) != v.end(); };
  if (has(orders.resume)) agent.resume();
  if (has(orders.stop)) agent.stop();
  if (has(orders.hold)) agent.hold();
  if (has(orders.release) && !agent.release(here)) {
    agent.hold();
    return false;
  }
  return true;
}

Mission::Mission(const LinkTable& links, Cell base, Cell target, int agents, MissionLimits limits, RelayRules rules)
    : links_(&links), base_(base), target_(target), agents_(agents), limits_(limits), rules_(rules),
      chain_(agents, rules), states_(agents, AgentState::Searching), dead_(agents, false) {}

bool Mission::wants_reports(std::span<const Cell> positions, const std::vector<bool>& alive) const {
  if (phase_ == Phase::Relay) return true;
  if (phase_ != Phase::Search) return false;
  for (int a = 0; a < agents_; ++a)
    if (alive[a] && states_[a] == AgentState::Searching && positions[a] == target_) return true;
  return false;
}

int Mission::stopped_count() const {
  return static_cast<int>(std::count(chain_.stopped().begin(), chain_.stopped().end(), true));
}

// Dead agents leave the chain; if T's agent dies before the chain closes,
// the chain starts over: stopped agents resume the search.
void Mission::note_deaths(const std::vector<bool>& alive, Orders& orders) {
  for (int a = 0; a < agents_; ++a) {
    if (alive[a] || dead_[a]) continue;
    dead_[a] = true;
    if (phase_ != Phase::Relay) continue;
    for (int s : chain_.drop(a)) {
      if (dead_[s]) continue;
      orders.resume.push_back(s);
      states_[s] = AgentState::Searching;
    }
    if (chain_.target_agent() < 0) {  // T's agent died: search again
      chain_ = ChainBuilder(agents_, rules_);
      phase_ = Phase::Search;
    }
  }
}

void Mission::close(int64_t tick, Orders& orders) {
  closed_tick_ = tick;
  orders.closed = true;
  std::vector<bool> on_route(agents_, false);
  for (int a : chain_.route()) on_route[a] = true;
  for (int a = 0; a < agents_; ++a) {
    if (dead_[a]) continue;
    if (on_route[a]) {
      orders.hold.push_back(a);
      states_[a] = AgentState::Holding;
    } else {
      orders.release.push_back(a);
      states_[a] = AgentState::Returning;  // Home at once if already at S (below)
    }
  }
  phase_ = Phase::Return;
}

Orders Mission::after_tick(int64_t tick, std::span<const Cell> positions, const std::vector<bool>& alive,
                           const AgentReports& reports) {
  Orders orders;
  if (phase_ == Phase::Done) return orders;
  // What moved() did this tick: a returning agent that reached S is home.
  for (int a = 0; a < agents_; ++a)
    if (states_[a] == AgentState::Returning && positions[a] == base_) states_[a] = AgentState::Home;
  note_deaths(alive, orders);
  if (phase_ == Phase::Search) {
    int found = -1;
    for (int a = 0; a < agents_ && found < 0; ++a)
      if (alive[a] && states_[a] == AgentState::Searching && positions[a] == target_) found = a;
    if (found >= 0) {
      if (discovery_tick_ < 0) {
        discovery_tick_ = tick;
        orders.discovered = true;
      }
      orders.stop.push_back(found);
      states_[found] = AgentState::Stopped;
      chain_.start(found, AgentGraph(*links_, positions, base_, alive), reports);
      phase_ = Phase::Relay;
    }
  }
  if (phase_ == Phase::Relay) {
    if (!chain_.closed()) {
      std::vector<bool> moving(agents_);
      for (int a = 0; a < agents_; ++a) moving[a] = alive[a] && states_[a] == AgentState::Searching;
      for (int a : chain_.step(AgentGraph(*links_, positions, base_, alive), moving, reports, positions)) {
        orders.stop.push_back(a);
        states_[a] = AgentState::Stopped;
      }
    }
    if (chain_.closed()) close(tick, orders);
    else orders.relay_point = chain_.relay_point();
  }
  // release() of an agent standing on S makes it home at once.
  for (int a : orders.release)
    if (positions[a] == base_) states_[a] = AgentState::Home;
  settle(tick, alive);
  return orders;
}

void Mission::end(int64_t tick, std::string reason) {
  phase_ = Phase::Done;
  done_tick_ = tick;
  reason_ = std::move(reason);
}

void Mission::settle(int64_t tick, const std::vector<bool>& alive) {
  if (discovery_tick_ >= 0 &&
      (limits_.last == Phase::Search || (limits_.last == Phase::Relay && closed_tick_ >= 0)))
    return end(tick, "ok");  // the last phase asked for is reached
  if (phase_ == Phase::Return) {
    bool all_home = true;
    for (int a = 0; a < agents_; ++a)
      if (alive[a] && states_[a] == AgentState::Returning) all_home = false;
    if (all_home) return end(tick, "ok");
  }
  if (phase_ == Phase::Relay) {
    bool moving = false;
    for (int a = 0; a < agents_ && !moving; ++a) moving = alive[a] && states_[a] == AgentState::Searching;
    if (!moving) return end(tick, "not enough agents to close the chain");
    if (limits_.max_relay_ticks > 0 && tick - discovery_tick_ >= limits_.max_relay_ticks)
      return end(tick, "max_relay_ticks reached before the chain closed");
  }
  if (tick >= limits_.max_ticks) {
    if (phase_ == Phase::Search) return end(tick, "max_ticks reached before discovery");
    if (phase_ == Phase::Relay) return end(tick, "max_ticks reached before the chain closed");
    return end(tick, "max_ticks reached before every agent returned");
  }
}

}  // namespace antsar
