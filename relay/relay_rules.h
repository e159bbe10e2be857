// The Phase II readings (SPEC section 4): which moving agent the relay may
// stop (`relay_rule`) and how the agents still moving behave
// (`relay_motion`), and what the relay needs to hear from each agent for
// them (`AgentReports`: every agent computes its own from its own map).
#pragma once

#include <climits>
#include <optional>
#include <string_view>

#include "world/cell.h"

namespace antsar {

enum class RelayRule {
  Home,    // candidates closer to S than L by their own home distance (default)
  Paper,   // the paper's Algorithm 2: any moving agent linked to L
  Strict,  // as Paper, but never an agent of infinite depth
};
enum class RelayMotion {
  Recruit,  // L names a relay point; agents that know it fly there (default)
  Model,    // the paper's: keep moving with the Phase I model
};

const char* relay_rule_name(RelayRule r);      // "home", "paper", "strict"
const char* relay_motion_name(RelayMotion m);  // "recruit", "model"
std::optional<RelayRule> parse_relay_rule(std::string_view name);
std::optional<RelayMotion> parse_relay_motion(std::string_view name);

struct RelayRules {
  RelayRule rule = RelayRule::Home;
  RelayMotion motion = RelayMotion::Recruit;
};

// Home distances are steps; an agent whose map knows no way home reports this.
inline constexpr int kUnreachable = INT_MAX;

// The relay's view of what agents report with their state. Each call answers
// for the current tick (after its moves and sharing).
class AgentReports {
 public:
  struct Point {
    Cell cell;
    int home_distance = kUnreachable;  // the point's steps to S along the namer's way home
  };
  virtual ~AgentReports() = default;
  virtual int home_distance(int agent) const = 0;
  // The relay point the agent would name as L (nullopt: it knows no way home).
  virtual std::optional<Point> relay_point(int agent) const = 0;
};

}  // namespace antsar
