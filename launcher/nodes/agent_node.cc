#include "launcher/nodes/agent_node.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <set>
#include <thread>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "launcher/sim/result.h"
#include "launcher/sim/team.h"

namespace antsar::emu {

AgentNode::AgentNode(const ProcessOptions& opt, const Scenario& s, int first, int count, const Faults& f,
                     int64_t crash_at, int64_t stall_at, bool rejoin)
    : opt_(opt), s_(s), first_(first), count_(count), faults_(f), crash_at_(crash_at), stall_at_(stall_at),
      p_(make_participant(opt, Role::Agent, first)), setup_t_(p_), orders_t_(p_), move_t_(p_),
      status_t_(p_), report_t_(p_), home_t_(p_), setup_(p_, setup_t_),
      orders_(p_, orders_t_, dds::topic_qos::lockstep_reader(dds::topic_qos::orders()), opt.copies()),
      delivery_t_(p_), deliveries_(p_, delivery_t_, delivery_qos(first), opt.copies()),
      pher_out_(p_, delivery_t_, opt.asked_for(mine(dds::topic_qos::pheromone())), opt.copies()),
      moves_(p_, move_t_, opt.asked_for(mine(dds::topic_qos::move())), opt.copies()),
      status_(p_, status_t_, mine(dds::topic_qos::agent_status())),
      reports_(p_, report_t_, mine(dds::topic_qos::agent_report())),
      home_out_(p_, home_t_, mine(dds::topic_qos::home_reports()), opt.copies()),
      rejoining_(rejoin) {
  if (count_of(s.faults, FaultSpec::Kind::Restart) > 0) {
    rejoin_t_.emplace(p_);
    rejoin_in_.emplace(p_, *rejoin_t_, dds::topic_qos::rejoin().partition(delivery_partition(first)));
  }
}

void AgentNode::await_setup() {
  const auto deadline = after_ms(opt_.startup_ms);
  std::vector<float> prior;
  Cell base{};
  while (width_ == 0) {
    watch_parent(opt_.parent_pid);
    if (Clk::now() > deadline) throw std::runtime_error("no Setup from the world within --startup-ms");
    setup_.wait_until(std::min(deadline, after_ms(200)));
    setup_.take([&](const antsar_Setup& m, const dds::SampleInfo&) {
      if (m.run != opt_.run || m.agents != s_.agents || m.width < 3 || m.height < 3) return;
      if (m.prior._length != 0 && m.prior._length != static_cast<uint32_t>(m.width) * m.height) return;
      width_ = m.width;
      height_ = m.height;
      base = {m.base_x, m.base_y};
      prior = dds::to_vector(m.prior);
    });
  }
  std::shared_ptr<const std::vector<float>> shared;
  if (!prior.empty()) shared = std::make_shared<const std::vector<float>>(std::move(prior));
  for (int i = 0; i < count_; ++i)
    team_.push_back(std::make_unique<Hosted>(agent_config(s_, width_, height_, base, first_ + i, shared)));
}

// The agent's writers must have matched the world's readers (and its readers
// the world's and relay's writers) before it says it is ready.
void AgentNode::await_peers() {
  const auto timeout = std::chrono::milliseconds(opt_.startup_ms);
  if (!pher_out_.wait_for_readers(1, timeout) || !deliveries_.wait_for_writers(1, timeout) ||
      !moves_.wait_for_readers(1, timeout) ||
      !orders_.wait_for_writers(1, timeout) || !home_out_.wait_for_readers(1, timeout))
    throw std::runtime_error("peers not matched within --startup-ms");
  // Copies' twin endpoints only now: their discovery does not slow the
  // reliable endpoints' (under loss it could stall it).
  orders_.start_copies(p_);
  deliveries_.start_copies(p_);
  pher_out_.start_copies(p_);
  moves_.start_copies(p_);
  home_out_.start_copies(p_);
}

void AgentNode::write_status(bool force) {
  const auto now = Clk::now();
  if (!force && now - last_status_ < std::chrono::seconds(1)) return;
  last_status_ = now;
  for (auto& h : team_) {
    antsar_AgentStatus st{};
    st.id = static_cast<uint16_t>(h->ctrl.id());
    st.run = opt_.run;
    st.pid = static_cast<uint32_t>(getpid());
    st.state = static_cast<uint8_t>(h->ctrl.state());
    st.tick = static_cast<int32_t>(tick_);
    st.pheromone_sent = static_cast<uint32_t>(h->sent);
    st.pheromone_recv = static_cast<uint32_t>(accepted_ / std::max(1, count_));
    status_.write(st);
  }
}

// A sample is hostile or malformed if it names unknown agents, a tick that
// cannot exist yet, cells outside the map, or more entries than cells.
void AgentNode::take_pheromones() {
  deliveries_.take([&](const antsar_Delivery& d, const dds::SampleInfo&) {
    if (d.view._length > 0) {
      take_view(d);
      return;
    }
    // A delivery is taken whole or not at all: one malformed message (an
    // unknown id, a tick that cannot exist yet, a cell outside the map, a
    // sequence longer than the map) drops it, counted and logged.
    // A tick exists once the world has sent its view: a process behind the
    // world (paused, or slow) still has views to act on, and takes their
    // ticks' deliveries now (each is kept for its tick) rather than wait
    // out every such tick's orders, which would keep it behind for good.
    const int64_t newest = views_.empty() ? tick_ : std::max(tick_, views_.back().tick);
    bool ok = d.run == opt_.run && d.first == first_ && d.tick >= 1 && d.tick <= newest + 1 &&
              d.messages._length <= static_cast<uint32_t>(4 * s_.agents * count_ + 16);
    const auto cells = static_cast<uint32_t>(width_ * height_);
    const bool entries_ok = emu::valid_entries(d, cells);  // else each message's are checked on their own
    for (const antsar_Pheromone& m : dds::view(d.messages))
      ok = ok && (entries_ok ? emu::valid_pheromone_shape(d, m, d.tick, s_.agents, cells)
                             : emu::valid_pheromone(d, m, d.tick, s_.agents, cells));
    if (!ok) {
      ++rejected_;
      spdlog::warn("agents {}+: dropped a malformed delivery (tick {}, {} messages)", first_, d.tick,
                   d.messages._length);
      return;
    }
    delivered_.insert(d.tick);
    if (d.messages._length > 0) {  // every message is of d's tick (valid_pheromone)
      std::vector<PheromoneEntry>& entries = inbox_[d.tick].entries;
      entries.reserve(entries.size() + d.cells._length);
    }
    for (const antsar_Pheromone& m : dds::view(d.messages)) take_one(d, m);
    // The relay's orders of the tick, carried by the world (no reports due).
    if (d.orders._length == 1) {
      if (d.orders._buffer[0].tick == d.tick) take_orders(d.orders._buffer[0]);
      else ++rejected_;  // another tick's orders: only a confused or hostile writer sends them
    }
  });
}

void AgentNode::take_one(const antsar_Delivery& d, const antsar_Pheromone& m) {
  ++samples_in_;
  if (m.receiver != dds::kBroadcast && !hosts(m.receiver)) return;  // someone else's catch-up
  if (m.tick < tick_ || m.tick <= heard_until_) {
    ++filtered_;  // too late for its tick (lockstep deadline passed, or its exchange done)
    ++late_;
    return;
  }
  Inbox& in = inbox_[m.tick];
  in.messages.push_back(Inbound{m.sender, m.receiver, m.kind, in.entries.size(), m.count});
  append_entries(d, m, in.entries);
}

void AgentNode::DdsRadio::begin(uint32_t tick) {
  tick_ = tick;
  entries_.clear();
  out_.clear();
}

void AgentNode::DdsRadio::add(Hosted& h, int receiver, uint8_t kind, size_t first, size_t count) {
  const auto sender = static_cast<uint16_t>(h.ctrl.id());
  out_.push_back({sender, static_cast<uint16_t>(receiver), kind, first, count});
  ++h.sent;
  h.bytes += message_bytes(static_cast<int64_t>(count));
  if (node_.faults_.duplicated(sender, receiver, tick_, kind, h.sense.pos)) {
    out_.push_back(out_.back());
    ++node_.faults_acted_;
  }
}

void AgentNode::DdsRadio::send(AgentController& a) {
  Hosted& h = node_.agent(a.id());
  if (!h.neighbours.empty()) {
    entries_.push_back(a.last_deposit());
    add(h, dds::kBroadcast, dds::kPheromoneDeposit, entries_.size() - 1, 1);
  }
  a.catch_up(h.newcomers, static_cast<uint32_t>(tick_), entries_, starts_);  // appends; starts_ index entries_
  for (size_t k = 0; k < h.newcomers.size(); ++k)
    add(h, h.newcomers[k], dds::kPheromoneCatchUp, starts_[k], starts_[k + 1] - starts_[k]);
}

// Every message of this tick in one sample (a packet, not one per message).
void AgentNode::DdsRadio::write() {
  stamp_ = 0;
  if (out_.empty()) return;
  wire_.clear();
  wire_.append(entries_);  // the same indexes as entries_
  msgs_.assign(out_.size(), antsar_Pheromone{});
  for (size_t k = 0; k < out_.size(); ++k) {
    antsar_Pheromone& m = msgs_[k];
    m.sender = out_[k].sender;
    m.tick = static_cast<int32_t>(tick_);
    m.receiver = out_[k].receiver;
    m.kind = out_[k].kind;
    set_range(m, out_[k].first, out_[k].count);
  }
  antsar_Delivery& d = sent_;
  d = antsar_Delivery{};
  d.run = node_.opt_.run;
  d.tick = static_cast<int32_t>(tick_);
  d.first = static_cast<uint16_t>(node_.first_);
  dds::borrow(d.messages, msgs_);
  wire_.lend(d);
  stamp_ = node_.pher_out_.write(d);
}

void AgentNode::DdsRadio::again() {
  if (stamp_ == 0) return;
  node_.pher_out_.again(sent_, stamp_);
  ++node_.resends_;
}

void AgentNode::DdsRadio::carry() {
  write();
  node_.receive_pheromones(tick_);
}

void AgentNode::merge_delayed(int64_t tick, bool all) {
  const auto now = Clk::now();
  for (auto it = delayed_.begin(); it != delayed_.end();) {
    if (all || it->when <= now) {
      agent(it->receiver).dropped_entries += agent(it->receiver).ctrl.receive(it->entries, static_cast<uint32_t>(tick));
      it = delayed_.erase(it);
    } else {
      ++it;
    }
  }
}

// The radio's wait for this tick's delivery: each message the medium
// brings passes the radio filter and the fault layer (lost, delayed) and
// is merged into its receiver's map; a lockstep run waits until every
// expected message is in or the delivery says nothing more is coming.
void AgentNode::receive_pheromones(int64_t tick) {
  // What each hosted agent's radio takes this tick, per peer in range and
  // kind, in lists beside the view's (a set of pairs cost a fifth of a
  // packed process's CPU).
  size_t missing = 0;
  std::vector<char> listening(count_, 0);  // shares this tick: only those hear
  for (int k = 0; k < count_; ++k) {
    Hosted& h = *team_[k];
    h.deposits.clear();
    h.catch_ups.clear();
    listening[k] = shares(s_.sharing, h.alive, h.ctrl.state());
    if (!listening[k]) continue;
    const int me = h.ctrl.id();
    const auto expect = [&](int j, uint8_t kind) {
      const bool lost = faults_.lost(j, me, tick, kind, h.sense.pos);
      faults_acted_ += lost;
      missing += !lost;
      return lost ? Hearing::Lost : Hearing::Expected;
    };
    for (int j : h.neighbours) h.deposits.push_back(expect(j, dds::kPheromoneDeposit));
    for (int j : h.newcomers) h.catch_ups.push_back(expect(j, dds::kPheromoneCatchUp));
  }
  const size_t agents = static_cast<size_t>(s_.agents);
  deposit_slot_.resize(agents * static_cast<size_t>(count_), -1);
  const auto set_slots = [&](bool on) {
    for (int k = 0; k < count_; ++k)
      if (listening[k]) {
        const std::vector<int>& nb = team_[k]->neighbours;
        for (size_t x = 0; x < nb.size(); ++x)
          deposit_slot_[static_cast<size_t>(k) * agents + static_cast<size_t>(nb[x])] = on ? static_cast<int32_t>(x) : -1;
      }
  };
  set_slots(true);
  // One message for hosted agent k: the radio filter, the fault layer,
  // then the merge (of every accepted copy: the merge is idempotent; only
  // the first one counts). An agent that does not share hears nothing.
  const auto hear = [&](const Inbound& m, std::span<const PheromoneEntry> entries, int k) {
    Hosted& h = *team_[k];
    const int me = h.ctrl.id();
    if (!listening[k] || m.sender == me) return;
    const bool deposit = m.kind == dds::kPheromoneDeposit;
    int32_t slot = -1;
    if (deposit) {
      slot = deposit_slot_[static_cast<size_t>(k) * agents + static_cast<size_t>(m.sender)];
      if (slot >= 0 && (static_cast<size_t>(slot) >= h.neighbours.size() || h.neighbours[slot] != m.sender)) slot = -1;
    } else {
      const auto at = std::lower_bound(h.newcomers.begin(), h.newcomers.end(), m.sender);
      if (at != h.newcomers.end() && *at == m.sender) slot = static_cast<int32_t>(at - h.newcomers.begin());
    }
    if (slot < 0) {
      ++filtered_;  // not in range, or not a newcomer
      return;
    }
    Hearing& state = (deposit ? h.deposits : h.catch_ups)[static_cast<size_t>(slot)];
    if (state == Hearing::Lost) return;
    if (state == Hearing::Expected) {
      state = Hearing::Got;
      --missing;
      ++accepted_;
    }
    const int d = faults_.delay(m.sender, me, tick, m.kind, h.sense.pos);
    if (d > 0) {
      ++faults_acted_;
      delayed_.push_back({Clk::now() + std::chrono::milliseconds(d), me, {entries.begin(), entries.end()}});
    } else {
      h.dropped_entries += h.ctrl.receive(entries, static_cast<uint32_t>(tick));
    }
  };

  const auto deadline = after_ms(opt_.timeout_ms);
  const bool wait = opt_.clock == Clock::Lockstep;
  while (true) {
    take_pheromones();
    auto it = inbox_.find(tick);
    if (it != inbox_.end()) {
      const std::vector<PheromoneEntry>& all = it->second.entries;
      for (const Inbound& m : it->second.messages) {
        const std::span<const PheromoneEntry> entries(all.data() + m.first, m.count);
        if (m.receiver != dds::kBroadcast) {
          if (hosts(m.receiver)) hear(m, entries, m.receiver - first_);  // a catch-up (valid_pheromone)
          continue;
        }
        for (int k = 0; k < count_; ++k) hear(m, entries, k);  // a deposit
      }
      inbox_.erase(it);
    }
    // The medium sends one Delivery per tick: once it is here, nothing
    // more of this tick is coming.
    if (!wait || missing == 0 || delivered_.count(tick) || Clk::now() > deadline) break;
    if (asked_again()) radio_.again();  // the medium lacks this process's batch
    deliveries_.wait_until(std::min(deadline, after_ms(50)));
  }
  set_slots(false);
  missing_ += missing;
  if (missing > 0) spdlog::debug("agents {}+: {} pheromone messages missing at tick {}", first_, missing, tick);
  inbox_.erase(inbox_.begin(), inbox_.lower_bound(tick + 1));
  heard_until_ = tick;  // what comes for this tick from now on is late
  delivered_.erase(delivered_.begin(), delivered_.lower_bound(tick + 1));
}

void AgentNode::apply(const OrdersMsg& o) {
  if (o.orders.discovered) discovered_at_ = o.tick;
  if (o.orders.closed) closed_at_ = o.tick;
  for (auto& hp : team_) {
    Hosted& h = *hp;
    if (!h.alive) continue;
    h.account.before_orders(o.orders, h.ctrl.energy());
    if (o.orders.discovered) {
      h.known_at_disc.clear();
      for (int c = 0; c < h.ctrl.map().size(); ++c)
        if (h.ctrl.map().known(c)) h.known_at_disc.push_back(static_cast<uint32_t>(c));
    }
    if (!obey(h.ctrl, o.orders, h.sense.pos)) h.account.note_stranding(closed_at_ >= 0 && closed_at_ < o.tick);
  }
  if (o.phase == Phase::Done) done_ = true;
}

void AgentNode::take_orders(const antsar_Orders& m) {
  if (!emu::valid_orders(m, opt_.run, s_.agents, width_, height_)) {
    ++rejected_;
    return;
  }
  if (m.tick <= standby_until_) return;  // before this process's agents came back
  if (m.tick <= orders_applied_) return;  // applied already (sent again by a relay that restarted)
  orders_in_.emplace(m.tick, orders_from_idl(m));
}

bool AgentNode::await_orders(int64_t tick, bool carried) {
  const auto deadline = after_ms(opt_.orders_wait_ms());
  while (true) {
    orders_.take([&](const antsar_Orders& m, const dds::SampleInfo&) { take_orders(m); });
    if (carried) take_pheromones();  // the tick's delivery may come after the radio is done
    // Apply every order up to this tick, oldest first, each once.
    while (!orders_in_.empty() && orders_in_.begin()->first <= tick) {
      apply(orders_in_.begin()->second);
      orders_applied_ = orders_in_.begin()->first;
      const bool got = orders_in_.begin()->first == tick;
      orders_in_.erase(orders_in_.begin());
      if (got) return true;
    }
    if (opt_.clock == Clock::Free) return false;
    if (Clk::now() > deadline) return false;
    if (carried) {
      if (asked_again()) radio_.again();  // the delivery that carries them waits for this process's batch
      deliveries_.wait_until(std::min(deadline, after_ms(100)));
    } else {
      orders_.wait_until(std::min(deadline, after_ms(100)));
    }
    watch_parent(opt_.parent_pid);
  }
}

void AgentNode::send_moves(int64_t tick) {
  moves_sent_.clear();
  for (auto& hp : team_)
    if (hp->alive) send_move(*hp, tick);
}

bool AgentNode::asked_again() {
  if (deliveries_.asked() == asked_seen_) return false;
  asked_seen_ = deliveries_.asked();
  return true;
}

void AgentNode::send_move(Hosted& h, int64_t tick) {
  antsar_Move m{};
  m.id = static_cast<uint16_t>(h.ctrl.id());
  m.run = opt_.run;
  m.tick = static_cast<int32_t>(tick);
  m.dir = static_cast<uint8_t>(h.ctrl.decide(h.sense));
  m.energy = h.ctrl.energy();
  m.state = static_cast<uint8_t>(h.ctrl.state());
  moves_sent_.emplace_back(m, moves_.write(m));
}

// What each searching or stopped agent (in a repair: every agent) computed
// from its own map, for the relay's stopping rule (a stopped agent may be L,
// or be resumed); the relay point only under recruiting motion.
void AgentNode::send_home_reports(int64_t tick, bool repairing) {
  std::vector<antsar_HomeReport> out;
  for (auto& hp : team_) {
    Hosted& h = *hp;
    const AgentState st = h.ctrl.state();
    // In a repair every agent reports (replacements come from the agents
    // flying home and those called out; the relay's mirror learns of an
    // arrival home a tick late, and waits for each it thinks is flying).
    const bool asked = repairing || st == AgentState::Searching || st == AgentState::Stopped;
    if (!h.alive || !asked) continue;
    antsar_HomeReport r{};
    r.id = static_cast<uint16_t>(h.ctrl.id());
    const int d = h.ctrl.home_distance();
    r.home_distance = d == kNoWayHome ? -1 : d;
    if (s_.relay.motion == RelayMotion::Recruit) {
      if (const auto p = h.ctrl.relay_point()) {
        r.has_point = true;
        r.point_x = static_cast<int16_t>(p->cell.x);
        r.point_y = static_cast<int16_t>(p->cell.y);
        r.point_distance = p->home_distance;
      }
    }
    out.push_back(r);
  }
  antsar_HomeReports m{};
  m.run = opt_.run;
  m.tick = static_cast<int32_t>(tick);
  m.first = static_cast<uint16_t>(first_);
  dds::borrow(m.agents, out);
  home_out_.write(m);
}

// A tick's view, checked whole (a hostile or corrupt one is dropped, never
// half applied) and kept until the main loop acts on it.
void AgentNode::take_view(const antsar_Delivery& d) {
  const int64_t last = views_.empty() ? tick_ : views_.back().tick;
  if (d.view._buffer[0].tick <= last || done_) return;
  std::optional<View> v = parse_view(d);
  if (!v) return;
  const antsar_WorldTick& t = d.view._buffer[0];
  // Ticks come one by one: a gap is a view this process never got (a
  // flood pushed it out of the reader, or the world's writer gave up).
  if (t.tick > last + 1) {
    views_missing_ += static_cast<uint64_t>(t.tick - last - 1);
    spdlog::warn("agents {}+: the views of ticks {}..{} never came", first_, last + 1, t.tick - 1);
  }
  views_.push_back(std::move(*v));
}

std::optional<AgentNode::View> AgentNode::parse_view(const antsar_Delivery& d) {
  const antsar_WorldTick& t = d.view._buffer[0];
  if (d.run != opt_.run || t.run != opt_.run) return std::nullopt;
  View v;
  v.tick = t.tick;
  v.phase = t.phase;
  v.reports_due = t.reports_due;
  if (t.phase != static_cast<uint8_t>(Phase::Done)) {
    if (d.view._length != 1 || d.first != first_ || !emu::valid_world_tick(t, first_, count_, s_.agents, width_, height_)) {
      ++rejected_;
      spdlog::warn("agents {}+: dropped a malformed world tick (tick {})", first_, t.tick);
      return std::nullopt;
    }
    for (const auto& a : dds::view(t.agents))
      v.agents.push_back({a.id, Cell{a.x, a.y}, a.done, a.open_mask, a.rssi, a.on_target, a.alive, a.sharing,
                          dds::to_vector(a.neighbours), dds::to_vector(a.newcomers)});
  }
  return v;
}

void AgentNode::take_rejoins() {
  if (!rejoin_in_) return;
  rejoin_in_->take([&](const antsar_Rejoin& r, const dds::SampleInfo& info) {
    if (!info.valid || !emu::valid_rejoin(r, opt_.run, first_, count_, width_, height_)) {
      if (info.valid && ++rejected_ <= 10)
        spdlog::warn("agents {}+: dropped a malformed Rejoin (id {}, tick {})", first_, r.id, r.tick);
      return;
    }
    if (!agent(r.id).alive) rejoins_[r.id] = r;
  });
}

// Agent r.id is alive again from the end of tick r.tick: a fresh
// controller where it fell (antsar sim's restart), its move of the next
// tick sent at once.
void AgentNode::rejoin(const antsar_Rejoin& r) {
  Hosted& h = agent(r.id);
  h.ctrl.restart(Cell{r.x, r.y}, r.energy, 0.0);
  if (r.has_point) h.ctrl.set_relay_point(Cell{r.point_x, r.point_y});
  h.alive = h.lived = true;
  spdlog::info("agents {}+: agent {} rejoins after tick {}", first_, r.id, r.tick);
  send_move(h, r.tick + 1);
}

void AgentNode::rejoin_at(int64_t tick) {
  for (auto it = rejoins_.begin(); it != rejoins_.end();) {
    if (it->second.tick > tick) {
      ++it;
      continue;
    }
    if (it->second.tick == tick) rejoin(it->second);
    it = rejoins_.erase(it);
  }
}

// A restarted process: its agents are dead until the world admits them
// again. Meanwhile it only drains its streams; it says it is ready (its
// AgentStatus, which claims its partition at the world) once the world's
// views show its agents dead (the world let go of the old process) and
// the relay's orders reach it (the relay's writer knows its reader).
void AgentNode::standby() {
  for (auto& h : team_) h->alive = h->lived = false;
  bool dead_seen = false, orders_seen = false, carried_seen = false;
  std::map<int64_t, View> recent;  // the last views, by tick
  // It may wait the whole run; only a world that goes silent ends it.
  const int silence_ms = std::max(opt_.startup_ms, std::max(opt_.timeout_ms * 4, 30000));
  auto last_view = Clk::now();
  Clk::time_point matched_since{};  // the reader first had the relay's writer
  while (true) {
    watch_parent(opt_.parent_pid);
    deliveries_.take([&](const antsar_Delivery& d, const dds::SampleInfo&) {
      if (d.first != first_) return;
      if (d.view._length == 0) {  // a pheromone delivery: only its carried orders matter here
        carried_seen = carried_seen || (d.orders._length == 1 && emu::valid_orders(d.orders._buffer[0], opt_.run,
                                                                                     s_.agents, width_, height_));
        return;
      }
      if (d.view._buffer[0].phase == static_cast<uint8_t>(Phase::Done)) {
        done_ = true;
        return;
      }
      std::optional<View> v = parse_view(d);
      if (!v) return;
      last_view = Clk::now();
      dead_seen = dead_seen || std::none_of(v->agents.begin(), v->agents.end(), [](const ViewAgent& a) { return a.alive; });
      recent[v->tick] = std::move(*v);
      while (recent.size() > 16) recent.erase(recent.begin());
    });
    if (done_) return;
    orders_.take([&](const antsar_Orders& m, const dds::SampleInfo&) {
      orders_seen = orders_seen || emu::valid_orders(m, opt_.run, s_.agents, width_, height_);
    });
    // Ticks without reports due send the relay's orders through the world:
    // then its writer having matched this reader is what can be seen (the
    // two ends match in the same exchange of announcements).
    if (carried_seen && !orders_seen && orders_.matched().current > 0) {
      if (matched_since == Clk::time_point{}) matched_since = Clk::now();
      orders_seen = Clk::now() - matched_since > std::chrono::milliseconds(200);
    }
    if (dead_seen && orders_seen) write_status(Clk::now() - last_status_ > std::chrono::milliseconds(200));
    take_rejoins();
    // A Rejoin of tick T comes while the world waits for the moves of T + 1:
    // one older than the newest view is an earlier process's (it stays in
    // the transient_local history of its id).
    if (!recent.empty())
      std::erase_if(rejoins_, [&](const auto& r) { return r.second.tick < recent.rbegin()->first; });
    if (!rejoins_.empty()) {
      const int64_t t = rejoins_.begin()->second.tick;
      const auto v = recent.find(t);
      if (v != recent.end()) {  // the view of the tick it comes back at: where it stands, what it senses
        on_tick(v->second);
        orders_in_.clear();
        standby_until_ = t;
        rejoin_at(t);
        write_status(true);
        return;
      }
    }
    if (Clk::now() - last_view > std::chrono::milliseconds(silence_ms))
      throw std::runtime_error("the world went silent (standby of a restarted process)");
    deliveries_.wait_until(after_ms(10));
  }
}

void AgentNode::on_tick(const View& t) {
  tick_ = t.tick;
  for (const ViewAgent& a : t.agents) {
    Hosted& h = agent(a.id);  // take_view(): only hosted ids
    h.sense.pos = a.pos;
    h.sense.open_mask = a.open_mask;
    h.sense.rssi = a.rssi;
    h.sense.on_target = a.on_target;
    h.neighbours.assign(a.neighbours.begin(), a.neighbours.end());
    h.newcomers.assign(a.newcomers.begin(), a.newcomers.end());
    // The world's word on who is alive is final (an agent it took for dead,
    // or one a forged Rejoin woke, acts no more).
    if (!a.alive && h.alive) {
      h.alive = false;
      spdlog::warn("agents {}+: the world counts agent {} dead at tick {}", first_, a.id, t.tick);
    }
    if (t.tick > 0 && h.alive) {
      const auto done = static_cast<Dir>(a.done);  // valid_world_tick(): 0..4
      h.ctrl.moved(done, h.sense.pos, static_cast<uint32_t>(t.tick));
    }
  }
}

void AgentNode::report() {
  for (auto& hp : team_) {
    Hosted& h = *hp;
    if (!h.lived) continue;  // never came back (a restarted process)
    antsar_AgentReport r{};
    r.id = static_cast<uint16_t>(h.ctrl.id());
    r.run = opt_.run;
    r.state = static_cast<uint8_t>(h.ctrl.state());
    r.energy = h.ctrl.energy();
    r.return_energy = h.ctrl.return_energy();
    r.energy_at_discovery = h.account.energy_at_discovery;
    r.energy_at_close = h.account.energy_at_close;
    r.stranded = static_cast<uint16_t>(h.account.stranded);
    r.stranded_by_close = static_cast<uint16_t>(h.account.stranded_by_close);
    r.sent = h.sent;
    r.bytes = h.bytes;
    r.dropped_entries = h.dropped_entries;
    // Process-wide counters go in the first hosted agent's report only.
    const bool first = h.ctrl.id() == first_;
    r.samples_in = first ? samples_in_ : 0;
    r.samples_accepted = first ? accepted_ : 0;
    r.samples_rejected = first ? rejected_ : 0;
    r.samples_filtered = first ? filtered_ : 0;
    r.samples_late = first ? late_ : 0;
    r.messages_missing = first ? missing_ : 0;
    r.views_missing = first ? views_missing_ : 0;
    r.faults_acted = first ? faults_acted_ : 0;
    r.resends = first ? resends_ : 0;
    r.hovers = h.hovers;
    dds::borrow(r.known_at_discovery, h.known_at_disc);
    reports_.write(r);
  }
  reports_.wait_for_acks(std::chrono::seconds(5));
}

int AgentNode::run() {
  await_setup();
  await_peers();
  if (rejoining_) {
    standby();
    if (done_) return 0;  // the run ended before it came back: nothing to report
  } else {
    write_status(true);
  }
  auto deadline = after_ms(opt_.startup_ms);
  while (!done_) {
    watch_parent(opt_.parent_pid);
    take_pheromones();  // also takes the ticks' views
    if (rejoin_in_) {  // a later restart of a dead agent hosted here: after this tick's moves
      take_rejoins();
      rejoin_at(tick_);
    }
    if (views_.empty()) {
      // The world may lack this process's moves: all of them again, in
      // their order (a copy goes on only after its writer's earlier ones).
      if (asked_again() && !moves_sent_.empty()) {
        for (const auto& [m, stamp] : moves_sent_) moves_.again(m, stamp);
        ++resends_;
      }
      if (!deliveries_.wait_until(std::min(deadline, after_ms(rejoin_in_ ? 10 : 200))) && Clk::now() > deadline)
        throw std::runtime_error("the world went silent");
      continue;
    }
    deadline = after_ms(std::max(opt_.timeout_ms * 4, 30000));
    const View t = std::move(views_.front());
    views_.pop_front();
    if (t.phase == static_cast<uint8_t>(Phase::Done)) {
      done_ = true;
      break;
    }
    on_tick(t);
    if (tick_ > 0) {
      exchange(
          radio_, static_cast<uint32_t>(tick_), count_, [this](int k) -> AgentController& { return team_[k]->ctrl; },
          [this](int k) { return shares(s_.sharing, team_[k]->alive, team_[k]->ctrl.state()); });
      merge_delayed(tick_, false);
      if (t.reports_due) send_home_reports(tick_, t.phase == static_cast<uint8_t>(Phase::Repair));
      // Without reports due the world carries the relay's orders in the
      // tick's delivery (lockstep; RelayNode::on_tick).
      await_orders(tick_, opt_.clock == Clock::Lockstep && !t.reports_due);
    }
    if (tick_ > 0)
      emu::act_on_faults(s_, Role::Agent, first_, count_, tick_, discovered_at_ == tick_, closed_at_ == tick_,
                         "antsar-agent");
    if (crash_at_ >= 0 && tick_ >= crash_at_) {
      std::fprintf(stderr, "antsar-agent %d: crashing at tick %lld as told (--crash-at-tick)\n", first_,
                   static_cast<long long>(tick_));
      std::fflush(stderr);
      raise(SIGKILL);
    }
    if (stall_at_ >= 0 && tick_ == stall_at_) {
      // Fault injection: stay silent past the world's deadline once.
      std::this_thread::sleep_for(std::chrono::milliseconds(opt_.timeout_ms + 500));
    }
    if (!done_) send_moves(tick_ + 1);
    write_status(false);
  }
  report();
  return 0;
}

}  // namespace antsar::emu
