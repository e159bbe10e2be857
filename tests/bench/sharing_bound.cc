// A bound, measured on this machine, on what the engine's sharing can reach.
//
// SPEC section 3's exchange written as plainly and as fast as the engine
// issue's design allows, replayed on the engine's own trajectory of each of
// the three sharing cases of antsar_bench: 16-bit maps in blocks of 64 open
// cells in Morton order, each block with its newest stamp; a catch-up finds
// the blocks changed since the pair's cursor with a few vector compares and
// counts and max-merges them with AVX2 (an unmasked maximum, exact here: no
// agent restarts and no value falls); every receiver's inbox in one array,
// its marks in another; the gains merged after all receivers; the medium
// is the engine's. Nothing else runs: no decisions, no moves, no mission.
// Its message and byte counts and every agent's final map must equal the
// engine's run for run (else it exits 1), so it does the engine's whole
// sharing work.
//
// The engine with sharing off, over the same ticks, gives the cost of
// everything but sharing; the sum of the two costs is the bound: what the
// engine would reach if its sharing were as lean as this.
//
// Run: build/bin/antsar_sharing_bound [--rounds N] [--portable]
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <CLI/CLI.hpp>

#include "agent/pheromone_map.h"
#include "launcher/sim/engine.h"
#include "launcher/sim/medium.h"
#include "launcher/sim/result.h"
#include "launcher/sim/scenario.h"
#include "world/link_table.h"

namespace {

using namespace antsar;
using Clock = std::chrono::steady_clock;

// One zeroed array of T, on transparent huge pages where the kernel has them.
template <class T>
class Pages {
 public:
  explicit Pages(size_t n) : bytes_((n * sizeof(T) + kHuge - 1) / kHuge * kHuge) {
    p_ = static_cast<T*>(std::aligned_alloc(kHuge, bytes_));
    if (p_ == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    madvise(p_, bytes_, MADV_HUGEPAGE);
#endif
    std::memset(p_, 0, bytes_);
  }
  ~Pages() { std::free(p_); }
  Pages(const Pages&) = delete;
  Pages& operator=(const Pages&) = delete;
  T* data() const { return p_; }

 private:
  static constexpr size_t kHuge = size_t{2} << 20;
  size_t bytes_;
  T* p_;
};

// The team's maps and the exchange's records, all in flat arrays indexed by
// agent. Block b of agent a holds the cells of slots 64b .. 64b + 63 of the
// compact layout (the maze's open cells in Morton order, those alone).
// Invariants: a block's stamp is the newest of its cells; values and stamps
// fit 16 bits (checked); inbox blocks are zero but for those marked.
class MinimalSharing {
 public:
  static constexpr int kBlock = 64;

  // portable: the plain loops even where AVX2 is there.
  MinimalSharing(const Grid& grid, const LinkTable& links, int agents, bool portable)
      : n_(agents), medium_(links, agents), heard_(grid.size()) {
    std::vector<int> open;
    for (int c = 0; c < grid.size(); ++c)
      if (grid.open(grid.cell(c))) open.push_back(c);
    const auto layout = PheromoneMap::compact_layout(grid.width(), grid.height(), open);
    blocks_ = static_cast<int>((open.size() + kBlock - 1) / kBlock);
    if (blocks_ > 64) throw std::runtime_error("more than 64 blocks of open cells");
    slots_ = static_cast<size_t>(blocks_) * kBlock;
    slot_.assign(layout->slot.begin(), layout->slot.end());
    per_ = 2 * slots_ + 64;  // values, stamps, the 64 block stamps
    maps_ = std::make_unique<Pages<uint16_t>>(per_ * n_);
    inbox_ = std::make_unique<Pages<uint16_t>>(slots_ * n_);
    cursor_ = std::make_unique<Pages<uint16_t>>(static_cast<size_t>(n_) * n_);
    marks_.assign(n_, 0);
    last_cell_.assign(n_, 0);
    last_value_.assign(n_, 0);
    std::vector<Cell> start(n_, grid.base());
    medium_.update(start, std::vector<bool>(n_, true));  // tick 0, as the engine
    width_ = grid.width();
    (void)portable;
#if defined(__x86_64__)
    avx2_ = !portable && __builtin_cpu_supports("avx2");
#endif
  }

