#include "launcher/emulation/protocol.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <sys/prctl.h>
#include <unistd.h>
#include <sys/wait.h>

#include <spdlog/spdlog.h>

#include "idl/bind.h"
#include "launcher/network.h"
#include "launcher/security/policy.h"
#include "launcher/security/pki.h"
#include "launcher/svg.h"  // write_text_file

namespace antsar::emu {

void ProcessOptions::add_to(CLI::App& app) {
  app.add_option("--scenario", scenario_file, "resolved scenario TOML (antsar run writes it)")->required()
      ->check(CLI::ExistingFile);
  app.add_option("--domain", domain, "DDS domain id of the run")->required()->check(CLI::Range(0, 230));
  app.add_option("--run", run, "run id (all processes of a run share it)")->required();
  app.add_option("--dds-loss", dds_loss, "Cyclone XmitLossiness, per mille of all packets")
      ->check(CLI::Range(0, 1000));
  app.add_option("--clock", clock, "lockstep or free")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Clock>{{"lockstep", Clock::Lockstep},
                                                                       {"free", Clock::Free}}));
  app.add_option("--tick-ms", tick_ms, "free-run tick period, ms")->check(CLI::Range(1, 60000));
  app.add_option("--timeout-ms", timeout_ms, "lockstep wait for a missing move or message, ms")
      ->check(CLI::Range(1, 3600000));
  app.add_option("--startup-ms", startup_ms, "wait for every process at start-up, ms")
      ->check(CLI::Range(1, 3600000));
  app.add_option("--parent-pid", parent_pid, "exit when this process is gone");
  app.add_option("--processes", processes, "number of agent processes in the run")->check(CLI::Range(1, 100000));
  app.add_option("--heartbeat-ms", heartbeat_ms, "Cyclone heartbeat interval, ms (0: the shipped config's)")
      ->check(CLI::Range(0, 60000));
  app.add_option("--discovery", discovery,
                 "star: agent processes discover only the world and the relay (started first); multicast: "
                 "every process every other")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, dds::Discovery>{{"star", dds::Discovery::Star}, {"multicast", dds::Discovery::Multicast}}));
  app.add_option("--interface", interface_name, "the network interface of the run's DDS (default lo)");
  app.add_option("--hub-address", hub_address,
                 "star: the address(es) the world and the relay are asked at, comma-separated (default: the "
                 "interface's own)");
  app.add_option("--ready-file", ready_file, "write this file once the DDS participant exists");
  app.add_option("--secure", secure_dir, "DDS Security: the folder antsar certs wrote (this role's identity in it)");
}

Scenario ProcessOptions::scenario() const { return load_scenario(scenario_file); }

void watch_parent(int parent_pid) {
  if (parent_pid <= 0) return;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent_pid) std::_Exit(3);
}

namespace {

// The identity's files, checked; throws Refused.
dds::SecurityFiles security_files(const std::string& dir, Role role, int first_id) {
  namespace sec = antsar::security;
  const std::string who = role == Role::World   ? "world"
                          : role == Role::Relay ? "relay"
                                                : sec::agent_identity_in(dir, first_id);
  const sec::IdentityFiles f = sec::files_of(std::filesystem::absolute(dir).string(), who);
  try {
    sec::check_files(f, static_cast<int64_t>(std::time(nullptr)));
  } catch (const sec::PkiError& e) {
    throw Refused(e.what());
  }
  return {f.ca, f.cert, f.key, f.governance, f.permissions};
}

}  // namespace

int exit_on(const char* program, const std::exception& e) {
  const bool refused = dynamic_cast<const Refused*>(&e) != nullptr;
  std::fprintf(stderr, "%s: %s: %s\n", program, refused ? "refused" : "error", e.what());
  if (refused) return kRefusedExit;
  return dynamic_cast<const NotAllReady*>(&e) ? kNotAllReadyExit : 2;
}

dds::Participant make_participant(const ProcessOptions& o, Role role, int first_id) {
  // Every unicast socket on the interface's own address, not on 0.0.0.0
  // where any interface of the host reaches it (idl/bind.h).
  const std::string address = ipv4_of_interface(o.interface_name);
  dds::bind_unicast_to(address);
  dds::ConfigOptions c;
  c.permille_loss = o.dds_loss;
  if (o.heartbeat_ms > 0) c.heartbeat_interval = std::to_string(o.heartbeat_ms) + " ms";
  c.discovery = o.discovery;
  c.hubs = 2;
  c.hub_index = role == Role::World ? 0 : role == Role::Relay ? 1 : -1;
  c.interface_name = o.interface_name;
  c.peer = o.hub_address.empty() ? address : o.hub_address;
  if (!o.secure_dir.empty()) c.security = security_files(o.secure_dir, role, first_id);
  std::optional<dds::Participant> p;
  try {
    p.emplace(o.domain, dds::config_xml(c));
  } catch (const dds::Error& e) {
    if (!c.security.enabled()) throw;
    // What our checks do not see (a document Cyclone cannot use): Cyclone's
    // log has the detail.
    throw Refused(c.security.permissions + ": Cyclone refused the secured participant (" + e.what() + ")");
  }
  if (!o.ready_file.empty()) write_text_file(o.ready_file, "ready\n");
  return std::move(*p);
}

