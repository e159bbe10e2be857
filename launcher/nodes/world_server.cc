#include "launcher/nodes/world_server.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "launcher/sim/medium.h"
#include "launcher/sim/radio_cuts.h"
#include "launcher/sim/result.h"
#include "launcher/sim/svg.h"
#include "launcher/sim/team.h"
#include "launcher/sim/world_state.h"
#include "world/complexity.h"
#include "world/link_table.h"
#include "world/radio.h"
#include "world/text_file.h"

namespace antsar::emu {

WorldServer::WorldServer(const ProcessOptions& opt, const Scenario& s, const WorldOutputs& out)
    : opt_(opt), s_(s), out_(out), grid_(scenario_grid(s)), links_(grid_, s.radio), cuts_(links_, s.faults),
      beacon_(beacon_field(grid_, s.radio)), world_(grid_, beacon_, s.agents), medium_(links_, s.agents),
      recorder_(s, grid_), p_(make_participant(opt, Role::World)), setup_t_(p_), tick_t_(p_), move_t_(p_),
      status_t_(p_), orders_t_(p_),
      report_t_(p_), result_t_(p_), delivery_t_(p_), setup_(p_, setup_t_), ticks_(p_, tick_t_, dds::topic_qos::tick(), opt.copies()),
      moves_(p_, move_t_, opt.asked_for(dds::topic_qos::lockstep_reader(dds::topic_qos::move()).partition(kAnySender)),
             opt.copies()),
      status_(p_, status_t_, dds::topic_qos::agent_status().partitions({kAnySender, kRelayPartition})),
      orders_(p_, orders_t_, dds::topic_qos::lockstep_reader(dds::topic_qos::orders()), opt.copies()),
      world_orders_(p_, orders_t_, dds::topic_qos::lockstep_reader(dds::topic_qos::orders()).partition(kWorldOrders),
                    opt.copies()),
      reports_(p_, report_t_, dds::topic_qos::agent_report().partition(kAnySender)),
      results_(p_, result_t_),
      alive_(s.agents, true), ready_(s.agents, false), states_(s.agents, AgentState::Searching),
      move_(s.agents, Dir::Stay), have_move_(s.agents, false), last_energy_(s.agents, 0.0),
      reports_in_(s.agents), last_heard_(s.agents, Clk::now()), suspect_(s.agents, false), gone_(s.agents, false),
      pher_in_(p_, delivery_t_, opt.asked_for(dds::topic_qos::pheromone().partition(kAnySender)), opt.copies()) {
  for (int first = 0; first < n(); first += out_.per_process)
    deliver_.push_back(std::make_unique<dds::CopiedWriter<antsar_Delivery>>(
        p_, delivery_t_, dds::topic_qos::delivery().partition(delivery_partition(first)), opt.copies()));
  restart_ticks_.assign(s.faults.size(), -1);
  restarted_.resize(s.faults.size());
  restarts_ = count_of(s.faults, FaultSpec::Kind::Restart) > 0;
  if (restarts_) rejoin_t_.emplace(p_);
  if (count_of(s.faults, FaultSpec::Kind::RestartRelay) > 0) {  // the relay's checkpoints go through the world
    checkpoint_t_.emplace(p_);
    checkpoint_.emplace(p_, *checkpoint_t_);
  }
}

void WorldServer::note_foreign(int lo, int hi) {
  if (++foreign_ <= 10)
    spdlog::warn("antsar-world: dropped a sample for agents {}..{} from a writer that is not their process's", lo, hi);
}

void WorldServer::publish_setup() {
  antsar_Setup m{};
  m.run = opt_.run;
  m.width = static_cast<uint16_t>(grid_.width());
  m.height = static_cast<uint16_t>(grid_.height());
  m.base_x = static_cast<int16_t>(grid_.base().x);
  m.base_y = static_cast<int16_t>(grid_.base().y);
  m.agents = static_cast<uint16_t>(n());
  std::vector<float> prior;
  if (s_.model.model == Model::IAAB) prior = beacon_prior(grid_, beacon_, s_.model.beacon_b);
  dds::borrow(m.prior, prior);
  setup_.write(m);
}

// SIGUSR1: the launcher has appended to the deaths file.
namespace {
volatile sig_atomic_t g_deaths_told = 0;
void on_deaths_told(int) { g_deaths_told = 1; }
}  // namespace

void listen_for_deaths_signal() {
  struct sigaction sa {};
  sa.sa_handler = on_deaths_told;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGUSR1, &sa, nullptr);
}

// The launcher saw these agents' processes end: they are gone for good (a
// late sample from before the end must not make them live again, as it
// does a lost liveliness), and declared dead as soon as they are silent.
void WorldServer::take_launcher_deaths() {
  if (!g_deaths_told || out_.deaths_file.empty()) return;
  g_deaths_told = 0;
  const TextFile f = read_text_file(out_.deaths_file, 1 << 20);
  if (!f.error.empty()) {
    spdlog::warn("antsar-world: cannot read the launcher's deaths: {}", f.error);
    return;
  }
  std::istringstream in(f.text);
  size_t line = 0;
  for (std::string text; std::getline(in, text);) {
    if (line++ < deaths_taken_) continue;  // told before (a restarted process's earlier end)
    ++deaths_taken_;
    if (text == "relay") {
      relay_lost();
      continue;
    }
    int first = 0, last = -1;
    std::istringstream(text) >> first >> last;
    for (int i = std::max(0, first); i <= std::min(last, n() - 1); ++i) {
      if (gone_[i]) continue;
      gone_[i] = true;
      spdlog::info("antsar-world: the launcher says agent {}'s process ended (tick {})", i, tick_);
    }
  }
}

