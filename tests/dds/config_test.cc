// The project configuration: loopback only, accepted by Cyclone, explicit
// (independent of CYCLONEDDS_URI), loss injection.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "launcher/dds/bind.h"
#include "tests/dds/dds_test_util.h"

namespace antsar::dds {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::kDomainBase;

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
  return s;
}

TEST(DdsConfig, TemplatePinsLoopback) {
  const std::string xml = config_xml();
  EXPECT_NE(xml.find(R"(<NetworkInterface name="lo" multicast="true"/>)"), std::string::npos);
  EXPECT_NE(xml.find(R"(<Domain id="any">)"), std::string::npos);
  EXPECT_EQ(xml.find("autodetermine"), std::string::npos);
  EXPECT_EQ(xml.find("eth"), std::string::npos);
  EXPECT_EQ(xml.find("XmitLossiness"), std::string::npos);
  EXPECT_EQ(xml.find("<!--antsar:"), std::string::npos);  // markers replaced
  EXPECT_EQ(std::string(config_template()).find("<Tracing>"), std::string::npos);
}

TEST(DdsConfig, LargeDatagramsOnlyOnLoopbackWithoutLoss) {
  const std::string big = "<MaxMessageSize>64000B</MaxMessageSize><FragmentSize>16000B</FragmentSize>";
  EXPECT_NE(config_xml().find(big), std::string::npos);
  EXPECT_NO_THROW({ Domain d(kDomainBase + 38, config_xml()); });  // Cyclone takes them
  EXPECT_EQ(config_xml(100).find("FragmentSize"), std::string::npos) << "under loss: Cyclone's defaults";
  ConfigOptions o;
  o.interface_name = "veth0";
  EXPECT_EQ(config_xml(o).find("FragmentSize"), std::string::npos) << "off loopback: Cyclone's defaults";
}

TEST(DdsConfig, LossElement) {
  const std::string xml = config_xml(100);
  EXPECT_NE(xml.find("<Internal>"), std::string::npos);
  EXPECT_NE(xml.find("<Test><XmitLossiness>100</XmitLossiness></Test>"), std::string::npos);
  // Under loss: fast repair.
  EXPECT_NE(xml.find(R"(<HeartbeatInterval min="1 ms" minsched="1 ms" max="100 ms">1 ms</HeartbeatInterval>)"),
            std::string::npos);
  EXPECT_NE(xml.find("<NackDelay>0 ms</NackDelay><AutoReschedNackDelay>1 ms</AutoReschedNackDelay>"), std::string::npos);
  EXPECT_NO_THROW({ Domain d(kDomainBase + 36, xml); });  // Cyclone takes the lowered floors
  // Without loss: the template's heartbeat, Cyclone's NACK timing.
  EXPECT_NE(config_xml().find("<HeartbeatInterval>500 ms</HeartbeatInterval>"), std::string::npos);
  EXPECT_EQ(config_xml().find("NackDelay"), std::string::npos);
  ConfigOptions o;
  o.permille_loss = 100;
  o.heartbeat_interval = "20 ms";
  EXPECT_NE(config_xml(o).find("<HeartbeatInterval>20 ms</HeartbeatInterval>"), std::string::npos);
  EXPECT_NO_THROW({ Domain d(kDomainBase + 36, config_xml(o)); });
  EXPECT_THROW(config_xml(-1), std::invalid_argument);
  EXPECT_THROW(config_xml(1001), std::invalid_argument);
  // The template's SPDP interval, lossy or not, unless one is given (a
  // relay restart to come).
  EXPECT_NE(xml.find("<SPDPInterval>5 s</SPDPInterval>"), std::string::npos);
  EXPECT_NE(config_xml().find("<SPDPInterval>5 s</SPDPInterval>"), std::string::npos);
  ConfigOptions fast;
  fast.spdp_interval = "100 ms";
  EXPECT_NE(config_xml(fast).find("<SPDPInterval>100 ms</SPDPInterval>"), std::string::npos);
  EXPECT_NO_THROW({ Domain d(kDomainBase + 36, config_xml(fast)); });
  // Cyclone accepts it.
  EXPECT_NO_THROW({ Domain d(kDomainBase + 30, xml); });
}

