// Preset table, layout seeds and the complexity calibration check: for each
// M preset the mean complexity over layouts 0..9 must be within 10% of the
// paper's Table 1. If a generator change breaks this, rerun antsar_calibrate
// (world/tools/calibrate_presets.cc) and update the p values in presets.cc.
#include "world/presets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "world/complexity.h"
#include "world/generator.h"
#include "world/rng.h"

namespace antsar {
namespace {

TEST(Presets, Table) {
  struct Row {
    const char* name;
    int side;
    double complexity;
  };
  const Row expected[] = {{"M1", 27, 22}, {"M2", 39, 47}, {"M3", 51, 81}, {"M4", 63, 129},
                          {"M5", 75, 210}, {"B8", 17, 0},  {"B15", 31, 0}};
  ASSERT_EQ(presets().size(), std::size(expected));
  for (const Row& r : expected) {
    const Preset* p = find_preset(r.name);
    ASSERT_NE(p, nullptr) << r.name;
    EXPECT_STREQ(p->name, r.name);
    EXPECT_EQ(p->width, r.side);
    EXPECT_EQ(p->height, r.side);
    EXPECT_EQ(p->paper_complexity, r.complexity);
    EXPECT_GT(p->p, 0.0);
    EXPECT_LE(p->p, 1.0);
  }
  EXPECT_EQ(find_preset("m1"), nullptr);
  EXPECT_EQ(find_preset("M6"), nullptr);
  EXPECT_EQ(find_preset(""), nullptr);
}

TEST(Presets, LayoutSeedIsStableHashOfNameAndLayout) {
  const Preset& m1 = *find_preset("M1");
  EXPECT_EQ(layout_seed(m1, 0), mix_seed(hash_name("M1"), 0));
  EXPECT_EQ(layout_seed(m1, 7), mix_seed(hash_name("M1"), 7));
  // Pinned so that a change of the hash (which would silently change every
  // preset layout) fails here.
  EXPECT_EQ(hash_name("M1"), 0x09160b07b5ac93cbull);
  EXPECT_EQ(layout_seed(m1, 0), 0x4040b4ce3cf21ab2ull);
  std::set<uint64_t> seeds;
  for (const Preset& p : presets()) {
    for (int l = 0; l < kLayoutsPerPreset; ++l) seeds.insert(layout_seed(p, l));
  }
  EXPECT_EQ(seeds.size(), presets().size() * kLayoutsPerPreset);
}

TEST(Presets, LayoutsAreFixedValidAndDistinct) {
  for (const Preset& p : presets()) {
    std::set<std::string> layouts;
    for (int l = 0; l < kLayoutsPerPreset; ++l) {
      const Grid g = make_preset(p, l);
      ASSERT_EQ(g.width(), p.width);
      ASSERT_EQ(g.height(), p.height);
      EXPECT_EQ(g.validate(), "") << p.name << " layout " << l;
      EXPECT_EQ(g.base(), (Cell{1, 1}));
      EXPECT_EQ(g.target(), (Cell{p.width - 2, p.height - 2}));
      GeneratorParams gp;
      gp.width = p.width;
      gp.height = p.height;
      gp.p = p.p;
      gp.seed = layout_seed(p, l);
      EXPECT_TRUE((generate_maze(gp).cells() == g.cells()).all());
      EXPECT_TRUE((make_preset(p, l).cells() == g.cells()).all());
      layouts.insert(std::string(reinterpret_cast<const char*>(g.cells().data()), static_cast<size_t>(g.size())));
    }
    EXPECT_EQ(layouts.size(), static_cast<size_t>(kLayoutsPerPreset)) << p.name;
  }
}

TEST(Presets, BraidOnlyAddsOpenings) {
  const Preset& p = *find_preset("M2");
  const Grid tree = make_preset(p, 4);
  const Grid braided = make_preset(p, 4, 0.3);
  EXPECT_GT(braided.open_count(), tree.open_count());
  for (int i = 0; i < tree.size(); ++i) {
    if (tree.open(tree.cell(i))) {
      EXPECT_TRUE(braided.open(braided.cell(i)));
    }
  }
}

TEST(Presets, BadLayoutThrows) {
  const Preset& p = *find_preset("M1");
  EXPECT_THROW(make_preset(p, -1), std::out_of_range);
  EXPECT_THROW(make_preset(p, kLayoutsPerPreset), std::out_of_range);
}

class PresetComplexity : public ::testing::TestWithParam<const char*> {};

TEST_P(PresetComplexity, MeanWithinTenPercentOfPaper) {
  const Preset& p = *find_preset(GetParam());
  ASSERT_GT(p.paper_complexity, 0);
  double sum = 0;
  for (int l = 0; l < kLayoutsPerPreset; ++l) {
    const int c = complexity(make_preset(p, l));
    ASSERT_GT(c, 0);
    sum += c;
  }
  const double mean = sum / kLayoutsPerPreset;
  EXPECT_LE(std::fabs(mean - p.paper_complexity), 0.10 * p.paper_complexity)
      << p.name << ": mean complexity " << mean << " with p = " << p.p << ", paper " << p.paper_complexity;
}

INSTANTIATE_TEST_SUITE_P(Paper, PresetComplexity, ::testing::Values("M1", "M2", "M3", "M4", "M5"));

}  // namespace
}  // namespace antsar
