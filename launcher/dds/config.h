// antsar::dds configuration: the project's Cyclone XML (idl/cyclonedds.xml,
// embedded at build time). Every process passes it to dds_create_domain()
// explicitly (Domain / Participant do so by default), so nothing depends
// on CYCLONEDDS_URI or the machine's default interface.
#pragma once

#include <string>

namespace antsar::dds {

// How participants find each other. Multicast: every participant discovers
// every other one on lo's multicast (the default; discovery grows with the
// square of the participant count). Star: multicast off; a hub takes a
// fixed participant index (so its unicast discovery port is known from the
// domain id) and the others ask only the hubs' ports on `peer`, so they
// discover the hubs and never each other: discovery grows with their
// number. A hub must be up before the others ask (a first announcement to
// a port nobody holds is lost until the periodic one). Star also gives each
// socket its own receive thread.
enum class Discovery { Multicast, Star };

// DDS Security (authentication, access control, cryptography, the plugins
// Cyclone ships): the files of one identity, as paths. All empty: off.
struct SecurityFiles {
  std::string identity_ca;   // CA certificate (PEM); also the permissions CA
  std::string certificate;   // this participant's identity certificate (PEM)
  std::string private_key;   // its key (PEM, no passphrase)
  std::string governance;    // signed governance document (S/MIME)
  std::string permissions;   // signed permissions of this identity (S/MIME)
  bool enabled() const { return !certificate.empty(); }
};

struct ConfigOptions {
  // The one network interface (the template's "lo"). Another name is for
  // the tests' own network namespaces (and, later, for runs across hosts).
  std::string interface_name = "lo";
  Discovery discovery = Discovery::Multicast;
  // Star: this participant's hub index (0 .. hubs-1), or -1 for one that is
  // not a hub. Every participant asks the ports of indexes 0 .. hubs-1.
  int hub_index = -1;
  int hubs = 1;
  // Star: the address the hubs are asked at (the interface's own address),
  // or one ADDRESS:PORT to ask that port only; several comma-separated (the
  // world and the relay on different hosts); host names are taken too.
  std::string peer = "127.0.0.1";
  // Drop this many per thousand of all outgoing packets (discovery, acks
  // and data alike; Internal/Test/XmitLossiness). 0: none. Data between
  // entities of one process never touches the network and is not affected.
  int permille_loss = 0;
  // If non-empty: write a Cyclone trace to this file ...
  std::string trace_file;
  // ... with these categories (e.g. "config,discovery" or "trace").
  std::string trace_categories = "config,discovery";
  // Overrides Internal/HeartbeatInterval (e.g. "100 ms"). Empty: the
  // template's 500 ms without loss (fastest discovery of many processes),
  // 1 ms with permille_loss > 0 (a reliable sample lost with nothing
  // after it is repaired about one interval later), which also brings the
  // heartbeat floors down to 1 ms (ceiling 100 ms) and NACKs at once
  // (Internal/NackDelay 0, AutoReschedNackDelay 1 ms): see config_xml().
  std::string heartbeat_interval;
  // Overrides Discovery/SPDPInterval (e.g. "500 ms"). Empty: the
  // template's 5 s. Under star discovery a hub that starts again (a
  // restarted relay) hears of the non-hubs only at their next SPDP.
  std::string spdp_interval;
  // If enabled: a <Security> section naming these files (the secure
  // participant's own checks come first: launcher/security).
  SecurityFiles security;
  // Raw XML inserted inside <Domain> (after everything else), for
  // experiments; must be well-formed Cyclone config.
  std::string extra_domain_xml;
  // Raw XML inserted inside <Internal>.
  std::string extra_internal_xml;
};

// The embedded idl/cyclonedds.xml as it is in the source tree.
const char* config_template() noexcept;

// The configuration to pass to dds_create_domain(): loopback only, domain
// id "any", with an <Internal><Test><XmitLossiness> element (and fast
// repair, see ConfigOptions) when permille_loss > 0. Throws
// std::invalid_argument unless 0 <= permille_loss <= 1000, and for a star
// whose hub_index is not in -1 .. hubs-1, hubs not in 1..100 or a peer that
// is not an IPv4 address or host name, an interface name that is not 1-15 letters,
// digits or ._-, and for security files with an empty path or one
// that is not absolute.
std::string config_xml(int permille_loss = 0);
std::string config_xml(const ConfigOptions& options);

// Writes config_xml(permille_loss) to a file in $TMPDIR (or /tmp) named
// after its content and returns "file:///..." for CYCLONEDDS_URI in child
// processes that do not link antsar_dds (e.g. Cyclone's own tools).
std::string config_uri(int permille_loss = 0);
// Same, to an explicit path.
std::string write_config_file(const std::string& path, int permille_loss = 0);

}  // namespace antsar::dds
