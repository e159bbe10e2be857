// antsar-relay: the relay process of the emulation. It reads the world's
// ticks (true positions, who is alive), runs the mission (discovery, the
// depth-guided chain, Dijkstra, release) and publishes each tick's orders.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <spdlog/spdlog.h>

#include "launcher/radio_cuts.h"
#include "launcher/emulation/protocol.h"
#include "launcher/team.h"
#include "world/link_table.h"
#include "world/radio.h"

using namespace antsar;
using namespace antsar::emu;

namespace {

// What the relay drops or misses, reported with every orders sample.
struct Counters {
  uint64_t bad_reports = 0, missing_reports = 0, bad_ticks = 0;  // bad_ticks: logged only
};

void publish(dds::Writer<antsar_Orders>& w, uint64_t run, int64_t tick, const Mission& m, const Orders& o,
             const Counters& c) {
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
  const std::string reason = m.reason();
  dds::borrow(msg.reason, reason);
  msg.reports_rejected = c.bad_reports;
  msg.reports_missing = c.missing_reports;
  msg.has_point = o.relay_point.has_value();
  if (o.relay_point) {
    msg.point_x = static_cast<int16_t>(o.relay_point->x);
    msg.point_y = static_cast<int16_t>(o.relay_point->y);
  }
  w.write(msg);
}

// Takes the HomeReports that have come in; in lockstep, waits until every
// live agent that is searching or stopped has reported for `tick`, or the
// deadline passes. Returns how many of those have no report of `tick`.
int await_reports(dds::Reader<antsar_HomeReports>& in, ReportTable& table, const Mission& mission,
                  const std::vector<bool>& alive, const ProcessOptions& opt, const Scenario& s, const Grid& grid,
                  int64_t tick, Senders& senders, uint64_t& bad) {
  const bool lockstep = opt.clock == Clock::Lockstep;
  // Agents report after the tick's pheromone exchange, which may itself wait
  // timeout_ms: give them as long as the world gives the relay.
  const auto deadline = after_ms(lockstep ? opt.orders_wait_ms() : 0);
  const bool repairing = mission.phase() == Phase::Repair;
  auto missing = [&] {
    int m = 0;
    for (int a = 0; a < s.agents; ++a) {
      const AgentState st = mission.states()[a];
      // In a repair the agents flying home report too (replacements); those
      // called out are searching.
      const bool asked = st == AgentState::Searching || st == AgentState::Stopped ||
                         (repairing && st == AgentState::Returning);
      m += alive[a] && asked && table.reported(a) != tick;
    }
    return m;
  };
  while (true) {
    in.take([&](const antsar_HomeReports& m, const dds::SampleInfo& info) {
      // Only the process of ids first.. may report for them (its writer's
      // partition says which it is).
      const std::optional<Senders::Sender> from = senders.of(in, info.publication);
      if ((!from || from->first != m.first || !table.take(m, opt.run, tick, grid.width(), grid.height())) && ++bad <= 10)
        spdlog::warn("antsar-relay: dropped a malformed or foreign HomeReports sample (run {}, tick {}, first {}, {} "
                     "entries)", m.run, m.tick, m.first, m.agents._length);
    });
    const int left = missing();
    if (left == 0 || Clk::now() >= deadline) return left;
    in.wait_until(std::min(deadline, after_ms(100)));
    watch_parent(opt.parent_pid);
  }
}

int run(const ProcessOptions& opt, int per_process) {
  const Scenario s = opt.scenario();
  const Grid grid = scenario_grid(s);
  const LinkTable links(grid, s.radio);
  Mission mission(links, grid.base(), grid.target(), s.agents, mission_limits(s), s.relay);
  RadioCuts cuts(links, s.faults);  // the relay graph's links under the schedule's cuts
  ReportTable reports(s.agents, per_process);
  Counters counters;

  dds::Participant p = make_participant(opt, Role::Relay);
  dds::Topic<antsar_WorldTick> tick_topic(p);
  dds::Topic<antsar_Orders> orders_topic(p);
  dds::Topic<antsar_AgentStatus> status_topic(p);
  dds::Topic<antsar_HomeReports> reports_topic(p);
  dds::Reader<antsar_WorldTick> ticks(p, tick_topic, dds::topic_qos::lockstep_reader(dds::topic_qos::tick()));
  dds::Reader<antsar_HomeReports> home_in(p, reports_topic,
                                          dds::topic_qos::lockstep_reader(dds::topic_qos::home_reports()).partition(kAnySender));
  dds::Writer<antsar_Orders> orders(p, orders_topic);
  dds::Writer<antsar_AgentStatus> status(p, status_topic, dds::topic_qos::agent_status().partition(kRelayPartition));
  Senders senders;  // whose HomeReports are whose

  // A writer delivers only to readers it has matched itself: wait until the
  // world and every agent process can hear the orders before saying ready.
  // Two seconds past the world's own deadline: when a process never comes,
  // the world (which knows which) is the one that says so.
  const auto startup = std::chrono::milliseconds(opt.startup_ms + 2000);
  if (!orders.wait_for_readers(static_cast<uint32_t>(opt.processes) + 1, startup) ||
      !ticks.wait_for_writers(1, startup) || !home_in.wait_for_writers(static_cast<uint32_t>(opt.processes), startup))
    throw std::runtime_error("the world and the agents were not all matched within --startup-ms");
  antsar_AgentStatus ready{};
  ready.id = kRelayStatusId;
  ready.pid = static_cast<uint32_t>(getpid());
  ready.run = opt.run;
  status.write(ready);

  std::vector<Cell> pos(s.agents);
  std::vector<bool> alive(s.agents, true);
  int64_t last = 0;
  auto deadline = after_ms(opt.startup_ms);
  while (true) {
    watch_parent(opt.parent_pid);
    if (!ticks.wait_until(std::min(deadline, after_ms(500)))) {
      if (Clk::now() > deadline) {
        spdlog::error("antsar-relay: no tick from the world for {} ms; giving up", opt.startup_ms);
        return 1;
      }
      continue;
    }
    bool done = false;
    ticks.take([&](const antsar_WorldTick& t, const dds::SampleInfo&) {
      if (done || t.run != opt.run || t.tick <= last) return;
      if (t.phase == static_cast<uint8_t>(Phase::Done)) {
        done = true;
        return;
      }
      if (!emu::valid_world_tick(t, 0, s.agents, s.agents, grid.width(), grid.height())) {
        ++counters.bad_ticks;
        spdlog::warn("antsar-relay: dropped a malformed world tick (tick {})", t.tick);
        return;
      }
      for (const auto& a : dds::view(t.agents)) {
        pos[a.id] = {a.x, a.y};
        alive[a.id] = a.alive;
      }
      last = t.tick;
      senders.learn(home_in);
      if (mission.wants_reports(pos, alive)) {
        const int missing =
            await_reports(home_in, reports, mission, alive, opt, s, grid, t.tick, senders, counters.bad_reports);
        if (missing > 0) {
          counters.missing_reports += static_cast<uint64_t>(missing);
          spdlog::warn("antsar-relay: tick {}: {} agents' reports missing (taken as no way home)", t.tick, missing);
        }
      }
      if (cuts.any()) mission.relink(cuts.at(t.tick));
      const Orders o = mission.after_tick(t.tick, pos, alive, reports);
      publish(orders, opt.run, t.tick, mission, o, counters);
      emu::act_on_faults(s, Role::Relay, 0, 0, t.tick, o.discovered, o.closed, "antsar-relay");
    });
    if (done) break;
    deadline = after_ms(std::max(opt.timeout_ms * 4, 30000));
  }
  orders.wait_for_acks(std::chrono::seconds(2));
  if (counters.bad_reports > 0 || counters.missing_reports > 0 || counters.bad_ticks > 0)
    spdlog::warn("antsar-relay: {} malformed report samples and {} malformed world ticks dropped, {} agent reports "
                 "missing in all",
                 counters.bad_reports, counters.bad_ticks, counters.missing_reports);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"antsar-relay: runs Phase II (depth-guided chain, Dijkstra) of an emulation run; started by antsar run"};
  ProcessOptions opt;
  opt.add_to(app);
  int per_process = 1;
  app.add_option("--agents-per-process", per_process, "agents per agent process (ids in blocks of this size)")
      ->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);
  try {
    watch_parent(opt.parent_pid);
    return run(opt, per_process);
  } catch (const std::exception& e) {
    return exit_on("antsar-relay", e);
  }
}
