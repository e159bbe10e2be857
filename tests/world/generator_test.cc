#include "world/generator.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "world/complexity.h"

namespace antsar {
namespace {

int edge_count(const Grid& g) {
  int e = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (!g.open({x, y})) continue;
      e += g.open({x + 1, y});
      e += g.open({x, y + 1});
    }
  }
  return e;
}

int reachable_count(const Grid& g, Cell from) {
  std::vector<uint8_t> seen(static_cast<size_t>(g.size()), 0);
  std::vector<Cell> stack{from};
  seen[static_cast<size_t>(g.index(from))] = 1;
  int n = 0;
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    ++n;
    for (Dir d : kSteps) {
      const Cell nb = step(c, d);
      if (g.open(nb) && !seen[static_cast<size_t>(g.index(nb))]) {
        seen[static_cast<size_t>(g.index(nb))] = 1;
        stack.push_back(nb);
      }
    }
  }
  return n;
}

int dead_ends(const Grid& g) {
  int n = 0;
  for (int y = 1; y < g.height(); y += 2) {
    for (int x = 1; x < g.width(); x += 2) {
      int k = 0;
      for (Dir d : kSteps) k += g.open(step(Cell{x, y}, d));
      n += k == 1;
    }
  }
  return n;
}

struct Case {
  int w, h;
  double p;
  uint64_t seed;
};

class PerfectMaze : public ::testing::TestWithParam<Case> {};

TEST_P(PerfectMaze, IsASpanningTree) {
  const Case c = GetParam();
  GeneratorParams gp;
  gp.width = c.w;
  gp.height = c.h;
  gp.p = c.p;
  gp.seed = c.seed;
  const Grid g = generate_maze(gp);
  ASSERT_EQ(g.width(), c.w);
  ASSERT_EQ(g.height(), c.h);
  EXPECT_EQ(g.validate(), "");
  EXPECT_EQ(g.base(), (Cell{1, 1}));
  EXPECT_EQ(g.target(), (Cell{c.w - 2, c.h - 2}));
  const int rooms = ((c.w - 1) / 2) * ((c.h - 1) / 2);
  // Every room plus one passage cell per tree edge.
  EXPECT_EQ(g.open_count(), 2 * rooms - 1);
  // A connected graph with V = E + 1 is a tree.
  EXPECT_EQ(g.open_count(), edge_count(g) + 1);
  EXPECT_EQ(reachable_count(g, g.base()), g.open_count());
  // Only room cells and passages between two rooms are open.
  for (int y = 0; y < c.h; ++y) {
    for (int x = 0; x < c.w; ++x) {
      if (x % 2 == 0 && y % 2 == 0) {
        EXPECT_FALSE(g.open({x, y}));
      }
      if (x % 2 == 1 && y % 2 == 1) {
        EXPECT_TRUE(g.open({x, y}));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, PerfectMaze,
                         ::testing::Values(Case{5, 5, 0.5, 1}, Case{7, 5, 0.0, 2}, Case{5, 9, 1.0, 3},
                                           Case{27, 27, 0.7, 4}, Case{41, 23, 0.3, 5}, Case{75, 75, 0.97, 6},
                                           Case{101, 61, 1.0, 7}, Case{63, 63, 0.0, 8}));

TEST(Generator, Deterministic) {
  GeneratorParams gp;
  gp.width = 39;
  gp.height = 31;
  gp.p = 0.8;
  gp.seed = 12345;
  const Grid a = generate_maze(gp);
  const Grid b = generate_maze(gp);
  EXPECT_TRUE((a.cells() == b.cells()).all());
  gp.seed = 12346;
  const Grid c = generate_maze(gp);
  EXPECT_FALSE((a.cells() == c.cells()).all());
  gp.seed = 12345;
  gp.p = 0.2;
  const Grid d = generate_maze(gp);
  EXPECT_FALSE((a.cells() == d.cells()).all());
  gp.p = 0.8;
  gp.braid = 0.5;
  EXPECT_TRUE((generate_maze(gp).cells() == generate_maze(gp).cells()).all());
}

TEST(Generator, PGovernsWindiness) {
  // Depth-first (p = 1) mazes have far more turns on the S-T path than
  // Prim-like ones (p = 0).
  double dfs = 0, prim = 0;
  for (uint64_t s = 1; s <= 10; ++s) {
    GeneratorParams gp;
    gp.width = gp.height = 51;
    gp.seed = s;
    gp.p = 1.0;
    dfs += complexity(generate_maze(gp));
    gp.p = 0.0;
    prim += complexity(generate_maze(gp));
  }
  EXPECT_GT(dfs, 2 * prim);
}

TEST(Generator, BraidAddsLoopsAndKeepsTree) {
  GeneratorParams gp;
  gp.width = 41;
  gp.height = 41;
  gp.p = 0.9;
  gp.seed = 77;
  const Grid tree = generate_maze(gp);
  const int dead0 = dead_ends(tree);
  ASSERT_GT(dead0, 10);
  gp.braid = 0.5;
  const Grid half = generate_maze(gp);
  gp.braid = 1.0;
  const Grid full = generate_maze(gp);
  for (const Grid* g : {&half, &full}) {
    EXPECT_EQ(g->validate(), "");
    // Braiding only opens walls: the perfect maze is contained.
    for (int y = 0; y < tree.height(); ++y) {
      for (int x = 0; x < tree.width(); ++x) {
        if (tree.open({x, y})) {
          EXPECT_TRUE(g->open({x, y}));
        }
      }
    }
    EXPECT_GT(edge_count(*g), g->open_count() - 1);  // loops
    EXPECT_EQ(reachable_count(*g, g->base()), g->open_count());
  }
  EXPECT_EQ(dead_ends(full), 0);
  EXPECT_LT(dead_ends(half), dead0);
  EXPECT_GT(dead_ends(half), 0);
  EXPECT_LT(half.open_count(), full.open_count());
  // Each opened dead end adds one passage: at most ceil(0.5 * dead0) cells.
  EXPECT_LE(half.open_count() - tree.open_count(), (dead0 + 1) / 2);
  EXPECT_GE(half.open_count() - tree.open_count(), 1);
}

TEST(Generator, RejectsBadParams) {
  GeneratorParams gp;
  gp.width = 26;
  EXPECT_THROW(generate_maze(gp), std::invalid_argument);
  gp.width = 3;
  EXPECT_THROW(generate_maze(gp), std::invalid_argument);
  gp.width = 27;
  gp.p = 1.5;
  EXPECT_THROW(generate_maze(gp), std::invalid_argument);
  gp.p = 0.5;
  gp.braid = -0.1;
  EXPECT_THROW(generate_maze(gp), std::invalid_argument);
  gp.braid = 0.0;
  EXPECT_NO_THROW(generate_maze(gp));
}

}  // namespace
}  // namespace antsar