void WorldServer::poll_status() {
  take_launcher_deaths();
  status_.take_all([&](const antsar_AgentStatus& st, const dds::SampleInfo& info) {
    if (info.valid && st.run != opt_.run) {
      ++other_run_;  // another run's process on this domain
      return;
    }
    if (st.id == kRelayStatusId) {
      relay_ready_ = info.instance_state == dds::InstanceState::kAlive;
      if (info.valid) relay_pid_ = st.pid;
      // The relay's liveliness is gone mid-run: where its launcher is
      // another host's, this is how the world hears that a new relay comes.
      if (!relay_ready_ && running_) relay_lost();
      if (relay_waiting_ && relay_ready_ && info.valid && st.pid != dead_relay_pid_) {
        relay_waiting_ = false;
        relay_back_.back().back_ms = std::chrono::duration<double, std::milli>(Clk::now() - relay_lost_at_).count();
        spdlog::info("antsar-world: the new relay (pid {}) is ready, {:.0f} ms after the old one ended", st.pid,
                     relay_back_.back().back_ms);
      }
      return;
    }
    if (st.id >= n()) return;
    if (info.valid && !from_owner(status_, info, st.id, st.id, /*claim=*/true)) return;
    if (info.instance_state == dds::InstanceState::kAlive) {
      if (info.valid) {
        ready_[st.id] = true;
        suspect_[st.id] = false;
        last_heard_[st.id] = Clk::now();
      }
    } else if (alive_[st.id] && ready_[st.id]) {
      suspect_[st.id] = true;  // liveliness lost: dead unless it still talks
    }
  });
}

// Lost packets or a busy machine can cost a live agent its liveliness for a
// moment, so an agent is only dead when its liveliness is gone, the world is
// waiting for its move, and it has been silent for kSilenceMs, both since its
// last move and since the tick began. Called only while collecting moves.
void WorldServer::declare_deaths(Clk::time_point tick_start) {
  const auto now = Clk::now();
  if (std::chrono::duration<double, std::milli>(now - tick_start).count() < kSilenceMs) return;
  for (int i = 0; i < n(); ++i) {
    if (!(suspect_[i] || gone_[i]) || !alive_[i] || have_move_[i]) continue;
    const double silent = std::chrono::duration<double, std::milli>(now - last_heard_[i]).count();
    if (silent < kSilenceMs) continue;
    alive_[i] = false;
    suspect_[i] = false;
    ready_[i] = false;  // a restart waits for its new process to say it is ready
    deaths_.push_back(i);
    // Its process is gone: with a restart to come, a new one may claim its
    // partition (the agent's own process, started again by the launcher).
    const int first = i - i % out_.per_process, last = std::min(n(), first + out_.per_process);
    if (restarts_ && std::none_of(alive_.begin() + first, alive_.begin() + last, [](bool a) { return a; }))
      senders_.release(first);
    death_ticks_.push_back(tick_);
    death_ms_.push_back(silent);
    spdlog::warn("antsar-world: agent {} is gone ({}, silent {:.0f} ms) at tick {}", i,
                 gone_[i] ? "its process ended" : "liveliness lost", silent, tick_);
  }
}

// Restart faults due at the end of this tick: each dead agent they name
// (every dead agent, for "restart dead") whose new process has said it is
// ready (within restart_wait_ms()) is alive again, searching, where it fell;
// its process is told so by a Rejoin sample.
void WorldServer::readmit(int64_t tick) {
  const bool disc = last_orders_.tick == tick && last_orders_.orders.discovered;
  const bool closed = last_orders_.tick == tick && last_orders_.orders.closed;
  for (size_t k = 0; k < s_.faults.size(); ++k) {
    const FaultSpec& f = s_.faults[k];
    if (f.kind != FaultSpec::Kind::Restart || restart_ticks_[k] >= 0 || !f.due(tick, disc, closed)) continue;
    restart_ticks_[k] = tick;
    const auto deadline = after_ms(opt_.restart_wait_ms());
    for (int a = 0; a < n(); ++a) {
      if (!f.restarts(a) || alive_[a]) continue;
      // A new process says it is ready once it has seen its agents dead in
      // a view and the relay's orders (AgentNode::standby); one that came
      // up after this tick's were sent (a slow start, loss) sees the
      // tick's view and delivery written again, every 200 ms, as new
      // samples (the copies of an earlier write it would drop).
      const size_t p = static_cast<size_t>(a / out_.per_process);
      auto again_at = after_ms(200);
      while (!ready_[a] && Clk::now() < deadline) {
        status_.wait_until(std::min(deadline, after_ms(50)));
        poll_status();
        watch_parent(opt_.parent_pid);
        if (Clk::now() >= again_at && !ready_[a]) {
          again_at = after_ms(200);
          write_anew_to(p);
        }
      }
      if (!ready_[a]) {
        spdlog::warn("antsar-world: agent {} cannot be restarted at tick {}: no new process of it was ready within "
                     "{} ms", a, tick, opt_.restart_wait_ms());
        continue;
      }
      alive_[a] = true;
      gone_[a] = suspect_[a] = false;
      last_heard_[a] = Clk::now();
      states_[a] = AgentState::Searching;
      const int first = a - a % out_.per_process;
      auto w = rejoin_.find(first);
      if (w == rejoin_.end())
        w = rejoin_.emplace(first, dds::Writer<antsar_Rejoin>(p_, *rejoin_t_, dds::topic_qos::rejoin().partition(
                                                                                 delivery_partition(first)))).first;
      antsar_Rejoin r{};
      r.id = static_cast<uint16_t>(a);
      r.run = opt_.run;
      r.tick = static_cast<int32_t>(tick);
      r.x = static_cast<int16_t>(world_.position(a).x);
      r.y = static_cast<int16_t>(world_.position(a).y);
      r.energy = last_energy_[a];
      if (const auto& pt = last_orders_.orders.relay_point) {
        r.has_point = true;
        r.point_x = static_cast<int16_t>(pt->x);
        r.point_y = static_cast<int16_t>(pt->y);
      }
      w->second.write(r);
      restarted_[k].push_back(a);
      comebacks_.emplace_back(a, tick);
      spdlog::info("antsar-world: agent {} restarted at tick {} (fault '{}')", a, tick, format_fault(f));
    }
  }
}

