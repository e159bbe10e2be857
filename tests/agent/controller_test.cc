#include "agent/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "agent/home_path.h"
#include "tests/agent/agent_test_util.h"

namespace antsar {
namespace {

using agent_test::chi_critical_999;
using agent_test::chi_square;
using agent_test::normalise;

constexpr int kW = 9;
constexpr int kH = 9;
constexpr Cell kBase{1, 1};
constexpr Cell kHere{4, 4};
constexpr Dir kAll[5] = {Dir::Stay, Dir::East, Dir::West, Dir::North, Dir::South};

uint32_t idx(Cell c) { return static_cast<uint32_t>(c.y * kW + c.x); }

AgentConfig config(Model m, int id = 0, uint64_t seed = 42) {
  AgentConfig c;
  c.id = id;
  c.agents = 4;
  c.width = kW;
  c.height = kH;
  c.base = kBase;
  c.run_seed = seed;
  c.model.model = m;
  return c;
}

Sense sense(Cell pos, uint8_t mask = 0xF) {
  Sense s;
  s.pos = pos;
  s.open_mask = mask;
  return s;
}

// Sets map values by merging them in (received at tick 1).
void set_values(AgentController& a, const std::map<std::pair<int, int>, float>& values) {
  std::vector<PheromoneEntry> entries;
  for (const auto& [xy, v] : values) entries.push_back({idx({xy.first, xy.second}), v});
  ASSERT_EQ(a.receive(entries, 1), 0);
}

// The crafted map around kHere = (4,4): stay n=0, E n=5, W n=10, N n=2,
// S n=30, plus some cells off the cross for the iAA-R averages.
const std::map<std::pair<int, int>, float> kCrafted = {
    {{5, 4}, 5.0f},  {{3, 4}, 10.0f}, {{4, 3}, 2.0f}, {{4, 5}, 30.0f},
    {{5, 3}, 7.0f},  {{6, 4}, 40.0f}, {{2, 5}, 1.0f}, {{3, 6}, 12.0f},
    {{6, 6}, 4.0f},  {{4, 2}, 60.0f},
};

// An independent evaluation of SPEC section 3's weight for a candidate cell.
double expected_weight(const AgentConfig& cfg, const std::vector<float>& map, Cell cell) {
  const ModelParams& m = cfg.model;
  auto raw = [&](Cell c) { return static_cast<double>(map[idx(c)]); };
  switch (m.model) {
    case Model::Random:
      return 1.0;
    case Model::AA: {
      double n = raw(cell);
      if (m.aa_cap > 0) n = std::min(n, m.aa_cap);
      return std::pow(m.c + n, m.alpha);
    }
    case Model::IAA:
      return std::pow(m.c + raw(cell), -m.alpha);
    case Model::IAAB:
      return std::pow(m.c + raw(cell) + (*cfg.prior)[idx(cell)], -m.alpha);
    case Model::IAAR: {
      // Mean over the cells within Chebyshev distance r the agent knows to be
      // open: the candidate itself and the cells its map holds.
      double sum = 0;
      int count = 0;
      for (int dy = -m.range_r; dy <= m.range_r; ++dy) {
        for (int dx = -m.range_r; dx <= m.range_r; ++dx) {
          const Cell c{cell.x + dx, cell.y + dy};
          if (c.x < 0 || c.y < 0 || c.x >= cfg.width || c.y >= cfg.height) continue;
          if (!(c == cell) && !(map[idx(c)] > 0)) continue;
          sum += raw(c);
          ++count;
        }
      }
      return std::pow(m.c + sum / count, -m.alpha);
    }
  }
  return 0;
}

struct Distribution {
  std::vector<Dir> moves;
  std::vector<double> probs;
};

Distribution expected(const AgentConfig& cfg, const std::vector<float>& map, const Sense& s) {
  Distribution d;
  std::vector<double> w;
  for (Dir dir : kAll) {
    if (dir == Dir::Stay && !cfg.model.allow_stay) continue;
    if (!s.open(dir)) continue;
    d.moves.push_back(dir);
    w.push_back(expected_weight(cfg, map, step(s.pos, dir)));
  }
  d.probs = normalise(w);
  return d;
}

// decide() draws from the model's distribution each call without touching
// the map: sample it many times on one controller.
std::array<int64_t, 5> sample(AgentController& a, const Sense& s, int n) {
  std::array<int64_t, 5> counts{};
  for (int i = 0; i < n; ++i) ++counts[static_cast<size_t>(a.decide(s))];
  return counts;
}

double chi_against(const std::array<int64_t, 5>& counts, const Distribution& d) {
  std::vector<int64_t> c;
  for (Dir dir : d.moves) c.push_back(counts[static_cast<size_t>(dir)]);
  return chi_square(c, d.probs);
}

// Checks the empirical distribution of decide() against the formula, and
// that every impossible move has count 0.
void check_model(const AgentConfig& cfg, const Sense& s, const std::map<std::pair<int, int>, float>& values,
                 std::array<int64_t, 5>* out = nullptr) {
  AgentController a(cfg);
  set_values(a, values);
  const Distribution d = expected(cfg, a.map().values(), s);
  constexpr int kDraws = 40000;
  const auto counts = sample(a, s, kDraws);
  int64_t total = 0;
  for (Dir dir : kAll) {
    const bool possible = std::find(d.moves.begin(), d.moves.end(), dir) != d.moves.end();
    if (!possible) {
      EXPECT_EQ(counts[static_cast<size_t>(dir)], 0) << dir_name(dir) << " is not a candidate";
    }
    total += counts[static_cast<size_t>(dir)];
  }
  EXPECT_EQ(total, kDraws);
  const int dof = static_cast<int>(d.moves.size()) - 1;
  if (dof >= 1) {
    const double chi = chi_against(counts, d);
    std::string detail;
    for (size_t i = 0; i < d.moves.size(); ++i) {
      detail += std::string(dir_name(d.moves[i])) + " expected " + std::to_string(d.probs[i]) + " got " +
                std::to_string(static_cast<double>(counts[static_cast<size_t>(d.moves[i])]) / kDraws) + "; ";
    }
    EXPECT_LT(chi, chi_critical_999(dof)) << model_name(cfg.model.model) << ": " << detail;
  }
  if (out) *out = counts;
}

TEST(Controller, RandomIsUniformOverOpenMoves) {
  check_model(config(Model::Random), sense(kHere), kCrafted);
  check_model(config(Model::Random), sense(kHere, 0b0101), kCrafted);  // E and N open
}

TEST(Controller, IaaWeightsAreInverseSquare) {
  std::array<int64_t, 5> counts{};
  const AgentConfig cfg = config(Model::IAA);
  check_model(cfg, sense(kHere), kCrafted, &counts);
  // Power check: the sample is far from uniform.
  Distribution uniform{{kAll, kAll + 5}, std::vector<double>(5, 0.2)};
  EXPECT_GT(chi_against(counts, uniform), 200.0);
  check_model(cfg, sense(kHere, 0b1010), kCrafted);  // W and S open
}

TEST(Controller, IaaWithoutStay) {
  AgentConfig cfg = config(Model::IAA);
  cfg.model.allow_stay = false;
  check_model(cfg, sense(kHere), kCrafted);
  AgentController a(cfg);
  EXPECT_EQ(a.decide(sense(kHere, 0)), Dir::Stay);  // nowhere to go
}

TEST(Controller, IaaUsesAlphaAndC) {
  AgentConfig cfg = config(Model::IAA);
  cfg.model.c = 3.0;
  cfg.model.alpha = 1.0;
  check_model(cfg, sense(kHere), kCrafted);
}

TEST(Controller, AaIsAttractiveAndCappedAtFive) {
  const AgentConfig cfg = config(Model::AA);
  ASSERT_EQ(cfg.model.aa_cap, 5.0);
  std::array<int64_t, 5> counts{};
  check_model(cfg, sense(kHere), kCrafted, &counts);
  // W (n=10) and S (n=30) both read 5, the same as E (n=5): about equal
  // counts, and far from the uncapped distribution.
  AgentConfig uncapped = cfg;
  uncapped.model.aa_cap = 0.0;
  AgentController probe(uncapped);
  set_values(probe, kCrafted);
  EXPECT_GT(chi_against(counts, expected(uncapped, probe.map().values(), sense(kHere))), 200.0);
  // Unbounded AA follows (c + n)^2 with the raw values.
  check_model(uncapped, sense(kHere), kCrafted);
}

TEST(Controller, GlobalCapSaturatesRepulsiveModels) {
  AgentConfig cfg = config(Model::IAA);
  cfg.model.cap = 3.0;
  AgentController a(cfg);
  set_values(a, kCrafted);
  // With cap 3, E (5), W (10), S (30) all read 3, N reads 2, stay 0.
  std::vector<double> w = {std::pow(20.0, -2), std::pow(23.0, -2), std::pow(23.0, -2), std::pow(22.0, -2),
                           std::pow(23.0, -2)};
  const Distribution d{{kAll, kAll + 5}, normalise(w)};
  EXPECT_LT(chi_against(sample(a, sense(kHere), 40000), d), chi_critical_999(4));
}

TEST(Controller, IaaBAddsTheBeaconPrior) {
  AgentConfig cfg = config(Model::IAAB);
  auto prior = std::make_shared<std::vector<float>>(kW * kH, 0.0f);
  (*prior)[idx({4, 4})] = 10.0f;  // stay
  (*prior)[idx({5, 4})] = 0.0f;   // E: strongest beacon
  (*prior)[idx({3, 4})] = 20.0f;  // W: weakest
  (*prior)[idx({4, 3})] = 15.0f;  // N
  (*prior)[idx({4, 5})] = 1.0f;   // S
  cfg.prior = prior;
  std::array<int64_t, 5> counts{};
  check_model(cfg, sense(kHere), kCrafted, &counts);
  // Distinct from plain iAA on the same map.
  AgentController probe(config(Model::IAA));
  set_values(probe, kCrafted);
  EXPECT_GT(chi_against(counts, expected(config(Model::IAA), probe.map().values(), sense(kHere))), 200.0);
  // The prior is read, never merged into the map.
  AgentController a(cfg);
  EXPECT_EQ(a.map().known_count(), 0);
}

TEST(Controller, IaaRAveragesOverKnownCellsWithinChebyshevR) {
  const AgentConfig cfg = config(Model::IAAR);
  std::array<int64_t, 5> counts{};
  check_model(cfg, sense(kHere), kCrafted, &counts);
  // Distinct from plain iAA on the same map.
  AgentController probe(config(Model::IAA));
  set_values(probe, kCrafted);
  EXPECT_GT(chi_against(counts, expected(config(Model::IAA), probe.map().values(), sense(kHere))), 200.0);
  // A hand-computed case: with only (6,4) = 40 known, the E candidate (5,4)
  // reads (0 + 40) / 2 = 20 (itself, unknown, and (6,4)); stay (4,4) and the
  // other candidates have no known cell within distance 1 and read 0.
  AgentController b(cfg);
  set_values(b, {{{6, 4}, 40.0f}});
  const double w0 = 1.0 / 400.0, we = 1.0 / 1600.0;
  const Distribution d{{kAll, kAll + 5}, normalise({w0, we, w0, w0, w0})};
  EXPECT_LT(chi_against(sample(b, sense(kHere), 40000), d), chi_critical_999(4));
}

TEST(Controller, IaaRWithRadiusTwo) {
  AgentConfig cfg = config(Model::IAAR);
  cfg.model.range_r = 2;
  check_model(cfg, sense(kHere), kCrafted);
  // Near the border the window is clipped to the grid.
  check_model(cfg, sense({1, 1}, 0b1001), {{{1, 2}, 3.0f}, {{2, 1}, 8.0f}, {{0, 0}, 1.0f}});
}

TEST(Controller, NeverMovesIntoAClosedNeighbour) {
  for (Model m : {Model::Random, Model::AA, Model::IAA, Model::IAAR}) {
    for (bool stay : {true, false}) {
      AgentConfig cfg = config(m, 1, 7);
      cfg.model.allow_stay = stay;
      AgentController a(cfg);
      set_values(a, kCrafted);
      for (uint8_t mask = 0; mask < 16; ++mask) {
        const Sense s = sense(kHere, mask);
        for (int i = 0; i < 300; ++i) {
          const Dir d = a.decide(s);
          ASSERT_TRUE(s.open(d)) << model_name(m) << " mask " << int(mask) << " chose " << dir_name(d);
          if (!stay && mask != 0) {
            ASSERT_NE(d, Dir::Stay) << model_name(m) << " mask " << int(mask);
          }
        }
      }
    }
  }
}

std::vector<Dir> sequence(const AgentConfig& cfg, int n) {
  AgentController a(cfg);
  std::vector<Dir> out;
  for (int i = 0; i < n; ++i) out.push_back(a.decide(sense(kHere)));
  return out;
}

TEST(Controller, SameSeedAndIdSameSequenceOtherwiseDifferent) {
  for (Model m : {Model::Random, Model::IAA}) {
    const auto a = sequence(config(m, 3, 99), 200);
    EXPECT_EQ(a, sequence(config(m, 3, 99), 200));
    EXPECT_NE(a, sequence(config(m, 2, 99), 200)) << "ids 2 and 3 share a stream";
    EXPECT_NE(a, sequence(config(m, 3, 100), 200)) << "run seeds 99 and 100 share a stream";
  }
  // Every id of a team gets its own stream.
  std::set<std::vector<Dir>> seqs;
  for (int id = 0; id < 20; ++id) seqs.insert(sequence(config(Model::Random, id, 5), 64));
  EXPECT_EQ(seqs.size(), 20u);
}

TEST(Controller, MovedDepositsTauAndPaysEnergy) {
  AgentConfig cfg = config(Model::IAA);
  cfg.model.tau = 2.5;
  AgentController a(cfg);
  EXPECT_EQ(a.state(), AgentState::Searching);
  a.moved(Dir::East, {2, 1}, 1);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 1}))), 2.5f);
  EXPECT_EQ(a.last_deposit(), (PheromoneEntry{idx({2, 1}), 2.5f}));
  EXPECT_EQ(a.map().known_count(), 1);
  EXPECT_DOUBLE_EQ(a.energy(), 1.0);  // first step from rest
  a.moved(Dir::Stay, {2, 1}, 2);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 1}))), 5.0f);
  EXPECT_EQ(a.last_deposit(), (PheromoneEntry{idx({2, 1}), 5.0f}));
  EXPECT_DOUBLE_EQ(a.energy(), 1.5);
  a.moved(Dir::South, {2, 2}, 3);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 2}))), 2.5f);
  EXPECT_DOUBLE_EQ(a.energy(), 3.0);  // turn
  a.moved(Dir::North, {2, 1}, 4);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 1}))), 7.5f);
  EXPECT_DOUBLE_EQ(a.energy(), 5.0);  // backwards
  EXPECT_DOUBLE_EQ(a.return_energy(), 0.0);
  EXPECT_EQ(a.map().known_count(), 2);
}

