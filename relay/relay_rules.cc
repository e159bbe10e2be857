#include "relay/relay_rules.h"

namespace antsar {

const char* relay_rule_name(RelayRule r) {
  switch (r) {
    case RelayRule::Home: return "home";
    case RelayRule::Paper: return "paper";
    case RelayRule::Strict: return "strict";
  }
  return "?";
}

const char* relay_motion_name(RelayMotion m) { return m == RelayMotion::Recruit ? "recruit" : "model"; }

std::optional<RelayRule> parse_relay_rule(std::string_view name) {
  for (RelayRule r : {RelayRule::Home, RelayRule::Paper, RelayRule::Strict})
    if (name == relay_rule_name(r)) return r;
  return std::nullopt;
}

std::optional<RelayMotion> parse_relay_motion(std::string_view name) {
  for (RelayMotion m : {RelayMotion::Recruit, RelayMotion::Model})
    if (name == relay_motion_name(m)) return m;
  return std::nullopt;
}

}  // namespace antsar
