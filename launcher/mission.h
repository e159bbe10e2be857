// The run's phase logic (SPEC sections 3-4), shared by both engines: it
// watches true positions after every tick, detects discovery, drives the
// chain builder, decides who holds and who is released, and notices the end.
// It gives orders; the caller carries them out (directly in-process, as DDS
// commands in the emulation). Pure logic: no transport, no agent internals.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "agent/controller.h"
#include "relay/chain_builder.h"
#include "world/link_table.h"

namespace antsar {

enum class Phase { Search, Relay, Return, Done };
const char* phase_name(Phase p);

struct Orders {
  std::vector<int> stop;     // agents to stop (in order)
  std::vector<int> hold;     // route agents: hold position
  std::vector<int> release;  // everyone else: fly home
  bool discovered = false;   // discovery happened this tick
  bool closed = false;       // the chain closed this tick
};

class Mission {
 public:
  Mission(const LinkTable& links, Cell base, Cell target, int agents, int64_t max_ticks);

  // After tick `tick`'s moves (and sharing): positions, each agent's state
  // and whether it is alive. Returns the orders for this tick.
  Orders after_tick(int64_t tick, std::span<const Cell> positions, std::span<const AgentState> states,
                    const std::vector<bool>& alive);
  // After the orders are carried out: ends the run when every released agent
  // is home, or fails it when max_ticks has passed.
  void settle(int64_t tick, std::span<const AgentState> states, const std::vector<bool>& alive);
  // An agent died (emulation only).
  void drop(int agent) { chain_.drop(agent); }

  Phase phase() const { return phase_; }
  bool failed() const { return !reason_.empty() && reason_ != "ok"; }
  const std::string& reason() const { return reason_; }
  int64_t discovery_tick() const { return discovery_tick_; }
  int64_t closed_tick() const { return closed_tick_; }
  int64_t done_tick() const { return done_tick_; }
  int target_agent() const { return chain_.target_agent(); }
  const ChainBuilder& chain() const { return chain_; }
  int stopped_count() const;

 private:
  void close(int64_t tick, int agents, Orders& orders);

  const LinkTable* links_;
  Cell base_, target_;
  int64_t max_ticks_;
  Phase phase_ = Phase::Search;
  ChainBuilder chain_;
  std::string reason_;
  int64_t discovery_tick_ = -1, closed_tick_ = -1, done_tick_ = -1;
};

}  // namespace antsar
