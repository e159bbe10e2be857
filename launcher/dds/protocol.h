// The lockstep protocol shared by antsar-world, antsar-agent and
// antsar-relay (see idl/antsar.idl for the order of a tick): who wrote a
// sample, the checks every received sample passes, Orders and reports.
#pragma once

#include <algorithm>
#include <chrono>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "launcher/dds/dds.h"
#include "launcher/dds/topics.h"
#include "launcher/dds/partitions.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/scenario.h"

namespace antsar::emu {

inline constexpr uint16_t kRelayStatusId = 0xFFFE;  // AgentStatus id the relay uses when ready

// Which agent process wrote a sample: the first id its writer's partition
// names (pF, see partitions.h) and the writer's participant. A writer in no
// sender partition is nobody (nullopt): the caller drops its samples and
// counts them. (Under DDS Security only agent-F's identity may write in pF.)
//
// A partition may also be claimed by one participant (the world claims pF
// for the participant whose AgentStatus it takes first, before tick 0:
// every agent process says it is ready that way); from then on only that
// participant's writers speak for pF, which keeps out a second participant
// writing there, even one holding agent-F's certificate.
class Senders {
 public:
  struct Sender {
    int first = -1;
    std::array<uint8_t, 16> participant{};
  };
  template <class R>
  std::optional<Sender> of(const R& reader, dds_instance_handle_t writer) {
    if (auto it = known_.find(writer); it != known_.end()) return it->second;
    const std::optional<dds::Publication> p = reader.publication(writer);
    if (!p) return std::nullopt;  // not matched (yet): ask again next time
    return known_.emplace(writer, judge(*p)).first->second;
  }
  // Judges every writer `reader` matches now that it has not seen: a
  // sample may be taken after its writer is gone (an agent's last report),
  // when it can no longer be asked about. Call it each tick.
  template <class R>
  void learn(const R& reader) {
    for (dds_instance_handle_t h : reader.publications())
      if (!known_.count(h)) (void)of(reader, h);
  }
  // Claims s.first for s.participant unless another participant has it;
  // whether s's participant holds it now.
  bool claim(const Sender& s);
  // Whether s's participant has claimed s.first.
  bool holds(const Sender& s) const;
  // Frees the claim on `first` (its process is dead and a new one may
  // take its place: a restart).
  void release(int first) { owner_.erase(first); }

 private:
  static std::optional<Sender> judge(const dds::Publication& p);
  std::unordered_map<dds_instance_handle_t, std::optional<Sender>> known_;
  std::map<int, std::array<uint8_t, 16>> owner_;
};

// Orders <-> IDL.
struct OrdersMsg {
  int64_t tick = 0;
  Phase phase = Phase::Search;
  Orders orders;
  std::vector<AgentState> states;
  int target_agent = -1;
  int64_t discovery_tick = -1, closed_tick = -1;
  int stopped = 0;
  std::vector<int> route;
  double route_cost = 0;
  MissionEnd end = MissionEnd::Running;
  uint64_t reports_rejected = 0, reports_missing = 0;
  std::vector<RouteRepair> repairs;
  std::vector<uint8_t> mission_state;  // Mission::checkpoint() after the orders, or empty
};
OrdersMsg orders_from_idl(const antsar_Orders& m);
// Tick `tick`'s orders `o` of mission `m` (its state after them), with the
// relay's counts of dropped and missing HomeReports so far; with_state:
// the mission's checkpoint too.
OrdersMsg orders_msg(int64_t tick, const Mission& m, const Orders& o, uint64_t reports_rejected,
                     uint64_t reports_missing, bool with_state);
// The Orders sample of `o` for run `run` and the storage it borrows (so it
// neither copies nor moves): orders_from_idl(sample()) gives `o` back,
// without its mission state unless with_state.
class OrdersSample {
 public:
  OrdersSample(const OrdersMsg& o, uint64_t run, bool with_state = true);
  OrdersSample(const OrdersSample&) = delete;
  OrdersSample& operator=(const OrdersSample&) = delete;
  const antsar_Orders& sample() const { return msg_; }