TEST(Controller, EvaporationScalesBeforeTheDeposit) {
  AgentConfig cfg = config(Model::IAA);
  cfg.model.evaporation = 0.5;
  AgentController a(cfg);
  a.moved(Dir::East, {2, 1}, 1);
  a.moved(Dir::East, {3, 1}, 2);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 1}))), 0.5f);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({3, 1}))), 1.0f);
}

TEST(Controller, StoppedAndHoldingHoverWithoutDepositing) {
  AgentController a(config(Model::IAA));
  a.moved(Dir::East, {2, 1}, 1);
  a.stop();
  EXPECT_EQ(a.state(), AgentState::Stopped);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(a.decide(sense({2, 1})), Dir::Stay);
  a.moved(Dir::Stay, {2, 1}, 2);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 1}))), 1.0f);  // no deposit
  EXPECT_DOUBLE_EQ(a.energy(), 1.5);                                     // hover paid
  a.hold();
  EXPECT_EQ(a.state(), AgentState::Holding);
  EXPECT_EQ(a.decide(sense({2, 1})), Dir::Stay);
  a.moved(Dir::Stay, {2, 1}, 3);
  EXPECT_DOUBLE_EQ(a.energy(), 2.0);
}

std::map<uint32_t, float> as_map(const std::vector<PheromoneEntry>& v) {
  std::map<uint32_t, float> m;
  for (const auto& e : v) {
    EXPECT_TRUE(m.emplace(e.cell, e.value).second) << "duplicate cell " << e.cell;
  }
  return m;
}