// Reliable data between two processes survives 20 % injected loss.
TEST(DdsConfig, ReliableAcrossProcessesWithLoss) {
  const dds_domainid_t domain = kDomainBase + 35;
  const std::string xml = config_xml(200);
  ASSERT_EQ(testing::thread_count(), 1) << "fork needs a single-threaded parent";
  Child child([&](int fd) {
    Participant p(domain, xml);
    Topic<antsar_test_Ping> t(p);
    Writer<antsar_test_Ping> w(p, t);
    if (!w.wait_for_readers(1, 20s)) return 2;
    for (int i = 0; i < 50; ++i) w.write(antsar_test_Ping{i, 1, static_cast<uint8_t>(i)});
    testing::signal_ready(fd);
    if (!w.wait_for_acks(20s)) return 3;
    for (;;) pause();
  });
  Participant p(domain, xml);
  Topic<antsar_test_Ping> t(p);
  Reader<antsar_test_Ping> r(p, t);
  int next = 0;
  testing::take_until<antsar_test_Ping>(r, 20000ms, [&](const antsar_test_Ping& c, const SampleInfo&) {
    EXPECT_EQ(c.tick, next);
    next = c.tick + 1;
    return next == 50;
  });
  EXPECT_EQ(next, 50);
  EXPECT_TRUE(child.wait_ready(1s));
}

// With Cyclone's standard port mapping (7400 + 250 * domain) this domain's
// SPDP port would be 7400 + 250 * 137 = 41650, inside the ephemeral range,
// where another process's socket may hold it. The project config maps
// domains below 32768: holding 41650 must not matter.
TEST(DdsConfig, DomainPortsAvoidEphemeralRange) {
  const dds_domainid_t domain = kDomainBase + 37;
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(static_cast<uint16_t>(7400 + 250 * domain));
  const bool held = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  EXPECT_NO_THROW({
    Participant p(domain);
    Topic<antsar_Move> t(p);
    Writer<antsar_Move> w(p, t);
    Reader<antsar_Move> r(p, t);
    EXPECT_TRUE(w.wait_for_readers(1, 5s));
  });
  close(fd);
  if (!held) GTEST_SKIP() << "port already in use by someone else; still passed";
  EXPECT_NE(config_xml().find("<DomainGain>100</DomainGain>"), std::string::npos);
}

TEST(DdsConfig, InvalidInterfaceIsRejected) {
  const std::string bad =
      replace_all(config_xml(), R"(name="lo")", R"(name="antsar_no_such_if0")");
  ASSERT_NE(bad, config_xml());
  try {
    Domain d(kDomainBase + 31, bad);
    FAIL() << "Cyclone accepted a nonexistent interface";
  } catch (const Error& e) {
    EXPECT_LT(e.code(), 0);
  }
}

TEST(DdsConfig, UnknownElementIsRejected) {
  const std::string bad = replace_all(config_xml(), "<Discovery>", "<Discovery><NoSuchOption>1</NoSuchOption>");
  EXPECT_THROW({ Domain d(kDomainBase + 32, bad); }, Error);
}

TEST(DdsConfig, SecondDomainWithSameIdIsRejected) {
  Domain d(kDomainBase + 33);
  try {
    Domain again(kDomainBase + 33);
    FAIL() << "second Domain with the same id";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_PRECONDITION_NOT_MET);
  }
  // but participants can share it
  Participant a(d), b(d);
  EXPECT_EQ(a.domain_id(), kDomainBase + 33);
  EXPECT_EQ(b.domain_id(), kDomainBase + 33);
}

TEST(DdsConfig, ConfigUriFileHoldsTheXml) {
  const std::string uri = config_uri(25);
  ASSERT_EQ(uri.rfind("file://", 0), 0u);
  EXPECT_EQ(read_file(uri.substr(7)), config_xml(25));
  EXPECT_EQ(config_uri(25), uri);  // named after its content
}

// Trace what a participant sees of a peer in another process and check
// that every locator is on loopback (127.0.0.1 or the lo multicast group),
// never the machine's other interface, while CYCLONEDDS_URI names a bogus
// interface (proving the explicit configuration is what counts).
ConfigOptions star(int hub_index, int hubs = 2) {
  ConfigOptions o;
  o.discovery = Discovery::Star;
  o.hub_index = hub_index;
  o.hubs = hubs;
  return o;
}