  const char* isa() const { return avx2_ ? "AVX2" : "portable C++"; }

  // Tick t: every agent deposits where it stands, then the exchange.
  void tick(uint32_t t, std::span<const Cell> positions, const std::vector<bool>& all) {
    if (t > 32766) throw std::runtime_error("past tick 32,766: stamps would not fit the signed compares");
    for (int i = 0; i < n_; ++i) {
      const int cell = positions[i].y * width_ + positions[i].x;
      const uint32_t s = slot_[cell];
      if (s >= slots_) throw std::runtime_error("an agent on a wall's cell");
      uint16_t& v = values(i)[s];
      if (v == 0xffff) throw std::runtime_error("a value past 65,535");
      ++v;
      stamps(i)[s] = static_cast<uint16_t>(t);
      block_stamps(i)[s / kBlock] = static_cast<uint16_t>(t);
      last_cell_[i] = cell;
      last_value_[i] = v;
    }
    medium_.update(positions, all);
    note_deposits();
    for (int i = 0; i < n_; ++i) {
      sent_ += static_cast<int64_t>(medium_.newcomers(i).size());
      if (avx2_) offer_avx2(i, t); else offer_plain(i, t);
    }
    for (int i = 0; i < n_; ++i)
      if (medium_.heard(i)) {
        ++sent_;
        bytes_ += message_bytes(1);
      }
    for (int j = 0; j < n_; ++j) {
      if (avx2_) take_avx2(j, t + 1); else take_plain(j, t + 1);
      hear(j, t + 1);
    }
  }

  int64_t sent() const { return sent_; }
  // Agent a's value of grid cell `cell` (0 for a wall's: never sent).
  float value(int a, int cell) const {
    const uint32_t s = slot_[cell];
    return s < slots_ ? static_cast<float>(values(a)[s]) : 0.0f;
  }
  int64_t bytes() const { return bytes_; }

 private:
  struct Heard {
    int first = -1, second = -1, agent = -1;
  };
  uint16_t* values(int a) const { return maps_->data() + per_ * a; }
  uint16_t* stamps(int a) const { return values(a) + slots_; }
  uint16_t* block_stamps(int a) const { return values(a) + 2 * slots_; }
  uint16_t* inbox(int a) const { return inbox_->data() + slots_ * a; }
  uint16_t* cursors(int a) const { return cursor_->data() + static_cast<size_t>(n_) * a; }

  // The two largest deposits of this tick per cell, and whose the largest is.
  void note_deposits() {
    for (int c : heard_cells_) heard_[c] = Heard{};
    heard_cells_.clear();
    for (int i = 0; i < n_; ++i) {
      Heard& d = heard_[last_cell_[i]];
      if (d.agent < 0) heard_cells_.push_back(last_cell_[i]);
      const int v = last_value_[i];
      if (v > d.first) {
        d.second = d.first;
        d.first = v;
        d.agent = i;
      } else if (v > d.second) {
        d.second = v;
      }
    }
  }

  void hear(int j, uint16_t stamp) {
    uint16_t* v = values(j);
    for (int c : medium_.occupied_in_range(j)) {
      const Heard& d = heard_[c];
      const int value = d.agent == j ? d.second : d.first;
      const uint32_t s = slot_[c];
      if (value <= v[s]) continue;
      v[s] = static_cast<uint16_t>(value);
      stamps(j)[s] = stamp;
      block_stamps(j)[s / kBlock] = stamp;
    }
  }

