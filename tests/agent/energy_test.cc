#include "agent/energy.h"

#include <gtest/gtest.h>

namespace antsar {
namespace {

TEST(Energy, StartsAtRestHeadingEast) {
  const Motion m;
  EXPECT_TRUE(m.at_rest);
  EXPECT_EQ(m.heading, Dir::East);
}

TEST(Energy, SpecTable) {
  const EnergyParams e;
  Motion m;
  EXPECT_DOUBLE_EQ(m.apply(Dir::Stay, e), 0.5);   // hover, still at rest
  EXPECT_TRUE(m.at_rest);
  EXPECT_EQ(m.heading, Dir::East);
  EXPECT_DOUBLE_EQ(m.apply(Dir::East, e), 1.0);   // first step from rest
  EXPECT_FALSE(m.at_rest);
  EXPECT_DOUBLE_EQ(m.apply(Dir::East, e), 1.0);   // forward
  EXPECT_DOUBLE_EQ(m.apply(Dir::North, e), 1.5);  // 90-degree turn
  EXPECT_EQ(m.heading, Dir::North);
  EXPECT_DOUBLE_EQ(m.apply(Dir::North, e), 1.0);  // forward in the new heading
  EXPECT_DOUBLE_EQ(m.apply(Dir::South, e), 2.0);  // backwards
  EXPECT_EQ(m.heading, Dir::South);
  EXPECT_DOUBLE_EQ(m.apply(Dir::West, e), 1.5);   // turn
  EXPECT_DOUBLE_EQ(m.apply(Dir::East, e), 2.0);   // backwards
  EXPECT_DOUBLE_EQ(m.apply(Dir::South, e), 1.5);  // turn the other way
}

TEST(Energy, FirstStepFromRestCostsStartWhateverTheDirection) {
  const EnergyParams e;
  for (Dir d : kSteps) {
    Motion m;
    // West is backwards relative to the initial east heading, North/South
    // turns: from rest all cost 1.
    EXPECT_DOUBLE_EQ(m.apply(d, e), 1.0) << dir_name(d);
    EXPECT_EQ(m.heading, d);
    EXPECT_FALSE(m.at_rest);
  }
  Motion m;
  m.apply(Dir::Stay, e);
  m.apply(Dir::Stay, e);
  EXPECT_DOUBLE_EQ(m.apply(Dir::West, e), 1.0);  // hovering is not a step
}

TEST(Energy, StayingKeepsHeading) {
  const EnergyParams e;
  Motion m;
  m.apply(Dir::North, e);
  EXPECT_DOUBLE_EQ(m.apply(Dir::Stay, e), 0.5);
  EXPECT_EQ(m.heading, Dir::North);
  EXPECT_FALSE(m.at_rest);
  EXPECT_DOUBLE_EQ(m.apply(Dir::North, e), 1.0);  // still forward after the hover
  m.apply(Dir::Stay, e);
  EXPECT_DOUBLE_EQ(m.apply(Dir::South, e), 2.0);  // still backwards after the hover
  m.apply(Dir::Stay, e);
  EXPECT_DOUBLE_EQ(m.apply(Dir::East, e), 1.5);
}

TEST(Energy, UsesTheGivenParameters) {
  EnergyParams e;
  e.hover = 0.25;
  e.forward = 3.0;
  e.turn = 5.0;
  e.backward = 7.0;
  e.start = 11.0;
  Motion m;
  EXPECT_DOUBLE_EQ(m.apply(Dir::Stay, e), 0.25);
  EXPECT_DOUBLE_EQ(m.apply(Dir::South, e), 11.0);
  EXPECT_DOUBLE_EQ(m.apply(Dir::South, e), 3.0);
  EXPECT_DOUBLE_EQ(m.apply(Dir::East, e), 5.0);
  EXPECT_DOUBLE_EQ(m.apply(Dir::West, e), 7.0);
}

}  // namespace
}  // namespace antsar
