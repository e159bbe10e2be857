#include "launcher/sim/engine.h"

#include <algorithm>
#include <stdexcept>
#include <string>


#include "agent/controller.h"
#include "launcher/sim/fault_schedule.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/radio_cuts.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/team.h"
#include "launcher/sim/world_state.h"
#include "world/complexity.h"
#include "world/link_table.h"
#include "world/radio.h"

namespace antsar {
namespace {


// The two largest deposits of this tick in one cell, and whose the largest is.
struct CellDeposits {
  float first = -1.0f, second = -1.0f;  // -1: none (map values are >= 0)
  int agent = -1;
};

class Engine {
 public:
  Engine(const Scenario& s, const RunOptions& o)
      : scenario_(s), options_(o), grid_(scenario_grid(s)), links_(grid_, s.radio),
        cuts_(links_, s.faults), beacon_(beacon_field(grid_, s.radio)), world_(grid_, beacon_, s.agents),
        team_(make_team(s, grid_, beacon_, o.wide_maps, o.plain_map_layout)), medium_(links_, s.agents),
        mission_(links_, grid_.base(), grid_.target(), s.agents, mission_limits(s), s.relay),
        reports_([this](int id) { return id >= 0 && id < n() ? &team_[id] : nullptr; }),
        alive_(s.agents, true), participating_(s.agents, true), dirs_(s.agents), deposits_(grid_.size()),
        placed_(s.agents, 0), cursors_(static_cast<size_t>(s.agents) * s.agents, 0) {
    for (const FaultSpec& f : s.faults)
      if (f.needs_processes())
        throw ScenarioError("faults: '" + format_fault(f) + "' acts on processes or DDS messages: antsar run only");
    r_.faults = fault_records(s);
    inbox_.reserve(team_.size());
    for (const auto& a : team_) inbox_.emplace_back(a.map());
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
  bool act_on_faults(const Orders& orders, int64_t tick);
  void restart(const FaultSpec& f, RunResult::FaultRecord& rec);
  void use_links(const LinkTable& links) {
    medium_.relink(links);
    mission_.relink(links);
  }
  void note_map_storage(int64_t tick);
  double team_energy() const {
    double e = 0;
    for (const auto& a : team_) e += a.energy();
    return e;
  }

  const Scenario& scenario_;
  const RunOptions& options_;
  Grid grid_;
  LinkTable links_;
  RadioCuts cuts_;  // the links of each tick under the schedule's cuts
  Eigen::ArrayXXd beacon_;
  WorldState world_;
  std::vector<AgentController> team_;
  Medium medium_;
  Mission mission_;
  ControllerReports reports_;
  std::vector<bool> alive_, participating_;
  bool any_dead_ = false;  // a kill fault has acted
  std::vector<Dir> dirs_;
  std::vector<PheromoneInbox> inbox_;     // per receiver: what it is offered this tick
  std::vector<int64_t> sizes_;            // per receiver: bytes of the catch-ups it was sent
  std::vector<CellDeposits> deposits_;    // per grid cell, this tick
  std::vector<int> deposit_cells_;        // cells with a deposit this tick
  std::vector<std::pair<uint32_t, int>> order_;  // (Morton code of the cell, id) of this tick's sharers
  std::vector<uint32_t> placed_;  // per agent: the last tick it was in order_ (0: never)
  // Every pair's exchange record (the stamp of its last catch-up), row j
  // holding what j's senders keep of j: a receiver's loop reads one row.
  std::vector<uint32_t> cursors_;
  std::optional<Cell> point_in_force_;  // the relay point every agent has been given
  RunResult r_;
  double energy_at_discovery_ = 0, energy_at_close_ = 0;
  std::vector<double> energy_before_return_;
};

// fn(i) for every agent, on `threads` threads (each agent's work touches
// only its own state). One thread calls no OpenMP at all: a serial parallel
// region still costs a microsecond, several times a tick.
template <class Fn>
void for_each_agent(int n, int threads, Fn fn) {
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) fn(i);
}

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
  for (size_t k = 0; k < r_.faults.size(); ++k) {
    RunResult::FaultRecord& rec = r_.faults[k];
    const FaultSpec& f = scenario_.faults[k];
    if (rec.tick < 0 && f.kind == FaultSpec::Kind::Cut && f.holds(tick)) rec.tick = tick;  // the window began
    if (rec.tick >= 0 || !f.due(tick, orders.discovered, orders.closed)) continue;
    rec.tick = tick;
    if (f.kind == FaultSpec::Kind::Restart) {
      restart(f, rec);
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
    inbox_[a] = PheromoneInbox(c.map());
    for (int j = 0; j < n(); ++j) cursors_[static_cast<size_t>(j) * n() + a] = 0;
    alive_[a] = true;
    back.push_back(a);
  }
  if (f.agents.empty()) rec.agents = back;
  rec.restarted = static_cast<int>(back.size());
}

// Own deposits to everyone in range; catch-ups to peers that just came into
// range (SPEC section 3). Every payload is read from the post-deposit maps
// before anyone merges, so the outcome does not depend on the order of
// delivery. No payload is built: each receiver's inbox is raised, tile by
// tile, to what its peers would send (the deposits heard at one cell reduce
// to their maximum; a catch-up offers the sender's cells changed since the
// pair's last exchange), then merged; the maps and the message counts are
// those of sending every payload in full.
void Engine::share(uint32_t tick) {
  for (int i = 0; i < n(); ++i) participating_[i] = shares(scenario_.sharing, alive_[i], team_[i].state());
  medium_.update(world_.positions(), participating_);
  for (int i = 0; i < n(); ++i) {
    if (!participating_[i]) continue;
    const PheromoneEntry e = team_[i].last_deposit();
    CellDeposits& d = deposits_[e.cell];
    if (d.agent < 0) deposit_cells_.push_back(static_cast<int>(e.cell));
    if (e.value > d.first) {
      d.second = d.first;
      d.first = e.value;
      d.agent = i;
    } else if (e.value > d.second) {
      d.second = e.value;
    }
  }
  // Per receiver: what it hears (reads the others' maps, writes its inbox
  // and, for each newcomer, that pair's exchange record in the sender).
  sizes_.assign(n(), 0);
  // Receivers in the Morton order of their cells: neighbours' catch-ups come
  // from the same few senders, whose maps then stay in cache. Every
  // receiver's outcome is independent of the order.
  // Agents move a cell a tick, so last tick's order is nearly sorted: it is
  // kept (minus those no longer sharing, plus new ones) and insertion-sorted.
  size_t kept = 0;
  for (auto& [code, j] : order_) {
    if (!participating_[j] || placed_[j] != tick - 1) continue;
    placed_[j] = tick;
    order_[kept++] = {morton_code(world_.position(j)), j};
  }
  order_.resize(kept);
  for (int j = 0; j < n(); ++j) {
    if (participating_[j] && placed_[j] != tick) {
      placed_[j] = tick;
      order_.push_back({morton_code(world_.position(j)), j});
    }
  }
  for (size_t k = 1; k < order_.size(); ++k) {
    const auto x = order_[k];
    size_t m = k;
    for (; m > 0 && x < order_[m - 1]; --m) order_[m] = order_[m - 1];
    order_[m] = x;
  }
  for_each_agent(static_cast<int>(order_.size()), options_.threads, [&](int k) {
    const int j = order_[k].second;
    PheromoneInbox& inbox = inbox_[j];
    if (k + 1 < static_cast<int>(order_.size())) {  // the next receiver's exchange records, ahead of need
      const int next = order_[k + 1].second;
      const uint32_t* row = cursors_.data() + static_cast<size_t>(next) * n();
      for (int i : medium_.newcomers(next)) {
        __builtin_prefetch(row + i);
        team_[i].map().prefetch();
      }
    }
    int64_t b = 0;
    uint32_t* row = cursors_.data() + static_cast<size_t>(j) * n();
    for (int i : medium_.newcomers(j)) b += message_bytes(InProcessExchange::offer_kept(team_[i], row[i], tick, inbox));
    sizes_[j] = b;
  });
  int64_t sent = 0, bytes = 0;
  for (int j = 0; j < n(); ++j) {
    if (!participating_[j]) continue;
    sent += static_cast<int64_t>(medium_.newcomers(j).size());
    bytes += sizes_[j];
  }
  for_each_agent(static_cast<int>(order_.size()), options_.threads, [&](int k) {
    const int j = order_[k].second;
    AgentController& a = team_[j];
    InProcessExchange::take(a, inbox_[j], tick);
    // The deposits heard, from this tick's record of them (the maps have
    // been read): only occupied cells in range can have one.
    for (int c : medium_.occupied_in_range(j)) {
      const CellDeposits& d = deposits_[c];
      InProcessExchange::hear(a, static_cast<uint32_t>(c), d.agent == j ? d.second : d.first, tick);  // never one's own deposit
    }
  });
  for (int c : deposit_cells_) deposits_[c] = CellDeposits{};
  deposit_cells_.clear();
  for (int i = 0; i < n(); ++i) {
    if (!medium_.heard(i)) continue;
    ++sent;
    bytes += message_bytes(1);
  }
  r_.messages.sent += sent;
  r_.messages.bytes += bytes;
}

void Engine::carry_out(const Orders& orders, int64_t tick) {
  if (orders.discovered) {
    r_.found = true;
    r_.phase1.ticks = tick;
    r_.phase1.team_steps = world_.team_steps();
    r_.phase1.team_energy = energy_at_discovery_ = team_energy();
    r_.phase1.coverage = world_.coverage();
    r_.phase1.mapped_coverage = mapped_coverage(team_, grid_);
    r_.phase1.target_agent = mission_.target_agent();
  }
  if (orders.closed) energy_at_close_ = team_energy();
  // Orders that change nothing (no command, and the relay point every
  // agent has already) leave the team alone.
  if (orders.commands() || orders.relay_point != point_in_force_) {
    point_in_force_ = orders.relay_point;
    for (int i = 0; i < n(); ++i) {
      if (!alive_[i]) continue;
      if (!obey(team_[i], orders, world_.position(i))) {
        mission_.stranded(i);  // its map knows no way home: it stays as a relay
        ++r_.ret.stranded;
      }
    }
  }
  // The mission's mirror of the states must be the controllers' truth: the
  // relay process of the emulation runs on that mirror alone.
  for (int i = 0; i < n(); ++i) {
    if (mission_.states()[i] != team_[i].state())
      throw std::logic_error("mission state mirror diverged for agent " + std::to_string(i));
  }
  if (!orders.closed) return;
  r_.ret.released = static_cast<int>(orders.release.size()) - r_.ret.stranded;
  energy_before_return_.resize(n());
  for (int i = 0; i < n(); ++i) energy_before_return_[i] = team_[i].energy();
  r_.phase2.closed = true;
  r_.phase2.ticks = tick - mission_.discovery_tick();
  r_.phase2.route = mission_.closed_route();
  r_.phase2.hops = static_cast<int>(r_.phase2.route.size());
  r_.phase2.cost = mission_.closed_route_cost();
  r_.phase2.stopped = mission_.stopped_count();
  r_.phase2.energy = energy_at_close_ - energy_at_discovery_;
  for (int a : r_.phase2.route) r_.phase2.route_cells.push_back(world_.position(a));
}

// The first map to leave the 16-bit form names the run's storage: checked
// after every tick until one has.
void Engine::note_map_storage(int64_t tick) {
  if (r_.engine.widened_at_tick >= 0) return;
  for (const auto& a : team_) {
    if (!a.map().wide()) continue;
    r_.engine.widened_at_tick = a.map().widening().stamp == 0 ? 0 : tick;  // stamp 0: wide from the start
    r_.engine.widened_because = a.map().widening().reason;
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
    const Orders orders = mission_.after_tick(tick, world_.positions(), alive_, reports_);
    carry_out(orders, tick);
    note_map_storage(tick);
    if (!r_.faults.empty() && act_on_faults(orders, tick)) {
      everyone_gone = true;
      break;
    }
    if (options_.progress && options_.progress_every > 0 && tick % options_.progress_every == 0) {
      Progress p;
      p.tick = tick;
      p.phase = phase_name(mission_.phase());
      const auto& st = mission_.states();
      p.searching = static_cast<int>(std::count(st.begin(), st.end(), AgentState::Searching));
      p.coverage = world_.coverage();
      options_.progress(p);
    }
  }
  r_.ticks = tick;
  r_.reason = everyone_gone ? "every agent is gone" : mission_.reason();
  r_.ok = !everyone_gone && mission_.end_reason() == MissionEnd::Ok;
  if (r_.phase2.closed) {
    r_.ret.ticks = tick - mission_.closed_tick();
    for (int i = 0; i < n(); ++i) {
      const double spent = team_[i].energy() - energy_before_return_[i];
      if (team_[i].state() == AgentState::Holding) r_.ret.hover_energy += spent;
      r_.ret.energy += team_[i].return_energy();
    }
  }
  r_.phase2.stopped = mission_.stopped_count();
  r_.total_energy = team_energy();
  r_.engine.map_storage = r_.engine.widened_at_tick >= 0 ? "32-bit" : "16-bit";
  r_.repairs = mission_.repairs();
  finish_result(r_, scenario_, grid_, world_.positions(), world_.visits(), mission_.states());
  return r_;
}

}  // namespace

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  Engine engine(scenario, options);
  return engine.run();
}

}  // namespace antsar