  void offer_plain(int i, uint32_t t) {
    const uint16_t *v = values(i), *st = stamps(i), *bs = block_stamps(i);
    uint16_t* row = cursors(i);
    for (int j : medium_.newcomers(i)) {
      const uint16_t since = row[j];
      row[j] = static_cast<uint16_t>(t);
      int count = 0;
      uint16_t* in = inbox(j);
      for (int b = 0; b < blocks_; ++b) {
        if (bs[b] <= since) continue;
        marks_[j] |= uint64_t{1} << b;
        for (int k = b * kBlock; k < (b + 1) * kBlock; ++k) {
          count += st[k] > since;
          in[k] = std::max(in[k], v[k]);
        }
      }
      bytes_ += message_bytes(count);
    }
  }

  void take_plain(int j, uint16_t stamp) {
    uint16_t *v = values(j), *st = stamps(j), *in = inbox(j);
    for (uint64_t m = marks_[j]; m; m &= m - 1) {
      const int b = __builtin_ctzll(m);
      bool grew = false;
      for (int k = b * kBlock; k < (b + 1) * kBlock; ++k) {
        if (in[k] > v[k]) {
          v[k] = in[k];
          st[k] = stamp;
          grew = true;
        }
        in[k] = 0;
      }
      if (grew) block_stamps(j)[b] = stamp;
    }
    marks_[j] = 0;
  }

#if defined(__x86_64__)
#define ANTSAR_AVX2 __attribute__((target("avx2,bmi,popcnt")))
  ANTSAR_AVX2 static __m256i load(const uint16_t* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); }
  // Bits of the 32 lanes of a and b greater than `since` (pack keeps pairs
  // of 128-bit lanes apart: the permute puts them back in order).
  ANTSAR_AVX2 static uint32_t bits(__m256i a, __m256i b, __m256i since) {
    const __m256i p = _mm256_packs_epi16(_mm256_cmpgt_epi16(a, since), _mm256_cmpgt_epi16(b, since));
    return static_cast<uint32_t>(_mm256_movemask_epi8(_mm256_permute4x64_epi64(p, 0xd8)));
  }
  ANTSAR_AVX2 void offer_avx2(int i, uint32_t t) {
    const uint16_t *v = values(i), *st = stamps(i), *bs = block_stamps(i);
    const __m256i b0 = load(bs), b1 = load(bs + 16), b2 = load(bs + 32), b3 = load(bs + 48);
    uint16_t* row = cursors(i);
    for (int j : medium_.newcomers(i)) {
      const __m256i since = _mm256_set1_epi16(static_cast<short>(row[j]));
      row[j] = static_cast<uint16_t>(t);
      // The blocks changed since the cursor.
      uint64_t m = uint64_t{bits(b0, b1, since)} | uint64_t{bits(b2, b3, since)} << 32;
      marks_[j] |= m;
      int count = 0;
      __m256i* in = reinterpret_cast<__m256i*>(inbox(j));
      for (; m; m &= m - 1) {
        const int b = __builtin_ctzll(m);
        const uint16_t* s = st + b * kBlock;
        const uint16_t* x = v + b * kBlock;
        count += __builtin_popcount(bits(load(s), load(s + 16), since)) +
                 __builtin_popcount(bits(load(s + 32), load(s + 48), since));
        __m256i* out = in + b * 4;
        for (int q = 0; q < 4; ++q)
          _mm256_store_si256(out + q, _mm256_max_epu16(_mm256_load_si256(out + q), load(x + 16 * q)));
      }
      bytes_ += message_bytes(count);
    }
  }