 private:
  antsar_Orders msg_{};
  std::vector<uint16_t> stop_, hold_, release_, resume_, route_;
  std::vector<uint8_t> states_;
  std::vector<std::vector<uint16_t>> repair_routes_;
  std::vector<antsar_RouteRepair> repairs_;
};
// The most bytes a mission's checkpoint of a team of `agents` may take on
// the wire (a longer one is refused as hostile).
inline size_t max_mission_state(int agents) { return 65536 + 4096 * static_cast<size_t>(agents); }

// Whether a world tick can be applied by the process of agents first ..
// first + count - 1 (the relay: 0 .. agents - 1): one entry per such agent
// in id order, each on a cell of the width x height grid, with a move
// (0..4) and an open mask (0..15) that exist and neighbours that are agents
// of the team of `agents`. A hostile or corrupt sample must be dropped
// whole, never half applied.
bool valid_world_tick(const antsar_WorldTick& t, int first, int count, int agents, int width, int height);

// Whether an Orders sample is whole and well-formed for run `run` of a
// team of `agents` on a width x height grid: every agent's state, a phase,
// ids of the team only, a relay point on the grid. Anything else is
// dropped and counted, never applied.
bool valid_orders(const antsar_Orders& m, uint64_t run, int agents, int width, int height);

// Whether a Rejoin sample can be acted on by the process of agents first ..
// first + count - 1 of run `run`: one of its agents, a tick that exists, a
// cell of the width x height grid, a finite energy >= 0, a relay point (if
// any) on the grid. Anything else is dropped and counted.
bool valid_rejoin(const antsar_Rejoin& r, uint64_t run, int first, int count, int width, int height);

// Whether one pheromone message of Delivery d is whole and well-formed for
// tick `tick` of a team of `agents` on a grid of `cells` cells: a deposit
// (one entry, to everyone) or a catch-up (to one agent), from an agent of
// the team, its entries within d's two arrays (of one length), each on the
// grid with a finite value >= 0. The medium and the agents drop, and count,
// every message that is not.
bool valid_pheromone(const antsar_Delivery& d, const antsar_Pheromone& m, int64_t tick, int agents, uint32_t cells);
// Whether d's two arrays are of one length and every entry in them is on a
// grid of `cells` cells with a finite value >= 0, in one pass over the
// arrays. If so, valid_pheromone(d, m, ...) equals
// valid_pheromone_shape(d, m, ...) for every message m of d.
bool valid_entries(const antsar_Delivery& d, uint32_t cells);
// valid_pheromone() without looking at m's entries.
bool valid_pheromone_shape(const antsar_Delivery& d, const antsar_Pheromone& m, int64_t tick, int agents, uint32_t cells);

// Whether the agents send HomeReports after the exchange of tick t: when the
// relay's mission will ask (Mission::wants_reports), as the tick shows it:
// Phase II, or a searching agent on T.
bool home_reports_due(const antsar_WorldTick& t);

// The relay's side of the agents' reports: filled from HomeReports
// samples, answering with each agent's newest report (unreported: no way
// home). A process hosting ids first..first+per-1 may report only those.
class ReportTable : public AgentReports {
 public:
  ReportTable(int agents, int per_process)
      : per_(std::max(per_process, 1)), home_(agents, kUnreachable), point_(agents), tick_(agents, -1) {}
  // Takes one sample's reports, if for this run and no newer than `tick`
  // (older reports of an agent never replace newer ones). Returns false,
  // taking nothing, if it is malformed (ids outside the sender's block,
  // distances or points that cannot exist in a width x height maze).
  bool take(const antsar_HomeReports& m, uint64_t run, int64_t tick, int width, int height);
  // The tick of the agent's newest report (-1: none yet).
  int64_t reported(int agent) const { return tick_[agent]; }
  int home_distance(int agent) const override { return home_[agent]; }
  std::optional<Point> relay_point(int agent) const override { return point_[agent]; }

 private:
  int per_;
  std::vector<int> home_;
  std::vector<std::optional<Point>> point_;
  std::vector<int64_t> tick_;
};
std::vector<uint16_t> to_u16(const std::vector<int>& v);

// Pheromone messages' entries as the wire holds them: two arrays of one
// length (Delivery.cells, Delivery.values), each message a range of them
// (Pheromone.first, Pheromone.count).
struct WireEntries {
  std::vector<uint32_t> cells;
  std::vector<float> values;
  WireEntries() = default;
  explicit WireEntries(std::span<const PheromoneEntry> e) { append(e); }
  void append(std::span<const PheromoneEntry> e);
  // Appends message m's entries of delivery d (after valid_pheromone());
  // returns where they start here.
  size_t append(const antsar_Delivery& d, const antsar_Pheromone& m);
  // Appends entries first .. first + count - 1 of another; returns where
  // they start here.
  size_t append(const WireEntries& from, size_t first, size_t count);
  void clear() {
    cells.clear();
    values.clear();
  }
  size_t size() const { return cells.size(); }
  // Points d's arrays at these entries (no copy: valid while this lives
  // unchanged; write() serialises at once).
  void lend(antsar_Delivery& d) const;
};
// Makes m the range first .. first + count - 1 of its delivery's entries.
inline void set_range(antsar_Pheromone& m, size_t first, size_t count) {
  m.first = static_cast<uint32_t>(first);
  m.count = static_cast<uint32_t>(count);
}
// Appends m's entries in d to out (after valid_pheromone()).
void append_entries(const antsar_Delivery& d, const antsar_Pheromone& m, std::vector<PheromoneEntry>& out);
// m's entries in d, copied (after valid_pheromone()).
std::vector<PheromoneEntry> entries_of(const antsar_Delivery& d, const antsar_Pheromone& m);

using Clk = std::chrono::steady_clock;
inline Clk::time_point after_ms(int ms) { return Clk::now() + std::chrono::milliseconds(ms); }
// The time left until deadline (0 once it has passed).
inline std::chrono::nanoseconds left_until(Clk::time_point deadline) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::max(deadline - Clk::now(), Clk::duration(0)));
}

}  // namespace antsar::emu