std::map<uint32_t, float> nonzero(const PheromoneMap& m) {
  std::map<uint32_t, float> r;
  for (int c = 0; c < m.size(); ++c)
    if (m.known(c)) r[static_cast<uint32_t>(c)] = m.value(c);
  return r;
}

TEST(Controller, CatchUpGivesWholeMapFirstThenOnlyNewerChanges) {
  AgentController a(config(Model::IAA));
  // Ticks 1..5: a walk, plus a merge.
  const Cell walk[] = {{2, 1}, {3, 1}, {3, 2}, {3, 1}, {4, 1}};
  for (uint32_t t = 1; t <= 5; ++t) a.moved(Dir::Stay, walk[t - 1], t);
  const PheromoneEntry far{idx({7, 7}), 3.0f};
  a.receive({&far, 1}, 3);
  std::vector<PheromoneEntry> out;
  a.catch_up(1, 5, out);
  EXPECT_EQ(as_map(out), nonzero(a.map()));
  EXPECT_EQ(out.size(), 5u);  // (2,1), (3,1), (3,2), (4,1), (7,7)
  // A merge during the same tick, after the payload was built, is newer.
  const PheromoneEntry late{idx({6, 6}), 1.5f};
  a.receive({&late, 1}, 5);
  // Ticks 6..8: one new cell, one old cell; a merge that grows, one that does not.
  a.moved(Dir::Stay, {4, 2}, 6);
  a.moved(Dir::Stay, {2, 1}, 7);
  const PheromoneEntry grow{idx({7, 7}), 4.0f}, stale{idx({3, 2}), 0.5f};
  a.receive(std::vector<PheromoneEntry>{grow, stale}, 7);
  a.moved(Dir::Stay, {2, 1}, 8);
  out.clear();
  a.catch_up(1, 8, out);
  const std::map<uint32_t, float> expected = {
      {idx({6, 6}), 1.5f}, {idx({4, 2}), 1.0f}, {idx({2, 1}), 3.0f}, {idx({7, 7}), 4.0f}};
  EXPECT_EQ(as_map(out), expected);
  // Nothing changed since: the next catch-up is empty.
  out.clear();
  a.catch_up(1, 9, out);
  EXPECT_TRUE(out.empty());
  // Another peer has never exchanged: it gets the whole map.
  out.clear();
  a.catch_up(2, 9, out);
  EXPECT_EQ(as_map(out), nonzero(a.map()));
  // Peers outside the team get nothing.
  out.clear();
  a.catch_up(-1, 9, out);
  a.catch_up(4, 9, out);
  EXPECT_TRUE(out.empty());
}

