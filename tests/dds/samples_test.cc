// The checks the emulation's processes make on every sample they take
// (launcher/dds/protocol.h): a well-formed sample passes, and each
// way of being malformed is refused on its own. tests/fuzz/fuzz_samples.cc
// drives the same checks with generated samples.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "launcher/dds/protocol.h"

namespace antsar::emu {
namespace {

constexpr int kAgents = 10, kW = 8, kH = 6;
constexpr uint32_t kCells = kW * kH;

// One pheromone message and the delivery whose two arrays hold its entries
// (after `before` other entries).
struct OneMessage {
  WireEntries e;
  antsar_Delivery d{};
  antsar_Pheromone m{};
  OneMessage(const std::vector<PheromoneEntry>& entries, int sender, int receiver, uint8_t kind,
             const std::vector<PheromoneEntry>& before = {})
      : e(before) {
    e.append(entries);
    e.lend(d);
    m.sender = static_cast<uint16_t>(sender);
    m.tick = 7;
    m.receiver = static_cast<uint16_t>(receiver);
    m.kind = kind;
    set_range(m, before.size(), entries.size());
  }
  bool valid(int64_t tick = 7) const { return valid_pheromone(d, m, tick, kAgents, kCells); }
};

TEST(PheromoneSample, DepositsAndCatchUpsOfTheTeamOnTheGridPass) {
  EXPECT_TRUE(OneMessage({{5, 2.0f}}, 3, dds::kBroadcast, dds::kPheromoneDeposit).valid());
  EXPECT_TRUE(OneMessage({{0, 1.0f}, {kCells - 1, 3.0f}}, 3, 9, dds::kPheromoneCatchUp).valid());
  // A message's entries are its range of the delivery's arrays.
  const OneMessage later({{4, 1.5f}, {6, 2.5f}}, 3, 9, dds::kPheromoneCatchUp, {{1, 9.0f}, {2, 9.0f}, {3, 9.0f}});
  ASSERT_TRUE(later.valid());
  EXPECT_EQ(entries_of(later.d, later.m), (std::vector<PheromoneEntry>{{4, 1.5f}, {6, 2.5f}}));
}

TEST(PheromoneSample, EachMalformedFieldIsRefused) {
  const auto base = [] { return OneMessage({{5, 2.0f}}, 3, 4, dds::kPheromoneCatchUp); };
  ASSERT_TRUE(base().valid());
  EXPECT_FALSE(base().valid(8)) << "another tick";
  auto x = base();
  x.m.sender = kAgents;
  EXPECT_FALSE(x.valid()) << "sender outside the team";
  x = base();
  x.m.receiver = kAgents;
  EXPECT_FALSE(x.valid()) << "catch-up to no agent";
  x = base();
  x.m.kind = 2;
  EXPECT_FALSE(x.valid()) << "unknown kind";
  x = base();
  x.d.values._length = 0;
  EXPECT_FALSE(x.valid()) << "a cell without its value";
  x = base();
  x.m.kind = dds::kPheromoneDeposit;
  EXPECT_FALSE(x.valid()) << "a deposit to one agent";
  EXPECT_FALSE(OneMessage({{1, 1.0f}, {2, 1.0f}}, 3, dds::kBroadcast, dds::kPheromoneDeposit).valid())
      << "a deposit of two cells";
  for (const PheromoneEntry bad : {PheromoneEntry{kCells, 1.0f}, PheromoneEntry{1, -1.0f},
                                   PheromoneEntry{1, std::numeric_limits<float>::infinity()},
                                   PheromoneEntry{1, std::nanf("")}})
    EXPECT_FALSE(OneMessage({{0, 1.0f}, bad}, 3, 4, dds::kPheromoneCatchUp).valid())
        << "entry cell " << bad.cell << " value " << bad.value;
}

TEST(PheromoneSample, ARangeOffTheDeliverysArraysIsRefused) {
  const std::vector<PheromoneEntry> two{{1, 1.0f}, {2, 1.0f}};
  auto x = OneMessage(two, 3, 4, dds::kPheromoneCatchUp);
  ASSERT_TRUE(x.valid());
  set_range(x.m, 1, 2);
  EXPECT_FALSE(x.valid()) << "one past the end";
  set_range(x.m, 3, 0);
  EXPECT_FALSE(x.valid()) << "an empty range past the end";
  set_range(x.m, 0xFFFFFFFFu, 2);
  EXPECT_FALSE(x.valid()) << "a start that wraps around";
  set_range(x.m, 1, 0xFFFFFFFFu);
  EXPECT_FALSE(x.valid()) << "a count that wraps around";
  set_range(x.m, 2, 0);
  EXPECT_TRUE(x.valid()) << "an empty catch-up at the end";
}

TEST(PheromoneSample, AWholeArrayCheckStandsForEachMessagesEntryCheck) {
  const std::vector<PheromoneEntry> fine{{0, 1.0f}, {kCells - 1, 0.0f}, {7, 3.5f}};
  const OneMessage good(fine, 3, 4, dds::kPheromoneCatchUp);
  ASSERT_TRUE(valid_entries(good.d, kCells));
  EXPECT_EQ(valid_pheromone_shape(good.d, good.m, 7, kAgents, kCells), valid_pheromone(good.d, good.m, 7, kAgents, kCells));
  for (const PheromoneEntry bad : {PheromoneEntry{kCells, 1.0f}, PheromoneEntry{1, -1.0f},
                                   PheromoneEntry{1, std::numeric_limits<float>::infinity()},
                                   PheromoneEntry{1, std::nanf("")}}) {
    // The bad entry outside the message's range: the arrays fail the whole
    // check, the message itself passes its own.
    const OneMessage x(fine, 3, 4, dds::kPheromoneCatchUp, {bad});
    EXPECT_FALSE(valid_entries(x.d, kCells)) << "entry cell " << bad.cell << " value " << bad.value;
    EXPECT_TRUE(valid_pheromone(x.d, x.m, 7, kAgents, kCells));
  }
  auto uneven = good;
  uneven.d.values._length = 2;
  EXPECT_FALSE(valid_entries(uneven.d, kCells)) << "arrays of two lengths";
  EXPECT_FALSE(valid_pheromone_shape(uneven.d, uneven.m, 7, kAgents, kCells));
}

struct OrdersFields {
  std::vector<uint16_t> stop{1}, hold{2}, release{3}, resume{}, route{1, 2, 3}, repaired_route{1, 4, 3};
  std::vector<uint8_t> states = std::vector<uint8_t>(kAgents, 0);
  std::vector<antsar_RouteRepair> repairs = std::vector<antsar_RouteRepair>(1);
  antsar_Orders m{};
  OrdersFields() {
    m.run = 42;
    m.tick = 5;
    m.phase = static_cast<uint8_t>(Phase::Relay);
    m.target_agent = 2;
    m.has_point = true;
    m.point_x = kW - 1;
    m.point_y = kH - 1;
    m.end = static_cast<uint8_t>(MissionEnd::Ok);
    repairs[0].agent = 2;
    repairs[0].broke = 4;
    repairs[0].repaired = -1;
    wire();
  }
  void wire() {
    dds::borrow(m.stop, stop);
    dds::borrow(m.hold, hold);
    dds::borrow(m.release, release);
    dds::borrow(m.resume, resume);
    dds::borrow(m.route, route);
    dds::borrow(m.states, states);
    dds::borrow(repairs[0].route, repaired_route);
    dds::borrow(m.repairs, repairs);
  }
  bool valid() { wire(); return valid_orders(m, 42, kAgents, kW, kH); }
};

// The world carries the relay's orders on inside its deliveries
// (OrdersSample of the OrdersMsg it read): the agents must read back what
// the relay wrote, field for field.
TEST(OrdersSample, GivesBackEveryFieldAndTheMissionStateOnlyWhenAsked) {
  OrdersMsg o;
  o.tick = 77;
  o.phase = Phase::Repair;
  o.orders.stop = {1, 2};
  o.orders.hold = {3};
  o.orders.release = {4, 5, 6};
  o.orders.resume = {7};
  o.orders.discovered = true;
  o.orders.closed = true;
  o.orders.relay_point = Cell{3, 4};
  o.states = {AgentState::Searching, AgentState::Stopped, AgentState::Home, AgentState::Returning, AgentState::Searching,
              AgentState::Searching, AgentState::Stopped, AgentState::Searching, AgentState::Home, AgentState::Searching};
  o.target_agent = 2;
  o.discovery_tick = 40;
  o.closed_tick = 60;
  o.stopped = 3;
  o.route = {2, 1, 9};
  o.route_cost = 12.625;
  o.end = MissionEnd::MaxTicksRouteBroken;
  o.reports_rejected = 11;
  o.reports_missing = 13;
  o.repairs = {{1, 70, -1, {}}, {9, 71, 75, {2, 8, 9}}};
  o.mission_state = {1, 2, 3, 4};
  const OrdersSample with(o, 42);
  ASSERT_TRUE(valid_orders(with.sample(), 42, kAgents, kW, kH));
  const OrdersMsg b = orders_from_idl(with.sample());
  EXPECT_EQ(b.tick, o.tick);
  EXPECT_EQ(b.phase, o.phase);
  EXPECT_EQ(b.orders.stop, o.orders.stop);
  EXPECT_EQ(b.orders.hold, o.orders.hold);
  EXPECT_EQ(b.orders.release, o.orders.release);
  EXPECT_EQ(b.orders.resume, o.orders.resume);
  EXPECT_TRUE(b.orders.discovered);
  EXPECT_TRUE(b.orders.closed);
  EXPECT_EQ(b.orders.relay_point, o.orders.relay_point);
  EXPECT_EQ(b.states, o.states);
  EXPECT_EQ(b.target_agent, o.target_agent);
  EXPECT_EQ(b.discovery_tick, o.discovery_tick);
  EXPECT_EQ(b.closed_tick, o.closed_tick);
  EXPECT_EQ(b.stopped, o.stopped);
  EXPECT_EQ(b.route, o.route);
  EXPECT_EQ(b.route_cost, o.route_cost);
  EXPECT_EQ(b.end, o.end);
  EXPECT_EQ(b.reports_rejected, o.reports_rejected);
  EXPECT_EQ(b.reports_missing, o.reports_missing);
  ASSERT_EQ(b.repairs.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(b.repairs[k].agent, o.repairs[k].agent);
    EXPECT_EQ(b.repairs[k].broke, o.repairs[k].broke);
    EXPECT_EQ(b.repairs[k].repaired, o.repairs[k].repaired);
    EXPECT_EQ(b.repairs[k].route, o.repairs[k].route);
  }
  EXPECT_EQ(b.mission_state, o.mission_state);
  EXPECT_TRUE(orders_from_idl(OrdersSample(o, 42, false).sample()).mission_state.empty());
  o.orders.relay_point.reset();
  EXPECT_FALSE(orders_from_idl(OrdersSample(o, 42).sample()).orders.relay_point);
}

TEST(OrdersSample, OrdersOfTheRunForTheTeamPass) {
  OrdersFields o;
  EXPECT_TRUE(o.valid());
  o.m.has_point = false;
  o.m.point_x = -5;  // no point: its cell is not looked at
  EXPECT_TRUE(o.valid());
}

TEST(OrdersSample, EachMalformedFieldIsRefused) {
  { OrdersFields o; o.m.run = 41; EXPECT_FALSE(o.valid()) << "another run"; }
  { OrdersFields o; o.states.pop_back(); EXPECT_FALSE(o.valid()) << "a state missing"; }
  { OrdersFields o; o.states[4] = 5; EXPECT_FALSE(o.valid()) << "no such state"; }
  { OrdersFields o; o.m.phase = 4; EXPECT_TRUE(o.valid()) << "repair"; }
  { OrdersFields o; o.m.phase = 5; EXPECT_FALSE(o.valid()) << "no such phase"; }
  { OrdersFields o; o.m.end = static_cast<uint8_t>(MissionEnd::MaxTicksBeforeReturn); EXPECT_TRUE(o.valid()) << "last end"; }
  { OrdersFields o; o.m.end = static_cast<uint8_t>(MissionEnd::MaxTicksBeforeReturn) + 1; EXPECT_FALSE(o.valid()) << "no such end"; }
  { OrdersFields o; o.repairs[0].agent = kAgents; EXPECT_FALSE(o.valid()) << "a repair of no agent"; }
  { OrdersFields o; o.repairs[0].broke = -1; EXPECT_FALSE(o.valid()) << "a repair that never broke"; }
  { OrdersFields o; o.repairs[0].repaired = -2; EXPECT_FALSE(o.valid()) << "a repair tick that cannot be"; }
  { OrdersFields o; o.repaired_route.push_back(kAgents); EXPECT_FALSE(o.valid()) << "a repaired route outside the team"; }
  { OrdersFields o; o.stop.push_back(kAgents); EXPECT_FALSE(o.valid()) << "stop outside the team"; }
  { OrdersFields o; o.hold.push_back(kAgents); EXPECT_FALSE(o.valid()) << "hold outside the team"; }
  { OrdersFields o; o.release.push_back(kAgents); EXPECT_FALSE(o.valid()) << "release outside the team"; }
  { OrdersFields o; o.resume.push_back(kAgents); EXPECT_FALSE(o.valid()) << "resume outside the team"; }
  { OrdersFields o; o.route.push_back(kAgents); EXPECT_FALSE(o.valid()) << "route outside the team"; }
  { OrdersFields o; o.m.target_agent = kAgents; EXPECT_FALSE(o.valid()) << "target agent outside the team"; }
  { OrdersFields o; o.m.target_agent = -2; EXPECT_FALSE(o.valid()) << "target agent below -1"; }
  { OrdersFields o; o.m.point_x = kW; EXPECT_FALSE(o.valid()) << "relay point east of the grid"; }
  { OrdersFields o; o.m.point_y = -1; EXPECT_FALSE(o.valid()) << "relay point north of the grid"; }
}

TEST(RejoinSample, OnlyARejoinOfTheProcessesAgentsOnTheGridPasses) {
  antsar_Rejoin r{};
  r.id = 4;
  r.run = 42;
  r.tick = 30;
  r.x = kW - 1;
  r.y = kH - 1;
  r.energy = 12.5;
  const auto ok = [](const antsar_Rejoin& x) { return valid_rejoin(x, 42, 3, 2, kW, kH); };  // agents 3 and 4
  EXPECT_TRUE(ok(r));
  { antsar_Rejoin x = r; x.run = 41; EXPECT_FALSE(ok(x)) << "another run"; }
  { antsar_Rejoin x = r; x.id = 5; EXPECT_FALSE(ok(x)) << "another process's agent"; }
  { antsar_Rejoin x = r; x.id = 2; EXPECT_FALSE(ok(x)) << "another process's agent"; }
  { antsar_Rejoin x = r; x.tick = 0; EXPECT_FALSE(ok(x)) << "before the first tick"; }
  { antsar_Rejoin x = r; x.x = kW; EXPECT_FALSE(ok(x)) << "east of the grid"; }
  { antsar_Rejoin x = r; x.y = -1; EXPECT_FALSE(ok(x)) << "north of the grid"; }
  { antsar_Rejoin x = r; x.energy = -1; EXPECT_FALSE(ok(x)) << "negative energy"; }
  { antsar_Rejoin x = r; x.energy = std::nan(""); EXPECT_FALSE(ok(x)) << "no energy"; }
  { antsar_Rejoin x = r; x.has_point = true; EXPECT_TRUE(ok(x)) << "a relay point at (0, 0)"; }
  { antsar_Rejoin x = r; x.has_point = true; x.point_x = kW; EXPECT_FALSE(ok(x)) << "a relay point off the grid"; }
  { antsar_Rejoin x = r; x.point_x = kW; EXPECT_TRUE(ok(x)) << "no point: its cell is not looked at"; }
}

TEST(WorldTickSample, OnlyAWholeTickOfTheProcessesAgentsOnTheGridPasses) {
  std::vector<uint16_t> nb{0, 9}, none{};
  std::vector<antsar_AgentTick> a(2);
  for (int k = 0; k < 2; ++k) {
    a[k] = antsar_AgentTick{};
    a[k].id = static_cast<uint16_t>(4 + k);
    a[k].x = static_cast<int16_t>(kW - 1);
    a[k].y = static_cast<int16_t>(k);
    a[k].done = 4;
    a[k].open_mask = 15;
    dds::borrow(a[k].neighbours, nb);
    dds::borrow(a[k].newcomers, none);
  }
  antsar_WorldTick t{};
  dds::borrow(t.agents, a);
  EXPECT_TRUE(valid_world_tick(t, 4, 2, kAgents, kW, kH));
  EXPECT_FALSE(valid_world_tick(t, 4, 3, kAgents, kW, kH)) << "an agent missing";
  EXPECT_FALSE(valid_world_tick(t, 3, 2, kAgents, kW, kH)) << "ids not the process's";
  a[1].x = kW;
  EXPECT_FALSE(valid_world_tick(t, 4, 2, kAgents, kW, kH)) << "off the grid";
  a[1].x = 0;
  a[1].done = 5;
  EXPECT_FALSE(valid_world_tick(t, 4, 2, kAgents, kW, kH)) << "no such move";
  a[1].done = 0;
  std::vector<uint16_t> stranger{kAgents};
  dds::borrow(a[1].newcomers, stranger);
  EXPECT_FALSE(valid_world_tick(t, 4, 2, kAgents, kW, kH)) << "a newcomer outside the team";
}

TEST(HomeReportsSample, ReportsOfTheSendersBlockAreTakenOthersRefusedWhole) {
  ReportTable table(kAgents, 5);
  std::vector<antsar_HomeReport> r(2);
  r[0] = antsar_HomeReport{};
  r[0].id = 5;
  r[0].home_distance = 12;
  r[1] = antsar_HomeReport{};
  r[1].id = 6;
  r[1].home_distance = -1;
  r[1].has_point = true;
  r[1].point_x = 3;
  r[1].point_y = 2;
  r[1].point_distance = 4;
  antsar_HomeReports m{};
  m.run = 42;
  m.tick = 3;
  m.first = 5;
  dds::borrow(m.agents, r);
  ASSERT_TRUE(table.take(m, 42, 3, kW, kH));
  EXPECT_EQ(table.home_distance(5), 12);
  EXPECT_EQ(table.home_distance(6), kUnreachable);
  ASSERT_TRUE(table.relay_point(6).has_value());
  EXPECT_EQ(table.relay_point(6)->cell, (Cell{3, 2}));
  r[0].home_distance = 99;
  r[1].id = 4;  // not in the block 5..9: the whole sample is refused
  EXPECT_FALSE(table.take(m, 42, 4, kW, kH));
  EXPECT_EQ(table.home_distance(5), 12) << "half applied";
  r[1].id = 6;
  r[1].point_x = kW;
  EXPECT_FALSE(table.take(m, 42, 4, kW, kH)) << "a relay point off the grid";
  EXPECT_FALSE(table.take(m, 41, 4, kW, kH)) << "another run";
}

}  // namespace
}  // namespace antsar::emu
