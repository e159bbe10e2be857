#include "agent/controller.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "agent/home_path.h"
#include "agent/roulette.h"
#include "world/seeds.h"

namespace antsar {

const char* state_name(AgentState s) {
  switch (s) {
    case AgentState::Searching: return "searching";
    case AgentState::Stopped: return "stopped";
    case AgentState::Holding: return "holding";
    case AgentState::Returning: return "returning";
    case AgentState::Home: return "home";
  }
  return "?";
}

AgentController::AgentController(const AgentConfig& config)
    : config_(config),
      rng_(agent_stream(config.run_seed, config.id)),
      map_(config.width, config.height, config.wide_map, config.map_layout),
      pos_(config.base) {
  const ModelParams& m = config_.model;
  inverse_square_ = (m.model == Model::IAA || m.model == Model::IAAB) && m.alpha == 2.0 && !(m.cap > 0.0);
  if (m.model == Model::IAAB && config_.prior) prior_ = config_.prior->data();
}

[[gnu::always_inline]] inline double AgentController::read(int cell) const {
  const ModelParams& m = config_.model;
  double v = map_.value(cell);
  if (m.model == Model::AA && m.aa_cap > 0.0) v = std::min(v, m.aa_cap);
  if (m.cap > 0.0) v = std::min(v, m.cap);
  return v;
}

// iAA-R's n: the mean over the cells within Chebyshev distance r that the
// agent knows to be open: the candidate itself and every cell its map holds.
double AgentController::range_mean(Cell cell) const {
  const ModelParams& m = config_.model;
  const int w = config_.width;
  const int idx = cell.y * w + cell.x;
  double sum = 0.0;
  int count = 0;
  for (int dy = -m.range_r; dy <= m.range_r; ++dy) {
    for (int dx = -m.range_r; dx <= m.range_r; ++dx) {
      const Cell c{cell.x + dx, cell.y + dy};
      if (c.x < 0 || c.y < 0 || c.x >= w || c.y >= config_.height) continue;
      const int ci = c.y * w + c.x;
      if (ci != idx && !map_.known(ci)) continue;
      sum += read(ci);
      ++count;
    }
  }
  return sum / count;
}

// (c + n)^alpha for AA, (c + n)^-alpha for the repulsive models.
[[gnu::always_inline]] inline double AgentController::weight(Cell cell) const {
  const ModelParams& m = config_.model;
  if (m.model == Model::Random) return 1.0;
  const int idx = cell.y * config_.width + cell.x;
  double n;
  if (m.model == Model::IAAR) {
    n = range_mean(cell);
  } else {
    n = read(idx);
    if (m.model == Model::IAAB && config_.prior) n += (*config_.prior)[idx];
  }
  const double base = m.c + n;
  const double mag = m.alpha == 2.0 ? base * base : std::pow(base, m.alpha);
  return m.model == Model::AA ? mag : 1.0 / mag;
}

Dir AgentController::decide(const Sense& here) {
  if (state_ == AgentState::Returning) {
    if (home_next_ < home_.size()) return dir_between(here.pos, home_[home_next_]);
    return Dir::Stay;
  }
  if (state_ != AgentState::Searching) return Dir::Stay;
  if (point_) {
    const std::optional<Dir> towards = toward_point(here);
    if (towards) return *towards;
  }
  return inverse_square_ ? draw_inverse_square(here) : draw_general(here);
}

Dir AgentController::draw_general(const Sense& here) {
  Dir candidates[5];
  double weights[5];
  int n = 0;
  if (config_.model.allow_stay) {
    candidates[n] = Dir::Stay;
    weights[n++] = weight(here.pos);
  }
  for (Dir d : kSteps) {
    if (!here.open(d)) continue;
    candidates[n] = d;
    weights[n++] = weight(step(here.pos, d));
  }
  if (n == 0) return Dir::Stay;
  const int pick = roulette(std::span<const double>(weights, n), rng_.uniform());
  return pick < 0 ? Dir::Stay : candidates[pick];
}

// weight() for iAA and iAA-B at alpha 2 without a cap, in the same
// operations: n = value (+ prior), base = c + n, 1 / (base * base). Every
// move is weighed, a closed one (and Stay when it is not a candidate) as 0:
// the sums, and so the pick, are those of the open candidates alone, and
// nothing branches on the maze or the draw.
Dir AgentController::draw_inverse_square(const Sense& here) {
  const unsigned open = here.open_mask & 15u;
  const bool stay = config_.model.allow_stay;
  if (!stay && open == 0) return Dir::Stay;  // no candidate: no draw
  const int w = config_.width;
  const int idx = here.pos.y * w + here.pos.x;
  const double c = config_.model.c;
  const auto weight_at = [&](int cell) {
    double n = map_.value(cell);
    if (prior_) n += prior_[cell];
    const double base = c + n;
    return 1.0 / (base * base);
  };
  double weights[5];  // indexed by Dir: Stay, East, West, North, South
  weights[0] = stay ? weight_at(idx) : 0.0;
  const int offsets[4] = {1, -1, -w, w};
  // Masks, not selects: the compiler turns a select into a branch here.
  for (int b = 0; b < 4; ++b) {
    const auto is_open = static_cast<int>(open >> b & 1u);
    const double x = weight_at(idx + (offsets[b] & -is_open));  // a closed move reads its own cell
    weights[b + 1] = std::bit_cast<double>(std::bit_cast<uint64_t>(x) & (0 - static_cast<uint64_t>(is_open)));
  }
  const int pick = roulette_nonnegative(weights, rng_.uniform());
  return pick < 0 ? Dir::Stay : static_cast<Dir>(pick);
}

// The step towards the named relay point, Stay once there; nullopt (move
// by the model) while the map does not know the point or no way to it.
std::optional<Dir> AgentController::toward_point(const Sense& here) {
  const Cell p = *point_;
  if (p.x < 0 || p.y < 0 || p.x >= config_.width || p.y >= config_.height) return std::nullopt;
  if (here.pos == p) return Dir::Stay;
  if (!map_.known(p.y * config_.width + p.x)) return std::nullopt;
  // The plan holds while the map knows the same cells (it is then still
  // the shortest way) and the agent is on it (a refused or missed move
  // takes it off).
  const bool on_plan = planned_ && plan_version_ == map_.known_version() && to_point_next_ < to_point_.size() &&
                       dir_between(here.pos, to_point_[to_point_next_]) != Dir::Stay;
  if (!on_plan) {
    std::vector<Cell> path = home_path(map_, config_.width, here.pos, p);
    planned_ = !path.empty();
    plan_version_ = map_.known_version();
    if (!planned_) return std::nullopt;
    to_point_.assign(path.begin() + 1, path.end());
    to_point_next_ = 0;
  }
  const Dir d = dir_between(here.pos, to_point_[to_point_next_]);
  return here.open(d) ? std::optional<Dir>(d) : std::nullopt;
}

void AgentController::set_relay_point(std::optional<Cell> point) {
  if (point == point_) return;
  point_ = point;
  planned_ = false;
  to_point_.clear();
  to_point_next_ = 0;
}

int AgentController::home_distance() { return home_field_.distance(map_, config_.width, pos_, config_.base); }

std::optional<RelayPoint> AgentController::relay_point() const {
  // Cached while the agent stands still on an unchanged map (a stopped
  // agent is asked every tick).
  if (point_cached_ && point_cache_version_ == map_.known_version() && point_cache_pos_ == pos_) return point_cache_;
  const std::vector<Cell> home = home_path(map_, config_.width, pos_, config_.base);
  point_cache_ = antsar::relay_point(map_, config_.width, home, config_.radio);
  point_cached_ = true;
  point_cache_version_ = map_.known_version();
  point_cache_pos_ = pos_;
  return point_cache_;
}

void AgentController::moved(Dir done, Cell now, uint32_t tick) {
  pos_ = now;
  if (planned_ && to_point_next_ < to_point_.size() && to_point_[to_point_next_] == now) ++to_point_next_;
  if (state_ == AgentState::Home) return;  // landed: no more energy
  const double cost = motion_.apply(done, config_.energy);
  energy_ += cost;
  if (state_ == AgentState::Returning) return_energy_ += cost;
  if (state_ == AgentState::Returning) {
    if (home_next_ < home_.size() && home_[home_next_] == now) ++home_next_;
    if (now == config_.base) state_ = AgentState::Home;
    return;
  }
  if (state_ != AgentState::Searching) return;
  const ModelParams& m = config_.model;
  if (m.evaporation > 0.0) map_.scale(static_cast<float>(1.0 - m.evaporation), deposit_stamp(tick));
  const int idx = now.y * config_.width + now.x;
  map_.deposit(idx, static_cast<float>(m.tau), deposit_stamp(tick));
  last_deposit_ = {static_cast<uint32_t>(idx), map_.value(idx)};
}

uint32_t* AgentController::exchange_record(int peer) {
  if (peer < 0 || peer >= config_.agents) return nullptr;
  if (last_exchange_.empty()) last_exchange_.assign(static_cast<size_t>(config_.agents), 0);
  return &last_exchange_[peer];
}

void AgentController::catch_up(int peer, uint32_t tick, std::vector<PheromoneEntry>& out) {
  uint32_t* cursor = exchange_record(peer);
  if (!cursor) return;
  map_.changes_since(*cursor, out);
  *cursor = deposit_stamp(tick);
}

void AgentController::catch_up(std::span<const int> peers, uint32_t tick, std::vector<PheromoneEntry>& payloads,
                               std::vector<uint32_t>& starts) {
  starts.clear();
  for (int p : peers) {
    starts.push_back(static_cast<uint32_t>(payloads.size()));
    catch_up(p, tick, payloads);
  }
  starts.push_back(static_cast<uint32_t>(payloads.size()));
}

int AgentController::catch_up_into(int peer, uint32_t tick, PheromoneInbox& inbox) {
  uint32_t* cursor = exchange_record(peer);
  return cursor ? catch_up_kept(*cursor, tick, inbox) : 0;
}

int AgentController::receive(std::span<const PheromoneEntry> entries, uint32_t tick) {
  int ignored = 0;
  const uint32_t stamp = merge_stamp(tick);
  for (const auto& e : entries) {
    if (!valid_entry(e, static_cast<uint32_t>(map_.size()))) {
      ++ignored;
      continue;
    }
    map_.merge(static_cast<int>(e.cell), e.value, stamp);
  }
  return ignored;
}

void AgentController::restart(Cell at, double energy, double return_energy) {
  *this = AgentController(config_);
  pos_ = at;
  energy_ = energy;
  return_energy_ = return_energy;
}

bool AgentController::release(Cell here) {
  if (here == config_.base) {
    state_ = AgentState::Home;
    return true;
  }
  std::vector<Cell> path = home_path(map_, config_.width, here, config_.base);
  if (path.empty()) return false;
  home_.assign(path.begin() + 1, path.end());
  home_next_ = 0;
  state_ = AgentState::Returning;
  return true;
}

}  // namespace antsar