TEST(Controller, CatchUpAppends) {
  AgentController a(config(Model::IAA));
  a.moved(Dir::Stay, {2, 1}, 1);
  std::vector<PheromoneEntry> out = {{0, 9.0f}};
  a.catch_up(0, 1, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (PheromoneEntry{0, 9.0f}));
  EXPECT_EQ(out[1], (PheromoneEntry{idx({2, 1}), 1.0f}));
}

// Feeds two controllers the same history: deposits on a walk, merges, and
// per-peer exchanges at different ticks.
void history(AgentController& a, uint32_t from_tick, uint32_t to_tick) {
  for (uint32_t t = from_tick; t <= to_tick; ++t) {
    const Cell c{1 + static_cast<int>(t % 7), 1 + static_cast<int>((t / 7) % 7)};
    a.moved(Dir::Stay, c, t);
    if (t % 3 == 0) {
      const PheromoneEntry e{idx({7 - static_cast<int>(t % 5), 7}), static_cast<float>(t)};
      a.receive({&e, 1}, t);
    }
  }
}

TEST(Controller, BatchedCatchUpEqualsPerPeerCatchUps) {
  AgentConfig cfg = config(Model::IAA);
  cfg.agents = 6;
  AgentController single(cfg), batched(cfg);
  std::vector<PheromoneEntry> scratch;
  std::vector<uint32_t> starts;
  auto both = [&](uint32_t from, uint32_t to) {
    history(single, from, to);
    history(batched, from, to);
  };
  // Peers 1 and 4 exchange at different ticks first, one at a time.
  both(1, 4);
  single.catch_up(1, 4, scratch);
  batched.catch_up(1, 4, scratch);
  both(5, 9);
  single.catch_up(4, 9, scratch);
  batched.catch_up(4, 9, scratch);
  both(10, 13);
  // Now peers 4, 0, 1 (never, tick 4, tick 9 histories), an outsider and 5
  // at tick 13, in one batch appended after existing content.
  const std::vector<int> peers = {4, 0, 1, 7, 5};
  std::vector<PheromoneEntry> snapshot = {{3, 1.0f}, {4, 2.0f}};
  batched.catch_up(peers, 13, snapshot, starts);
  ASSERT_EQ(starts.size(), peers.size() + 1);
  EXPECT_EQ(starts.back(), snapshot.size());
  EXPECT_EQ(snapshot[0], (PheromoneEntry{3, 1.0f}));
  EXPECT_EQ(snapshot[1], (PheromoneEntry{4, 2.0f}));
  for (size_t k = 0; k < peers.size(); ++k) {
    std::vector<PheromoneEntry> expected;
    single.catch_up(peers[k], 13, expected);
    ASSERT_GE(starts[k], 2u);
    ASSERT_LE(starts[k], starts[k + 1]);
    const std::vector<PheromoneEntry> got(snapshot.begin() + starts[k], snapshot.begin() + starts[k + 1]);
    EXPECT_EQ(got, expected) << "peer " << peers[k];
  }
  // Both recorded the exchanges alike: the next catch-ups agree too.
  both(14, 16);
  for (int p = 0; p < 6; ++p) {
    std::vector<PheromoneEntry> a, b;
    single.catch_up(p, 16, a);
    batched.catch_up(p, 16, b);
    EXPECT_EQ(a, b) << "peer " << p;
  }
  // An empty batch appends nothing.
  snapshot.clear();
  batched.catch_up(std::span<const int>{}, 17, snapshot, starts);
  EXPECT_TRUE(snapshot.empty());
  EXPECT_EQ(starts, std::vector<uint32_t>{0});
}

