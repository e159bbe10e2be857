// participant_options (launcher/nodes/process.h): what each role's
// participant is configured with, and the heartbeat and SPDP timing
// under loss, in the XML the process hands to Cyclone.
#include <gtest/gtest.h>

#include <string>

#include "launcher/dds/config.h"
#include "launcher/dds/copies.h"
#include "launcher/nodes/process.h"

namespace antsar::emu {
namespace {

std::string xml_of(const ProcessOptions& o, Role role) { return dds::config_xml(participant_options(o, role)); }

TEST(ParticipantOptions, TheHubsHaveTheirIndexesAndTheAgentsNone) {
  ProcessOptions o;
  EXPECT_EQ(participant_options(o, Role::World).hub_index, 0);
  EXPECT_EQ(participant_options(o, Role::Relay).hub_index, 1);
  EXPECT_EQ(participant_options(o, Role::Agent).hub_index, -1);
  EXPECT_EQ(participant_options(o, Role::Agent).hubs, 2);
}

// Under loss: the agent processes heartbeat 1 ms after a write (the loss
// config), the hubs at 5 ms within Cyclone's floors (their discovery
// writers have every process as a reader), and everyone announces itself
// every second.
TEST(ParticipantOptions, UnderLossTheHubsHeartbeatSlowerAndEveryoneAnnouncesEverySecond) {
  ProcessOptions o;
  o.dds_loss = 300;
  const std::string agent = xml_of(o, Role::Agent), world = xml_of(o, Role::World), relay = xml_of(o, Role::Relay);
  EXPECT_NE(agent.find(R"(<HeartbeatInterval min="1 ms" minsched="1 ms" max="100 ms">1 ms</HeartbeatInterval>)"),
            std::string::npos)
      << agent;
  for (const std::string& hub : {world, relay}) {
    EXPECT_NE(hub.find("<HeartbeatInterval>5 ms</HeartbeatInterval>"), std::string::npos) << hub;
    EXPECT_EQ(hub.find("minsched"), std::string::npos) << "Cyclone's floors";
  }
  for (const std::string& x : {agent, world, relay})
    EXPECT_NE(x.find("<SPDPInterval>1000 ms</SPDPInterval>"), std::string::npos) << x;
}

TEST(ParticipantOptions, WithoutLossOrWhenGivenTheTimingIsLeftAlone) {
  ProcessOptions lossless;
  for (Role r : {Role::Agent, Role::World, Role::Relay}) {
    const dds::ConfigOptions c = participant_options(lossless, r);
    EXPECT_TRUE(c.heartbeat_interval.empty());
    EXPECT_TRUE(c.spdp_interval.empty());
  }
  ProcessOptions given;
  given.dds_loss = 300;
  given.heartbeat_ms = 20;
  given.spdp_ms = 250;  // a relay restart to come
  for (Role r : {Role::Agent, Role::World, Role::Relay}) {
    const dds::ConfigOptions c = participant_options(given, r);
    EXPECT_EQ(c.heartbeat_interval, "20 ms");
    EXPECT_EQ(c.spdp_interval, "250 ms");
  }
}

// The copies of each lockstep sample: none without loss; under loss the
// fewest, at least two, that all lose a sample at most 1% of the time.
TEST(ProcessOptionsCopies, AsManyAsMakeAWholeLossRare) {
  EXPECT_EQ(ProcessOptions::auto_copies(0), 1);
  EXPECT_EQ(ProcessOptions::auto_copies(1), 2);
  EXPECT_EQ(ProcessOptions::auto_copies(100), 2);   // 0.1^2 = 1%
  EXPECT_EQ(ProcessOptions::auto_copies(101), 3);
  EXPECT_EQ(ProcessOptions::auto_copies(215), 3);   // 0.215^3 < 1%
  EXPECT_EQ(ProcessOptions::auto_copies(216), 4);
  EXPECT_EQ(ProcessOptions::auto_copies(300), 4);
  EXPECT_EQ(ProcessOptions::auto_copies(398), 5);
  EXPECT_EQ(ProcessOptions::auto_copies(399), ProcessOptions::kMaxAutoCopies);
  EXPECT_EQ(ProcessOptions::auto_copies(1000), ProcessOptions::kMaxAutoCopies);
  ProcessOptions o;
  EXPECT_EQ(o.copies(), 1);
  EXPECT_FALSE(o.asks_repair());
  o.dds_loss = 300;
  EXPECT_EQ(o.copies(), 4);
  EXPECT_TRUE(o.asks_repair());
  EXPECT_TRUE(dds::best_effort(o.asked_for(dds::Qos().reliable()))) << "moves and batches: best-effort";
  o.dds_copies = 1;
  EXPECT_EQ(o.copies(), 1) << "asked for";
  EXPECT_FALSE(o.asks_repair());
  EXPECT_FALSE(dds::best_effort(o.asked_for(dds::Qos().reliable())));
  o.dds_copies = 0;
  o.clock = Clock::Free;
  EXPECT_FALSE(o.asks_repair()) << "a free-running world waits for nothing, and asks for nothing";
}

// The world sends no tick while it waits for a restarted agent's process:
// it must give up on it well before the relay gives up on the world.
TEST(ProcessOptionsWaits, ARestartWaitEndsWellWithinTheRelaysPatience) {
  ProcessOptions o;
  EXPECT_EQ(o.silence_after_tick_ms(), 30000);
  EXPECT_EQ(o.restart_wait_ms(), 15000);
  o.timeout_ms = 20000;
  EXPECT_EQ(o.silence_after_tick_ms(), 80000);
  EXPECT_EQ(o.restart_wait_ms(), 40000);
  o.startup_ms = 5000;
  EXPECT_EQ(o.restart_wait_ms(), 5000) << "and within --startup-ms";
}

}  // namespace
}  // namespace antsar::emu