void WorldServer::await_ready() {
  const auto deadline = after_ms(opt_.startup_ms);
  while (true) {
    poll_status();
    const int ready = static_cast<int>(std::count(ready_.begin(), ready_.end(), true));
    if (ready == n() && relay_ready_) break;
    if (Clk::now() > deadline) {
      // The ids that never came, as ranges ("3, 7-9"): a host that never
      // came (--roles) is then plain to see.
      std::string missing;
      for (int i = 0; i < n();) {
        if (ready_[i]) {
          ++i;
          continue;
        }
        int j = i;
        while (j + 1 < n() && !ready_[j + 1]) ++j;
        missing += (missing.empty() ? "" : ", ") + std::to_string(i) + (j > i ? "-" + std::to_string(j) : "");
        i = j + 1;
      }
      throw NotAllReady(ready < n() ? "only " + std::to_string(ready) + " of " + std::to_string(n()) +
                                          " agents ready within --startup-ms (missing: " + missing + ")"
                                    : std::string("every agent but not the relay ready within --startup-ms"));
    }
    if (out_.progress) progress(0, Phase::Search, false);
    status_.wait_until(std::min(deadline, after_ms(200)));
    watch_parent(opt_.parent_pid);
  }
  // Ready statuses arrive once the agents have matched the world's writers;
  // the world's writers must also have matched the agents' readers (a
  // writer delivers only to readers it knows), or tick 0 could be lost.
  const auto left = [&] { return left_until(deadline); };
  const auto procs = static_cast<uint32_t>(opt_.processes);
  bool matched = ticks_.wait_for_readers(1, left()) && moves_.wait_for_writers(procs, left()) &&
                 pher_in_.wait_for_writers(procs, left());
  for (auto& w : deliver_) matched = matched && w->wait_for_readers(1, left());
  if (!matched) throw std::runtime_error("agent endpoints not all matched within --startup-ms");
  const double secs = std::chrono::duration<double>(Clk::now() - start_).count();
  spdlog::info("antsar-world: {} agents in {} processes and the relay matched in {:.2f} s", n(), deliver_.size(), secs);
  discovery_seconds_ = secs;
}

void WorldServer::await_copies() {
  const auto deadline = after_ms(opt_.startup_ms);
  const auto left = [&] { return left_until(deadline); };
  const auto procs = static_cast<uint32_t>(opt_.processes);
  bool matched = moves_.wait_for_twin_writers(procs, left()) && pher_in_.wait_for_twin_writers(procs, left());
  for (auto& w : deliver_) matched = matched && w->wait_for_twin_readers(1, left());
  if (!matched) throw std::runtime_error("the copies' endpoints (--dds-copies) not all matched within --startup-ms");
  discovery_seconds_ = std::chrono::duration<double>(Clk::now() - start_).count();
  spdlog::info("antsar-world: the copies' endpoints matched at {:.2f} s", discovery_seconds_);
}

void WorldServer::collect_moves(int64_t tick) {
  std::fill(have_move_.begin(), have_move_.end(), false);
  // Whose writers are whose, while they are all there to be asked.
  senders_.learn(moves_);
  senders_.learn(status_);
  senders_.learn(reports_);
  senders_.learn(pher_in_);
  const bool lockstep = opt_.clock == Clock::Lockstep;
  const auto tick_start = Clk::now();
  const auto deadline = after_ms(lockstep ? opt_.timeout_ms : opt_.tick_ms);
  moves_wait_.begin(tick_start);
  while (true) {
    moves_.take([&](const antsar_Move& m, const dds::SampleInfo& info) {
      if (m.id >= n() || m.dir > 4) {
        ++bad_moves_;
        return;
      }
      if (!from_owner(moves_, info, m.id, m.id)) return;
      if (m.run != opt_.run) {
        ++other_run_;  // its own process, but another run's (a second run on this domain)
        return;
      }
      last_energy_[m.id] = m.energy;
      last_heard_[m.id] = Clk::now();
      suspect_[m.id] = false;
      if (m.tick != tick) return;  // late (after its deadline) or stale
      move_[m.id] = static_cast<Dir>(m.dir);
      have_move_[m.id] = true;
      moves_wait_.heard();
    });
    poll_status();
    declare_deaths(tick_start);
    bool all = true;
    for (int i = 0; i < n() && all; ++i)
      if (alive_[i] && !have_move_[i]) all = false;
    if ((lockstep && all) || Clk::now() >= deadline) break;
    // A process whose moves are missing may lack its view or delivery, or,
    // after a tick with reports due, the relay's orders, which went to it
    // from the relay: the relay is asked too, and writes them again.
    if (moves_wait_.due()) {
      ask_stragglers([&](int i) { return alive_[i] && !have_move_[i]; }, true, moves_wait_.resends());
      if (reports_due_ && !relay_waiting_) ask_relay();
    }
    moves_.wait_until(moves_wait_.wake(std::min(deadline, after_ms(100))));
    watch_parent(opt_.parent_pid);
  }
  moves_wait_.end();
}

void WorldServer::publish_tick(int64_t tick, Phase phase, const std::vector<Dir>& done) {
  Sent& o = sent_;
  antsar_WorldTick& t = o.tick;
  t = antsar_WorldTick{};
  t.run = opt_.run;
  t.tick = static_cast<int32_t>(tick);
  t.phase = static_cast<uint8_t>(phase);
  o.views.assign(n(), antsar_AgentTick{});
  o.nb.resize(n());
  o.fresh.resize(n());
  if (phase != Phase::Done) {
    for (int i = 0; i < n(); ++i) {
      const Sense sense = world_.sense(i);
      antsar_AgentTick& v = o.views[i];
      v.id = static_cast<uint16_t>(i);
      v.x = static_cast<int16_t>(sense.pos.x);
      v.y = static_cast<int16_t>(sense.pos.y);
      v.done = static_cast<uint8_t>(done[i]);
      v.open_mask = sense.open_mask;
      v.rssi = sense.rssi;
      v.on_target = sense.on_target;
      v.alive = alive_[i];
      v.sharing = shares(true, alive_[i], states_[i]);  // the run's switch aside (idl/antsar.idl)
      o.nb[i].clear();
      o.fresh[i].clear();
      for (int j : medium_.neighbours(i)) o.nb[i].push_back(static_cast<uint16_t>(j));
      for (int j : medium_.newcomers(i)) o.fresh[i].push_back(static_cast<uint16_t>(j));
      dds::borrow(v.neighbours, o.nb[i]);
      dds::borrow(v.newcomers, o.fresh[i]);
    }
    dds::borrow(t.agents, o.views);
    t.reports_due = home_reports_due(t);
  }
  reports_due_ = t.reports_due;
  // Every agent, to the relay, which builds its graph from the positions:
  // without the radio lists, a tenth of the bytes at 100 agents.
  o.bare = o.views;
  for (antsar_AgentTick& v : o.bare) v.neighbours = v.newcomers = {};
  o.relay = t;
  if (phase != Phase::Done) dds::borrow(o.relay.agents, o.bare);
  o.relay_stamp = ticks_.write(o.relay);
  // Each agent process is sent its own agents' views: a tick's size and
  // decoding cost per process do not grow with the team.
  o.view_stamp.assign(deliver_.size(), 0);
  o.delivery_stamp.assign(deliver_.size(), 0);
  for (size_t p = 0; p < deliver_.size(); ++p) {
    antsar_WorldTick slice;
    o.view_stamp[p] = deliver_[p]->write(view_for(p, slice));
  }
}

