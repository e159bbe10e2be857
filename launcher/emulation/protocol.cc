#include "launcher/emulation/protocol.h"

#include <csignal>
#include <cstdlib>
#include <sys/prctl.h>
#include <unistd.h>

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
}

Scenario ProcessOptions::scenario() const { return load_scenario(scenario_file); }

void watch_parent(int parent_pid) {
  if (parent_pid <= 0) return;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent_pid) std::_Exit(3);
}

dds::Participant make_participant(const ProcessOptions& o) {
  dds::ConfigOptions c;
  c.permille_loss = o.dds_loss;
  if (o.heartbeat_ms > 0) c.heartbeat_interval = std::to_string(o.heartbeat_ms) + " ms";
  return dds::Participant(o.domain, dds::config_xml(c));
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
  return o;
}

std::vector<uint16_t> to_u16(const std::vector<int>& v) { return {v.begin(), v.end()}; }

}  // namespace antsar::emu
