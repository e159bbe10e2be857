#include "relay/chain_builder.h"

#include <algorithm>

#include "relay/depth.h"

namespace antsar {

ChainBuilder::ChainBuilder(int agents, RelayRules rules)
    : rules_(rules), stopped_(agents, false), home_(agents, kUnreachable), point_(agents) {}

void ChainBuilder::stop(int agent, const AgentReports& reports) {
  stopped_[agent] = true;
  order_.push_back(agent);
  last_ = agent;
  if (rules_.rule == RelayRule::Home) home_[agent] = reports.home_distance(agent);
  if (rules_.motion == RelayMotion::Recruit) point_[agent] = reports.relay_point(agent);
}

void ChainBuilder::start(int target_agent, const AgentGraph& g, const AgentReports& reports) {
  target_agent_ = target_agent;
  stop(target_agent, reports);
  if (!cheapest_path(g, target_agent, g.base()).nodes.empty()) close(g, /*any_agent=*/true);
}

std::optional<Cell> ChainBuilder::relay_point() const {
  if (closed_ || last_ < 0 || !point_[last_]) return std::nullopt;
  return point_[last_]->cell;
}

// L's record is what it reported when stopped; a report that was missing
// then (a lost sample, a late process) is asked for again.
void ChainBuilder::refresh_last(const AgentReports& reports) {
  if (rules_.rule == RelayRule::Home && home_[last_] == kUnreachable) home_[last_] = reports.home_distance(last_);
  if (rules_.motion == RelayMotion::Recruit && !point_[last_]) point_[last_] = reports.relay_point(last_);
}

std::vector<int> ChainBuilder::step(const AgentGraph& g, const std::vector<bool>& moving,
                                    const AgentReports& reports, std::span<const Cell> positions) {
  std::vector<int> newly;
  if (closed_ || last_ < 0 || target_agent_ < 0) return newly;
  if (repairing_) {
    close(g, /*any_agent=*/false);  // the stopped agents may link up already
    if (closed_) return newly;
  }
  refresh_last(reports);
  const std::vector<int> depth = depths(g);
  const bool by_home = rules_.rule == RelayRule::Home;
  while (true) {
    if (reaches_home(g)) {
      close(g, /*any_agent=*/false);
      // In a repair the anchor L links to may itself be cut off from S
      // (another route agent died): then stopping goes on.
      if (closed_ || !repairing_) return newly;
    }
    // The home distance a candidate must not exceed, from L's report:
    // Home, strictly below L's; Recruit, at most its point's, unless the
    // candidate stands on the point (the Home limit stays).
    const bool has_point = rules_.motion == RelayMotion::Recruit && point_[last_];
    const int home_limit = !by_home ? kUnreachable : home_[last_] == kUnreachable ? -1 : home_[last_] - 1;
    const int limit = has_point ? std::min(home_limit, point_[last_]->home_distance) : home_limit;
    const bool limited = by_home || has_point;
    int best = -1, best_home = 0;
    double best_cost = 0.0;
    for (const Edge& e : g.edges(last_)) {
      const int a = e.to;
      if (a == g.base() || !moving[a] || stopped_[a]) continue;
      if (depth[a] == kInfiniteDepth && rules_.rule == RelayRule::Strict) continue;
      const int h = limited ? reports.home_distance(a) : 0;
      if (limited && (h == kUnreachable || h > limit)) {
        const bool on_point = has_point && static_cast<size_t>(a) < positions.size() &&
                              positions[a] == point_[last_]->cell;
        if (!on_point || h == kUnreachable || h > home_limit) continue;
      }
      bool better = best < 0 || depth[a] < depth[best];
      if (!better && depth[a] == depth[best]) {
        if (by_home) better = h < best_home || (h == best_home && a < best);
        else better = e.cost < best_cost || (e.cost == best_cost && a < best);
      }
      if (better) {
        best = a;
        best_home = h;
        best_cost = e.cost;
      }
    }
    if (best < 0) return newly;
    stop(best, reports);
    newly.push_back(best);
  }
}

// L links to S, or (in repair) to an anchor.
bool ChainBuilder::reaches_home(const AgentGraph& g) const {
  if (g.linked(last_, g.base())) return true;
  for (int a : anchors_)
    if (g.linked(last_, a)) return true;
  return false;
}

void ChainBuilder::close(const AgentGraph& g, bool any_agent) {
  std::vector<bool> usable;
  if (!any_agent) {
    usable.assign(g.nodes(), false);
    for (int a = 0; a < g.agents(); ++a) usable[a] = stopped_[a];
  }
  const Route r = cheapest_path(g, target_agent_, g.base(), usable);
  if (r.nodes.empty()) return;
  route_.assign(r.nodes.begin(), r.nodes.end() - 1);  // drop S
  route_cost_ = r.cost;
  closed_ = true;
  repairing_ = false;
  anchors_.clear();
}

bool ChainBuilder::reopen(int dead) {
  const auto it = std::find(route_.begin(), route_.end(), dead);
  if (!closed_ || it == route_.end()) return false;
  std::fill(stopped_.begin(), stopped_.end(), false);
  order_.assign(route_.begin(), it);
  anchors_.assign(it + 1, route_.end());
  for (int a : order_) stopped_[a] = true;
  for (int a : anchors_) stopped_[a] = true;
  last_ = order_.empty() ? -1 : order_.back();  // -1: T's agent died, step() does nothing
  closed_ = false;
  repairing_ = true;
  route_.clear();
  route_cost_ = 0.0;
  return true;
}

std::vector<int> ChainBuilder::drop(int agent) {
  std::vector<int> freed;
  if (agent < 0 || agent >= static_cast<int>(stopped_.size()) || closed_) return freed;
  if (const auto a = std::find(anchors_.begin(), anchors_.end(), agent); a != anchors_.end()) {
    anchors_.erase(a);
    stopped_[agent] = false;
    return freed;
  }
  const auto it = std::find(order_.begin(), order_.end(), agent);
  if (it == order_.end()) return freed;
  for (auto k = it + 1; k != order_.end(); ++k) freed.push_back(*k);
  for (auto k = it; k != order_.end(); ++k) stopped_[*k] = false;
  order_.erase(it, order_.end());
  last_ = order_.empty() ? -1 : order_.back();
  if (agent == target_agent_ && !repairing_) target_agent_ = -1;  // in a repair: last() is -1
  return freed;
}

ChainBuilder::State ChainBuilder::state() const {
  return {stopped_, order_, home_, anchors_, route_, point_, target_agent_, last_, closed_, repairing_, route_cost_};
}

bool ChainBuilder::restore(const State& s) {
  const int n = static_cast<int>(stopped_.size());
  const auto ids = [n](const std::vector<int>& v) {
    return std::all_of(v.begin(), v.end(), [n](int a) { return a >= 0 && a < n; });
  };
  const auto id_or_none = [n](int a) { return a >= -1 && a < n; };
  if (s.stopped.size() != stopped_.size() || s.home.size() != home_.size() || s.point.size() != point_.size() ||
      !ids(s.order) || !ids(s.anchors) || !ids(s.route) || !id_or_none(s.target_agent) || !id_or_none(s.last))
    return false;
  stopped_ = s.stopped;
  order_ = s.order;
  home_ = s.home;
  anchors_ = s.anchors;
  route_ = s.route;
  point_ = s.point;
  target_agent_ = s.target_agent;
  last_ = s.last;
  closed_ = s.closed;
  repairing_ = s.repairing;
  route_cost_ = s.route_cost;
  return true;
}

}  // namespace antsar
