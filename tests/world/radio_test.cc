#include "world/radio.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tests/world/test_util.h"
#include "world/generator.h"
#include "world/rng.h"

namespace antsar {
namespace {

using testing::grid_from;

// 20 log10(2400) = 20 * 3.3802112417116060 = 67.604224834232121
// so PL(d <= d0, 0 walls) = 67.604224834232121 - 28 = 39.604224834232121.
constexpr double kPl1 = 39.604224834232121;

TEST(PathLoss, ReferenceDistance) {
  RadioParams p;
  EXPECT_NEAR(path_loss(p, 1.0, 0), kPl1, 1e-9);
}

TEST(PathLoss, BelowReferenceDistanceIsClamped) {
  RadioParams p;
  // max(0.5, d0 = 1) = 1, log10(1) = 0.
  EXPECT_NEAR(path_loss(p, 0.5, 0), kPl1, 1e-9);
  EXPECT_NEAR(path_loss(p, 0.0, 0), kPl1, 1e-9);
}

TEST(PathLoss, DistanceAndWalls) {
  RadioParams p;
  // d = 10: 28 * log10(10) = 28; 2 walls: 2 * 4.4349 = 8.8698.
  // 39.604224834232121 + 28 + 8.8698 = 76.474024834232121
  EXPECT_NEAR(path_loss(p, 10.0, 2), 76.474024834232121, 1e-9);
  // d = 5: 28 * log10(5) = 28 * 0.69897000433601886 = 19.571160121408528
  // 39.604224834232121 + 19.571160121408528 = 59.175384955640649
  EXPECT_NEAR(path_loss(p, 5.0, 0), 59.175384955640649, 1e-9);
  // d = 2, 3 walls: 28 * 0.30102999566398120 = 8.4288398785914736; 3 * 4.4349 = 13.3047
  // 39.604224834232121 + 8.4288398785914736 + 13.3047 = 61.337764712823595
  EXPECT_NEAR(path_loss(p, 2.0, 3), 61.337764712823595, 1e-9);
}

TEST(PathLoss, OtherFrequencyAndCoefficient) {
  RadioParams p;
  p.freq_mhz = 1000.0;  // 20 log10(1000) = 60
  p.n = 20.0;           // 20 log10(100) = 40
  p.wall_db = 3.0;
  // 60 + 40 - 28 + 3 * 1 = 75
  EXPECT_NEAR(path_loss(p, 100.0, 1), 75.0, 1e-9);
}

TEST(Distance, CellSize) {
  RadioParams p;
  EXPECT_DOUBLE_EQ(distance_m(p, {1, 1}, {4, 5}), 5.0);
  p.cell_size = 0.5;
  EXPECT_DOUBLE_EQ(distance_m(p, {1, 1}, {4, 5}), 2.5);
  EXPECT_DOUBLE_EQ(distance_m(p, {3, 3}, {3, 3}), 0.0);
}

// Open 7x7 interior with walls placed per test.
const std::vector<std::string> kOpen7 = {
    "#######",  //
    "#.....#",  //
    "#.....#",  //
    "#.....#",  //
    "#.....#",  //
    "#.....#",  //
    "#######",
};

Grid open7_with(std::initializer_list<Cell> walls) {
  Grid g = grid_from(kOpen7);
  for (Cell c : walls) g.set_open(c, false);
  return g;
}

TEST(WallCount, StraightLines) {
  EXPECT_EQ(wall_count(open7_with({}), {1, 3}, {5, 3}), 0);
  EXPECT_EQ(wall_count(open7_with({{3, 3}}), {1, 3}, {5, 3}), 1);
  EXPECT_EQ(wall_count(open7_with({{3, 3}}), {5, 3}, {1, 3}), 1);
  EXPECT_EQ(wall_count(open7_with({{2, 3}, {3, 3}, {4, 3}}), {1, 3}, {5, 3}), 3);
  // A wall in the next row is not touched by a horizontal centre line.
  EXPECT_EQ(wall_count(open7_with({{3, 2}, {3, 4}}), {1, 3}, {5, 3}), 0);
  // Vertical.
  EXPECT_EQ(wall_count(open7_with({{2, 2}, {2, 4}}), {2, 1}, {2, 5}), 2);
  EXPECT_EQ(wall_count(open7_with({{1, 3}, {3, 3}}), {2, 1}, {2, 5}), 0);
}

TEST(WallCount, DiagonalThroughCorners) {
  // (1,1) -> (3,3) passes the corners (2,2) and (3,3) of the lattice, so it
  // touches (2,1), (1,2), (2,2), (3,2), (2,3) besides the endpoints.
  EXPECT_EQ(wall_count(open7_with({}), {1, 1}, {3, 3}), 0);
  EXPECT_EQ(wall_count(open7_with({{2, 1}}), {1, 1}, {3, 3}), 1);  // touched only at a corner
  EXPECT_EQ(wall_count(open7_with({{1, 2}}), {1, 1}, {3, 3}), 1);
  EXPECT_EQ(wall_count(open7_with({{3, 2}}), {3, 3}, {1, 1}), 1);
  EXPECT_EQ(wall_count(open7_with({{2, 1}, {1, 2}, {2, 2}, {3, 2}, {2, 3}}), {1, 1}, {3, 3}), 5);
  // Cells off the diagonal band are not touched.
  EXPECT_EQ(wall_count(open7_with({{3, 1}, {1, 3}}), {1, 1}, {3, 3}), 0);
  // Anti-diagonal.
  EXPECT_EQ(wall_count(open7_with({{4, 1}, {5, 2}}), {5, 1}, {3, 3}), 2);
}

TEST(WallCount, CornerTouchOnShallowLine) {
  // (1.5,1.5) -> (4.5,2.5): y = 1.5 + (x - 1.5) / 3 meets y = 2 exactly at
  // x = 3, the lattice corner shared by (2,1), (3,1), (2,2), (3,2). Both side
  // cells (3,1) and (2,2) are touched only at that corner and count.
  EXPECT_EQ(wall_count(open7_with({{3, 1}}), {1, 1}, {4, 2}), 1);
  EXPECT_EQ(wall_count(open7_with({{2, 2}}), {1, 1}, {4, 2}), 1);
  EXPECT_EQ(wall_count(open7_with({{4, 1}, {1, 2}}), {1, 1}, {4, 2}), 0);
}

TEST(WallCount, NoCornerOnSlopeHalf) {
  // (1.5,1.5) -> (5.5,3.5): y = 1.5 + (x - 1.5) / 2. Touched cells:
  // (1,1) (2,1) (2,2) (3,2) (4,2) (4,3) (5,3); no corner crossing.
  EXPECT_EQ(wall_count(open7_with({{2, 1}}), {1, 1}, {5, 3}), 1);
  EXPECT_EQ(wall_count(open7_with({{3, 2}}), {1, 1}, {5, 3}), 1);
  EXPECT_EQ(wall_count(open7_with({{3, 1}}), {1, 1}, {5, 3}), 0);
  EXPECT_EQ(wall_count(open7_with({{1, 2}}), {1, 1}, {5, 3}), 0);
  EXPECT_EQ(wall_count(open7_with({{3, 3}}), {1, 1}, {5, 3}), 0);
  EXPECT_EQ(wall_count(open7_with({{2, 1}, {2, 2}, {3, 2}, {4, 2}, {4, 3}}), {5, 3}, {1, 1}), 5);
}

TEST(WallCount, EndpointsAndOutside) {
  Grid g = open7_with({{3, 3}});
  EXPECT_EQ(wall_count(g, {3, 3}, {3, 3}), 1);  // a wall endpoint counts
  EXPECT_EQ(wall_count(g, {1, 1}, {1, 1}), 0);
  EXPECT_EQ(wall_count(g, {3, 3}, {5, 3}), 1);
  // Border wall (0,1) plus the outside cell (-1,1).
  EXPECT_EQ(wall_count(g, {1, 1}, {-1, 1}), 2);
}

// Reference: a cell is touched iff the segment meets its closed square.
// Coordinates are doubled so centres are odd integers; the parameter bounds
// are ratios of small integers, and IEEE division rounds equal ratios to the
// same double, so ties (corners) are decided exactly.
int reference_wall_count(const Grid& g, Cell a, Cell b) {
  const double ax = 2 * a.x + 1, ay = 2 * a.y + 1;
  const double dx = 2.0 * (b.x - a.x), dy = 2.0 * (b.y - a.y);
  int count = 0;
  for (int cy = std::min(a.y, b.y); cy <= std::max(a.y, b.y); ++cy) {
    for (int cx = std::min(a.x, b.x); cx <= std::max(a.x, b.x); ++cx) {
      double lo = 0, hi = 1;
      bool hit = true;
      auto clip = [&](double p0, double d, double s0, double s1) {
        if (d == 0) {
          if (p0 < s0 || p0 > s1) hit = false;
          return;
        }
        double t0 = (s0 - p0) / d, t1 = (s1 - p0) / d;
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
      };
      clip(ax, dx, 2.0 * cx, 2.0 * cx + 2);
      clip(ay, dy, 2.0 * cy, 2.0 * cy + 2);
      if (hit && lo <= hi && g.wall({cx, cy})) ++count;
    }
  }
  return count;
}

TEST(WallCount, MatchesGeometricReferenceAndIsSymmetric) {
  GeneratorParams gp;
  gp.width = 21;
  gp.height = 21;
  gp.braid = 0.3;
  gp.seed = 7;
  const Grid g = generate_maze(gp);
  Rng rng(99);
  int nonzero = 0;
  for (int k = 0; k < 4000; ++k) {
    const Cell a{static_cast<int>(rng.below(21)), static_cast<int>(rng.below(21))};
    const Cell b{static_cast<int>(rng.below(21)), static_cast<int>(rng.below(21))};
    const int c = wall_count(g, a, b);
    ASSERT_EQ(c, reference_wall_count(g, a, b)) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
    ASSERT_EQ(c, wall_count(g, b, a));
    nonzero += c > 0;
  }
  EXPECT_GT(nonzero, 1000);
}

// 9x5, one wall in the middle row.
const std::vector<std::string> kWallRow = {
    "#########",  //
    "#.......#",  //
    "#...#...#",  //
    "#.......#",  //
    "#########",
};

TEST(LinkCost, Impenetrable) {
  const Grid g = grid_from(kWallRow);
  RadioParams p;
  p.walls = WallModel::Impenetrable;
  EXPECT_EQ(link_cost(g, p, {1, 1}, {6, 1}), std::optional<double>(5.0));  // d = 5 <= R, clear
  EXPECT_FALSE(link_cost(g, p, {1, 1}, {7, 1}).has_value());                // d = 6 > R
  EXPECT_FALSE(link_cost(g, p, {3, 2}, {5, 2}).has_value());                // wall (4,2) between
  EXPECT_FALSE(link_cost(g, p, {3, 1}, {5, 3}).has_value());                // diagonal via (4,2)
  EXPECT_FALSE(link_cost(g, p, {3, 1}, {4, 2}).has_value());                // endpoint is a wall
  EXPECT_EQ(link_cost(g, p, {3, 1}, {3, 1}), std::optional<double>(0.0));   // self
  EXPECT_EQ(link_cost(g, p, {1, 1}, {4, 1}), std::optional<double>(3.0));
  // (1.5,1.5) -> (4.5,3.5) has slope 2/3 and enters column 4 at y = 3.17,
  // below row 2, so (4,2) is not touched: clear link of length sqrt(13).
  const auto clear = link_cost(g, p, {1, 1}, {4, 3});
  ASSERT_TRUE(clear.has_value());
  EXPECT_DOUBLE_EQ(*clear, std::sqrt(13.0));
  // Range is settable; exactly R links.
  p.range = 3.0;
  EXPECT_TRUE(link_cost(g, p, {1, 1}, {4, 1}).has_value());
  EXPECT_FALSE(link_cost(g, p, {1, 1}, {4, 3}).has_value());
}

TEST(LinkCost, Penetrable) {
  const Grid g = grid_from(kWallRow);
  RadioParams p;
  p.walls = WallModel::Penetrable;
  // 10^(w / N) = 10^(4.4349 / 28) = 10^0.15838928... = 1.4400888429469392
  constexpr double kOneWall = 1.4400888429469392;
  // d = 2, c = 1 ((4,2) between): d_eff = 2 * 1.44008884 = 2.8801776858938783 <= 5
  auto c = link_cost(g, p, {3, 2}, {5, 2});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(*c, 2.0 * kOneWall, 1e-12);
  EXPECT_NEAR(*c, 2.8801776858938783, 1e-12);
  // d = 5 through one wall: 5 * 1.44 = 7.2 > 5 -> no link (impenetrable: none either).
  EXPECT_FALSE(link_cost(g, p, {1, 2}, {6, 2}).has_value());
  // d = 5 clear: d_eff = d.
  EXPECT_EQ(link_cost(g, p, {1, 1}, {6, 1}), std::optional<double>(5.0));
  // diagonal (3,1)->(5,3) through the centre of (4,2): d = 2 sqrt 2, c = 1:
  // 2.8284271247461903 * 1.4400888429469392 = 4.0731863454354790
  c = link_cost(g, p, {3, 1}, {5, 3});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(*c, 2.0 * std::sqrt(2.0) * kOneWall, 1e-12);
  // Self link costs max(0, d0) = d0; adjacent cells max(1, d0).
  EXPECT_EQ(link_cost(g, p, {1, 1}, {1, 1}), std::optional<double>(1.0));
  p.d0 = 2.0;
  EXPECT_EQ(link_cost(g, p, {1, 1}, {1, 1}), std::optional<double>(2.0));
  EXPECT_EQ(link_cost(g, p, {1, 1}, {2, 1}), std::optional<double>(2.0));
  // d = 2 < d0 = 2? equal: max(2, 2) * 1.44 = 2.88.
  c = link_cost(g, p, {3, 2}, {5, 2});
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(*c, 2.0 * kOneWall, 1e-12);
  // Two walls: d = 2 -> 2 * 1.44^2 = 4.1475 <= 5; three walls would be 5.97 > 5.
  p.d0 = 1.0;
  Grid g2 = grid_from(kWallRow);
  g2.set_open({3, 2}, false);
  c = link_cost(g2, p, {2, 2}, {5, 2});  // d = 3, c = 2: 3 * 2.0738 = 6.22 > 5
  EXPECT_FALSE(c.has_value());
  g2.set_open({3, 2}, true);
  g2.set_open({4, 1}, false);
  c = link_cost(g2, p, {4, 3}, {4, 1});  // endpoint (4,1) wall + (4,2): c = 2, d = 2
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(*c, 2.0 * kOneWall * kOneWall, 1e-12);
}

TEST(BeaconField, ValuesAndWalls) {
  const Grid g = grid_from({
      "#######",  //
      "#.....#",  //
      "#..#..#",  //
      "#....T#",  //
      "#######",
  });
  RadioParams p;
  const Eigen::ArrayXXd f = beacon_field(g, p);
  ASSERT_EQ(f.rows(), 5);
  ASSERT_EQ(f.cols(), 7);
  EXPECT_EQ(f(2, 3), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(f(0, 0), -std::numeric_limits<double>::infinity());
  // At T: 20 - 39.604224834232121 = -19.604224834232121.
  EXPECT_NEAR(f(3, 5), -19.604224834232121, 1e-9);
  // (1,3): d = 4, clear row: 20 - (39.604224834232121 + 28 log10 4 = 16.857679757182947)
  EXPECT_NEAR(f(3, 1), 20.0 - (kPl1 + 16.857679757182947), 1e-9);
  // (1,1) from (5,3): d = sqrt(20), segment slope 1/2 touches (3,2): one wall.
  EXPECT_NEAR(f(1, 1), 20.0 - path_loss(p, std::sqrt(20.0), 1), 1e-12);
  EXPECT_EQ(wall_count(g, {5, 3}, {1, 1}), 1);
  // Every open cell is finite and at most the value at T.
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      if (g.open({x, y})) {
        EXPECT_TRUE(std::isfinite(f(y, x)));
        EXPECT_LE(f(y, x), f(3, 5));
      }
    }
  }
}

}  // namespace
}  // namespace antsar
