// The security policy of an antsar run, as DDS Security documents, and the
// folder `antsar certs` writes and `antsar run --secure` reads.
//
// Governance: only authenticated participants join (join access control);
// discovery and liveliness are encrypted; every topic is read- and
// write-controlled with metadata and data encrypted (AES-GCM, which also
// authenticates them).
//
// Permissions, one document per identity, default DENY:
//   world   publishes Setup, WorldTick, RunResult and the deliveries
//           (partitions a*); subscribes Orders and what agents send (p*),
//           and the relay's status;
//   relay   publishes Orders and its status (partition "relay");
//           subscribes WorldTick and the agents' HomeReports (p*);
//   agent-F (the process whose first id is F) publishes Move, AgentStatus,
//           AgentReport, HomeReports and its pheromone batch in partition
//           pF only; subscribes Setup, Orders and its own deliveries (aF).
//   agent   (--shared-agent: one identity for every agent process) the
//           same in every pF / aF.
// A sample's ids must belong to the process its writer's partition names;
// the world and the relay drop (and count) any that do not.
#pragma once

#include "launcher/process/exit_codes.h"

#include <string>
#include <vector>

namespace antsar::security {

using antsar::kRefusedExit;

// The files of one identity in a certs folder.
struct IdentityFiles {
  std::string ca;           // identity CA and permissions CA (one CA)
  std::string cert, key;
  std::string governance;   // signed governance (.p7s)
  std::string permissions;  // signed permissions of this identity (.p7s)
};

// The identity names of a run: "world", "relay", and "agent-F" per agent
// process (or "agent" shared).
std::string agent_identity(int first_id, bool shared);
// The files of `identity` under dir (which need not exist).
IdentityFiles files_of(const std::string& dir, const std::string& identity);
// Which identity an agent process of first id F uses in dir: "agent-F",
// or the shared "agent" if dir has that and not agent-F.
std::string agent_identity_in(const std::string& dir, int first_id);

// The governance document (unsigned XML) for domains 0..230 (the most Cyclone 0.10.2 parses).
std::string governance_xml();
// The permissions document of one identity (unsigned XML): subject is its
// certificate's RFC 2253 subject; not_before/not_after ISO times.
std::string permissions_xml(const std::string& identity, const std::string& subject, const std::string& not_before,
                            const std::string& not_after);

struct CertsOptions {
  int agents = 10;
  int per_process = 1;  // agents per agent process
  int days = 30;
  bool shared_agent = false;
};
// Writes CA, governance, and per identity its certificate, key (mode 0600)
// and signed permissions into dir (created if missing; existing files are
// replaced). Returns the identity names written. Throws PkiError or
// std::runtime_error (a file that cannot be written).
std::vector<std::string> write_certs(const std::string& dir, const CertsOptions& o, int64_t now);

// Checks every file a secured process of `identity` needs (PkiError names
// the first bad one and why): present, CA self-signed and valid, identity
// valid now and signed by the CA with a matching key, governance and
// permissions signed by the CA.
void check_files(const IdentityFiles& f, int64_t now);

}  // namespace antsar::security