// One participant in a child (`other`), one here (`mine`, traced): every
// locator the trace mentions is loopback's (or the unused multicast group
// Cyclone names in its config lines).
void expect_loopback_only(dds_domainid_t domain, ConfigOptions other, ConfigOptions mine) {
  ASSERT_EQ(testing::thread_count(), 1) << "fork needs a single-threaded parent";
  Child child([domain, other](int fd) {
    Participant p(domain, config_xml(other));
    Topic<antsar_test_Ping> t(p);
    Writer<antsar_test_Ping> w(p, t);
    testing::signal_ready(fd);
    // exit when the parent's reader has gone (parent kills us anyway)
    for (;;) pause();
    return 0;
  });
  ASSERT_TRUE(child.wait_ready(10s));

  const char* old = std::getenv("CYCLONEDDS_URI");
  const std::string saved = old ? old : "";
  setenv("CYCLONEDDS_URI",
         "<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"antsar_bogus0\"/>"
         "</Interfaces></General></Domain></CycloneDDS>",
         1);
  const std::string trace = std::string(::testing::TempDir()) + "antsar_dds_trace_" +
                            std::to_string(getpid()) + ".log";
  {
    mine.trace_file = trace;
    mine.trace_categories = "config,discovery";
    Participant p(domain, config_xml(mine));
    Topic<antsar_test_Ping> t(p);
    Reader<antsar_test_Ping> r(p, t);
    EXPECT_TRUE(r.wait_for_writers(1, 10s));
  }
  if (old)
    setenv("CYCLONEDDS_URI", saved.c_str(), 1);
  else
    unsetenv("CYCLONEDDS_URI");
  child.kill();

  const std::string log = read_file(trace);
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.find("selected interfaces: lo (index"), std::string::npos);
  EXPECT_NE(log.find("ownip: udp/127.0.0.1"), std::string::npos);
  EXPECT_EQ(log.find("antsar_bogus0"), std::string::npos);

  // Every locator mentioned, except the line listing the host's interfaces.
  std::set<std::string> addrs;
  std::istringstream lines(log);
  std::string line;
  const std::regex loc(R"((udp|udp6|tcp|tcp6)/([0-9a-fA-F.:\[\]]+?)(:\d+)?(?=[\s,()\]}@]|$))");
  size_t n = 0;
  while (std::getline(lines, line)) {
    if (line.find(" interfaces: ") != std::string::npos && line.find("selected") == std::string::npos)
      continue;  // "interfaces: lo udp/127.0.0.1(q1) eth0 udp/..." (what exists, not what is used)
    for (std::sregex_iterator it(line.begin(), line.end(), loc), end; it != end; ++it) {
      addrs.insert((*it)[1].str() + "/" + (*it)[2].str());
      ++n;
    }
  }
  EXPECT_GT(n, 2u);
  for (const auto& a : addrs)
    EXPECT_TRUE(a == "udp/127.0.0.1" || a == "udp/239.255.0.1") << "non-loopback locator " << a;
  std::remove(trace.c_str());
}

TEST(DdsConfig, DiscoveryUsesLoopbackOnly) { expect_loopback_only(kDomainBase + 34, {}, {}); }

// The same for star discovery, from a participant that is not a hub.
TEST(DdsConfig, StarDiscoveryUsesLoopbackOnly) { expect_loopback_only(kDomainBase + 51, star(0, 1), star(-1, 1)); }