antsar_Delivery WorldServer::view_for(size_t p, antsar_WorldTick& slice) const {
  const Sent& o = sent_;
  const size_t first = p * static_cast<size_t>(out_.per_process);
  slice = o.tick;
  if (o.tick.phase != static_cast<uint8_t>(Phase::Done)) {
    slice.agents._buffer = const_cast<antsar_AgentTick*>(o.views.data()) + first;
    slice.agents._length = slice.agents._maximum =
        static_cast<uint32_t>(std::min<size_t>(out_.per_process, o.views.size() - first));
  }
  antsar_Delivery d{};
  d.run = opt_.run;
  d.tick = o.tick.tick;
  d.first = static_cast<uint16_t>(first);
  d.view._buffer = &slice;
  d.view._length = d.view._maximum = 1;
  d.view._release = false;
  return d;
}

antsar_Delivery WorldServer::delivery_for(size_t p) const {
  const Sent& o = sent_;
  antsar_Delivery d{};
  d.run = opt_.run;
  d.tick = o.tick.tick;
  d.first = static_cast<uint16_t>(p * static_cast<size_t>(out_.per_process));
  dds::borrow(d.messages, o.msgs[p]);
  to_process_[p].lend(d);
  if (o.carried) {
    d.orders._buffer = const_cast<antsar_Orders*>(&o.carried->sample());
    d.orders._length = d.orders._maximum = 1;
    d.orders._release = false;
  }
  return d;
}

// Loss leaves a few samples of a stage behind (at 300 per mille with three
// copies, 2.7%); many processes behind are still at work (both cores
// busy), and asking them costs the CPU they need. Measured with every
// process behind asked: 20 agents at 300 per mille 68.8 -> 61.1 ticks/s
// against no asking (4 runs each, in turns). So a wait's first resend asks
// only stragglers; from its second on, the asks being the only repair of
// best-effort moves and batches, every process behind is asked.
void WorldServer::ask_stragglers(const std::function<bool(int)>& behind, bool with_delivery, int resend) {
  const int per = out_.per_process;
  std::vector<size_t> late;
  for (size_t p = 0; p < deliver_.size(); ++p)
    for (int i = static_cast<int>(p) * per; i < std::min(n(), static_cast<int>(p + 1) * per); ++i)
      if (behind(i)) {
        late.push_back(p);
        break;
      }
  if (resend <= 1 && late.size() > std::max<size_t>(2, deliver_.size() / 4)) return;
  for (size_t p : late) again_to(p, with_delivery);
}

void WorldServer::ask_relay() {
  if (sent_.relay_stamp == 0) return;  // without copies nothing is written again
  ticks_.again(sent_.relay, sent_.relay_stamp);
  ++resends_;
}

void WorldServer::again_to(size_t p, bool with_delivery) {
  ++resends_;
  antsar_WorldTick slice;
  deliver_[p]->again(view_for(p, slice), sent_.view_stamp[p]);
  if (with_delivery && sent_.delivery_stamp[p] != 0) deliver_[p]->again(delivery_for(p), sent_.delivery_stamp[p]);
}

void WorldServer::write_anew_to(size_t p) {
  antsar_WorldTick slice;
  sent_.view_stamp[p] = deliver_[p]->write(view_for(p, slice));
  if (sent_.delivery_stamp[p] != 0) sent_.delivery_stamp[p] = deliver_[p]->write(delivery_for(p));
}

// The launcher says the relay ended and starts a new one: the new relay
// takes up from the state of the last orders (empty before the first).
void WorldServer::relay_lost() {
  // No restart scheduled (the launcher ends the run), or this relay's end
  // already taken (from the launcher and from its liveliness both; before
  // the first relay says who it is, both pids are 0).
  if (!checkpoint_ || relay_pid_ == dead_relay_pid_) return;
  antsar_RelayCheckpoint c{};
  c.run = opt_.run;
  c.tick = static_cast<int32_t>(last_orders_.tick);
  c.reports_rejected = last_orders_.reports_rejected;
  c.reports_missing = last_orders_.reports_missing;
  dds::borrow(c.mission_state, last_orders_.mission_state);
  c.restart = static_cast<uint32_t>(relay_back_.size() + 1);
  checkpoint_->write(c);
  relay_waiting_ = true;
  relay_ready_ = false;
  dead_relay_pid_ = relay_pid_;
  relay_lost_at_ = Clk::now();
  relay_back_.push_back({last_orders_.tick, -1});
  spdlog::warn("antsar-world: the relay ended after tick {}; a new one takes up from there", last_orders_.tick);
}

// Takes the relay's orders up to this tick (keeping the last); true once
// those of this tick are in. While a new relay is coming (relay_lost), the
// deadline counts from its ready, within --startup-ms.
bool WorldServer::await_orders(int64_t tick) {
  const bool lockstep = opt_.clock == Clock::Lockstep;
  auto deadline = after_ms(lockstep ? opt_.orders_wait_ms() : 0);
  bool got = false, waited = false;
  dds::Resend& wait = lockstep && reports_due_ ? reports_wait_ : orders_wait_;
  wait.begin();
  while (true) {
    if (relay_waiting_) {
      waited = true;
      deadline = std::max(deadline, relay_lost_at_ + std::chrono::milliseconds(opt_.startup_ms));
    } else if (waited) {
      waited = false;
      deadline = after_ms(lockstep ? opt_.orders_wait_ms() : 0);
    }
    const auto take = [&](const antsar_Orders& m, const dds::SampleInfo&) {
      // Orders of a tick not yet run, or of one answered before (only a
      // confused relay sends them), or malformed: dropped and counted.
      if (m.tick > tick || (last_orders_.tick > 0 && m.tick <= last_orders_.tick) ||
          !emu::valid_orders(m, opt_.run, n(), grid_.width(), grid_.height())) {
        ++bad_orders_;
        return;
      }
      OrdersMsg o = orders_from_idl(m);
      if (o.orders.discovered) recorder_.discovered(o.tick, o.target_agent, world_);
      if (o.orders.closed)
        recorder_.closed(o.tick, o.route, o.route_cost, static_cast<int>(o.orders.release.size()), world_);
      states_ = o.states;
      if (o.tick == tick) got = true;
      last_orders_ = std::move(o);
    };
    orders_.take(take);
    world_orders_.take(take);
    if (got || (!lockstep && !relay_waiting_) || Clk::now() > deadline) {
      wait.end();
      return got;
    }
    // The relay may lack its tick (it then waits for it; a new relay is
    // sent the checkpoint instead). With reports due, it may wait for the
    // report of an agent process that lacks its delivery: every process
    // is sent its view and delivery again (one that has them counts an
    // ask and, waiting for the relay's orders, does not answer).
    if (wait.due() && !relay_waiting_) {
      ask_relay();
      if (reports_due_)
        for (size_t p = 0; p < deliver_.size(); ++p) again_to(p, true);
    }
    // The relay writes a lockstep tick's orders to the world alone when no
    // reports are due (RelayNode::on_tick).
    (lockstep && !reports_due_ ? world_orders_ : orders_)
        .wait_until(wait.wake(std::min(deadline, after_ms(relay_waiting_ ? 20 : 100))));
    poll_status();
    watch_parent(opt_.parent_pid);
  }
}

