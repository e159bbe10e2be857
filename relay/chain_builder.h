// Phase II (SPEC section 4): from the agent on the target, stop agents one by
// one, each linked to the last stopped agent L and chosen by the relay rule,
// until L links to S, then pick the cheapest route over the stopped agents
// with Dijkstra. Pure logic over agent graphs and what agents report: the
// caller moves the agents and rebuilds the graph every tick.
// Invariant: under RelayRule::Home every stop lowers L's home distance, so
// the chain never has more links than T's agent has steps home.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "relay/agent_graph.h"
#include "relay/dijkstra.h"
#include "relay/relay_rules.h"

namespace antsar {

class ChainBuilder {
 public:
  explicit ChainBuilder(int agents, RelayRules rules = {});

  // Discovery: `target_agent` stands on T and stops. If the graph of all
  // agents already connects it to S, the chain closes at once over any agent
  // (Dijkstra over the whole graph).
  void start(int target_agent, const AgentGraph& g, const AgentReports& reports);

  // After a tick's moves: the stopping repetition. moving[i] says whether
  // agent i may still be stopped (searching and alive); positions are where
  // the agents stand. Returns the agents stopped this call, in order.
  //  - candidates: moving agents linked to L; Strict drops infinite depth;
  //    Home keeps only home distances below L's; Recruit keeps only home
  //    distances at most L's relay point's, or agents standing on the point;
  //  - best: smallest depth (finite before infinite), then the smaller home
  //    distance (Home) or the cheaper link to L (Paper, Strict), then the
  //    lower id.
  std::vector<int> step(const AgentGraph& g, const std::vector<bool>& moving, const AgentReports& reports,
                        std::span<const Cell> positions = {});

  bool closed() const { return closed_; }
  int last() const { return last_; }
  int target_agent() const { return target_agent_; }
  const RelayRules& rules() const { return rules_; }
  const std::vector<bool>& stopped() const { return stopped_; }
  // Agents stopped so far, in stopping order (T's agent first).
  const std::vector<int>& order() const { return order_; }
  // Under Recruit while the chain is open: the relay point L named.
  std::optional<Cell> relay_point() const;
  // Valid once closed(): agent ids from the victim to the base (S excluded).
  const std::vector<int>& route() const { return route_; }
  double route_cost() const { return route_cost_; }
  // An agent died. If it was stopped, the chain is cut there: it and every
  // agent stopped after it are no longer stopped, L falls back to the agent
  // stopped just before it, and the procedure carries on from there. If it
  // was T's agent, nothing is stopped any more (target_agent() is -1 and
  // step() does nothing): the caller restarts the search. Returns the live
  // agents that are no longer stopped, in stopping order.
  // During a repair, an anchor that dies only stops being stopped, and T's
  // agent dying leaves target_agent() as it was (last() is -1).
  std::vector<int> drop(int agent);

  // Route repair (beyond the paper): a closed chain one of whose route
  // agents, `dead`, died opens again at the break. The live route agents
  // stay stopped: those from T's agent to the break keep their order and the
  // last of them is L; those beyond it, towards S, are anchors. step() then
  // stops agents by the same rule (and L's relay point) until L links to S
  // or to an anchor that still reaches S, and the new route is the cheapest
  // over the stopped agents. If `dead` is T's agent, nothing can repair it
  // (last() is -1; target_agent() still names the agent that found T).
  // False, with nothing changed, if the chain is not closed or `dead` is
  // not on its route.
  bool reopen(int dead);
  bool repairing() const { return repairing_; }

  // Everything the builder has decided so far, as plain data (a relay that
  // restarts takes up from it: launcher/sim/mission_checkpoint.h).
  struct State {
    std::vector<bool> stopped;
    std::vector<int> order, home, anchors, route;
    std::vector<std::optional<AgentReports::Point>> point;
    int target_agent = -1, last = -1;
    bool closed = false, repairing = false;
    double route_cost = 0.0;
  };
  State state() const;
  // The builder as `s` left it, or false (nothing changed) if `s` does not
  // fit a team of this size (lengths, ids out of the team).
  bool restore(const State& s);

 private:
  void stop(int agent, const AgentReports& reports);
  void refresh_last(const AgentReports& reports);
  void close(const AgentGraph& g, bool any_agent);
  bool reaches_home(const AgentGraph& g) const;

  RelayRules rules_;
  std::vector<bool> stopped_;
  std::vector<int> order_;  // stopped agents in stopping order
  // Of each stopped agent, as it reported when stopped: its home distance
  // (Home rule) and the relay point it names (Recruit).
  std::vector<int> home_;
  std::vector<std::optional<AgentReports::Point>> point_;
  int target_agent_ = -1;
  int last_ = -1;
  bool closed_ = false;
  bool repairing_ = false;
  std::vector<int> anchors_;  // in repair: live route agents beyond the break
  std::vector<int> route_;
  double route_cost_ = 0.0;
};

}  // namespace antsar