// Star discovery stays on loopback and asks the hubs' ports only.
TEST(DdsConfig, StarDiscoveryIsUnicastOnLoopbackToTheHubsOnly) {
  const std::string leaf = config_xml(star(-1));
  EXPECT_NE(leaf.find(R"(<NetworkInterface name="lo" multicast="true"/>)"), std::string::npos);
  EXPECT_NE(leaf.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(leaf.find("<ParticipantIndex>none</ParticipantIndex>"), std::string::npos);
  EXPECT_NE(leaf.find(R"(<Peers><Peer address="127.0.0.1"/></Peers>)"), std::string::npos);
  EXPECT_NE(leaf.find("<MaxAutoParticipantIndex>2</MaxAutoParticipantIndex>"), std::string::npos);
  EXPECT_NE(leaf.find("<MultipleReceiveThreads>true</MultipleReceiveThreads>"), std::string::npos);
  EXPECT_EQ(leaf.find("<!--antsar:"), std::string::npos);
  EXPECT_NE(config_xml(star(1)).find("<ParticipantIndex>1</ParticipantIndex>"), std::string::npos);
  // The default is multicast on lo, without peers.
  EXPECT_EQ(config_xml().find("<Peers>"), std::string::npos);
  EXPECT_NE(config_xml().find("<AllowMulticast>true</AllowMulticast>"), std::string::npos);
  EXPECT_THROW(config_xml(star(2)), std::invalid_argument);
  EXPECT_THROW(config_xml(star(-2)), std::invalid_argument);
  EXPECT_THROW(config_xml(star(0, 0)), std::invalid_argument);
  ConfigOptions bad = star(-1);
  bad.peer = "localhost\"/><Peer address=\"10.0.0.1";
  EXPECT_THROW(config_xml(bad), std::invalid_argument);
}

// A hub and two others: each other one discovers the hub, and never the
// other (its writer matches its own reader and the hub's, never a third).
TEST(DdsConfig, StarLeavesDiscoverTheHubAndNeverEachOther) {
  const dds_domainid_t domain = kDomainBase + 50;
  ASSERT_EQ(testing::thread_count(), 1) << "fork needs a single-threaded parent";
  auto node = [domain](int hub_index, bool leaf) {
    return [=](int fd) {
      Participant p(domain, config_xml(star(hub_index, 1)));
      Topic<antsar_Move> t(p);
      Writer<antsar_Move> w(p, t);
      Reader<antsar_Move> r(p, t);
      if (leaf && !w.wait_for_readers(2, 20s)) return 2;
      testing::signal_ready(fd);
      if (!leaf) {
        for (;;) pause();
      }
      std::this_thread::sleep_for(2s);  // both leaves up: time to hear of each other, if they could
      return w.matched().current == 2 && w.matched().total == 2 ? 0 : 3;
    };
  };
  Child hub(node(0, false));
  ASSERT_TRUE(hub.wait_ready(10s));
  Child a(node(-1, true));
  Child b(node(-1, true));
  EXPECT_TRUE(a.wait_ready(20s));
  EXPECT_TRUE(b.wait_ready(20s));
  const int sa = a.wait(), sb = b.wait();
  EXPECT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0) << sa;
  EXPECT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0) << sb;
}

}  // namespace
}  // namespace antsar::dds

namespace antsar::dds {
namespace {

TEST(DdsConfig, SecurityNamesTheIdentitysFilesAsFileUris) {
  ConfigOptions o;
  EXPECT_EQ(config_xml(o).find("<Security>"), std::string::npos);  // off unless asked
  o.security = {"/c/ca.pem", "/c/me.pem", "/c/me.key", "/c/gov.p7s", "/c/perm.p7s"};
  const std::string xml = config_xml(o);
  for (const char* part : {"<IdentityCertificate>file:/c/me.pem</IdentityCertificate>",
                           "<IdentityCA>file:/c/ca.pem</IdentityCA>", "<PrivateKey>file:/c/me.key</PrivateKey>",
                           "<PermissionsCA>file:/c/ca.pem</PermissionsCA>", "<Governance>file:/c/gov.p7s</Governance>",
                           "<Permissions>file:/c/perm.p7s</Permissions>"})
    EXPECT_NE(xml.find(part), std::string::npos) << part;
  o.security.private_key = "me.key";
  EXPECT_THROW(config_xml(o), std::invalid_argument);
}

TEST(DdsConfig, AnotherInterfaceIsNamedOnlyWhenAskedAndMustBeAName) {
  ConfigOptions o;
  EXPECT_NE(config_xml(o).find("<NetworkInterface name=\"lo\""), std::string::npos);
  o.interface_name = "v1";
  EXPECT_NE(config_xml(o).find("<NetworkInterface name=\"v1\""), std::string::npos);
  EXPECT_EQ(config_xml(o).find("name=\"lo\""), std::string::npos);
  for (const char* bad : {"", "eth0\"/><x", "a-name-far-too-long"}) {
    o.interface_name = bad;
    EXPECT_THROW(config_xml(o), std::invalid_argument) << bad;
  }
}

TEST(DdsConfig, BindUnicastToTakesOnlyAnIpv4Address) {
  EXPECT_THROW(bind_unicast_to("localhost"), std::invalid_argument);
  EXPECT_EQ(bound_unicast_address(), 0u);  // nothing changed: dds_tests' own sockets stay as Cyclone makes them
}

}  // namespace
}  // namespace antsar::dds
