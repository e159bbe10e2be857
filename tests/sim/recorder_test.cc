// The one recorder of a run's result (launcher/sim/recorder.h): snapshots
// taken the tick they happen, the result assembled from them, the mission's
// last word and the agents' accounts, with reference values.
#include "launcher/sim/recorder.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "tests/test_mazes.h"
#include "world/maze_io.h"

namespace antsar {
namespace {

// On the 7 x 5 maze of tests/test_mazes.h (12 open cells).
struct Fixture {
  Fixture() : grid(parse_maze(test::kSmallMaze, "rec")), beacon(Eigen::ArrayXXd::Zero(grid.height(), grid.width())),
              world(grid, beacon, 3), recorder(s, grid) {
    s.agents = 3;
  }
  Scenario s;
  Grid grid;
  Eigen::ArrayXXd beacon;
  WorldState world;
  Recorder recorder;
};

AgentAccount account(AgentState st, double energy, double disc, double close, double ret = 0, int stranded = 0,
                     int by_close = 0) {
  AgentAccount a;
  a.state = st;
  a.energy = energy;
  a.energy_at_discovery = disc;
  a.energy_at_close = close;
  a.return_energy = ret;
  a.stranded = stranded;
  a.stranded_by_close = by_close;
  return a;
}

TEST(Recorder, SnapshotsAreThoseOfTheirTickNotOfTheEnd) {
  Fixture f;
  f.world.apply(0, Dir::East);   // (2,1)
  f.world.apply(1, Dir::South);  // (1,2)
  f.recorder.discovered(4, 1, f.world);
  f.world.apply(0, Dir::South);  // (2,2)
  f.recorder.closed(9, std::vector<int>{0, 1}, 7.5, 1, f.world);
  f.world.apply(0, Dir::East);   // (3,2): after the close, not on the record
  f.world.apply(2, Dir::East);
  const std::vector<AgentAccount> accounts(3, account(AgentState::Holding, 10, 2, 6));
  const std::vector<AgentState> states(3, AgentState::Holding);
  const RunResult r = f.recorder.finish(20, "", {MissionEnd::Ok, 2, {}}, accounts, {}, f.world, states);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.phase1.ticks, 4);
  EXPECT_EQ(r.phase1.team_steps, 2);
  EXPECT_DOUBLE_EQ(r.phase1.coverage, 3.0 / 12);  // S and the two cells stood on
  EXPECT_EQ(r.phase1.target_agent, 1);
  EXPECT_TRUE(r.phase2.closed);
  EXPECT_EQ(r.phase2.ticks, 5);
  EXPECT_EQ(r.phase2.route, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.phase2.route_cells, (std::vector<Cell>{{2, 2}, {1, 2}}));
  EXPECT_EQ(r.phase2.hops, 2);
  EXPECT_DOUBLE_EQ(r.phase2.cost, 7.5);
  EXPECT_EQ(r.phase2.stopped, 2);
  EXPECT_EQ(r.ret.ticks, 11);
  EXPECT_EQ(r.ticks, 20);
  EXPECT_EQ(r.final_positions[0], (Cell{3, 2}));
}

TEST(Recorder, EnergiesAndReleasesComeFromTheAgentsAccounts) {
  Fixture f;
  f.recorder.discovered(3, 0, f.world);
  f.recorder.closed(8, std::vector<int>{0}, 1.0, 2, f.world);
  const std::vector<AgentAccount> accounts = {
      account(AgentState::Holding, 12.5, 3, 7),               // the route relay, hovering since the close
      account(AgentState::Home, 11, 2.5, 6, 4),               // flew home, 4 of it on the way
      account(AgentState::Holding, 9, 2, 8, 0, 1, 1),         // released, knew no way home
  };
  const std::vector<AgentState> states = {AgentState::Holding, AgentState::Home, AgentState::Holding};
  const RunResult r = f.recorder.finish(30, "", {MissionEnd::Ok, 0, {}}, accounts, {}, f.world, states);
  EXPECT_DOUBLE_EQ(r.phase1.team_energy, 7.5);
  EXPECT_DOUBLE_EQ(r.phase2.energy, 21 - 7.5);
  EXPECT_DOUBLE_EQ(r.ret.hover_energy, (12.5 - 7) + (9 - 8));
  EXPECT_DOUBLE_EQ(r.ret.energy, 4);
  EXPECT_EQ(r.ret.released, 1);  // 2 released, 1 of them stranded
  EXPECT_EQ(r.ret.stranded, 1);
  EXPECT_DOUBLE_EQ(r.total_energy, 32.5);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.reason, "ok");
}

