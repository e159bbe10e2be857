// antsar-relay's work as a class: it reads the world's ticks (true
// positions, who is alive), runs the mission (discovery, the depth-guided
// chain, Dijkstra, release, repair) over the agents' HomeReports and
// publishes each tick's Orders.
#pragma once

#include <cstdint>
#include <vector>

#include "launcher/dds/dds.h"
#include "launcher/dds/protocol.h"
#include "launcher/dds/topics.h"
#include "launcher/nodes/process.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/radio_cuts.h"
#include "launcher/sim/scenario.h"
#include "world/grid.h"
#include "world/link_table.h"

namespace antsar::emu {

class RelayNode {
 public:
  // Loads the scenario of `opt` (throws ScenarioError) and joins the run's
  // domain (throws Refused / dds::Error). per_process: the agents each agent
  // process hosts (ids in blocks of this size). resume > 0: this relay is
  // the run's resume-th restart (a restart relay fault) and takes up from
  // the state the world kept.
  RelayNode(const ProcessOptions& opt, int per_process, int resume = 0);
  // Says ready once the world and every agent process are matched, then
  // answers every world tick with Orders until the world says Done.
  // Returns the process's exit code (0, or 1 when the world went silent).
  int run();

 private:
  // What the relay drops or misses, reported with every Orders sample.
  struct Counters {
    uint64_t bad_reports = 0, missing_reports = 0, bad_ticks = 0;  // bad_ticks: logged only
  };
  void say_ready();
  // A restarted relay: waits for the world's RelayCheckpoint and takes up
  // from it (throws if none comes within --startup-ms or it does not fit).
  void take_up();
  // Acts on one world tick sample; false once the world said Done.
  bool on_tick(const antsar_WorldTick& t);
  // Takes the HomeReports that have come in; in lockstep, waits until every
  // live agent that is searching or stopped has reported for `tick`, or the
  // deadline passes. Returns how many of those have no report of `tick`.
  int await_reports(int64_t tick);

  ProcessOptions opt_;
  Scenario s_;
  Grid grid_;
  LinkTable links_;
  Mission mission_;
  RadioCuts cuts_;  // the relay graph's links under the schedule's cuts
  ReportTable reports_;
  Counters counters_;
  dds::Participant p_;
  dds::Topic<antsar_WorldTick> tick_topic_;
  dds::Topic<antsar_Orders> orders_topic_;
  dds::Topic<antsar_AgentStatus> status_topic_;
  dds::Topic<antsar_HomeReports> reports_topic_;
  dds::Topic<antsar_RelayCheckpoint> checkpoint_topic_;
  dds::CopiedReader<antsar_WorldTick> ticks_;
  dds::CopiedReader<antsar_HomeReports> home_in_;
  dds::CopiedWriter<antsar_Orders> orders_;        // to the world and every agent process
  dds::CopiedWriter<antsar_Orders> world_orders_;  // a lockstep tick without reports due: the world's alone
  dds::Writer<antsar_AgentStatus> status_;
  Senders senders_;  // whose HomeReports are whose
  std::vector<Cell> pos_;
  std::vector<bool> alive_;
  int64_t last_ = 0;
  int resume_;
  bool with_state_;  // the run may restart the relay: every Orders carries the mission's state
  // The last orders as written, kept for the world's asking: when it writes
  // the tick again that this relay has (CopiedReader::asked), it lacks
  // them, and they go again.
  struct Sent {
    OrdersMsg msg;                        // borrowed by sample
    std::optional<OrdersSample> sample;
    dds::CopiedWriter<antsar_Orders>* to = nullptr;
    dds_time_t stamp = 0;
  } sent_;
  uint64_t asked_seen_ = 0;
};

}  // namespace antsar::emu