void WorldServer::Expected::reset(const Medium& medium, const std::vector<char>& sharing) {
  const size_t n = sharing.size();
  deposit_.assign(n, kNo);
  begin_.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) begin_[i + 1] = begin_[i] + medium.newcomers(static_cast<int>(i)).size();
  catch_up_.assign(begin_[n], kNo);
  unexpected_.clear();
  missing_ = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!sharing[i]) continue;
    if (!medium.neighbours(static_cast<int>(i)).empty()) {
      deposit_[i] = kWanted;
      ++missing_;
    }
    std::fill(catch_up_.begin() + static_cast<std::ptrdiff_t>(begin_[i]),
              catch_up_.begin() + static_cast<std::ptrdiff_t>(begin_[i + 1]), kWanted);
    missing_ += begin_[i + 1] - begin_[i];
  }
}

bool WorldServer::Expected::arrived(int sender, int receiver, bool deposit, const Medium& medium) {
  uint8_t* state = nullptr;
  if (deposit) {
    state = &deposit_[sender];
  } else {
    const auto from = medium.newcomers(sender);
    const auto at = std::lower_bound(from.begin(), from.end(), receiver);
    if (at != from.end() && *at == receiver) state = &catch_up_[begin_[sender] + static_cast<size_t>(at - from.begin())];
  }
  if (state && *state == kWanted) {
    *state = kHere;
    --missing_;
    return true;
  }
  if (state && *state == kHere) return true;  // a duplicate of a message it expected
  return !unexpected_.insert({sender, deposit ? dds::kBroadcast : receiver}).second;  // counted once
}

bool WorldServer::Expected::wants(int sender) const {
  if (deposit_[sender] == kWanted) return true;
  for (size_t k = begin_[sender]; k < begin_[sender + 1]; ++k)
    if (catch_up_[k] == kWanted) return true;
  return false;
}

void WorldServer::Expected::give_up(int sender) {
  const auto drop = [&](uint8_t& s) {
    if (s != kWanted) return;
    s = kNo;
    --missing_;
  };
  drop(deposit_[sender]);
  for (size_t k = begin_[sender]; k < begin_[sender + 1]; ++k) drop(catch_up_[k]);
}

std::pair<int, int> WorldServer::Expected::first_missing(const Medium& medium) const {
  for (size_t i = 0; i < deposit_.size(); ++i) {
    const auto to = medium.newcomers(static_cast<int>(i));
    for (size_t k = 0; k < to.size(); ++k)
      if (catch_up_[begin_[i] + k] == kWanted) return {static_cast<int>(i), to[k]};
    if (deposit_[i] == kWanted) return {static_cast<int>(i), dds::kBroadcast};
  }
  return {-1, -1};
}

