// The log-free, tiled pheromone map against the change-log map of the first
// engine (the oracle, tests/agent/log_pheromone_map.h): on random sequences
// of deposits, merges, evaporation and catch-ups, on grids of every shape
// (tile edges, one row, the largest maze), with stamps near their top.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "agent/pheromone_map.h"
#include "tests/agent/log_pheromone_map.h"
#include "world/cell.h"
#include "world/rng.h"

namespace antsar {
namespace {

using oracle::LogPheromoneMap;

std::map<uint32_t, float> as_map(const std::vector<PheromoneEntry>& v) {
  std::map<uint32_t, float> m;
  for (const auto& e : v) {
    EXPECT_EQ(m.count(e.cell), 0u) << "cell " << e.cell << " twice";
    m[e.cell] = e.value;
  }
  return m;
}

template <class A, class B>
void expect_same(const A& fast, const B& slow, int cells, const char* what) {
  for (int c = 0; c < cells; ++c) {
    ASSERT_EQ(fast.value(c), slow.value(c)) << what << ": value of cell " << c;
    ASSERT_EQ(fast.stamp(c), slow.stamp(c)) << what << ": stamp of cell " << c;
  }
  ASSERT_EQ(fast.known_count(), slow.known_count()) << what;
}

void expect_same_catch_ups(const PheromoneMap& fast, const LogPheromoneMap& slow, uint32_t since) {
  std::vector<PheromoneEntry> a, b;
  fast.changes_since(since, a);
  slow.changes_since(since, b);
  ASSERT_EQ(as_map(a), as_map(b)) << "since " << since;
  ASSERT_EQ(fast.count_since(since), static_cast<int>(b.size())) << "since " << since;
}

// One random history on a w x h grid, the two maps side by side; every few
// steps a team of senders offers catch-ups to a receiver through an inbox,
// which must equal receiving their payloads one by one. `whole` keeps every
// value a whole number (what the 16-bit form holds); otherwise merges offer
// halves, which widen the maps at once.
// `layout`: the maps' layout (null: plain tiles); `sender_layout`: the
// senders' own, if it differs (catch-ups then go cell by cell).
void run_history(uint64_t seed, int w, int h, uint32_t first_stamp, bool evaporate, bool whole = false,
                 std::shared_ptr<const PheromoneMap::Layout> layout = nullptr,
                 std::shared_ptr<const PheromoneMap::Layout> sender_layout = nullptr) {
  Rng rng(seed);
  const int cells = w * h;
  PheromoneMap fast(w, h, false, layout);
  LogPheromoneMap slow(cells);
  std::vector<PheromoneMap> senders(3, PheromoneMap(w, h, false, sender_layout ? sender_layout : layout));
  std::vector<LogPheromoneMap> senders_slow(3, LogPheromoneMap(cells));
  uint32_t stamp = first_stamp;
  std::vector<uint32_t> cursors(3, 0);
  for (int step = 0; step < 400; ++step) {
    // Each map changes a little: deposits and merges at random cells.
    auto touch = [&](PheromoneMap& f, LogPheromoneMap& s) {
      const int c = static_cast<int>(rng.below(static_cast<uint64_t>(cells)));
      if (rng.below(3) == 0) {
        f.deposit(c, 1.0f, stamp);
        s.deposit(c, 1.0f, stamp);
      } else {
        const float v = static_cast<float>(rng.below(8)) * (whole ? 1.0f : 0.5f);
        ASSERT_EQ(f.merge(c, v, stamp), s.merge(c, v, stamp));
      }
    };
    touch(fast, slow);
    for (int k = 0; k < 3; ++k) {
      touch(senders[k], senders_slow[k]);
      touch(senders[k], senders_slow[k]);
    }
    if (evaporate && step % 9 == 0) {
      fast.scale(0.75f);
      slow.scale(0.75f);
      for (int k = 0; k < 3; ++k) {
        senders[k].scale(0.75f);
        senders_slow[k].scale(0.75f);
      }
    }
    if (step % 5 == 4) {
      // Catch-ups from some senders (since their last exchange), plus a few
      // single offers (deposits heard), into the receiver.
      const uint64_t before = fast.known_version();
      const int known_before = fast.known_count();
      PheromoneInbox inbox(fast);
      std::vector<PheromoneEntry> all;
      for (int k = 0; k < 3; ++k) {
        if (rng.below(2) == 0) continue;
        std::vector<PheromoneEntry> payload;
        senders_slow[k].changes_since(cursors[k], payload);
        ASSERT_EQ(senders[k].offer_since(cursors[k], inbox), static_cast<int>(payload.size()));
        all.insert(all.end(), payload.begin(), payload.end());
        cursors[k] = stamp;
      }
      for (int k = 0; k < 4; ++k) {
        const PheromoneEntry e{static_cast<uint32_t>(rng.below(static_cast<uint64_t>(cells))),
                               static_cast<float>(rng.below(6))};
        inbox.offer(static_cast<int>(e.cell), e.value);
        all.push_back(e);
      }
      const int grown = fast.take(inbox, stamp + 1);
      int grown_slow = 0;
      for (const auto& e : all) grown_slow += slow.merge(static_cast<int>(e.cell), e.value, stamp + 1);
      EXPECT_TRUE(inbox.empty());
      // The same cells grew (a cell offered twice grows once in the inbox).
      EXPECT_LE(grown, grown_slow);
      ASSERT_NO_FATAL_FAILURE(expect_same(fast, slow, cells, "after take"));
      if (fast.known_count() != known_before) {
        EXPECT_NE(fast.known_version(), before);
      }
      stamp += 2;
    }
    if (rng.below(3) == 0) ++stamp;
    ASSERT_NO_FATAL_FAILURE(expect_same(fast, slow, cells, "step"));
    for (int k = 0; k < 3; ++k) ASSERT_NO_FATAL_FAILURE(expect_same(senders[k], senders_slow[k], cells, "sender"));
    if (step % 13 == 0) {
      for (uint32_t since : {0u, stamp, stamp - 1, stamp - 7, first_stamp + static_cast<uint32_t>(rng.below(stamp - first_stamp + 1))})
        ASSERT_NO_FATAL_FAILURE(expect_same_catch_ups(fast, slow, since));
    }
  }
  // The width the maps ended in: narrow exactly while the narrow form held.
  if (whole && !evaporate && stamp <= PheromoneMap::kNarrowMax) {
    EXPECT_FALSE(fast.wide());
    for (const auto& m : senders) EXPECT_FALSE(m.wide());
  }
  if (first_stamp <= PheromoneMap::kNarrowMax && stamp > PheromoneMap::kNarrowMax + 2 && !evaporate) {
    EXPECT_TRUE(fast.wide());
    if (whole) {
      EXPECT_EQ(fast.widening().reason, WideningReason::StampAbove65535);
    }
    EXPECT_GT(fast.widening().stamp, 0u);
  }
  if (evaporate) {
    EXPECT_TRUE(fast.wide());
  }
}

// A random share of a grid's cells, as a maze's open cells would be.
std::vector<int> some_cells(uint64_t seed, int cells) {
  Rng rng(seed);
  std::vector<int> out;
  for (int c = 0; c < cells; ++c)
    if (rng.below(2) == 0) out.push_back(c);
  return out;
}

// Compact layouts (a random half of the cells first, then the rest): the
// histories touch cells of both groups and stay exact, narrow and wide,
// also between maps of different layouts (exchanged cell by cell).
TEST(PheromoneMapOracle, RandomHistoriesOnCompactLayouts) {
  uint64_t seed = 200;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {9, 8}, {17, 3}, {51, 51}}) {
    const auto compact = PheromoneMap::compact_layout(w, h, some_cells(seed, w * h));
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, false, false, compact)) << w << " x " << h;
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, false, true, compact)) << w << " x " << h;
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 65535 - 500, false, true, compact)) << w << " x " << h;
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, true, false, compact)) << w << " x " << h;
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, false, true, compact, PheromoneMap::tile_layout(w, h)))
        << w << " x " << h;
  }
}

