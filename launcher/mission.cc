#include "launcher/mission.h"

#include <algorithm>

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

Mission::Mission(const LinkTable& links, Cell base, Cell target, int agents, int64_t max_ticks)
    : links_(&links), base_(base), target_(target), max_ticks_(max_ticks), chain_(agents) {}

int Mission::stopped_count() const {
  return static_cast<int>(std::count(chain_.stopped().begin(), chain_.stopped().end(), true));
}

void Mission::close(int64_t tick, int agents, Orders& orders) {
  closed_tick_ = tick;
  orders.closed = true;
  std::vector<bool> on_route(agents, false);
  for (int a : chain_.route()) on_route[a] = true;
  for (int a = 0; a < agents; ++a) (on_route[a] ? orders.hold : orders.release).push_back(a);
  phase_ = Phase::Return;
}

Orders Mission::after_tick(int64_t tick, std::span<const Cell> positions, std::span<const AgentState> states,
                           const std::vector<bool>& alive) {
  Orders orders;
  const int n = static_cast<int>(positions.size());
  if (phase_ == Phase::Done) return orders;
  if (phase_ == Phase::Search) {
    int found = -1;
    for (int a = 0; a < n && found < 0; ++a)
      if (alive[a] && states[a] == AgentState::Searching && positions[a] == target_) found = a;
    if (found >= 0) {
      discovery_tick_ = tick;
      orders.discovered = true;
      orders.stop.push_back(found);
      chain_.start(found, AgentGraph(*links_, positions, base_, alive));
      phase_ = Phase::Relay;
    }
  }
  if (phase_ == Phase::Relay) {
    if (!chain_.closed()) {
      std::vector<bool> moving(n);
      for (int a = 0; a < n; ++a) moving[a] = alive[a] && states[a] == AgentState::Searching;
      for (int a : chain_.step(AgentGraph(*links_, positions, base_, alive), moving)) orders.stop.push_back(a);
    }
    if (chain_.closed()) close(tick, n, orders);
  }
  return orders;
}

void Mission::settle(int64_t tick, std::span<const AgentState> states, const std::vector<bool>& alive) {
  if (phase_ == Phase::Done) return;
  if (phase_ == Phase::Return) {
    bool all_home = true;
    for (size_t a = 0; a < states.size(); ++a)
      if (alive[a] && states[a] == AgentState::Returning) all_home = false;
    if (all_home) {
      phase_ = Phase::Done;
      done_tick_ = tick;
      reason_ = "ok";
      return;
    }
  }
  if (tick >= max_ticks_) {
    if (phase_ == Phase::Search) reason_ = "max_ticks reached before discovery";
    else if (phase_ == Phase::Relay) reason_ = "max_ticks reached before the chain closed";
    else reason_ = "max_ticks reached before every agent returned";
    phase_ = Phase::Done;
    done_tick_ = tick;
  }
}

}  // namespace antsar
