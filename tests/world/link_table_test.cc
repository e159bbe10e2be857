#include "world/link_table.h"

#include <gtest/gtest.h>


#include "world/generator.h"
#include "world/presets.h"

namespace antsar {
namespace {

void check_table(const Grid& g, const RadioParams& rp) {
  const LinkTable t(g, rp);
  EXPECT_EQ(&t.grid(), &g);
  size_t total = 0;
  for (int a = 0; a < g.size(); ++a) {
    const Cell ca = g.cell(a);
    const auto links = t.links(a);
    if (!g.open(ca)) {
      EXPECT_TRUE(links.empty());
      continue;
    }
    total += links.size();
    for (size_t k = 1; k < links.size(); ++k) ASSERT_LT(links[k - 1].cell, links[k].cell);
    // Equal to link_cost for every pair of open cells.
    for (int b = 0; b < g.size(); ++b) {
      const Cell cb = g.cell(b);
      if (!g.open(cb)) {
        EXPECT_LT(t.cost(a, b), 0.0);
        continue;
      }
      const auto expected = link_cost(g, rp, ca, cb);
      const double got = t.cost(a, b);
      if (expected) {
        ASSERT_EQ(got, *expected) << ca.x << "," << ca.y << " - " << cb.x << "," << cb.y;
      } else {
        ASSERT_LT(got, 0.0) << ca.x << "," << ca.y << " - " << cb.x << "," << cb.y;
      }
      ASSERT_EQ(got, t.cost(b, a));  // symmetric
    }
    const double self = t.cost(a, a);
    EXPECT_EQ(self, rp.walls == WallModel::Impenetrable ? 0.0 : rp.d0);
  }
  EXPECT_GT(total, static_cast<size_t>(g.open_count()));  // more than self links
}

TEST(LinkTable, MatchesLinkCostImpenetrable) {
  GeneratorParams gp;
  gp.width = 17;
  gp.height = 15;
  gp.braid = 0.5;
  gp.seed = 3;
  const Grid g = generate_maze(gp);
  RadioParams rp;
  check_table(g, rp);
  rp.range = 2.5;
  rp.cell_size = 0.7;
  check_table(g, rp);
}

TEST(LinkTable, MatchesLinkCostPenetrable) {
  GeneratorParams gp;
  gp.width = 17;
  gp.height = 15;
  gp.seed = 4;
  const Grid g = generate_maze(gp);
  RadioParams rp;
  rp.walls = WallModel::Penetrable;
  check_table(g, rp);
  rp.d0 = 1.5;
  rp.range = 7.0;
  rp.cell_size = 1.3;
  check_table(g, rp);
}

TEST(LinkTable, PenetrableHasMoreLinks) {
  const Grid g = make_preset(*find_preset("B8"), 0);
  RadioParams rp;
  const LinkTable imp(g, rp);
  rp.walls = WallModel::Penetrable;
  const LinkTable pen(g, rp);
  size_t ni = 0, np = 0;
  for (int a = 0; a < g.size(); ++a) {
    ni += imp.links(a).size();
    np += pen.links(a).size();
    for (const auto& l : imp.links(a)) EXPECT_GE(pen.cost(a, l.cell), 0.0);  // a clear link stays
  }
  EXPECT_GT(np, ni);
}

// (Build speed is measured by antsar_bench, not here.)
TEST(LinkTable, M5BaseLinks) {
  const Grid g = make_preset(*find_preset("M5"), 0);
  RadioParams rp;
  const LinkTable t(g, rp);
  const int base = g.index(g.base());
  EXPECT_EQ(t.cost(base, base), 0.0);
  EXPECT_EQ(t.cost(base, g.index({2, 1})), g.open({2, 1}) ? 1.0 : -1.0);
}

}  // namespace
}  // namespace antsar