// A compact layout places the named cells first, in Morton order, 64 to a
// tile, then the rest from the next tile on; slot and cell are inverse.
TEST(PheromoneMapLayout, CompactLayoutPlacesTheNamedCellsFirst) {
  const int w = 20, h = 15;
  std::vector<int> first = some_cells(9, w * h);
  const size_t named = first.size();
  first.push_back(first.front());  // repeated: ignored
  first.push_back(-3);             // outside: ignored
  first.push_back(w * h);
  const auto l = PheromoneMap::compact_layout(w, h, first);
  const size_t first_tiles = (named + 63) / 64, rest_tiles = (w * h - named + 63) / 64;
  ASSERT_EQ(l->tiles, static_cast<int>(first_tiles + rest_tiles));
  ASSERT_EQ(l->slot.size(), static_cast<size_t>(w * h));
  ASSERT_EQ(l->cell.size(), static_cast<size_t>(l->tiles) * 64);
  std::vector<uint8_t> is_first(w * h, 0);
  for (size_t k = 0; k < named; ++k) is_first[first[k]] = 1;
  for (int c = 0; c < w * h; ++c) {
    ASSERT_EQ(l->cell[l->slot[c]], c);
    if (is_first[c]) {
      EXPECT_LT(l->slot[c], named) << c;
    } else {
      EXPECT_GE(l->slot[c], first_tiles * 64) << c;
    }
  }
  int padding = 0;
  for (size_t s = 0; s + 1 < named; ++s)
    EXPECT_LT(morton_code({l->cell[s] % w, l->cell[s] / w}), morton_code({l->cell[s + 1] % w, l->cell[s + 1] / w}));
  for (int32_t c : l->cell) padding += c < 0;
  EXPECT_EQ(padding, l->tiles * 64 - w * h);
  // A layout of another grid size is refused.
  EXPECT_THROW(PheromoneMap(w + 1, h, false, l), std::invalid_argument);
}