  ANTSAR_AVX2 void take_avx2(int j, uint16_t stamp) {
    __m256i* v = reinterpret_cast<__m256i*>(values(j));
    __m256i* st = reinterpret_cast<__m256i*>(stamps(j));
    __m256i* in = reinterpret_cast<__m256i*>(inbox(j));
    const __m256i s = _mm256_set1_epi16(static_cast<short>(stamp));
    const __m256i ones = _mm256_set1_epi16(-1);
    for (uint64_t m = marks_[j]; m; m &= m - 1) {
      const int b = __builtin_ctzll(m);
      __m256i any = _mm256_setzero_si256();
      for (int q = b * 4; q < b * 4 + 4; ++q) {
        const __m256i x = _mm256_load_si256(in + q), y = _mm256_load_si256(v + q);
        const __m256i top = _mm256_max_epu16(x, y);
        const __m256i grew = _mm256_xor_si256(_mm256_cmpeq_epi16(top, y), ones);
        any = _mm256_or_si256(any, grew);
        _mm256_store_si256(v + q, top);
        _mm256_store_si256(st + q, _mm256_blendv_epi8(_mm256_load_si256(st + q), s, grew));
        _mm256_store_si256(in + q, _mm256_setzero_si256());
      }
      if (!_mm256_testz_si256(any, any)) block_stamps(j)[b] = stamp;
    }
    marks_[j] = 0;
  }
#undef ANTSAR_AVX2
#else
  void offer_avx2(int i, uint32_t t) { offer_plain(i, t); }
  void take_avx2(int j, uint16_t stamp) { take_plain(j, stamp); }
#endif

