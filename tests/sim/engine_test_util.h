// Checks shared by the engine tests.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include "launcher/sim/engine.h"
#include "tests/test_mazes.h"
#include "world/link_table.h"

namespace antsar::engine_test {

// `text` written to the test folder as `name`, beside and renamed into
// place: ctest runs each test in a process of its own, two at a time, and
// a test of the same suite must never read the file while another
// truncates and rewrites it.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  const std::string part = path + "." + std::to_string(getpid()) + ".part";
  FILE* f = std::fopen(part.c_str(), "wb");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  std::rename(part.c_str(), path.c_str());
  return path;
}

// The U maze (tests/test_mazes.h) written to the test folder as `name`.
inline std::string umaze_file(const std::string& name) { return write_temp(name, test::kUMaze); }

// The U maze with impenetrable walls and 24 agents, seed 1: the chain runs
// the U in 9 or more hops and about 15 agents are released behind it.
inline Scenario umaze_scenario(const std::string& name) {
  Scenario s;
  s.maze_file = umaze_file(name);
  s.agents = 24;
  s.seed = 1;
  return s;
}

// The route must be real: the first agent stands on T, consecutive route
// cells link, and the last one links to S; the cost is the sum of links.
inline void expect_valid_route(const Scenario& s, const RunResult& r) {
  ASSERT_TRUE(r.phase2.closed);
  ASSERT_EQ(r.phase2.route.size(), r.phase2.route_cells.size());
  ASSERT_FALSE(r.phase2.route.empty());
  const Grid g = scenario_grid(s);
  LinkTable links(g, s.radio);
  EXPECT_EQ(r.phase2.route_cells.front(), g.target());
  double cost = 0;
  for (size_t k = 0; k < r.phase2.route_cells.size(); ++k) {
    const Cell a = r.phase2.route_cells[k];
    const Cell b = k + 1 < r.phase2.route_cells.size() ? r.phase2.route_cells[k + 1] : g.base();
    const double c = links.cost(g.index(a), g.index(b));
    ASSERT_GE(c, 0.0) << "route hop " << k << " does not link";
    cost += c;
  }
  EXPECT_NEAR(cost, r.phase2.cost, 1e-9);
  EXPECT_EQ(r.phase2.hops, static_cast<int>(r.phase2.route.size()));
}

}  // namespace antsar::engine_test