// Grid shapes around the 8 x 8 tile: smaller than a tile, exact tiles,
// one past, one row, one column.
TEST(PheromoneMapOracle, RandomHistoriesOnEveryShape) {
  uint64_t seed = 1;
  for (auto [w, h] : std::vector<std::pair<int, int>>{
           {1, 1}, {3, 5}, {8, 8}, {9, 8}, {8, 9}, {17, 3}, {64, 1}, {1, 40}, {27, 27}, {51, 51}})
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, false)) << w << " x " << h;
}

// Whole values only: the maps stay in their 16-bit form, and are exact.
TEST(PheromoneMapOracle, RandomHistoriesInTheNarrowForm) {
  uint64_t seed = 50;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {8, 8}, {9, 8}, {17, 3}, {27, 27}, {51, 51}})
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, false, true)) << w << " x " << h;
}

// Stamps cross 65,535 in the middle of the history (tick 32,768 of a run):
// the maps widen there and stay exact on both sides of it.
TEST(PheromoneMapOracle, StampsCrossingTheNarrowLimitWiden) {
  uint64_t seed = 60;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{9, 8}, {27, 27}})
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 65535 - 500, false, true)) << w << " x " << h;
}

TEST(PheromoneMapOracle, RandomHistoriesWithEvaporation) {
  uint64_t seed = 100;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{9, 9}, {27, 27}, {5, 13}})
    ASSERT_NO_FATAL_FAILURE(run_history(seed++, w, h, 1, true)) << w << " x " << h;
}

// Stamps are 32 bits: runs of up to 2^31 ticks (stamp 2t + 1) are exact;
// here a history whose stamps end a few thousand below 2^32.
TEST(PheromoneMapOracle, StampsNearTheTopOfTheirRange) {
  ASSERT_NO_FATAL_FAILURE(run_history(7, 19, 11, 4294960000u, false));
  ASSERT_NO_FATAL_FAILURE(run_history(8, 19, 11, 4294960000u, true));
}

// The largest maze SPEC allows, 4097 x 4097: a few changes far apart are
// found, and only they.
TEST(PheromoneMapOracle, TheLargestMaze) {
  const int w = 4097, h = 4097;
  PheromoneMap m(w, h);
  EXPECT_EQ(m.size(), w * h);
  const std::vector<int> cells = {0, w - 1, w * (h - 1), w * h - 1, w * 2048 + 2048};
  uint32_t stamp = 10;
  for (int c : cells) m.deposit(c, 1.0f, stamp++);
  std::vector<PheromoneEntry> all;
  m.changes_since(0, all);
  ASSERT_EQ(all.size(), cells.size());
  for (const auto& e : all) EXPECT_NE(std::find(cells.begin(), cells.end(), static_cast<int>(e.cell)), cells.end());
  EXPECT_EQ(m.count_since(12), 2);
  PheromoneMap other(w, h);
  PheromoneInbox inbox(other);
  EXPECT_EQ(m.offer_since(11, inbox), 3);
  EXPECT_EQ(other.take(inbox, 99), 3);
  EXPECT_EQ(other.known_count(), 3);
  EXPECT_TRUE(other.known(w * h - 1));
  EXPECT_FALSE(other.known(0));
}

