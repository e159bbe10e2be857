#include "launcher/nodes/relay_node.h"

#include <unistd.h>

#include <algorithm>
#include <spdlog/spdlog.h>

#include "launcher/sim/team.h"

namespace antsar::emu {

RelayNode::RelayNode(const ProcessOptions& opt, int per_process, int resume)
    : opt_(opt),
      s_(opt.scenario()),
      grid_(scenario_grid(s_)),
      links_(grid_, s_.radio),
      mission_(links_, grid_.base(), grid_.target(), s_.agents, mission_limits(s_), s_.relay),
      cuts_(links_, s_.faults),
      reports_(s_.agents, per_process),
      p_(make_participant(opt, Role::Relay)),
      tick_topic_(p_),
      orders_topic_(p_),
      status_topic_(p_),
      reports_topic_(p_),
      checkpoint_topic_(p_),
      ticks_(p_, tick_topic_, dds::topic_qos::lockstep_reader(dds::topic_qos::tick()), opt_.copies()),
      home_in_(p_, reports_topic_, dds::topic_qos::lockstep_reader(dds::topic_qos::home_reports()).partition(kAnySender),
               opt_.copies()),
      orders_(p_, orders_topic_, dds::topic_qos::orders(), opt_.copies()),
      world_orders_(p_, orders_topic_, dds::topic_qos::orders().partition(kWorldOrders), opt_.copies()),
      status_(p_, status_topic_, dds::topic_qos::agent_status().partition(kRelayPartition)),
      pos_(s_.agents),
      alive_(s_.agents, true),
      resume_(resume),
      with_state_(count_of(s_.faults, FaultSpec::Kind::RestartRelay) > 0) {}

void RelayNode::take_up() {
  dds::Reader<antsar_RelayCheckpoint> in(p_, checkpoint_topic_);
  const auto deadline = after_ms(opt_.startup_ms);
  while (true) {
    bool done = false;
    in.take([&](const antsar_RelayCheckpoint& c, const dds::SampleInfo&) {
      if (done || c.run != opt_.run || c.restart != static_cast<uint32_t>(resume_)) return;
      const std::span<const uint8_t> state(c.mission_state._buffer, c.mission_state._length);
      if (!state.empty() && !mission_.restore(state))
        throw std::runtime_error("the world's checkpoint of the relay (tick " + std::to_string(c.tick) +
                                 ") is not a state of this run's mission");
      last_ = c.tick;
      counters_.bad_reports = c.reports_rejected;
      counters_.missing_reports = c.reports_missing;
      done = true;
    });
    if (done) break;
    if (Clk::now() > deadline) throw std::runtime_error("no checkpoint of the relay from the world within --startup-ms");
    in.wait_until(std::min(deadline, after_ms(100)));
    watch_parent(opt_.parent_pid);
  }
  spdlog::info("antsar-relay: restarted; taking up after tick {} (phase {})", last_, phase_name(mission_.phase()));
}

void RelayNode::say_ready() {
  // A writer delivers only to readers it has matched itself: wait until the
  // world and every agent process can hear the orders before saying ready.
  // Two seconds past the world's own deadline: when a process never comes,
  // the world (which knows which) is the one that says so.
  const auto startup = std::chrono::milliseconds(opt_.startup_ms + 2000);
  if (!orders_.wait_for_readers(static_cast<uint32_t>(opt_.processes) + 1, startup) ||
      !world_orders_.wait_for_readers(1, startup) ||
      !ticks_.wait_for_writers(1, startup) || !home_in_.wait_for_writers(static_cast<uint32_t>(opt_.processes), startup))
    throw std::runtime_error("the world and the agents were not all matched within --startup-ms");
  // Copies' twin endpoints only now: their discovery does not slow the
  // reliable endpoints' (under loss it could stall it).
  ticks_.start_copies(p_);
  orders_.start_copies(p_);
  world_orders_.start_copies(p_);
  home_in_.start_copies(p_);
  antsar_AgentStatus ready{};
  ready.id = kRelayStatusId;
  ready.pid = static_cast<uint32_t>(getpid());
  ready.run = opt_.run;
  status_.write(ready);
}

int RelayNode::await_reports(int64_t tick) {
  const bool lockstep = opt_.clock == Clock::Lockstep;
  // Agents report after the tick's pheromone exchange, which may itself wait
  // timeout_ms: give them as long as the world gives the relay.
  const auto deadline = after_ms(lockstep ? opt_.orders_wait_ms() : 0);
  const bool repairing = mission_.phase() == Phase::Repair;
  auto missing = [&] {
    int m = 0;
    for (int a = 0; a < s_.agents; ++a) {
      const AgentState st = mission_.states()[a];
      // In a repair the agents flying home report too (replacements); those
      // called out are searching.
      const bool asked = st == AgentState::Searching || st == AgentState::Stopped ||
                         (repairing && st == AgentState::Returning);
      m += alive_[a] && asked && reports_.reported(a) != tick;
    }
    return m;
  };
  while (true) {
    home_in_.take([&](const antsar_HomeReports& m, const dds::SampleInfo& info) {
      // Only the process of ids first.. may report for them (its writer's
      // partition says which it is).
      const std::optional<Senders::Sender> from = senders_.of(home_in_, info.publication);
      if ((!from || from->first != m.first || !reports_.take(m, opt_.run, tick, grid_.width(), grid_.height())) &&
          ++counters_.bad_reports <= 10)
        spdlog::warn("antsar-relay: dropped a malformed or foreign HomeReports sample (run {}, tick {}, first {}, {} "
                     "entries)", m.run, m.tick, m.first, m.agents._length);
    });
    const int left = missing();
    if (left == 0 || Clk::now() >= deadline) return left;
    home_in_.wait_until(std::min(deadline, after_ms(100)));
    watch_parent(opt_.parent_pid);
  }
}

bool RelayNode::on_tick(const antsar_WorldTick& t) {
  if (t.phase == static_cast<uint8_t>(Phase::Done)) return false;
  if (!emu::valid_world_tick(t, 0, s_.agents, s_.agents, grid_.width(), grid_.height())) {
    ++counters_.bad_ticks;
    spdlog::warn("antsar-relay: dropped a malformed world tick (tick {})", t.tick);
    return true;
  }
  for (const auto& a : dds::view(t.agents)) {
    pos_[a.id] = {a.x, a.y};
    alive_[a.id] = a.alive;
  }
  last_ = t.tick;
  senders_.learn(home_in_);
  if (mission_.wants_reports(pos_, alive_)) {
    const int missing = await_reports(t.tick);
    if (missing > 0) {
      counters_.missing_reports += static_cast<uint64_t>(missing);
      spdlog::warn("antsar-relay: tick {}: {} agents' reports missing (taken as no way home)", t.tick, missing);
    }
  }
  if (cuts_.any()) mission_.relink(cuts_.at(t.tick));
  const Orders o = mission_.after_tick(t.tick, pos_, alive_, reports_);
  // Without reports due, in lockstep, the world carries the orders on in
  // its deliveries (one sample a process less a tick): they go to it alone.
  auto& to = opt_.clock == Clock::Lockstep && !t.reports_due ? world_orders_ : orders_;
  sent_.sample.reset();
  sent_.msg = orders_msg(t.tick, mission_, o, counters_.bad_reports, counters_.missing_reports, with_state_);
  sent_.sample.emplace(sent_.msg, opt_.run);
  sent_.to = &to;
  sent_.stamp = to.write(sent_.sample->sample());
  // A fault that ends this relay acts once the world has its orders (and
  // with them the state a new relay takes up from).
  for (const FaultSpec& f : s_.faults)
    if (f.process == FaultSpec::Process::Relay && f.kind != FaultSpec::Kind::Pause && f.due(t.tick, o.discovered, o.closed))
      to.wait_for_acks(std::chrono::seconds(2));
  emu::act_on_faults(s_, Role::Relay, 0, 0, t.tick, o.discovered, o.closed, "antsar-relay");
  return true;
}

int RelayNode::run() {
  if (resume_ > 0) take_up();
  say_ready();
  int silence_ms = opt_.startup_ms;  // before the first tick; then silence_after_tick_ms()
  auto deadline = after_ms(silence_ms);
  bool done = false;
  while (!done) {
    watch_parent(opt_.parent_pid);
    if (!ticks_.wait_until(std::min(deadline, after_ms(500)))) {
      if (Clk::now() > deadline) {
        spdlog::error("antsar-relay: no tick from the world for {} ms; giving up", silence_ms);
        return 1;
      }
      continue;
    }
    ticks_.take([&](const antsar_WorldTick& t, const dds::SampleInfo&) {
      if (done || t.run != opt_.run || t.tick <= last_) return;
      done = !on_tick(t);
    });
    if (ticks_.asked() != asked_seen_) {  // the world still waits for the last orders
      asked_seen_ = ticks_.asked();
      if (sent_.sample) sent_.to->again(sent_.sample->sample(), sent_.stamp);
    }
    silence_ms = opt_.silence_after_tick_ms();
    deadline = after_ms(silence_ms);
  }
  orders_.wait_for_acks(std::chrono::seconds(2));
  world_orders_.wait_for_acks(std::chrono::seconds(2));
  if (counters_.bad_reports > 0 || counters_.missing_reports > 0 || counters_.bad_ticks > 0)
    spdlog::warn("antsar-relay: {} malformed report samples and {} malformed world ticks dropped, {} agent reports "
                 "missing in all",
                 counters_.bad_reports, counters_.bad_ticks, counters_.missing_reports);
  return 0;
}

}  // namespace antsar::emu
