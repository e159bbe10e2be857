// The run's phase logic (SPEC sections 3-4), shared by both engines: it
// watches true positions after every tick, detects discovery, drives the
// chain builder, decides who holds and who is released, and notices the end.
// It gives orders and keeps the agent states those orders imply (a mirror
// of the controllers' own states, so a separate relay process can run it);
// the caller carries the orders out. Pure logic: no transport.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "agent/controller.h"
#include "launcher/sim/route_repair.h"
#include "relay/chain_builder.h"
#include "world/link_table.h"

namespace antsar {

// Repair (beyond the paper): Return with the route broken by a dead route
// agent; replacements are stopped from the agents flying home or called out
// from S (4 on the wire, after Done, so the first four keep their numbers).
enum class Phase : uint8_t { Search = 0, Relay = 1, Return = 2, Done = 3, Repair = 4 };
const char* phase_name(Phase p);
// "search" -> Search, "relay" -> Relay, anything else -> Return.
Phase last_phase(const std::string& stop_after);

// Why a mission ended (its phase Done): the mission was done, or how it
// failed. The text (mission_end_text) is what the result JSON says.
enum class MissionEnd : uint8_t {
  Running,                   // not ended
  Ok,                        // the last phase asked for was reached
  RouteNotRepaired,          // every agent home with the route still broken
  NotEnoughAgents,           // Phase II with no searching agent left
  MaxRelayTicks,             // Phase II past max_relay_ticks
  MaxTicksBeforeDiscovery,   // max_ticks in Phase I
  MaxTicksBeforeClosure,     // max_ticks in Phase II
  MaxTicksRouteBroken,       // max_ticks in a repair
  MaxTicksBeforeReturn,      // max_ticks with agents still flying home (the last: valid_orders
                             // bounds the wire's octet by it)
};
const char* mission_end_text(MissionEnd e);

struct Orders {
  std::vector<int> stop;     // agents to stop (in order)
  std::vector<int> hold;     // route agents: hold position
  std::vector<int> release;  // everyone else: fly home
  std::vector<int> resume;   // stopped agents back to searching (a chain agent died)
  bool discovered = false;   // discovery happened this tick
  bool closed = false;       // the chain closed this tick
  // The relay point in force (relay_motion = recruit, chain open): moving
  // agents that know it fly there. Sent with every tick's orders.
  std::optional<Cell> relay_point;
  // Whether any agent is told to change state.
  bool commands() const { return !stop.empty() || !hold.empty() || !release.empty() || !resume.empty(); }
};

// What an agent does with its orders (both engines call this).
// Returns false if a release found no way home (the agent then holds).
bool obey(AgentController& agent, const Orders& orders, Cell here);

struct MissionLimits {
  int64_t max_ticks = 100000;
  int64_t max_relay_ticks = 0;  // ticks from discovery to a closed chain; 0 = no limit
  Phase last = Phase::Return;   // the last phase to run (Relay: end when the
                                // chain closes; Search: end at discovery)
};

class Mission {
 public:
  // Keeps a pointer to `links`, which must outlive the mission (or its next
  // relink()).
  Mission(const LinkTable& links, Cell base, Cell target, int agents, MissionLimits limits = {}, RelayRules rules = {});

  // After tick `tick`'s moves and sharing: true positions, who is alive and
  // what the agents report (asked only during Phase II and at discovery).
  // Returns the orders for this tick; states() then holds the states after
  // them, and phase() is Done when every released agent is home, a limit
  // has passed, or no moving agent is left to close the chain.
  // From the next tick on, the relay's graph uses `links` (a table of the
  // same grid, which must outlive its use here): a radio cut.
  void relink(const LinkTable& links) { links_ = &links; }
  Orders after_tick(int64_t tick, std::span<const Cell> positions, const std::vector<bool>& alive,
                    const AgentReports& reports);
  // Whether after_tick() of a tick at which these agents stand on T (or
  // not) will ask for reports: the relay process waits for them only then
  // (Phase II, a repair, or a searching agent on T).
  bool wants_reports(std::span<const Cell> positions, const std::vector<bool>& alive) const;
  // A released agent whose map knew no way home holds instead.
  void stranded(int agent) { states_[agent] = AgentState::Holding; }

  const std::vector<AgentState>& states() const { return states_; }
  Phase phase() const { return phase_; }
  MissionEnd end_reason() const { return end_; }
  // mission_end_text(end_reason()): "" while running, "ok", or why it failed.
  const char* reason() const { return mission_end_text(end_); }
  int64_t discovery_tick() const { return discovery_tick_; }
  int64_t closed_tick() const { return closed_tick_; }
  int64_t done_tick() const { return done_tick_; }
  int target_agent() const { return chain_.target_agent(); }
  const ChainBuilder& chain() const { return chain_; }
  int stopped_count() const;

  // Route repairs (beyond the paper): a route agent died after the chain
  // closed (`broke`: the tick its death was seen); the live route agents
  // hold, the agents that are home are called out again, and those flying
  // or called out that pass the stopping rule from the break are stopped
  // (told to hold) until the route links up again (`repaired`: that tick,
  // -1 while broken), with the new `route`. Released agents keep flying
  // home meanwhile. A repair with no stop for as many ticks as the maze has
  // open cells gives up. The run ends as ever when no agent is left flying,
  // then with the reason "the route broke and could not be repaired" if it
  // is still broken.
  const std::vector<RouteRepair>& repairs() const { return repairs_; }
  // The route as the chain first closed (empty before), and its cost.
  const std::vector<int>& closed_route() const { return closed_route_; }
  double closed_route_cost() const { return closed_route_cost_; }

  // The mission's whole state between two ticks, as bytes (CBOR): what a
  // relay process that restarts takes up from (the world keeps the last
  // one). A mission of the same scenario that restores it gives the same
  // orders from the next tick on as this one would.
  std::vector<uint8_t> checkpoint() const;
  // Takes up from checkpoint() bytes; false, with nothing changed, if they
  // are malformed or are not of a team and maze of this mission's size.
  bool restore(std::span<const uint8_t> bytes);

 private:
  void note_deaths(int64_t tick, const std::vector<bool>& alive, Orders& orders);
  void break_route(int agent, int64_t tick, Orders& orders);
  void repair(int64_t tick, std::span<const Cell> positions, const std::vector<bool>& alive,
              const AgentReports& reports, Orders& orders);
  void release(int agent, Orders& orders);
  void close(int64_t tick, Orders& orders);
  void settle(int64_t tick, const std::vector<bool>& alive);
  void end(int64_t tick, MissionEnd why);

  const LinkTable* links_;
  Cell base_, target_;
  int agents_;
  MissionLimits limits_;
  RelayRules rules_;
  Phase phase_ = Phase::Search;
  ChainBuilder chain_;
  std::vector<AgentState> states_;
  std::vector<bool> dead_;
  MissionEnd end_ = MissionEnd::Running;
  int64_t discovery_tick_ = -1, closed_tick_ = -1, done_tick_ = -1;
  std::vector<RouteRepair> repairs_;
  int64_t repair_progress_ = -1;  // the repair's first tick, then its last stop
  bool repair_gave_up_ = false;
  std::vector<int> closed_route_;
  double closed_route_cost_ = 0.0;
};

}  // namespace antsar