// The radio medium over DDS: gathers this tick's pheromone messages (every
// sharing agent's deposit when it has peers in range, a catch-up for every
// newcomer) and sends each agent process one Delivery holding exactly what
// its agents' radios hear. Lost or late messages are simply not forwarded.
bool WorldServer::forward_pheromones(int64_t tick) {
  const int per = out_.per_process;
  held_.clear();
  held_entries_.clear();
  to_process_.resize(deliver_.size());
  for (WireEntries& w : to_process_) w.clear();
  std::vector<char> sharing(n());
  for (int i = 0; i < n(); ++i) sharing[i] = shares(s_.sharing, alive_[i], states_[i]);
  expected_.reset(medium_, sharing);
  const bool lockstep = opt_.clock == Clock::Lockstep;
  const auto started = Clk::now();
  const auto deadline = after_ms(lockstep ? opt_.timeout_ms : std::max(1, opt_.tick_ms / 2));
  const uint32_t cells = static_cast<uint32_t>(grid_.size());
  // One pheromone message the medium was sent: judged, held for forwarding
  // (duplicates too) and struck off what the tick expects.
  const auto take_pheromone = [&](const antsar_Pheromone& m, const antsar_Delivery& d, bool entries_ok) {
    ++medium_in_;
    if (!(entries_ok ? emu::valid_pheromone_shape(d, m, tick, n(), cells) : emu::valid_pheromone(d, m, tick, n(), cells))) {
      if (++medium_bad_ <= 10)
        spdlog::warn("antsar-world: medium dropped a malformed pheromone sample (sender {}, tick {}, {} entries)",
                     m.sender, m.tick, m.count);
      return;
    }
    const bool deposit = m.kind == dds::kPheromoneDeposit;
    if (!expected_.arrived(m.sender, m.receiver, deposit, medium_)) ++medium_unexpected_;
    const size_t at = (deposit ? held_entries_ : to_process_[m.receiver / per]).append(d, m);
    held_.push_back({m.sender, m.receiver, m.kind, static_cast<uint32_t>(at), m.count});  // duplicates too
  };
  batches_wait_.begin();
  while (expected_.missing() > 0) {
    pher_in_.take([&](const antsar_Delivery& d, const dds::SampleInfo& info) {
      // One sample per agent process and tick, holding its agents' messages:
      // a batch from a process that may not send for those agents is
      // dropped whole; otherwise each message is judged on its own.
      bool senders_ok = d.run == opt_.run && d.first < n() && d.first % per == 0;
      for (const antsar_Pheromone& m : dds::view(d.messages))
        senders_ok = senders_ok && m.sender >= d.first && m.sender < d.first + per;
      if (senders_ok && !from_owner(pher_in_, info, d.first, d.first)) {
        medium_in_ += d.messages._length;
        return;
      }
      if (!senders_ok) {
        medium_in_ += d.messages._length;
        if (++medium_bad_ <= 10)
          spdlog::warn("antsar-world: medium dropped a pheromone batch not of its sender's process (first {}, {} "
                       "messages)", d.first, d.messages._length);
        return;
      }
      batches_wait_.heard();
      const bool entries_ok = emu::valid_entries(d, cells);  // else each message's are checked on their own
      for (const antsar_Pheromone& m : dds::view(d.messages)) take_pheromone(m, d, entries_ok);
    });
    if (expected_.missing() == 0 || Clk::now() > deadline) break;
    // A process whose batch is missing may lack its view.
    if (batches_wait_.due()) ask_stragglers([&](int i) { return expected_.wants(i); }, false, batches_wait_.resends());
    pher_in_.wait_until(batches_wait_.wake(std::min(deadline, after_ms(50))));
    poll_status();
    // A sender whose liveliness is gone sends nothing more: stop waiting.
    if (Clk::now() - started > std::chrono::milliseconds(static_cast<int>(kSilenceMs)))
      for (int i = 0; i < n(); ++i)
        if (suspect_[i] || gone_[i] || !alive_[i]) expected_.give_up(i);
    watch_parent(opt_.parent_pid);
  }
  batches_wait_.end();
  if (expected_.missing() > 0) {
    medium_missing_ += expected_.missing();
    const auto [from, to] = expected_.first_missing(medium_);
    spdlog::warn("antsar-world: medium forwards tick {} without {} message(s) (first: from {} to {})", tick,
                 expected_.missing(), from, to);
  }
  // In lockstep without reports due, the relay's orders of the tick go
  // inside the deliveries: the agents then need no sample of the relay's.
  std::optional<OrdersSample>& carried = sent_.carried;
  carried.reset();
  bool orders_came = true;
  if (lockstep && !reports_due_) {
    orders_came = last_orders_.tick == tick || await_orders(tick);
    if (orders_came) {
      carried.emplace(last_orders_, opt_.run, false);
      ++orders_carried_;
    }
  }
  // One Delivery per agent process: the deposits of the senders its agents
  // hear, and the catch-ups addressed to its agents, in the order they came.
  std::vector<uint32_t> deposits;
  std::vector<std::vector<uint32_t>> catch_ups(deliver_.size());
  for (size_t k = 0; k < held_.size(); ++k)
    (held_[k].kind == dds::kPheromoneCatchUp ? catch_ups[held_[k].receiver / per] : deposits).push_back(static_cast<uint32_t>(k));
  std::vector<char> heard(n());
  sent_.msgs.resize(deliver_.size());
  for (size_t p = 0; p < deliver_.size(); ++p) {
    const int first = static_cast<int>(p) * per, last = std::min(n(), first + per);
    std::fill(heard.begin(), heard.end(), 0);
    for (int r = first; r < last; ++r)
      for (int s : medium_.neighbours(r)) heard[s] = 1;
    std::vector<antsar_Pheromone>& msgs = sent_.msgs[p];
    msgs.clear();
    WireEntries& entries = to_process_[p];  // its catch-ups' already
    const auto forward = [&](const Held& h) {
      antsar_Pheromone m{};
      m.sender = h.sender;
      m.tick = static_cast<int32_t>(tick);
      m.receiver = h.receiver;
      m.kind = h.kind;
      const bool deposit = h.kind == dds::kPheromoneDeposit;
      set_range(m, deposit ? entries.append(held_entries_, h.first, h.count) : h.first, h.count);
      msgs.push_back(m);
    };
    const std::vector<uint32_t>& mine = catch_ups[p];
    size_t c = 0;
    for (uint32_t k : deposits) {
      for (; c < mine.size() && mine[c] < k; ++c) forward(held_[mine[c]]);
      if (heard[held_[k].sender]) forward(held_[k]);
    }
    for (; c < mine.size(); ++c) forward(held_[mine[c]]);
    sent_.delivery_stamp[p] = deliver_[p]->write(delivery_for(p));
    medium_out_ += msgs.size();
    ++deliveries_;
  }
  return orders_came;
}

void WorldServer::collect_reports() {
  const auto deadline = after_ms(std::max(opt_.timeout_ms * 2, 10000));
  while (Clk::now() < deadline) {
    reports_.take([&](const antsar_AgentReport& r, const dds::SampleInfo& info) {
      if (r.id >= n() || r.run != opt_.run || !from_owner(reports_, info, r.id, r.id)) return;
      Report& rep = reports_in_[r.id];
      rep.have = true;
      rep.r = r;
      rep.r.known_at_discovery = {};
      rep.known = dds::to_vector(r.known_at_discovery);
    });
    poll_status();
    bool all = true;
    for (int i = 0; i < n(); ++i)
      if (alive_[i] && !reports_in_[i].have) all = false;
    if (all) return;
    reports_.wait_until(std::min(deadline, after_ms(100)));
  }
}

void WorldServer::progress(int64_t tick, Phase phase, bool force) {
  const auto now = Clk::now();
  if (!force && now - last_progress_ < std::chrono::seconds(1)) return;
  const double dt = std::chrono::duration<double>(now - last_progress_).count();
  const bool first = last_progress_.time_since_epoch().count() == 0;
  const double tps = first ? 0 : (tick - ticks_at_start_) / dt;
  const double mps = first ? 0 : static_cast<double>(medium_in_ - msgs_at_start_) / dt;
  last_progress_ = now;
  ticks_at_start_ = tick;
  msgs_at_start_ = medium_in_;
  const int live = static_cast<int>(std::count(alive_.begin(), alive_.end(), true));
  const int ready = static_cast<int>(std::count(ready_.begin(), ready_.end(), true));
  if (tick == 0) {
    std::fprintf(stderr, "antsar: waiting for agents: %d/%d ready%s\n", ready, n(), relay_ready_ ? ", relay ready" : "");
  } else {
    const char* chain = last_orders_.orders.closed || phase == Phase::Return || phase == Phase::Done ? "closed"
                        : phase == Phase::Relay ? "forming" : "-";
    std::fprintf(stderr,
                 "antsar: tick %lld  phase %s  found %s  chain %s (%d stopped)  live %d/%d  %.1f ticks/s  %.0f msgs/s\n",
                 static_cast<long long>(tick), phase_name(phase), last_orders_.discovery_tick >= 0 ? "yes" : "no",
                 chain, last_orders_.stopped, live, n(), tps, mps);
  }
  std::fflush(stderr);
}