// The engine's form of an exchange: the receiver's inbox instead of the
// payload. Taking it must leave the receiver as receiving the payload, the
// size must be the payload's, and the exchange must be recorded alike.
TEST(Controller, CatchUpIntoAnInboxEqualsReceivingTheCatchUp) {
  AgentConfig cfg = config(Model::IAA);
  cfg.agents = 4;
  AgentController sender_a(cfg), sender_b(cfg);
  cfg.id = 2;
  AgentController receiver_a(cfg), receiver_b(cfg);
  PheromoneInbox inbox(receiver_b.map());
  for (uint32_t t : {3u, 8u, 9u, 15u}) {
    history(sender_a, t > 3 ? t - 4 : 1, t);
    history(sender_b, t > 3 ? t - 4 : 1, t);
    const Cell c{1 + static_cast<int>(t % 5), 2};
    receiver_a.moved(Dir::Stay, c, t);
    receiver_b.moved(Dir::Stay, c, t);
    std::vector<PheromoneEntry> payload;
    sender_a.catch_up(2, t, payload);
    const int size = InProcessExchange::offer(sender_b, 2, t, inbox);
    EXPECT_EQ(size, static_cast<int>(payload.size())) << "tick " << t;
    receiver_a.receive(payload, t);
    InProcessExchange::take(receiver_b, inbox, t);
    EXPECT_TRUE(inbox.empty());
    ASSERT_EQ(receiver_a.map().values(), receiver_b.map().values()) << "tick " << t;
    std::vector<PheromoneEntry> la, lb;
    receiver_a.map().changes_since(0, la);
    receiver_b.map().changes_since(0, lb);
    EXPECT_EQ(as_map(la), as_map(lb)) << "tick " << t;
    for (int cell = 0; cell < receiver_a.map().size(); ++cell)
      ASSERT_EQ(receiver_a.map().stamp(cell), receiver_b.map().stamp(cell)) << "tick " << t << " cell " << cell;
    EXPECT_EQ(receiver_a.map().known_count(), receiver_b.map().known_count());
  }
  // Recorded alike: the merge of tick 15 came after the exchange's deposit
  // stamp, so both send it at the next exchange, and then nothing.
  std::vector<PheromoneEntry> payload;
  sender_a.catch_up(2, 16, payload);
  EXPECT_EQ(InProcessExchange::offer(sender_b, 2, 16, inbox), static_cast<int>(payload.size()));
  EXPECT_EQ(payload.size(), 1u);
  InProcessExchange::take(receiver_b, inbox, 16);
  payload.clear();
  sender_a.catch_up(2, 17, payload);
  EXPECT_TRUE(payload.empty());
  EXPECT_EQ(InProcessExchange::offer(sender_b, 2, 17, inbox), 0);
  // Peers outside the team: nothing, and no crash.
  EXPECT_EQ(InProcessExchange::offer(sender_b, -1, 16, inbox), 0);
  EXPECT_EQ(InProcessExchange::offer(sender_b, 4, 16, inbox), 0);
}

