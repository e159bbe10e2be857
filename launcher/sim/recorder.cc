#include "launcher/sim/recorder.h"

#include "launcher/sim/team.h"

namespace antsar {

void Recorder::discovered(int64_t tick, int target_agent, const WorldState& world) {
  discovery_tick_ = tick;
  target_agent_ = target_agent;
  steps_at_discovery_ = world.team_steps();
  coverage_at_discovery_ = world.coverage();
}

void Recorder::known_at_discovery(const PheromoneMap& map) {
  for (int c = 0; c < grid_.size(); ++c)
    if (map.known(c)) known_[c] = 1;
}

void Recorder::closed(int64_t tick, std::span<const int> route, double cost, int released, const WorldState& world) {
  closed_tick_ = tick;
  route_.assign(route.begin(), route.end());
  route_cells_.clear();
  for (int a : route_) route_cells_.push_back(world.position(a));
  route_cost_ = cost;
  released_ = released;
}

RunResult Recorder::finish(int64_t ticks, const std::string& failure, const MissionOutcome& mission,
                           std::span<const AgentAccount> agents, const RunResult::Messages& messages,
                           const WorldState& world, std::span<const AgentState> states) const {
  RunResult r;
  r.ticks = ticks;
  r.reason = failure.empty() ? mission_end_text(mission.end) : failure;
  r.ok = failure.empty() && mission.end == MissionEnd::Ok;
  // Team sums run over the agents in id order, in both engines: the same
  // accounts give the same bits.
  double at_discovery = 0, at_close = 0, total = 0;
  for (const AgentAccount& a : agents) {
    at_discovery += a.energy_at_discovery;
    at_close += a.energy_at_close;
    total += a.energy;
  }
  if (found()) {
    r.found = true;
    r.phase1.ticks = discovery_tick_;
    r.phase1.team_steps = steps_at_discovery_;
    r.phase1.team_energy = at_discovery;
    r.phase1.coverage = coverage_at_discovery_;
    r.phase1.mapped_coverage = known_share(known_, grid_);
    r.phase1.target_agent = target_agent_;
  }
  r.phase2.stopped = mission.stopped;
  if (closed()) {
    r.phase2.closed = true;
    r.phase2.ticks = closed_tick_ - discovery_tick_;
    r.phase2.route = route_;
    r.phase2.route_cells = route_cells_;
    r.phase2.hops = static_cast<int>(route_.size());
    r.phase2.cost = route_cost_;
    r.phase2.energy = at_close - at_discovery;
    r.ret.ticks = ticks - closed_tick_;
    int stranded_by_close = 0;
    for (const AgentAccount& a : agents) {
      if (a.state == AgentState::Holding) r.ret.hover_energy += a.energy - a.energy_at_close;
      r.ret.energy += a.return_energy;
      stranded_by_close += a.stranded_by_close;
    }
    r.ret.released = released_ - stranded_by_close;
  }
  for (const AgentAccount& a : agents) r.ret.stranded += a.stranded;
  r.messages = messages;
  r.total_energy = total;
  r.repairs = mission.repairs;
  finish_result(r, s_, grid_, world.positions(), world.visits(), states);
  for (const AgentAccount& a : agents) r.final_dead.push_back(!a.alive);
  return r;
}

}  // namespace antsar