std::optional<Senders::Sender> Senders::judge(const dds::Publication& p) {
  if (p.partitions.size() != 1) return std::nullopt;
  const std::optional<int> first = sender_of(p.partitions[0]);
  if (!first) return std::nullopt;
  return Sender{*first, p.participant};
}

bool Senders::claim(const Sender& s) { return owner_.emplace(s.first, s.participant).first->second == s.participant; }

bool Senders::holds(const Sender& s) const {
  const auto it = owner_.find(s.first);
  return it != owner_.end() && it->second == s.participant;
}

OrdersMsg orders_from_idl(const antsar_Orders& m) {
  OrdersMsg o;
  o.tick = m.tick;
  o.phase = static_cast<Phase>(m.phase);
  o.orders.discovered = m.discovered;
  o.orders.closed = m.closed;
  auto ints = [](const auto& seq) {
    std::vector<int> v;
    for (auto x : dds::view(seq)) v.push_back(x);
    return v;
  };
  o.orders.stop = ints(m.stop);
  o.orders.hold = ints(m.hold);
  o.orders.release = ints(m.release);
  o.orders.resume = ints(m.resume);
  for (auto s : dds::view(m.states)) o.states.push_back(static_cast<AgentState>(s));
  o.target_agent = m.target_agent;
  o.discovery_tick = m.discovery_tick;
  o.closed_tick = m.closed_tick;
  o.stopped = m.stopped;
  o.route = ints(m.route);
  o.route_cost = m.route_cost;
  o.reason = m.reason ? m.reason : "";
  if (m.has_point) o.orders.relay_point = Cell{m.point_x, m.point_y};
  o.reports_rejected = m.reports_rejected;
  o.reports_missing = m.reports_missing;
  for (const auto& r : dds::view(m.repairs)) o.repairs.push_back({r.agent, r.broke, r.repaired, ints(r.route)});
  return o;
}

bool valid_world_tick(const antsar_WorldTick& t, int first, int count, int agents, int width, int height) {
  if (t.agents._length != static_cast<uint32_t>(count) || first < 0 || first + count > agents) return false;
  const auto ids_ok = [agents](const auto& seq) {
    for (uint16_t id : dds::view(seq))
      if (id >= agents) return false;
    return true;
  };
  auto k = static_cast<uint32_t>(first);
  for (const auto& a : dds::view(t.agents)) {
    if (a.id != k++ || a.x < 0 || a.y < 0 || a.x >= width || a.y >= height || a.done > 4 || a.open_mask > 15)
      return false;
    if (!ids_ok(a.neighbours) || !ids_ok(a.newcomers)) return false;
  }
  return true;
}

namespace {

// Stops this process for `ms` milliseconds: a forked helper (which only
// sleeps and signals) sends the SIGCONT.
void pause_self(int ms) {
  const pid_t me = getpid();
  const pid_t helper = fork();
  if (helper == 0) {
    timespec t{ms / 1000, static_cast<long>(ms % 1000) * 1000000L};
    while (nanosleep(&t, &t) != 0) {
    }
    kill(me, SIGCONT);
    _exit(0);
  }
  if (helper < 0) return;  // no helper, no pause: it would never end
  raise(SIGSTOP);
  waitpid(helper, nullptr, 0);
}

}  // namespace

void act_on_faults(const Scenario& s, Role role, int first, int count, int64_t tick, bool discovered_now,
                   bool closed_now, const char* program) {
  const auto mine = [&](const FaultSpec& f, int index) {
    if (f.kind == FaultSpec::Kind::KillAgents) {
      if (role != Role::Agent) return false;
      for (int a : fault_agents(f, s.agents, s.seed, index))
        if (a >= first && a < first + count) return true;
      return false;
    }
    // A loss window acts in the receivers' fault layer; a restart in the
    // launcher (a new process) and the world (which admits it again).
    if (f.kind == FaultSpec::Kind::Loss || f.kind == FaultSpec::Kind::Restart) return false;
    switch (f.process) {
      case FaultSpec::Process::World: return role == Role::World;
      case FaultSpec::Process::Relay: return role == Role::Relay;
      case FaultSpec::Process::Agent: return role == Role::Agent && f.agent >= first && f.agent < first + count;
    }
    return false;
  };
  for (size_t k = 0; k < s.faults.size(); ++k) {
    const FaultSpec& f = s.faults[k];
    if (!f.due(tick, discovered_now, closed_now) || !mine(f, static_cast<int>(k) + 1)) continue;
    spdlog::warn("{}: fault '{}' acts at tick {}", program, format_fault(f), tick);
    spdlog::default_logger()->flush();
    if (f.kind == FaultSpec::Kind::Pause) pause_self(f.ms);
    else raise(SIGKILL);
  }
}