TEST(Controller, ReceiveMergesByMaxAndCountsIgnored) {
  AgentController a(config(Model::IAA));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<PheromoneEntry> entries = {
      {idx({2, 2}), 3.0f},
      {static_cast<uint32_t>(kW * kH), 1.0f},  // just outside
      {std::numeric_limits<uint32_t>::max(), 1.0f},
      {idx({3, 3}), nan},
      {idx({4, 4}), -1.0f},
      {idx({5, 5}), 2.0f},
  };
  EXPECT_EQ(a.receive(entries, 1), 4);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 2}))), 3.0f);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({5, 5}))), 2.0f);
  EXPECT_EQ(a.map().value(static_cast<int>(idx({3, 3}))), 0.0f);
  EXPECT_EQ(a.map().value(static_cast<int>(idx({4, 4}))), 0.0f);
  EXPECT_EQ(a.map().known_count(), 2);
  // Lower values never lower the map; duplicates are harmless.
  const std::vector<PheromoneEntry> again = {{idx({2, 2}), 1.0f}, {idx({2, 2}), 3.0f}, {idx({5, 5}), 2.5f}};
  EXPECT_EQ(a.receive(again, 2), 0);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({2, 2}))), 3.0f);
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({5, 5}))), 2.5f);
  EXPECT_EQ(a.receive({}, 3), 0);
}

