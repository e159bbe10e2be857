#include "agent/pheromone_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "world/rng.h"

namespace antsar {
namespace {

std::vector<PheromoneEntry> all_changes(const PheromoneMap& m, uint32_t since = 0) {
  std::vector<PheromoneEntry> out;
  m.changes_since(since, out);
  return out;
}

// A random map: about half the cells non-zero, by deposits and merges.
PheromoneMap random_map(Rng& rng, int cells, uint32_t first_stamp) {
  PheromoneMap m(cells);
  uint32_t stamp = first_stamp;
  for (int k = 0; k < cells; ++k) {
    const int c = static_cast<int>(rng.below(static_cast<uint64_t>(cells)));
    if (rng.below(2) == 0) {
      m.deposit(c, static_cast<float>(1 + rng.below(3)), stamp);
    } else {
      m.merge(c, static_cast<float>(rng.uniform() * 10.0), stamp);
    }
    if (rng.below(4) == 0) ++stamp;
  }
  return m;
}

// Copy of `into` after merging every non-zero cell of `from` (a catch-up).
PheromoneMap merged(const PheromoneMap& into, const PheromoneMap& from, uint32_t stamp) {
  PheromoneMap r = into;
  const auto entries = all_changes(from);
  r.merge(entries, stamp);
  return r;
}

TEST(PheromoneMap, StartsEmpty) {
  PheromoneMap m(12);
  EXPECT_EQ(m.size(), 12);
  EXPECT_EQ(m.known_count(), 0);
  for (int c = 0; c < 12; ++c) {
    EXPECT_EQ(m.value(c), 0.0f);
    EXPECT_FALSE(m.known(c));
  }
  EXPECT_TRUE(all_changes(m).empty());
}

TEST(PheromoneMap, DepositAdds) {
  PheromoneMap m(10);
  m.deposit(3, 1.0f, 1);
  m.deposit(3, 1.0f, 2);
  m.deposit(3, 0.5f, 2);
  m.deposit(7, 2.0f, 3);
  EXPECT_FLOAT_EQ(m.value(3), 2.5f);
  EXPECT_FLOAT_EQ(m.value(7), 2.0f);
  EXPECT_TRUE(m.known(3));
  EXPECT_FALSE(m.known(4));
  EXPECT_EQ(m.known_count(), 2);
}

TEST(PheromoneMap, MergeIsMaxAndReportsGrowth) {
  PheromoneMap m(10);
  EXPECT_TRUE(m.merge(2, 3.0f, 1));
  EXPECT_FALSE(m.merge(2, 1.0f, 2));  // lower: no change
  EXPECT_FLOAT_EQ(m.value(2), 3.0f);
  EXPECT_FALSE(m.merge(2, 3.0f, 2));  // equal: no change
  EXPECT_TRUE(m.merge(2, 4.0f, 3));
  EXPECT_FLOAT_EQ(m.value(2), 4.0f);
  EXPECT_FALSE(m.merge(5, std::numeric_limits<float>::quiet_NaN(), 4));
  EXPECT_EQ(m.value(5), 0.0f);
  EXPECT_FALSE(m.merge(5, -1.0f, 4));
  EXPECT_EQ(m.value(5), 0.0f);
  // A merge that did not change anything is not logged.
  EXPECT_TRUE(all_changes(m, 3).empty());
}

TEST(PheromoneMap, ScaleMultipliesWithoutLogging) {
  PheromoneMap m(6);
  m.deposit(1, 2.0f, 1);
  m.deposit(4, 4.0f, 2);
  m.scale(0.5f);
  EXPECT_FLOAT_EQ(m.value(1), 1.0f);
  EXPECT_FLOAT_EQ(m.value(4), 2.0f);
  EXPECT_TRUE(all_changes(m, 2).empty());
  // Catch-ups report the current (scaled) values.
  const auto all = all_changes(m);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0], (PheromoneEntry{1, 1.0f}));
  EXPECT_EQ(all[1], (PheromoneEntry{4, 2.0f}));
}

