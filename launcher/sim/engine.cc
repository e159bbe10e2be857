#include "launcher/sim/engine.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "agent/controller.h"
#include "launcher/sim/exchange.h"
#include "launcher/sim/fault_schedule.h"
#include "launcher/sim/in_process_radio.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/parallel.h"
#include "launcher/sim/radio_cuts.h"
#include "launcher/sim/recorder.h"
#include "launcher/sim/team.h"
#include "launcher/sim/world_state.h"
#include "world/complexity.h"
#include "world/link_table.h"
#include "world/radio.h"

namespace antsar {
namespace {

class Engine {
 public:
  Engine(const Scenario& s, const RunOptions& o)
      : scenario_(s), options_(o), grid_(scenario_grid(s)), links_(grid_, s.radio),
        cuts_(links_, s.faults), beacon_(beacon_field(grid_, s.radio)), world_(grid_, beacon_, s.agents),
        team_(make_team(s, grid_, beacon_, o.wide_maps, o.plain_map_layout)), medium_(links_, s.agents),
        radio_(team_, medium_, world_, o.threads),
        mission_(links_, grid_.base(), grid_.target(), s.agents, mission_limits(s), s.relay),
        reports_([this](int id) { return id >= 0 && id < n() ? &team_[id] : nullptr; }), recorder_(s, grid_),
        accounts_(s.agents), alive_(s.agents, true), participating_(s.agents, true), dirs_(s.agents) {
    for (const FaultSpec& f : s.faults)
      if (f.needs_processes())
        throw ScenarioError("faults: '" + format_fault(f) + "' acts on processes or DDS messages: antsar run only");
    faults_ = fault_records(s);
    medium_.update(world_.positions(), participating_);  // tick 0: everyone at S
  }

  RunResult run();

 private:
  int n() const { return scenario_.agents; }
  void move(uint32_t tick);
  template <bool kAnyDead>
  void move_team(uint32_t tick);
  void share(uint32_t tick);
  void carry_out(const Orders& orders, int64_t tick);
  void check_mirror(const Orders& orders) const;
  bool act_on_faults(const Orders& orders, int64_t tick);
  void restart(const FaultSpec& f, RunResult::FaultRecord& rec);
  void restart_relay();
  void use_links(const LinkTable& links) {
    medium_.relink(links);
    mission_.relink(links);
  }
  void note_map_storage(int64_t tick);