// Runs a released agent: decide, the world applies the move (a move that
// does not lead to an adjacent cell would be a stay), moved. Returns the
// cells visited after the release cell.
std::vector<Cell> fly_home(AgentController& a, Cell from, uint32_t tick, int max_ticks = 200) {
  std::vector<Cell> visited;
  Cell pos = from;
  for (int i = 0; i < max_ticks && a.state() == AgentState::Returning; ++i) {
    const Dir d = a.decide(sense(pos));
    pos = step(pos, d);
    a.moved(d, pos, tick++);
    visited.push_back(pos);
  }
  return visited;
}

TEST(Controller, ReleaseFollowsAPathOverKnownCellsToBase) {
  AgentController a(config(Model::IAA));
  // Known cells: an L from (6,6) west to (1,6), then north to the base
  // (1,1); the direct way over (2..6, 1..5) is unknown.
  std::map<std::pair<int, int>, float> known;
  for (int x = 1; x <= 6; ++x) known[{x, 6}] = 1.0f;
  for (int y = 1; y <= 6; ++y) known[{1, y}] = 1.0f;
  known[{6, 5}] = 1.0f;  // a dead end next to the start
  set_values(a, known);
  ASSERT_TRUE(a.release({6, 6}));
  EXPECT_EQ(a.state(), AgentState::Returning);
  const std::vector<Cell> visited = fly_home(a, {6, 6}, 10);
  ASSERT_EQ(visited.size(), 10u);  // 5 west + 5 north, the shortest over known cells
  Cell prev{6, 6};
  for (const Cell& c : visited) {
    EXPECT_NE(dir_between(prev, c), Dir::Stay) << "not a step: " << c.x << "," << c.y;
    EXPECT_TRUE(a.map().known(static_cast<int>(idx(c))) || c == kBase) << c.x << "," << c.y << " is unknown";
    prev = c;
  }
  EXPECT_EQ(visited.back(), kBase);
  EXPECT_EQ(a.state(), AgentState::Home);
  // From rest: first step 1, 4 forward, a turn 1.5, 4 forward.
  EXPECT_DOUBLE_EQ(a.return_energy(), 10.5);
  EXPECT_DOUBLE_EQ(a.energy(), 10.5);
  // Home: no more moves and no more energy.
  EXPECT_EQ(a.decide(sense(kBase)), Dir::Stay);
  a.moved(Dir::Stay, kBase, 30);
  EXPECT_DOUBLE_EQ(a.energy(), 10.5);
}

TEST(Controller, ReleaseAfterSearchingReturnsOverItsOwnTrail) {
  AgentConfig cfg = config(Model::IAA);
  AgentController a(cfg);
  // Search a little along a known trail, then get released at its end.
  const Cell trail[] = {{2, 1}, {3, 1}, {3, 2}, {3, 3}, {4, 3}, {5, 3}};
  Cell pos = kBase;
  uint32_t t = 1;
  for (Cell c : trail) {
    a.moved(dir_between(pos, c), c, t++);
    pos = c;
  }
  const double searched = a.energy();
  ASSERT_TRUE(a.release(pos));
  const auto visited = fly_home(a, pos, t);
  ASSERT_EQ(visited.size(), 6u);
  EXPECT_EQ(visited.back(), kBase);
  EXPECT_EQ(a.state(), AgentState::Home);
  EXPECT_GT(a.return_energy(), 0.0);
  EXPECT_DOUBLE_EQ(a.energy(), searched + a.return_energy());
  // While returning nothing was deposited.
  EXPECT_FLOAT_EQ(a.map().value(static_cast<int>(idx({3, 2}))), 1.0f);
}