TEST(Recorder, AStrandingAfterTheCloseCountsOnlyAsStranded) {
  Fixture f;
  f.recorder.discovered(3, 0, f.world);
  f.recorder.closed(8, std::vector<int>{0}, 1.0, 2, f.world);
  const std::vector<AgentAccount> accounts = {account(AgentState::Holding, 1, 0, 0),
                                              account(AgentState::Holding, 1, 0, 0, 0, 1, 0),
                                              account(AgentState::Home, 1, 0, 0)};
  const std::vector<AgentState> states(3, AgentState::Holding);
  const RunResult r = f.recorder.finish(30, "", {MissionEnd::Ok, 0, {}}, accounts, {}, f.world, states);
  EXPECT_EQ(r.ret.released, 2);
  EXPECT_EQ(r.ret.stranded, 1);
}

TEST(Recorder, AFailureOverridesTheMissionsEnd) {
  Fixture f;
  const std::vector<AgentAccount> accounts(3);
  const std::vector<AgentState> states(3, AgentState::Searching);
  const RunResult r =
      f.recorder.finish(50, "every agent is gone", {MissionEnd::Ok, 0, {}}, accounts, {}, f.world, states);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "every agent is gone");
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.phase2.closed);
  EXPECT_EQ(r.phase1.ticks, 0);
  EXPECT_EQ(r.ret.ticks, 0);
  const RunResult timeout =
      f.recorder.finish(50, "", {MissionEnd::MaxTicksBeforeDiscovery, 0, {}}, accounts, {}, f.world, states);
  EXPECT_FALSE(timeout.ok);
  EXPECT_EQ(timeout.reason, mission_end_text(MissionEnd::MaxTicksBeforeDiscovery));
}

TEST(Recorder, MappedCoverageIsTheShareOfOpenCellsSomeMapKnew) {
  Fixture f;
  f.recorder.discovered(3, 0, f.world);
  f.recorder.known_at_discovery(static_cast<uint32_t>(f.grid.index({1, 1})));
  f.recorder.known_at_discovery(static_cast<uint32_t>(f.grid.index({1, 1})));  // twice: once
  f.recorder.known_at_discovery(static_cast<uint32_t>(f.grid.index({2, 2})));
  f.recorder.known_at_discovery(static_cast<uint32_t>(f.grid.index({0, 0})));  // a wall: not an open cell
  f.recorder.known_at_discovery(1000000u);                                     // outside: ignored
  const std::vector<AgentAccount> accounts(3);
  const std::vector<AgentState> states(3, AgentState::Searching);
  const RunResult r = f.recorder.finish(5, "", {MissionEnd::Ok, 0, {}}, accounts, {}, f.world, states);
  EXPECT_DOUBLE_EQ(r.phase1.mapped_coverage, 2.0 / 12);
}

TEST(Recorder, MessagesAreTheTeamsTotals) {
  Fixture f;
  RunResult::Messages m;
  m.sent = 30;
  m.bytes = 600;
  m.dropped = 2;
  const std::vector<AgentAccount> accounts(3);
  const std::vector<AgentState> states(3, AgentState::Searching);
  const RunResult r = f.recorder.finish(5, "", {MissionEnd::Ok, 0, {}}, accounts, m, f.world, states);
  EXPECT_EQ(r.messages.sent, 30);
  EXPECT_EQ(r.messages.bytes, 600);
  EXPECT_EQ(r.messages.dropped, 2);
  EXPECT_DOUBLE_EQ(r.messages.sent_per_agent, 10.0);
}

}  // namespace
}  // namespace antsar