bool valid_rejoin(const antsar_Rejoin& r, uint64_t run, int first, int count, int width, int height) {
  const auto on_grid = [&](int x, int y) { return x >= 0 && y >= 0 && x < width && y < height; };
  return r.run == run && r.id >= first && r.id < first + count && r.tick >= 1 && on_grid(r.x, r.y) &&
         std::isfinite(r.energy) && r.energy >= 0 && (!r.has_point || on_grid(r.point_x, r.point_y));
}

bool valid_orders(const antsar_Orders& m, uint64_t run, int agents, int width, int height) {
  if (m.run != run || m.states._length != static_cast<uint32_t>(agents) || m.phase > static_cast<uint8_t>(Phase::Repair))
    return false;
  for (uint8_t st : dds::view(m.states))
    if (st > static_cast<uint8_t>(AgentState::Home)) return false;
  const auto ids_ok = [agents](const auto& seq) {
    for (uint16_t id : dds::view(seq))
      if (id >= agents) return false;
    return true;
  };
  if (!ids_ok(m.stop) || !ids_ok(m.hold) || !ids_ok(m.release) || !ids_ok(m.resume) || !ids_ok(m.route)) return false;
  for (const auto& r : dds::view(m.repairs))
    if (r.agent >= agents || r.broke < 0 || r.repaired < -1 || !ids_ok(r.route)) return false;
  if (m.target_agent < -1 || m.target_agent >= agents) return false;
  return !m.has_point || (m.point_x >= 0 && m.point_y >= 0 && m.point_x < width && m.point_y < height);
}

bool valid_pheromone(const antsar_Pheromone& m, int64_t tick, int agents, uint32_t cells) {
  const bool shape = (m.kind == dds::kPheromoneDeposit && m.receiver == dds::kBroadcast && m.entries._length == 1) ||
                     (m.kind == dds::kPheromoneCatchUp && m.receiver < agents && m.entries._length <= cells);
  if (m.tick != tick || m.sender >= agents || !shape) return false;
  for (const auto& e : dds::view(m.entries))
    if (e.cell >= cells || !(e.value >= 0.0f) || std::isinf(e.value)) return false;
  return true;
}

bool home_reports_due(const antsar_WorldTick& t) {
  if (t.phase == static_cast<uint8_t>(Phase::Relay) || t.phase == static_cast<uint8_t>(Phase::Repair)) return true;
  if (t.phase != static_cast<uint8_t>(Phase::Search)) return false;
  for (const auto& a : dds::view(t.agents))
    if (a.alive && a.sharing && a.on_target) return true;
  return false;
}

bool ReportTable::take(const antsar_HomeReports& m, uint64_t run, int64_t tick, int width, int height) {
  const int n = static_cast<int>(home_.size());
  const int64_t cells = static_cast<int64_t>(width) * height;
  if (m.run != run || m.first >= n || m.first % per_ != 0 || m.agents._length > static_cast<uint32_t>(per_))
    return false;
  for (const auto& r : dds::view(m.agents)) {
    const bool point_ok = !r.has_point || (r.point_x >= 0 && r.point_y >= 0 && r.point_x < width &&
                                           r.point_y < height && r.point_distance >= 0 && r.point_distance < cells);
    if (r.id < m.first || r.id >= std::min(n, m.first + per_) || r.home_distance < -1 || r.home_distance >= cells ||
        !point_ok)
      return false;
  }
  if (m.tick > tick) return true;  // valid, but for a tick the relay has not reached (free-run)
  for (const auto& r : dds::view(m.agents)) {
    if (tick_[r.id] > m.tick) continue;
    home_[r.id] = r.home_distance < 0 ? kUnreachable : r.home_distance;
    point_[r.id] = r.has_point ? std::optional<Point>(Point{Cell{r.point_x, r.point_y}, r.point_distance})
                               : std::nullopt;
    tick_[r.id] = m.tick;
  }
  return true;
}

std::vector<uint16_t> to_u16(const std::vector<int>& v) { return {v.begin(), v.end()}; }

}  // namespace antsar::emu
