#include "launcher/sim/mission.h"

#include <algorithm>
#include <utility>

#include "relay/agent_graph.h"

namespace antsar {

const char* mission_end_text(MissionEnd e) {
  switch (e) {
    case MissionEnd::Running: return "";
    case MissionEnd::Ok: return "ok";
    case MissionEnd::RouteNotRepaired: return "the route broke and could not be repaired";
    case MissionEnd::NotEnoughAgents: return "not enough agents to close the chain";
    case MissionEnd::MaxRelayTicks: return "max_relay_ticks reached before the chain closed";
    case MissionEnd::MaxTicksBeforeDiscovery: return "max_ticks reached before discovery";
    case MissionEnd::MaxTicksBeforeClosure: return "max_ticks reached before the chain closed";
    case MissionEnd::MaxTicksRouteBroken: return "max_ticks reached with the route broken";
    case MissionEnd::MaxTicksBeforeReturn: return "max_ticks reached before every agent returned";
  }
  return "?";
}

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Search: return "search";
    case Phase::Relay: return "relay";
    case Phase::Return: return "return";
    case Phase::Done: return "done";
    case Phase::Repair: return "repair";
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
  if (phase_ == Phase::Relay || phase_ == Phase::Repair) return true;
  if (phase_ != Phase::Search) return false;
  // An agent alive again (a restart) searches from this tick's
  // after_tick() on, whatever its state was when it died.
  for (int a = 0; a < agents_; ++a)
    if (alive[a] && (states_[a] == AgentState::Searching || dead_[a]) && positions[a] == target_) return true;
  return false;
}

int Mission::stopped_count() const {
  return static_cast<int>(std::count(chain_.stopped().begin(), chain_.stopped().end(), true));
}

