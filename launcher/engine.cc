#include "launcher/engine.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "agent/controller.h"
#include "launcher/medium.h"
#include "launcher/mission.h"
#include "launcher/team.h"
#include "launcher/world_state.h"
#include "world/complexity.h"
#include "world/link_table.h"
#include "world/radio.h"

namespace antsar {
namespace {

// Catch-up payloads one agent sends this tick: newcomer k gets
// entries[starts[k]..end).
struct Outbox {
  std::vector<PheromoneEntry> entries;
  std::vector<uint32_t> starts;  // one per newcomer
};

class Engine {
 public:
  Engine(const Scenario& s, const RunOptions& o)
      : scenario_(s), options_(o), grid_(scenario_grid(s)), links_(grid_, s.radio),
        beacon_(beacon_field(grid_, s.radio)), world_(grid_, beacon_, s.agents),
        team_(make_team(s, grid_, beacon_)), medium_(links_, s.agents),
        mission_(links_, grid_.base(), grid_.target(), s.agents, s.max_ticks, last_phase(s.stop_after)),
        alive_(s.agents, true), participating_(s.agents, true), dirs_(s.agents), outbox_(s.agents) {
    medium_.update(world_.positions(), participating_);  // tick 0: everyone at S
  }

  RunResult run();

 private:
  int n() const { return scenario_.agents; }
  void move(uint32_t tick);
  void share(uint32_t tick);
  void carry_out(const Orders& orders, int64_t tick);
  double team_energy() const {
    double e = 0;
    for (const auto& a : team_) e += a.energy();
    return e;
  }

  const Scenario& scenario_;
  const RunOptions& options_;
  Grid grid_;
  LinkTable links_;
  Eigen::ArrayXXd beacon_;
  WorldState world_;
  std::vector<AgentController> team_;
  Medium medium_;
  Mission mission_;
  std::vector<bool> alive_, participating_;
  std::vector<Dir> dirs_;
  std::vector<Outbox> outbox_;
  RunResult r_;
  double energy_at_discovery_ = 0, energy_at_close_ = 0;
  std::vector<double> energy_before_return_;
};

void Engine::move(uint32_t tick) {
  const int threads = options_.threads;
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
  for (int i = 0; i < n(); ++i) dirs_[i] = team_[i].decide(world_.sense(i));
  for (int i = 0; i < n(); ++i) {
    if (team_[i].state() != AgentState::Home) dirs_[i] = world_.apply(i, dirs_[i]);
  }
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
  for (int i = 0; i < n(); ++i) team_[i].moved(dirs_[i], world_.position(i), tick);
}

// Own deposits to everyone in range; catch-ups to peers that just came into
// range. Payloads are built from post-deposit maps before anyone merges, so
// the outcome does not depend on the order of delivery.
void Engine::share(uint32_t tick) {
  for (int i = 0; i < n(); ++i) participating_[i] = alive_[i] && team_[i].state() == AgentState::Searching;
  medium_.update(world_.positions(), participating_);
  const int threads = options_.threads;
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
  for (int i = 0; i < n(); ++i) {
    Outbox& box = outbox_[i];
    box.entries.clear();
    team_[i].catch_up(medium_.newcomers(i), tick, box.entries, box.starts);
  }
  int64_t dropped = 0;
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static) reduction(+ : dropped)
  for (int j = 0; j < n(); ++j) {
    for (int i : medium_.neighbours(j)) {
      const PheromoneEntry e = team_[i].last_deposit();
      dropped += team_[j].receive({&e, 1}, tick);
    }
    for (int i : medium_.newcomers(j)) {
      auto list = medium_.newcomers(i);
      const auto k = std::lower_bound(list.begin(), list.end(), j) - list.begin();
      const Outbox& box = outbox_[i];
      dropped += team_[j].receive(
          std::span<const PheromoneEntry>(box.entries.data() + box.starts[k], box.entries.size() - box.starts[k]),
          tick);
    }
  }
  for (int i = 0; i < n(); ++i) {
    if (!medium_.neighbours(i).empty()) {
      ++r_.messages.sent;
      r_.messages.bytes += message_bytes(1);
    }
    const Outbox& box = outbox_[i];
    for (uint32_t start : box.starts) {
      ++r_.messages.sent;
      r_.messages.bytes += message_bytes(static_cast<int64_t>(box.entries.size() - start));
    }
  }
  r_.messages.dropped += dropped;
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
  for (int i = 0; i < n(); ++i) {
    if (!obey(team_[i], orders, world_.position(i))) {
      mission_.stranded(i);  // its map knows no way home: it stays as a relay
      ++r_.ret.stranded;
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
  const ChainBuilder& chain = mission_.chain();
  r_.phase2.closed = true;
  r_.phase2.ticks = tick - mission_.discovery_tick();
  r_.phase2.route = chain.route();
  r_.phase2.hops = static_cast<int>(chain.route().size());
  r_.phase2.cost = chain.route_cost();
  r_.phase2.stopped = mission_.stopped_count();
  r_.phase2.energy = energy_at_close_ - energy_at_discovery_;
  for (int a : chain.route()) r_.phase2.route_cells.push_back(world_.position(a));
}

RunResult Engine::run() {
  int64_t tick = 0;
  while (mission_.phase() != Phase::Done) {
    ++tick;
    const auto t = static_cast<uint32_t>(tick);
    move(t);
    if (scenario_.sharing) share(t);
    carry_out(mission_.after_tick(tick, world_.positions(), alive_), tick);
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
  r_.reason = mission_.reason();
  r_.ok = r_.reason == "ok";
  if (r_.phase2.closed) {
    r_.ret.ticks = tick - mission_.closed_tick();
    for (int i = 0; i < n(); ++i) {
      const double spent = team_[i].energy() - energy_before_return_[i];
      if (team_[i].state() == AgentState::Holding) r_.ret.hover_energy += spent;
      r_.ret.energy += team_[i].return_energy();
    }
  }
  r_.total_energy = team_energy();
  finish_result(r_, scenario_, grid_, world_.positions(), world_.visits());
  return r_;
}

}  // namespace

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  Engine engine(scenario, options);
  return engine.run();
}

}  // namespace antsar