  const Scenario& scenario_;
  const RunOptions& options_;
  Grid grid_;
  LinkTable links_;
  RadioCuts cuts_;  // the links of each tick under the schedule's cuts
  Eigen::ArrayXXd beacon_;
  WorldState world_;
  std::vector<AgentController> team_;
  Medium medium_;
  InProcessRadio radio_;
  Mission mission_;
  ControllerReports reports_;
  Recorder recorder_;
  std::vector<AgentAccount> accounts_;  // per agent: its snapshots and strandings so far
  std::vector<bool> alive_, participating_;
  bool any_dead_ = false;  // a kill fault has acted
  std::vector<Dir> dirs_;
  std::optional<Cell> point_in_force_;  // the relay point every agent has been given
  std::vector<RunResult::FaultRecord> faults_;  // the schedule as it acts
  RunResult::Engine storage_;                   // how the maps were stored
};

// A dead agent (a kill fault) stays where it fell and spends nothing.
// Until a kill has acted no agent is tested for it (kAnyDead false): that
// test alone cost the no-sharing benchmark 4.6%.
void Engine::move(uint32_t tick) {
  if (any_dead_) move_team<true>(tick);
  else move_team<false>(tick);
}

template <bool kAnyDead>
void Engine::move_team(uint32_t tick) {
  const auto live = [this](int i) { return !kAnyDead || alive_[i]; };
  for_each_agent(n(), options_.threads, [&](int i) {
    if (live(i)) dirs_[i] = team_[i].decide(world_.sense(i));
  });
  for (int i = 0; i < n(); ++i) {
    if (live(i) && team_[i].state() != AgentState::Home) dirs_[i] = world_.apply(i, dirs_[i]);
  }
  for_each_agent(n(), options_.threads, [&](int i) {
    if (live(i)) team_[i].moved(dirs_[i], world_.position(i), tick);
  });
}

// Kill and restart faults due at the end of this tick (after its orders),
// and the first tick of each cut noted; true if nobody is left alive.
bool Engine::act_on_faults(const Orders& orders, int64_t tick) {
  for (size_t k = 0; k < faults_.size(); ++k) {
    RunResult::FaultRecord& rec = faults_[k];
    const FaultSpec& f = scenario_.faults[k];
    if (rec.tick < 0 && f.kind == FaultSpec::Kind::Cut && f.holds(tick)) rec.tick = tick;  // the window began
    if (rec.tick >= 0 || !f.due(tick, orders.discovered, orders.closed)) continue;
    rec.tick = tick;
    if (f.kind == FaultSpec::Kind::Restart) {
      restart(f, rec);
      continue;
    }
    if (f.kind == FaultSpec::Kind::RestartRelay) {
      restart_relay();
      rec.relay_restarted = 1;
      continue;
    }
    for (int a : rec.agents) {
      rec.killed += alive_[a];
      alive_[a] = false;
      any_dead_ = true;
    }
  }
  return std::find(alive_.begin(), alive_.end(), true) == alive_.end();
}

// A restart fault: each dead agent it names (all, for "restart dead")
// comes back where it fell with a fresh controller. Its peers do not know:
// their records of their last exchange with it stand, while its own
// records start empty.
void Engine::restart(const FaultSpec& f, RunResult::FaultRecord& rec) {
  std::vector<int> back;
  for (int a = 0; a < n(); ++a) {
    if (!f.restarts(a) || alive_[a]) continue;
    AgentController& c = team_[a];
    c.restart(world_.position(a), c.energy(), c.return_energy());
    c.set_relay_point(point_in_force_);
    radio_.forget(a);
    alive_[a] = true;
    back.push_back(a);
  }
  if (f.agents.empty()) rec.agents = back;
  rec.restarted = static_cast<int>(back.size());
}

// A relay restart: a new mission takes up from the old one's checkpoint,
// as a new relay process does from the state the world kept (what the
// checkpoint leaves out would show here as a different run, what restore
// leaves out as a different checkpoint).
void Engine::restart_relay() {
  Mission fresh(links_, grid_.base(), grid_.target(), n(), mission_limits(scenario_), scenario_.relay);
  const std::vector<uint8_t> state = mission_.checkpoint();
  if (!fresh.restore(state) || fresh.checkpoint() != state)
    throw std::logic_error("a mission's own checkpoint did not restore to itself");
  mission_ = std::move(fresh);
}

// The medium's step (who is in range among the sharing agents), then the
// exchange (the radio runs on the engine's threads).
void Engine::share(uint32_t tick) {
  for (int i = 0; i < n(); ++i) participating_[i] = shares(scenario_.sharing, alive_[i], team_[i].state());
  medium_.update(world_.positions(), participating_);
  exchange(
      radio_, tick, n(), [this](int i) -> AgentController& { return team_[i]; },
      [this](int i) { return participating_[i]; });
}

// The mission's orders of this tick, obeyed by every live agent; the
// recorder takes its snapshots before they act (discovery, closing).
void Engine::carry_out(const Orders& orders, int64_t tick) {
  if (orders.discovered) {
    recorder_.discovered(tick, mission_.target_agent(), world_);
    for (const AgentController& a : team_) recorder_.known_at_discovery(a.map());
  }
  if (orders.discovered || orders.closed)
    for (int i = 0; i < n(); ++i) accounts_[i].before_orders(orders, team_[i].energy());
  // Orders that change nothing (no command, and the relay point every
  // agent has already) leave the team alone.
  if (orders.commands() || orders.relay_point != point_in_force_) {
    point_in_force_ = orders.relay_point;
    for (int i = 0; i < n(); ++i) {
      if (!alive_[i]) continue;
      if (!obey(team_[i], orders, world_.position(i))) {
        mission_.stranded(i);  // its map knows no way home: it stays as a relay
        accounts_[i].note_stranding(recorder_.closed());
      }
    }
  }
  if (orders.closed)
    recorder_.closed(tick, mission_.closed_route(), mission_.closed_route_cost(),
                     static_cast<int>(orders.release.size()), world_);
  check_mirror(orders);
}

// The mission's mirror of the states must be the controllers' truth: the
// relay process of the emulation runs on that mirror alone. Checked
// wherever a state can change: on orders with commands, and outside the
// search (flying home ends by itself). A search without commands changes
// no state, and a divergence would outlast it to the next check.
void Engine::check_mirror(const Orders& orders) const {
  if (!orders.commands() && mission_.phase() == Phase::Search) return;
  for (int i = 0; i < n(); ++i) {
    if (mission_.states()[i] != team_[i].state())
      throw std::logic_error("mission state mirror diverged for agent " + std::to_string(i));
  }
}

// The first map to leave the 16-bit form names the run's storage: checked
// after every tick until one has.
void Engine::note_map_storage(int64_t tick) {
  if (storage_.widened_at_tick >= 0) return;
  for (const auto& a : team_) {
    if (!a.map().wide()) continue;
    storage_.widened_at_tick = a.map().widening().stamp == 0 ? 0 : tick;  // stamp 0: wide from the start
    storage_.widened_because = a.map().widening().reason;
    return;
  }
}

RunResult Engine::run() {
  int64_t tick = 0;
  bool everyone_gone = false;
  while (mission_.phase() != Phase::Done) {
    ++tick;
    const auto t = static_cast<uint32_t>(tick);
    if (cuts_.any()) use_links(cuts_.at(tick));
    move(t);
    if (scenario_.sharing) share(t);
    if (options_.on_tick) {
      if (!scenario_.sharing) participating_.assign(n(), false);
      options_.on_tick(tick, world_.positions(), participating_);
    }
    const Orders orders = mission_.after_tick(tick, world_.positions(), alive_, reports_);
    carry_out(orders, tick);
    note_map_storage(tick);
    if (!faults_.empty() && act_on_faults(orders, tick)) {
      everyone_gone = true;
      break;
    }
    if (options_.progress && options_.progress_every > 0 && tick % options_.progress_every == 0) {
      Progress p;
      p.tick = tick;
      p.phase = mission_.phase();
      const auto& st = mission_.states();
      p.searching = static_cast<int>(std::count(st.begin(), st.end(), AgentState::Searching));
      p.coverage = world_.coverage();
      options_.progress(p);
    }
  }
  if (options_.on_end) options_.on_end(team_);
  for (int i = 0; i < n(); ++i) {
    AgentAccount& a = accounts_[i];
    a.state = team_[i].state();
    a.energy = team_[i].energy();
    a.return_energy = team_[i].return_energy();
    a.alive = alive_[i];
  }
  const MissionOutcome outcome{mission_.end_reason(), mission_.stopped_count(), mission_.repairs()};
  RunResult::Messages messages;
  messages.sent = radio_.sent();
  messages.bytes = radio_.bytes();
  RunResult r = recorder_.finish(tick, everyone_gone ? "every agent is gone" : "", outcome, accounts_, messages,
                                 world_, mission_.states());
  r.faults = std::move(faults_);
  r.engine = storage_;
  r.engine.map_storage = storage_.widened_at_tick >= 0 ? "32-bit" : "16-bit";
  return r;
}

}  // namespace

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  Engine engine(scenario, options);
  return engine.run();
}

}  // namespace antsar