// Dead agents leave the chain; if T's agent dies before the chain closes,
// the chain starts over: stopped agents resume the search. After it
// closed, a dead route agent breaks the route (repair). A dead agent alive
// again (restarted) is a searching agent like any other (in a repair, a
// candidate), released at once when the route stands.
void Mission::note_deaths(int64_t tick, const std::vector<bool>& alive, Orders& orders) {
  // Every death of the tick first: an agent a cut frees may be dying too.
  std::vector<int> newly;
  for (int a = 0; a < agents_; ++a) {
    if (alive[a] != dead_[a]) continue;  // as it was: alive and not dead, or dead and known dead
    if (!alive[a]) {
      newly.push_back(a);
      continue;
    }
    dead_[a] = false;  // restarted: searching again; after closure it flies home
    states_[a] = AgentState::Searching;
    if (phase_ == Phase::Return) release(a, orders);
  }
  for (int a : newly) dead_[a] = true;
  for (int a : newly) {
    if (phase_ == Phase::Return || phase_ == Phase::Repair) {
      break_route(a, tick, orders);
      continue;
    }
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

void Mission::release(int agent, Orders& orders) {
  orders.release.push_back(agent);
  states_[agent] = AgentState::Returning;  // Home at once if already at S (after_tick)
}

// A dead route agent opens the chain at the break; one dying while it is
// open cuts it as in Phase II, and the agents it frees fly home.
void Mission::break_route(int agent, int64_t tick, Orders& orders) {
  if (chain_.reopen(agent)) {
    repairs_.push_back({agent, tick, -1, {}});
    repair_gave_up_ = false;
    phase_ = Phase::Repair;
    return;
  }
  if (phase_ != Phase::Repair) return;  // not on the route
  for (int a : chain_.drop(agent))
    if (!dead_[a]) release(a, orders);
}

// One tick of a repair. The agents that are home are called out again
// (resume: they search, and fly to L's relay point under recruit); those
// still flying home go on. Replacements are stopped from both; once the
// route links up, its agents hold and every other agent of the repair
// flies home. With no stop for as many ticks as
// the maze has open cells (an agent flying along known cells reaches any
// of them sooner), the repair gives up and sends its agents home.
void Mission::repair(int64_t tick, std::span<const Cell> positions, const std::vector<bool>& alive,
                     const AgentReports& reports, Orders& orders) {
  RouteRepair& r = repairs_.back();
  if (repair_gave_up_) return;
  if (chain_.last() < 0) {  // T's agent died: nobody can stand in for it
    repair_gave_up_ = true;
    return;
  }
  if (repair_progress_ < r.broke) repair_progress_ = tick;
  for (int a = 0; a < agents_; ++a)
    if (alive[a] && states_[a] == AgentState::Home) {
      orders.resume.push_back(a);
      states_[a] = AgentState::Searching;
    }
  std::vector<bool> moving(agents_);
  for (int a = 0; a < agents_; ++a)
    moving[a] = alive[a] && (states_[a] == AgentState::Returning || states_[a] == AgentState::Searching);
  for (int a : chain_.step(AgentGraph(*links_, positions, base_, alive), moving, reports, positions)) {
    orders.hold.push_back(a);
    states_[a] = AgentState::Holding;
    repair_progress_ = tick;
  }
  const bool give_up = !chain_.closed() && tick - repair_progress_ > links_->grid().open_count();
  if (!chain_.closed() && !give_up) {
    orders.relay_point = chain_.relay_point();
    return;
  }
  if (give_up) {  // the holders stay (what is left of the route); the others go home
    for (int a = 0; a < agents_; ++a)
      if (!dead_[a] && states_[a] == AgentState::Searching) release(a, orders);
    repair_gave_up_ = true;
    return;
  }
  std::vector<bool> on_route(agents_, false);
  for (int a : chain_.route()) on_route[a] = true;
  for (int a = 0; a < agents_; ++a)  // the repair's holders (not the stranded) and those called out
    if (!dead_[a] && ((chain_.stopped()[a] && !on_route[a] && states_[a] == AgentState::Holding) ||
                      states_[a] == AgentState::Searching))
      release(a, orders);
  r.repaired = tick;
  r.route = chain_.route();
  phase_ = Phase::Return;
}

void Mission::close(int64_t tick, Orders& orders) {
  closed_tick_ = tick;
  closed_route_ = chain_.route();
  closed_route_cost_ = chain_.route_cost();
  orders.closed = true;
  std::vector<bool> on_route(agents_, false);
  for (int a : chain_.route()) on_route[a] = true;
  for (int a = 0; a < agents_; ++a) {
    if (dead_[a]) continue;
    if (on_route[a]) {
      orders.hold.push_back(a);
      states_[a] = AgentState::Holding;
    } else {
      release(a, orders);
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
  note_deaths(tick, alive, orders);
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
  // Not on the tick the route broke: the agents' reports for a repair are
  // asked for from the next tick on (the relay process waits for them only
  // when wants_reports() said so before the tick).
  if (phase_ == Phase::Repair && repairs_.back().broke != tick) repair(tick, positions, alive, reports, orders);
  // release() of an agent standing on S makes it home at once.
  for (int a : orders.release)
    if (positions[a] == base_) states_[a] = AgentState::Home;
  settle(tick, alive);
  return orders;
}

void Mission::end(int64_t tick, MissionEnd why) {
  phase_ = Phase::Done;
  done_tick_ = tick;
  end_ = why;
}

void Mission::settle(int64_t tick, const std::vector<bool>& alive) {
  if (discovery_tick_ >= 0 &&
      (limits_.last == Phase::Search || (limits_.last == Phase::Relay && closed_tick_ >= 0)))
    return end(tick, MissionEnd::Ok);  // the last phase asked for is reached
  if (phase_ == Phase::Return || phase_ == Phase::Repair) {
    bool all_home = true;
    for (int a = 0; a < agents_; ++a)
      if (alive[a] && (states_[a] == AgentState::Returning || states_[a] == AgentState::Searching)) all_home = false;
    if (all_home) return end(tick, phase_ == Phase::Return ? MissionEnd::Ok : MissionEnd::RouteNotRepaired);
  }
  if (phase_ == Phase::Relay) {
    bool moving = false;
    for (int a = 0; a < agents_ && !moving; ++a) moving = alive[a] && states_[a] == AgentState::Searching;
    if (!moving) return end(tick, MissionEnd::NotEnoughAgents);
    if (limits_.max_relay_ticks > 0 && tick - discovery_tick_ >= limits_.max_relay_ticks)
      return end(tick, MissionEnd::MaxRelayTicks);
  }
  if (tick >= limits_.max_ticks) {
    // A search that started over (T's agent died) follows a discovery: the
    // chain is what never closed.
    if (phase_ == Phase::Search)
      return end(tick, discovery_tick_ < 0 ? MissionEnd::MaxTicksBeforeDiscovery : MissionEnd::MaxTicksBeforeClosure);
    if (phase_ == Phase::Relay) return end(tick, MissionEnd::MaxTicksBeforeClosure);
    if (phase_ == Phase::Repair) return end(tick, MissionEnd::MaxTicksRouteBroken);
    return end(tick, MissionEnd::MaxTicksBeforeReturn);
  }
}

}  // namespace antsar