// A restart: a fresh controller standing where the agent fell, with the
// energy it had spent; it learns again from a peer's catch-up.
TEST(Controller, ARestartForgetsEverythingButWhereItStandsAndItsEnergy) {
  const AgentConfig cfg = config(Model::IAA, 1);
  AgentController a(cfg);
  const Cell trail[] = {{2, 1}, {3, 1}, {3, 2}, {3, 3}};
  Cell pos = kBase;
  uint32_t t = 1;
  for (Cell c : trail) {
    a.moved(dir_between(pos, c), c, t++);
    pos = c;
  }
  a.set_relay_point(Cell{3, 1});
  a.stop();
  std::vector<PheromoneEntry> sent;
  a.catch_up(2, t, sent);
  ASSERT_EQ(sent.size(), 4u);
  const double spent = a.energy();
  a.restart(pos, a.energy(), a.return_energy());
  EXPECT_EQ(a.state(), AgentState::Searching);
  EXPECT_EQ(a.position(), pos);
  EXPECT_DOUBLE_EQ(a.energy(), spent);
  EXPECT_FALSE(a.named_point().has_value());
  for (int c = 0; c < a.map().size(); ++c) ASSERT_FALSE(a.map().known(c)) << "cell " << c;
  EXPECT_EQ(a.home_distance(), kNoWayHome);
  // Its draws are those of a fresh controller at that cell (the stream starts over).
  AgentController fresh(cfg);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(a.decide(sense(pos)), fresh.decide(sense(pos)));
  // Its own exchange records are gone: its next catch-up to agent 2 is its
  // whole (new) map, and a peer's catch-up teaches it the trail again.
  a.moved(Dir::Stay, pos, t);
  sent.clear();
  a.catch_up(2, t, sent);
  EXPECT_EQ(sent.size(), 1u);
  AgentController peer(config(Model::IAA, 2));
  Cell p = kBase;
  for (Cell c : trail) {
    peer.moved(dir_between(p, c), c, t);
    p = c;
  }
  std::vector<PheromoneEntry> learnt;
  peer.catch_up(1, t, learnt);
  EXPECT_EQ(a.receive(learnt, t), 0);
  EXPECT_NE(a.home_distance(), kNoWayHome) << "the trail leads home again";
}

TEST(Controller, ReleaseWithoutAKnownWayFails) {
  AgentController a(config(Model::IAA));
  set_values(a, {{{5, 5}, 1.0f}, {{5, 6}, 1.0f}, {{1, 2}, 1.0f}});  // two unconnected pieces
  EXPECT_FALSE(a.release({5, 6}));
  EXPECT_NE(a.state(), AgentState::Returning);
  EXPECT_NE(a.state(), AgentState::Home);
}

TEST(Controller, ReleaseAtBaseIsHome) {
  AgentController a(config(Model::IAA));
  EXPECT_TRUE(a.release(kBase));
  EXPECT_EQ(a.state(), AgentState::Home);
  EXPECT_EQ(a.decide(sense(kBase)), Dir::Stay);
}

// iAA and iAA-B at alpha 2 without a cap draw by a reduced rule; a cap
// too large to bite sends the same model through the general rule. Both
// must make the same decisions, draw for draw, on any map, any open mask
// (the closed ones too) and with or without Stay.
TEST(Controller, TheReducedInverseSquareDrawIsTheGeneralRule) {
  Rng world(7);
  for (Model m : {Model::IAA, Model::IAAB}) {
    for (bool stay : {true, false}) {
      for (double c : {20.0, 0.5, 0.0}) {
        AgentConfig fast = config(m, 1, 99);
        fast.model.allow_stay = stay;
        fast.model.c = c;
        if (m == Model::IAAB) {
          auto prior = std::make_shared<std::vector<float>>(kW * kH);
          for (float& p : *prior) p = static_cast<float>(world.uniform() * 3.0);
          fast.prior = prior;
        }
        AgentConfig general = fast;
        general.model.cap = 1e12;  // never reached: the same weights by the general rule
        AgentController a(fast), b(general);
        std::vector<PheromoneEntry> entries;
        for (int y = 1; y < kH - 1; ++y)
          for (int x = 1; x < kW - 1; ++x)
            if (world.uniform() < 0.6) entries.push_back({idx({x, y}), static_cast<float>(1 + (world.next() % 40))});
        ASSERT_EQ(a.receive(entries, 1), 0);
        ASSERT_EQ(b.receive(entries, 1), 0);
        for (int k = 0; k < 2000; ++k) {
          const Cell at{1 + static_cast<int>(world.next() % (kW - 2)), 1 + static_cast<int>(world.next() % (kH - 2))};
          const auto mask = static_cast<uint8_t>(world.next() % 16);
          const Dir da = a.decide(sense(at, mask)), db = b.decide(sense(at, mask));
          ASSERT_EQ(da, db) << model_name(m) << " stay " << stay << " c " << c << " draw " << k;
          if (da != Dir::Stay) {
            EXPECT_TRUE(sense(at, mask).open(da));
          }
        }
      }
    }
  }
}

TEST(Controller, ModelNamesRoundTrip) {
  for (Model m : {Model::Random, Model::AA, Model::IAA, Model::IAAB, Model::IAAR}) {
    const auto parsed = parse_model(model_name(m));
    ASSERT_TRUE(parsed.has_value()) << model_name(m);
    EXPECT_EQ(*parsed, m);
  }
  EXPECT_STREQ(model_name(Model::IAAB), "iAA-B");
  EXPECT_FALSE(parse_model("iaa").has_value());
  EXPECT_FALSE(parse_model("").has_value());
}

}  // namespace
}  // namespace antsar