TEST(PheromoneMap, MergeIsIdempotent) {
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const PheromoneMap a = random_map(rng, 40, 1);
    const PheromoneMap aa = merged(a, a, 1000);
    EXPECT_EQ(aa.values(), a.values()) << "trial " << trial;
    // Nothing grew, so nothing new is logged.
    EXPECT_TRUE(all_changes(aa, 999).empty()) << "trial " << trial;
    // Merging twice is merging once.
    const PheromoneMap b = random_map(rng, 40, 1);
    const PheromoneMap ab = merged(a, b, 1000);
    EXPECT_EQ(merged(ab, b, 1001).values(), ab.values());
  }
}

TEST(PheromoneMap, MergeIsCommutative) {
  Rng rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const PheromoneMap a = random_map(rng, 40, 1);
    const PheromoneMap b = random_map(rng, 40, 1);
    const PheromoneMap ab = merged(a, b, 1000);
    const PheromoneMap ba = merged(b, a, 1000);
    ASSERT_EQ(ab.values(), ba.values()) << "trial " << trial;
    for (int c = 0; c < 40; ++c) ASSERT_EQ(ab.value(c), std::max(a.value(c), b.value(c)));
  }
}

TEST(PheromoneMap, MergeIsAssociative) {
  Rng rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const PheromoneMap a = random_map(rng, 40, 1);
    const PheromoneMap b = random_map(rng, 40, 1);
    const PheromoneMap c = random_map(rng, 40, 1);
    const PheromoneMap left = merged(merged(a, b, 1000), c, 1001);   // (A + B) + C
    const PheromoneMap right = merged(a, merged(b, c, 1000), 1001);  // A + (B + C)
    ASSERT_EQ(left.values(), right.values()) << "trial " << trial;
    // And any delivery order of the three catch-ups gives the same map.
    const PheromoneMap other = merged(merged(c, a, 1000), b, 1001);
    ASSERT_EQ(left.values(), other.values()) << "trial " << trial;
  }
}

TEST(PheromoneMap, ChangesSinceZeroIsTheWholeNonZeroMap) {
  Rng rng(14);
  const PheromoneMap m = random_map(rng, 64, 1);
  const auto all = all_changes(m);
  std::set<uint32_t> cells;
  for (const auto& e : all) {
    EXPECT_TRUE(cells.insert(e.cell).second) << "duplicate cell " << e.cell;
    EXPECT_EQ(e.value, m.value(static_cast<int>(e.cell)));
  }
  for (int c = 0; c < 64; ++c) EXPECT_EQ(cells.count(static_cast<uint32_t>(c)) == 1, m.known(c)) << c;
  EXPECT_EQ(static_cast<int>(all.size()), m.known_count());
}

TEST(PheromoneMap, CatchUpAfterKChanges) {
  PheromoneMap m(20);
  m.deposit(1, 1.0f, 1);
  m.deposit(2, 1.0f, 2);
  m.merge(3, 5.0f, 3);
  const uint32_t checkpoint = 3;
  // k = 4 changes after the checkpoint, one of them to an old cell.
  m.deposit(4, 1.0f, 4);
  m.deposit(1, 1.0f, 4);
  m.merge(9, 2.5f, 5);
  m.deposit(4, 1.0f, 6);
  const auto since = all_changes(m, checkpoint);
  ASSERT_EQ(since.size(), 3u);
  // With the current values (a one-row map: in cell order).
  EXPECT_EQ(since[0], (PheromoneEntry{1, 2.0f}));
  EXPECT_EQ(since[1], (PheromoneEntry{4, 2.0f}));
  EXPECT_EQ(since[2], (PheromoneEntry{9, 2.5f}));
  EXPECT_TRUE(all_changes(m, 6).empty());
  const auto at5 = all_changes(m, 5);
  ASSERT_EQ(at5.size(), 1u);
  EXPECT_EQ(at5[0], (PheromoneEntry{4, 2.0f}));
}