  int n_;
  int width_ = 0;
  int blocks_ = 0;
  size_t slots_ = 0, per_ = 0;
  bool avx2_ = false;
  Medium medium_;
  std::vector<uint32_t> slot_;  // grid cell -> slot
  std::unique_ptr<Pages<uint16_t>> maps_, inbox_, cursor_;
  std::vector<uint64_t> marks_;  // per receiver: its inbox's blocks offered
  std::vector<Heard> heard_;
  std::vector<int> heard_cells_;
  std::vector<int> last_cell_, last_value_;
  int64_t sent_ = 0, bytes_ = 0;
};

struct Case {
  const char* name;
  const char* preset;
  int agents;
  int64_t max_ticks;
  bool until_discovery;
  const char* reference;  // the exact reference's speed in the engine issue (M agent-steps/s)
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

Scenario scenario_of(const Case& c, bool sharing, int64_t max_ticks) {
  Scenario s;
  s.preset = c.preset;
  s.agents = c.agents;
  s.sharing = sharing;
  s.max_ticks = max_ticks;
  if (c.until_discovery) s.stop_after = "search";
  return s;
}

// Seconds of a whole run (set-up included, as antsar_bench counts it).
double time_run(const Scenario& s, const RunOptions& o, RunResult* out) {
  const auto t0 = Clock::now();
  RunResult r = run_scenario(s, o);
  const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
  if (out) *out = std::move(r);
  return dt;
}

int run(int rounds, bool portable) {
  const Case cases[] = {
      {"iAA M3, 100 agents, until discovery", "M3", 100, 100000, true, "5.5"},
      {"iAA M5, 600 agents", "M5", 600, 1000, false, "2.0"},
      {"iAA M3, 600 agents", "M3", 600, 400, false, "1.2-1.7"},
  };
  std::printf("| case | engine | engine, sharing off | minimal sharing alone | bound: both | engine / bound |"
              " reference |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const char* isa = "";
  for (const Case& c : cases) {
    // The engine's trajectory, recorded once.
    std::vector<Cell> path;
    bool everyone_shares = true;
    RunOptions rec;
    rec.on_tick = [&](int64_t, std::span<const Cell> pos, const std::vector<bool>& sharing) {
      path.insert(path.end(), pos.begin(), pos.end());
      everyone_shares = everyone_shares && std::find(sharing.begin(), sharing.end(), false) == sharing.end();
    };
    std::vector<std::vector<float>> maps;  // the engine's, as the run ended
    rec.on_end = [&](std::span<const AgentController> team) {
      for (const AgentController& a : team) maps.push_back(a.map().values());
    };
    const Scenario on = scenario_of(c, true, c.max_ticks);
    RunResult truth;
    time_run(on, rec, &truth);
    if (!everyone_shares || truth.engine.map_storage != "16-bit") {
      std::fprintf(stderr, "%s: not every agent shares every tick, or the maps left 16 bits: no bound\n", c.name);
      return 1;
    }
    const int64_t ticks = truth.ticks;
    const Scenario off = scenario_of(c, false, ticks);
    const Grid grid = scenario_grid(on);
    const LinkTable links(grid, on.radio);
    const std::vector<bool> all(c.agents, true);
    std::vector<double> engine, steps, sharing;
    for (int r = 0; r < rounds; ++r) {
      engine.push_back(static_cast<double>(ticks) * c.agents / time_run(on, {}, nullptr) / 1e6);
      RunResult alone;
      const double dt = time_run(off, {}, &alone);
      steps.push_back(static_cast<double>(alone.ticks) * c.agents / dt / 1e6);
      MinimalSharing m(grid, links, c.agents, portable);
      const auto t0 = Clock::now();
      for (int64_t t = 1; t <= ticks; ++t)
        m.tick(static_cast<uint32_t>(t), std::span<const Cell>(path).subspan((t - 1) * c.agents, c.agents), all);
      sharing.push_back(static_cast<double>(ticks) * c.agents /
                        std::chrono::duration<double>(Clock::now() - t0).count() / 1e6);
      isa = m.isa();
      if (m.sent() != truth.messages.sent || m.bytes() != truth.messages.bytes) {
        std::fprintf(stderr, "%s: the minimal sharing sent %lld messages of %lld bytes, the engine %lld of %lld\n",
                     c.name, static_cast<long long>(m.sent()), static_cast<long long>(m.bytes()),
                     static_cast<long long>(truth.messages.sent), static_cast<long long>(truth.messages.bytes));
        return 1;
      }
      for (int a = 0; a < c.agents; ++a)
        for (int cell = 0; cell < grid.size(); ++cell)
          if (m.value(a, cell) != maps[a][cell]) {
            std::fprintf(stderr, "%s: agent %d's map holds %g at cell %d, the engine's %g\n", c.name, a,
                         m.value(a, cell), cell, maps[a][cell]);
            return 1;
          }
    }
    const double e = median(engine), s = median(steps), m = median(sharing);
    const double bound = 1.0 / (1.0 / s + 1.0 / m);
    std::printf("| %s (%lld ticks) | %.2f | %.2f | %.2f | %.2f | %.2f | %s |\n", c.name, static_cast<long long>(ticks),
                e, s, m, bound, e / bound, c.reference);
    std::fflush(stdout);
  }
  std::printf("\nM agent-steps/s, medians of %d rounds (each round: the engine, the engine with sharing off,\n"
              "the minimal sharing; whole runs, set-up included). Bound: 1 / (1 / sharing off + 1 / minimal\n"
              "sharing). Minimal sharing kernels: %s. Messages, bytes and every agent's final map equal to the\n"
              "engine's in every round.\n",
              rounds, isa);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Measures a bound on the in-process engine's speed on the three sharing cases of antsar_bench: the\n"
               "engine's sharing written minimally (see tests/bench/sharing_bound.cc) and replayed on the engine's\n"
               "own trajectory, against the engine with sharing on and off. Prints a Markdown table.\n"
               "Exits 1 if the minimal sharing's messages, bytes or final maps differ from the engine's."};
  int rounds = 5;
  bool portable = false;
  app.add_option("--rounds", rounds, "rounds per case, medians reported")->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--portable", portable, "the minimal sharing's plain loops, not its AVX2 kernels");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; bad input: 2 (1 is a mismatch)
  }
  try {
    return run(rounds, portable);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "antsar_sharing_bound: %s\n", e.what());
    return 1;
  }
}
