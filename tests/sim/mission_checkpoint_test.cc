// Mission::checkpoint / restore (launcher/sim/mission.h): a mission that
// takes up from a checkpoint gives the orders the old one would have, in
// every phase (the relay restart of both engines rests on it), and bytes
// that are not a checkpoint of this mission change nothing.
#include <gtest/gtest.h>

#include <cmath>

#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "launcher/sim/engine.h"
#include "launcher/sim/fault_schedule.h"
#include "launcher/sim/mission.h"
#include "launcher/sim/result.h"
#include "tests/sim/engine_test_util.h"
#include "world/link_table.h"

namespace antsar {
namespace {

// A long chain, and a repair when a route agent dies.
Scenario umaze() { return engine_test::umaze_scenario("checkpoint_umaze.txt"); }

// The result without its fault list (which names the restarts).
nlohmann::json without_faults(const RunResult& r) {
  nlohmann::json j = nlohmann::json::parse(result_json(r));
  j.erase("faults");
  j["scenario"].erase("faults");
  return j;
}

std::string restarts_at(int64_t from, int64_t to, int64_t every) {
  std::string s;
  for (int64_t t = from; t <= to; t += every) s += "restart relay at " + std::to_string(t) + "; ";
  return s;
}

TEST(MissionCheckpoint, ARelayRestartedEveryTickChangesNothingInAnyPhase) {
  Scenario s = umaze();
  const RunResult base = run_scenario(s);
  ASSERT_TRUE(base.ok) << base.reason;
  ASSERT_GE(base.phase2.ticks, 3);
  const int64_t end = base.ticks;
  s.faults = parse_faults(restarts_at(1, end, 1));
  const RunResult r = run_scenario(s);
  EXPECT_EQ(without_faults(r), without_faults(base));
  ASSERT_EQ(r.faults.size(), static_cast<size_t>(end));
  EXPECT_EQ(r.faults.front().relay_restarted, 1);
  EXPECT_EQ(r.faults.back().relay_restarted, 1);
  EXPECT_NE(result_json(r).find("\"relay_restarted\": 1"), std::string::npos);
}

TEST(MissionCheckpoint, ARestartAtDiscoveryAtClosureAndDuringARepairChangesNothing) {
  Scenario s = umaze();
  const RunResult base = run_scenario(s);
  ASSERT_TRUE(base.ok) << base.reason;
  // A route agent killed the tick after closure: a repair follows.
  const int64_t closed = base.phase1.ticks + base.phase2.ticks;
  const std::string kill = "kill " + std::to_string(base.phase2.route.back()) + " at " + std::to_string(closed + 1);
  s.faults = parse_faults(kill);
  const RunResult repaired = run_scenario(s);
  ASSERT_EQ(repaired.repairs.size(), 1u);
  ASSERT_GT(repaired.repairs[0].repaired, repaired.repairs[0].broke + 1);
  s.faults = parse_faults(kill + "; restart relay at discovery; restart relay at closure; " +
                          restarts_at(repaired.repairs[0].broke - 1, repaired.repairs[0].repaired + 1, 1));
  const RunResult r = run_scenario(s);
  nlohmann::json a = without_faults(r), b = without_faults(repaired);
  EXPECT_EQ(a, b);
  EXPECT_EQ(r.faults[1].tick, base.phase1.ticks);  // at discovery
  EXPECT_EQ(r.faults[2].tick, closed);             // at closure
}

class Fixture : public testing::Test {
 protected:
  Fixture() : grid_(scenario_grid(s_)), links_(grid_, s_.radio) {}
  Mission mission() const { return Mission(links_, grid_.base(), grid_.target(), s_.agents); }
  Scenario s_ = umaze();
  Grid grid_;
  LinkTable links_;
};

using MissionCheckpointBytes = Fixture;

TEST_F(MissionCheckpointBytes, RoundTripsToTheSameBytes) {
  Mission m = mission();
  const std::vector<uint8_t> bytes = m.checkpoint();
  Mission other = mission();
  ASSERT_TRUE(other.restore(bytes));
  EXPECT_EQ(other.checkpoint(), bytes);
}

TEST_F(MissionCheckpointBytes, MalformedOrForeignBytesAreRefusedAndChangeNothing) {
  Mission m = mission();
  const std::vector<uint8_t> before = m.checkpoint();
  // Truncated, garbage, empty.
  EXPECT_FALSE(m.restore(std::span(before).first(before.size() / 2)));
  EXPECT_FALSE(m.restore({}));
  std::mt19937 rng(7);
  for (int k = 0; k < 200; ++k) {
    std::vector<uint8_t> junk(before);
    junk[rng() % junk.size()] = static_cast<uint8_t>(rng());
    (void)m.restore(junk);  // may parse: then it must still be a mission of this team
    Mission fresh = mission();
    ASSERT_TRUE(fresh.restore(m.checkpoint())) << "a restore left a state that is not a checkpoint";
  }
  m = mission();
  // A checkpoint of another team size, a state out of range, a repair with no record.
  auto edited = [&](auto edit) {
    nlohmann::json j = nlohmann::json::from_cbor(before);
    edit(j);
    return nlohmann::json::to_cbor(j);
  };
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["agents"] = 25; })));
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["states"] = nlohmann::json::binary(std::vector<uint8_t>(24, 9)); })));
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["phase"] = 4; })));
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["chain"]["order"] = {3, 99}; })));
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["chain"]["point"][0] = {100000, 1, 3}; })));
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["dead"] = "no"; })));
  // A float where an integer is read (casting NaN to int is undefined:
  // found by fuzz_checkpoint, whose corpus keeps that input).
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["chain"]["last"] = std::nan(""); })));
  EXPECT_FALSE(m.restore(edited([](nlohmann::json& j) { j["agents"] = 24.0; })));
  EXPECT_EQ(m.checkpoint(), before);
}

}  // namespace
}  // namespace antsar