// The result from the recorder's snapshots, the relay's last orders and
// every agent's final report (an agent never heard at the end counts with
// the energy of its last move).
RunResult WorldServer::assemble(int64_t ticks) {
  const OrdersMsg& o = last_orders_;
  std::vector<AgentAccount> accounts(n());
  RunResult::Messages messages;
  // Final states as the agents report them (a released agent that knew no
  // way home holds: the relay's mirror cannot know that).
  std::vector<AgentState> states = states_;
  for (int i = 0; i < n(); ++i) {
    const Report& rep = reports_in_[i];
    AgentAccount& a = accounts[i];
    a.reported = rep.have;
    a.alive = alive_[i];
    a.state = static_cast<AgentState>(std::min<uint8_t>(rep.r.state, 4));
    a.energy = rep.have ? rep.r.energy : last_energy_[i];
    a.return_energy = rep.r.return_energy;
    a.energy_at_discovery = rep.r.energy_at_discovery;
    a.energy_at_close = rep.r.energy_at_close;
    a.stranded = rep.r.stranded;
    a.stranded_by_close = rep.r.stranded_by_close;
    for (uint32_t c : rep.known) recorder_.known_at_discovery(c);
    messages.sent += static_cast<int64_t>(rep.r.sent);
    messages.bytes += static_cast<int64_t>(rep.r.bytes);
    messages.dropped += static_cast<int64_t>(rep.r.dropped_entries);
    if (rep.have) states[i] = a.state;
  }
  RunResult r = recorder_.finish(ticks, failure_, MissionOutcome{o.end, o.stopped, o.repairs}, accounts, messages,
                                 world_, states);
  // The schedule as it acted: the tick each fault was due at, as this world
  // saw the run (-1: never reached); for a kill, how many of its agents
  // the world found dead.
  r.faults = fault_records(s_);
  for (size_t k = 0; k < s_.faults.size(); ++k) {
    const FaultSpec& f = s_.faults[k];
    RunResult::FaultRecord& rec = r.faults[k];
    if (f.kind == FaultSpec::Kind::Restart) {
      rec.tick = restart_ticks_[k];
      if (f.agents.empty()) rec.agents = restarted_[k];
      rec.restarted = static_cast<int>(restarted_[k].size());
      continue;
    }
    if (f.when == FaultSpec::When::Discovery) rec.tick = o.discovery_tick;
    else if (f.when == FaultSpec::When::Closure) rec.tick = o.closed_tick;
    else if (std::max<int64_t>(f.tick, 1) <= ticks) rec.tick = std::max<int64_t>(f.tick, 1);  // ticks count from 1
    for (int a : rec.agents) rec.killed += std::count(deaths_.begin(), deaths_.end(), a) > 0;
    // A relay restart fault acted if a new relay took up after its tick
    // (faults due at one tick share one restart, as they do in antsar sim).
    if (f.kind == FaultSpec::Kind::RestartRelay)
      rec.relay_restarted = rec.tick >= 0 && std::any_of(relay_back_.begin(), relay_back_.end(), [&](const RelayRestart& x) {
                              return x.tick == rec.tick && x.back_ms >= 0;
                            });
  }
  r.extra_json = emulation_figures(ticks).dump();
  return r;
}