// Values past 65,535: the deposit that would overflow widens the map, which
// then holds the exact value; a peer's fractional value widens on merge.
TEST(PheromoneMapOracle, ValuesBeyondTheNarrowFormWiden) {
  PheromoneMap m(10, 10);
  LogPheromoneMap slow(100);
  uint32_t stamp = 2;
  for (int i = 0; i < 65535; ++i) {
    m.deposit(5, 1.0f, stamp);
    slow.deposit(5, 1.0f, stamp);
  }
  EXPECT_FALSE(m.wide());
  EXPECT_EQ(m.value(5), 65535.0f);
  m.deposit(5, 1.0f, stamp + 2);
  slow.deposit(5, 1.0f, stamp + 2);
  EXPECT_TRUE(m.wide());
  EXPECT_EQ(m.widening().reason, WideningReason::ValueAbove65535);
  EXPECT_EQ(m.widening().stamp, stamp + 2);
  ASSERT_NO_FATAL_FAILURE(expect_same(m, slow, 100, "past 65535"));

  PheromoneMap e(10, 10);
  e.deposit(2, 1.0f, 3);
  e.scale(1.0f);
  EXPECT_FALSE(e.wide());
  e.scale(0.5f);
  EXPECT_TRUE(e.wide());
  EXPECT_EQ(e.widening().reason, WideningReason::Evaporation);
  EXPECT_EQ(e.value(2), 0.5f);

  PheromoneMap a(10, 10), b(10, 10);
  b.merge(7, 2.5f, 9);
  EXPECT_TRUE(b.wide());
  EXPECT_EQ(b.widening().reason, WideningReason::FractionalValue);
  // A narrow receiver offered a wide sender's catch-up widens at take().
  a.deposit(3, 1.0f, 4);
  PheromoneInbox inbox(a);
  EXPECT_EQ(b.offer_since(0, inbox), 1);
  EXPECT_EQ(a.take(inbox, 11), 1);
  EXPECT_TRUE(a.wide());
  EXPECT_EQ(a.value(7), 2.5f);
  EXPECT_EQ(a.stamp(7), 11u);
  EXPECT_EQ(a.value(3), 1.0f);
  EXPECT_TRUE(inbox.empty());
  // A wide receiver takes a narrow sender's catch-up exactly.
  PheromoneMap c(10, 10);
  c.deposit(1, 3.0f, 5);
  PheromoneInbox to_a(a);
  EXPECT_EQ(c.offer_since(0, to_a), 1);
  EXPECT_EQ(a.take(to_a, 13), 1);
  EXPECT_EQ(a.value(1), 3.0f);
  EXPECT_FALSE(c.wide());
}

// The recency list keeps catch-ups exact even for a caller that breaks the
// "stamps never decrease" contract, and payloads list cells in tile order
// whatever order the tiles changed in.
TEST(PheromoneMapOracle, CatchUpsStayExactWhenStampsGoBack) {
  const int w = 24, h = 24;  // 9 tiles
  PheromoneMap m(w, h);
  const std::vector<std::pair<int, uint32_t>> changes = {
      {23 * w + 23, 9}, {0, 5}, {12 * w + 12, 3}, {23 * w + 23, 4}, {1, 7}, {12 * w + 13, 9}};
  std::map<int, std::pair<float, uint32_t>> latest;  // cell -> (value, stamp of its latest change)
  for (auto [c, st] : changes) {
    m.deposit(c, 1.0f, st);
    latest[c] = {latest[c].first + 1.0f, st};
  }
  auto tile = [&](uint32_t c) { return (c / w / 8) * 3 + (c % w) / 8; };
  for (uint32_t since = 0; since <= 10; ++since) {
    std::vector<PheromoneEntry> want;
    for (auto [c, vs] : latest)
      if (vs.second > since) want.push_back({static_cast<uint32_t>(c), vs.first});
    std::sort(want.begin(), want.end(), [&](const PheromoneEntry& x, const PheromoneEntry& y) {
      return tile(x.cell) != tile(y.cell) ? tile(x.cell) < tile(y.cell) : x.cell < y.cell;
    });
    std::vector<PheromoneEntry> got;
    m.changes_since(since, got);
    EXPECT_EQ(got, want) << "since " << since;
    EXPECT_EQ(m.count_since(since), static_cast<int>(want.size())) << "since " << since;
  }
}

}  // namespace
}  // namespace antsar