// After every batch of many changes, changes_since(s) must equal a
// reference model for several s: exactly the cells whose latest change has
// a stamp > s, once each, with the current value.
TEST(PheromoneMap, ChangesSinceMatchesReferenceThroughCompaction) {
  for (int cells : {1, 3, 8, 50}) {
    PheromoneMap m(cells);
    std::vector<uint32_t> latest(static_cast<size_t>(cells), 0);
    Rng rng(100 + static_cast<uint64_t>(cells));
    uint32_t stamp = 1;
    std::vector<uint32_t> checkpoints;
    for (int k = 1; k <= 6000; ++k) {
      if (rng.below(3) == 0) ++stamp;  // several changes may share a stamp
      const int c = static_cast<int>(rng.below(static_cast<uint64_t>(cells)));
      if (rng.below(2) == 0) {
        m.deposit(c, 0.25f * static_cast<float>(1 + rng.below(4)), stamp);
        latest[static_cast<size_t>(c)] = stamp;
      } else {
        const float v = static_cast<float>(rng.below(2000)) * 0.5f;
        const bool grows = v > m.value(c);
        ASSERT_EQ(m.merge(c, v, stamp), grows);
        if (grows) latest[static_cast<size_t>(c)] = stamp;
      }
      if (k % 50 == 0) checkpoints.push_back(stamp);
      if (k % 97 != 0) continue;
      std::vector<uint32_t> sinces = {0, stamp, stamp - 1, static_cast<uint32_t>(rng.below(stamp + 1))};
      for (size_t i = checkpoints.size() > 3 ? checkpoints.size() - 3 : 0; i < checkpoints.size(); ++i)
        sinces.push_back(checkpoints[i]);
      for (uint32_t since : sinces) {
        const auto got = all_changes(m, since);
        std::set<uint32_t> seen;
        for (const auto& e : got) {
          ASSERT_LT(e.cell, static_cast<uint32_t>(cells));
          ASSERT_TRUE(seen.insert(e.cell).second) << "duplicate cell " << e.cell << " since " << since;
          ASSERT_EQ(e.value, m.value(static_cast<int>(e.cell)));
          const uint32_t s = latest[e.cell];
          ASSERT_GT(s, since) << "cell " << e.cell << " unchanged since " << since;
          ASSERT_EQ(m.stamp(static_cast<int>(e.cell)), s);
        }
        ASSERT_EQ(m.count_since(since), static_cast<int>(got.size()));
        size_t expected = 0;
        for (int c = 0; c < cells; ++c) expected += latest[static_cast<size_t>(c)] > since;
        ASSERT_EQ(got.size(), expected) << "cells " << cells << " change " << k << " since " << since;
      }
    }
  }
}

// A catch-up sends current values: after evaporation, the scaled ones.
TEST(PheromoneMap, CatchUpValuesFollowScaling) {
  PheromoneMap m(6);
  m.deposit(1, 4.0f, 1);
  m.merge(3, 2.0f, 2);
  m.scale(0.5f);
  EXPECT_EQ(all_changes(m), (std::vector<PheromoneEntry>{{1, 2.0f}, {3, 1.0f}}));
  PheromoneMap empty(6);
  PheromoneInbox inbox(empty);
  EXPECT_EQ(m.offer_since(0, inbox), 2);
  EXPECT_EQ(empty.take(inbox, 9), 2);
  EXPECT_EQ(empty.values(), m.values());
}

// A narrow map far beyond a maze's size: 1000 x 600 cells, 9,375 tiles,
// every cell changed. A catch-up's count passes 16 bits (the kernels count
// a tile in 16 bits) and stays exact, the whole and a part of it.
TEST(PheromoneMap, CatchUpOfTheWholeOfAVeryLargeMapCountsEveryCell) {
  const int w = 1000, h = 600;
  PheromoneMap m(w, h);
  for (int c = 0; c < w * h; ++c) m.deposit(c, 1.0f, 1 + static_cast<uint32_t>(c % 3));
  m.deposit(7, 1.0f, 3);
  ASSERT_FALSE(m.wide());
  PheromoneMap other(w, h);
  PheromoneInbox inbox(other);
  EXPECT_EQ(m.offer_since(0, inbox), w * h);
  EXPECT_EQ(other.take(inbox, 9), w * h);
  EXPECT_EQ(other.values(), m.values());
  PheromoneInbox later(other);
  EXPECT_EQ(m.offer_since(2, later), m.count_since(2));
  EXPECT_EQ(m.count_since(2), w * h / 3 + 1);
}

}  // namespace
}  // namespace antsar