// What the emulation adds to the result: its own counters, the deaths and
// comebacks, and whether the run is the one antsar sim gives (and if not,
// why not).
nlohmann::json WorldServer::emulation_figures(int64_t ticks) {
  // A counter of the agents' final reports, summed over them.
  const auto total = [this](uint64_t antsar_AgentReport::*field) {
    uint64_t sum = 0;
    for (const Report& rep : reports_in_) sum += rep.r.*field;
    return sum;
  };
  const uint64_t agent_hovers = total(&antsar_AgentReport::hovers);
  nlohmann::json e;
  const double wall = std::chrono::duration<double>(Clk::now() - run_start_).count();
  e["clock"] = opt_.clock == Clock::Lockstep ? "lockstep" : "free";
  e["processes"] = static_cast<int>(deliver_.size());
  e["agents_per_process"] = out_.per_process;
  e["dds_copies"] = opt_.copies();  // each lockstep sample sent this many times (dds::CopiedWriter)
  e["medium_samples_in"] = medium_in_;
  e["medium_samples_out"] = medium_out_;
  e["medium_samples_rejected"] = medium_bad_;
  e["medium_missing"] = medium_missing_;
  e["medium_unexpected"] = medium_unexpected_;
  e["deliveries"] = deliveries_;
  e["orders_carried_ticks"] = orders_carried_;  // the relay's orders reached the agents inside the deliveries
  e["mean_radio_neighbours"] = sharing_sum_ > 0 ? neighbour_sum_ / sharing_sum_ : 0.0;
  e["discovery_seconds"] = discovery_seconds_;
  e["run_seconds"] = wall;
  e["ticks_per_second"] = wall > 0 ? ticks / wall : 0.0;
  e["hovers"] = hovers_;
  e["bad_moves"] = bad_moves_;
  e["foreign_samples_dropped"] = foreign_;
  e["other_run_samples_dropped"] = other_run_;
  e["bad_orders"] = bad_orders_;
  e["relay_reports_rejected"] = last_orders_.reports_rejected;
  e["relay_reports_missing"] = last_orders_.reports_missing;
  nlohmann::json dead = nlohmann::json::array();
  for (size_t k = 0; k < deaths_.size(); ++k) dead.push_back({{"agent", deaths_[k]}, {"tick", death_ticks_[k]}, {"noticed_after_ms", death_ms_[k]}});
  e["dead_agents"] = dead;
  nlohmann::json back = nlohmann::json::array();
  for (const auto& [a, t] : comebacks_) back.push_back({{"agent", a}, {"tick", t}});
  e["restarted_agents"] = back;
  nlohmann::json relay = nlohmann::json::array();
  for (const RelayRestart& r : relay_back_) relay.push_back({{"after_tick", r.tick}, {"back_after_ms", r.back_ms}});
  e["relay_restarts"] = relay;
  int missing = 0;
  for (int i = 0; i < n(); ++i) missing += !reports_in_[i].have;
  e["missing_reports"] = missing;
  // Sample counters are per process (in each process's first report).
  e["pheromone_samples_in"] = total(&antsar_AgentReport::samples_in);
  e["pheromone_samples_accepted"] = total(&antsar_AgentReport::samples_accepted);
  e["pheromone_samples_rejected"] = total(&antsar_AgentReport::samples_rejected);
  e["pheromone_samples_filtered"] = total(&antsar_AgentReport::samples_filtered);
  e["agent_hovers"] = agent_hovers;
  // Samples written again under loss (dds::Resend): the agent processes'
  // answers to asks, and the world's asks (a process's view, with or
  // without its delivery, or the relay's tick, each once). The relay's
  // answers are not counted.
  e["resends"] = {{"agents", total(&antsar_AgentReport::resends)},
                  {"world", resends_}};
  // Honest determinism: every way this run's ticks can differ from antsar
  // sim's, counted. The run is the deterministic one (deterministic: true)
  // only in lockstep with every count 0.
  const uint64_t messages_missing = total(&antsar_AgentReport::messages_missing);
  const uint64_t faults_acted = total(&antsar_AgentReport::faults_acted);
  const uint64_t samples_late = total(&antsar_AgentReport::samples_late);
  const uint64_t views_missing = total(&antsar_AgentReport::views_missing);
  const nlohmann::json why = {{"moves_past_deadline", hovers_},
                              {"agent_hovers", agent_hovers},
                              {"medium_messages_missing", medium_missing_},
                              {"agent_messages_missing", messages_missing},
                              {"agent_views_missing", views_missing},
                              {"pheromone_samples_late", samples_late},
                              {"relay_reports_missing", last_orders_.reports_missing},
                              {"agents_dead", deaths_.size()},
                              {"relay_restarts", relay_back_.size()},
                              {"final_reports_missing", missing},
                              {"faults_acted", faults_acted}};
  bool deterministic = opt_.clock == Clock::Lockstep;
  std::string because = deterministic ? "" : "free-running clock";
  for (const auto& [what, count] : why.items()) {
    if (count.get<uint64_t>() == 0) continue;
    deterministic = false;
    because += (because.empty() ? "" : ", ") + what + " " + std::to_string(count.get<uint64_t>());
  }
  e["deterministic"] = deterministic;
  e["nondeterminism"] = why;
  nondeterminism_ = because;
  return e;
}

int WorldServer::run() {
  publish_setup();
  await_ready();
  // Copies' twin endpoints only now, once the reliable ones have matched:
  // under loss their discovery, beside the rest, could stall it.
  ticks_.start_copies(p_);
  moves_.start_copies(p_);
  orders_.start_copies(p_);
  world_orders_.start_copies(p_);
  pher_in_.start_copies(p_);
  for (auto& w : deliver_) w->start_copies(p_);
  if (opt_.asks_repair()) await_copies();
  run_start_ = Clk::now();
  std::vector<bool> sharing(n(), true);
  medium_.update(world_.positions(), sharing);  // tick 0: everyone at S
  std::vector<Dir> done(n(), Dir::Stay);
  publish_tick(0, Phase::Search, done);
  Phase phase = Phase::Search;
  int64_t tick = 0;
  running_ = true;
  while (phase != Phase::Done) {
    tick_ = ++tick;
    if (cuts_.any()) medium_.relink(cuts_.at(tick));
    collect_moves(tick);
    for (int i = 0; i < n(); ++i) {
      done[i] = Dir::Stay;
      if (!alive_[i]) continue;
      if (!have_move_[i]) {
        ++hovers_;  // missed the deadline: hovers this tick
        continue;
      }
      done[i] = world_.apply(i, move_[i]);
    }
    for (int i = 0; i < n(); ++i) sharing[i] = shares(s_.sharing, alive_[i], states_[i]);
    medium_.update(world_.positions(), sharing);
    publish_tick(tick, phase, done);
    for (int i = 0; i < n(); ++i)
      if (sharing[i]) {
        neighbour_sum_ += static_cast<double>(medium_.neighbours(i).size());
        sharing_sum_ += 1;
      }
    // Takes the tick's orders first when it carries them.
    const bool orders_came = forward_pheromones(tick);
    if (last_orders_.tick != tick && (!orders_came || !await_orders(tick))) {
      if (opt_.clock == Clock::Lockstep) {
        failure_ = "the relay sent no orders for tick " + std::to_string(tick);
        break;
      }
    }
    phase = last_orders_.phase;
    emu::act_on_faults(s_, Role::World, 0, 0, tick, last_orders_.tick == tick && last_orders_.orders.discovered,
                       last_orders_.tick == tick && last_orders_.orders.closed, "antsar-world");
    if (restarts_ && phase != Phase::Done) readmit(tick);
    if (out_.progress) progress(tick, phase, false);
    if (opt_.clock == Clock::Free && tick >= s_.max_ticks && phase != Phase::Done) {
      failure_ = "max_ticks reached";
      break;
    }
    if (std::count(alive_.begin(), alive_.end(), true) == 0) {
      failure_ = "every agent is gone";
      break;
    }
  }
  running_ = false;  // the relay ends now
  if (out_.progress) progress(tick, phase, true);
  publish_tick(tick + 1, Phase::Done, done);
  collect_reports();
  const RunResult r = assemble(tick);
  if (!out_.json.empty()) write_text_file(out_.json, result_json(r) + "\n");
  if (!out_.svg.empty()) write_text_file(out_.svg, run_svg(grid_, r));
  if (!out_.summary.empty())
    write_text_file(out_.summary, result_summary(r) + "emulation: " +
                                      (nondeterminism_.empty() ? "deterministic (the run antsar sim gives)"
                                                               : "not deterministic: " + nondeterminism_) + "\n");
  antsar_RunResult rr{};
  rr.run = opt_.run;
  const std::string text = result_json(r, -1);
  dds::borrow(rr.json, text);
  results_.write(rr);
  return r.ok ? 0 : 1;
}

}  // namespace antsar::emu
