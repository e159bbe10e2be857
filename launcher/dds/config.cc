#include "launcher/dds/config.h"

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <arpa/inet.h>

#include "world/text_file.h"

namespace antsar::dds {

namespace detail {
extern const char* const kConfigTemplate;  // config_xml.cc (generated)
}

namespace {

constexpr std::string_view kInternalMarker = "<!--antsar:internal-->";
constexpr std::string_view kDomainMarker = "<!--antsar:domain-->";
constexpr std::string_view kDiscoveryMarker = "<!--antsar:discovery-->";

void replace_marker(std::string& xml, std::string_view marker, const std::string& with) {
  const auto pos = xml.find(marker);
  if (pos == std::string::npos)
    throw std::logic_error("antsar cyclonedds.xml lacks the marker " + std::string(marker));
  xml.replace(pos, marker.size(), with);
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

// Replaces the text of the first <element>...</element> in xml.
void set_element(std::string& xml, const std::string& element, const std::string& value) {
  const std::string open = "<" + element + ">", close = "</" + element + ">";
  const auto b = xml.find(open);
  const auto e = b == std::string::npos ? b : xml.find(close, b);
  if (e == std::string::npos) throw std::logic_error("antsar cyclonedds.xml lacks " + element);
  xml.replace(b + open.size(), e - b - open.size(), value);
}

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

// Star discovery (ConfigOptions::discovery): multicast off, a hub at its
// fixed index, everyone asking the hubs' ports only.
void make_star(std::string& xml, const ConfigOptions& o) {
  if (o.hubs < 1 || o.hubs > 100) throw std::invalid_argument("star discovery: hubs must be within 1..100");
  if (o.hub_index < -1 || o.hub_index >= o.hubs)
    throw std::invalid_argument("star discovery: hub index " + std::to_string(o.hub_index) + " is not within -1.." +
                                std::to_string(o.hubs - 1));
  // One or more peers, comma-separated: each an IPv4 address or a host
  // name (a cluster's service name), with an optional :port.
  std::string peers;
  std::stringstream list(o.peer);
  for (std::string one; std::getline(list, one, ',');) {
    const auto colon = one.find(':');
    const std::string host = one.substr(0, colon), port = colon == std::string::npos ? "" : one.substr(colon + 1);
    const bool port_ok = colon == std::string::npos ||
                         (!port.empty() && port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos &&
                          std::stoi(port) > 0 && std::stoi(port) < 65536);
    const bool name_ok = !host.empty() && host.size() <= 253 &&
                         host.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.-") ==
                             std::string::npos;
    if (!(is_ipv4(host) || name_ok) || !port_ok)
      throw std::invalid_argument("star discovery: peer '" + one +
                                  "' is not an IPv4 address or host name (with an optional :port)");
    peers += "<Peer address=\"" + one + "\"/>";
  }
  if (peers.empty()) throw std::invalid_argument("star discovery: no peer given");
  set_element(xml, "AllowMulticast", "false");
  // A receive thread per socket, each blocking in recvmsg (one in select()
  // over every socket costs a syscall more per packet): 100 lockstep
  // processes ran at 36 vs 33 ticks/s (medians of 3 alternating runs) and
  // matched as fast.
  set_element(xml, "MultipleReceiveThreads", "true");
  set_element(xml, "ParticipantIndex", o.hub_index >= 0 ? std::to_string(o.hub_index) : "none");
  replace_marker(xml, kDiscoveryMarker,
                 "<Peers>" + peers + "</Peers><MaxAutoParticipantIndex>" +
                     std::to_string(o.hubs) + "</MaxAutoParticipantIndex>");  // ports of indexes 0 .. max - 1
}

// <Security> with the identity's files as file: URIs. The three plugins
// Cyclone ships load by their default names (Debian's libddsc finds them in
// its own folder).
std::string security_xml(const SecurityFiles& f) {
  const auto uri = [](const char* what, const std::string& path) {
    if (path.empty() || path[0] != '/')
      throw std::invalid_argument(std::string("security: the ") + what + " file must be an absolute path, got '" +
                                  path + "'");
    return "file:" + xml_escape(path);
  };
  return "<Security><Authentication><IdentityCertificate>" + uri("certificate", f.certificate) +
         "</IdentityCertificate><IdentityCA>" + uri("identity CA", f.identity_ca) + "</IdentityCA><PrivateKey>" +
         uri("private key", f.private_key) + "</PrivateKey></Authentication><AccessControl><PermissionsCA>" +
         uri("permissions CA", f.identity_ca) + "</PermissionsCA><Governance>" + uri("governance", f.governance) +
         "</Governance><Permissions>" + uri("permissions", f.permissions) + "</Permissions></AccessControl></Security>";
}

}  // namespace

const char* config_template() noexcept { return detail::kConfigTemplate; }

std::string config_xml(int permille_loss) {
  ConfigOptions o;
  o.permille_loss = permille_loss;
  return config_xml(o);
}

std::string config_xml(const ConfigOptions& o) {
  if (o.permille_loss < 0 || o.permille_loss > 1000)
    throw std::invalid_argument("permille_loss must be within 0..1000");
  std::string xml = detail::kConfigTemplate;
  if (o.interface_name != "lo") {
    const bool ok = !o.interface_name.empty() && o.interface_name.size() <= 15 &&
                    o.interface_name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
                        std::string::npos;
    if (!ok) throw std::invalid_argument("interface name '" + o.interface_name + "' is not a network interface name");
    const std::string lo = "<NetworkInterface name=\"lo\"";
    const auto at = xml.find(lo);
    if (at == std::string::npos) throw std::logic_error("antsar cyclonedds.xml lacks the lo interface");
    xml.replace(at, lo.size(), "<NetworkInterface name=\"" + o.interface_name + "\"");
  }
  if (o.interface_name == "lo" && o.permille_loss == 0) {
    // Large samples in few datagrams (Cyclone's defaults: 1344-byte
    // fragments, 14720-byte datagrams). A packed process's Delivery is
    // large (600 agents, 20 a process: about 270 KB a tick); in 16 KB
    // fragments Cyclone reassembles a twelfth as many. Measured
    // (bench-emulation --agents 600 --agents-per-process 20, 4 pairs):
    // 13.9 -> 15.9 ticks/s. Only on loopback (a datagram this size over
    // a real network is split into IP fragments, and one lost loses it)
    // and without loss (a lost fragment is a larger retransmission).
    const auto at = xml.find("</General>");
    if (at == std::string::npos) throw std::logic_error("antsar cyclonedds.xml lacks </General>");
    xml.insert(at, "<MaxMessageSize>64000B</MaxMessageSize><FragmentSize>16000B</FragmentSize>");
  }
  std::string internal = o.extra_internal_xml;
  if (o.permille_loss > 0)
    internal += "<Test><XmitLossiness>" + std::to_string(o.permille_loss) + "</XmitLossiness></Test>";
  std::string domain = o.extra_domain_xml;
  if (o.security.enabled()) domain += security_xml(o.security);
  if (!o.trace_file.empty())
    domain += "<Tracing><Category>" + xml_escape(o.trace_categories) + "</Category><OutputFile>" +
              xml_escape(o.trace_file) + "</OutputFile></Tracing>";
  const std::string hb =
      !o.heartbeat_interval.empty() ? o.heartbeat_interval : (o.permille_loss > 0 ? "1 ms" : "");
  if (!hb.empty()) set_element(xml, "HeartbeatInterval", xml_escape(hb));
  // Under loss the processes ask for 1 s (participant_options). Before
  // star discovery, at 300 per mille, an SPDP every 250 ms matched 10
  // processes in 0.5-1.1 s instead of 6-15 s, but 20 processes in 7 s,
  // 86 s or never (both cores busy), against 6-10 s with the 5 s interval.
  if (!o.spdp_interval.empty()) set_element(xml, "SPDPInterval", xml_escape(o.spdp_interval));
  if (o.permille_loss > 0) {
    // Under loss every lockstep stage waits for a repair: a sample with
    // nothing after it is seen missing only at a heartbeat, and the NACK
    // and the retransmission may be lost too. A heartbeat 1 ms after a
    // write (the 20 ms minsched floor lowered), backing off to 100 ms while
    // a reader still lacks data, the NACK at once and re-sent after 1 ms.
    // Measured (10 and 20 agents, 300 permille): Cyclone's floors 1-2.5
    // ticks/s; this about 100 and 60. Faster heartbeats went faster with 10
    // agents (250 us: about 140) but stalled discovery of 20 processes in
    // every trial (500 us: 1 in 4), as did a 2 or 10 ms ceiling (every
    // discovery writer heartbeating to every lossy peer: both cores busy).
    // Larger fragments were slower (one loss takes more). Re-measured with
    // star discovery (2026-12-17): a 250 us heartbeat (and NACKs re-sent
    // after 250 us) ran 10 agents at 211 ticks/s (22% of lossless) but
    // still stalled the discovery of 20 processes, both cores busy and the
    // hubs' memory growing; NACKs re-sent after 100-250 us alone: 110-113
    // ticks/s for 10, 20 stalled likewise; a 250 us heartbeat and 250 us
    // NACK re-sends in the agent processes only (the hubs at 1 ms): 75
    // ticks/s for 10 (no gain), 20 once 53 and once stalled.
    // What did help is not here but in the lockstep streams: best-effort
    // copies of every sample beside the main one (dds::CopiedWriter,
    // --dds-copies; ProcessOptions::auto_copies under any loss), so a stage
    // waits for a repair only when all are lost, and the agents' moves and
    // batches best-effort throughout, repaired by the world's asks
    // (ProcessOptions::asks_repair). With copies,
    // this repair timing against NACKs re-sent after 5 or 20 ms, or a 500 us
    // or 2 ms heartbeat, was no faster (2 ms slower) within the VM's noise.
    const std::string open = "<HeartbeatInterval>";
    if (o.heartbeat_interval.empty())  // a given interval keeps Cyclone's floors
      xml.replace(xml.find(open), open.size(), R"(<HeartbeatInterval min="1 ms" minsched="1 ms" max="100 ms">)");
    internal += "<NackDelay>0 ms</NackDelay><AutoReschedNackDelay>1 ms</AutoReschedNackDelay>";
  }
  if (o.discovery == Discovery::Star) make_star(xml, o); else replace_marker(xml, kDiscoveryMarker, "");
  replace_marker(xml, kInternalMarker, internal);
  replace_marker(xml, kDomainMarker, domain);
  return xml;
}

std::string write_config_file(const std::string& path, int permille_loss) {
  write_text_file(path, config_xml(permille_loss));
  return "file://" + path;
}

std::string config_uri(int permille_loss) {
  const char* dir = std::getenv("TMPDIR");
  std::string d = (dir && *dir) ? dir : "/tmp";
  const std::string xml = config_xml(permille_loss);
  char name[64];
  std::snprintf(name, sizeof name, "/antsar-cyclonedds-%016zx.xml", std::hash<std::string>{}(xml));
  return write_config_file(d + name, permille_loss);
}

}  // namespace antsar::dds
