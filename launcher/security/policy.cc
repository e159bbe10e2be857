#include "launcher/security/policy.h"

#include <filesystem>
#include <sstream>

#include "launcher/dds/partitions.h"
#include "launcher/security/pki.h"
#include "world/text_file.h"

namespace antsar::security {
namespace fs = std::filesystem;
namespace {

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

// The lockstep topics whose samples may have best-effort copies on a twin
// topic (launcher/dds/copies.h: the name + "_copy"), allowed with them.
bool copied(const std::string& topic) {
  return topic == "Move" || topic == "Delivery" || topic == "Orders" || topic == "WorldTick" || topic == "HomeReports";
}

// One <publish> or <subscribe> rule: topics in partitions (none: the
// default partition only).
std::string rule(const char* verb, const std::vector<std::string>& topics, const std::vector<std::string>& partitions) {
  std::ostringstream o;
  o << "        <" << verb << ">\n          <topics>";
  for (const auto& t : topics) {
    o << "<topic>antsar_" << t << "</topic>";
    if (copied(t)) o << "<topic>antsar_" << t << "_copy</topic>";
  }
  o << "</topics>\n";
  if (!partitions.empty()) {
    o << "          <partitions>";
    for (const auto& p : partitions) o << "<partition>" << p << "</partition>";
    o << "</partitions>\n";
  }
  o << "        </" << verb << ">\n";
  return o.str();
}

std::string rules_of(const std::string& identity) {
  using emu::kAnyDelivery;
  using emu::kAnySender;
  using emu::kRelayPartition;
  using emu::kWorldOrders;
  if (identity == "world")
    return rule("publish", {"Setup", "WorldTick", "RunResult", "RelayCheckpoint"}, {}) + rule("publish", {"Delivery", "Rejoin"}, {kAnyDelivery}) +
           rule("subscribe", {"Orders"}, {}) + rule("subscribe", {"Orders"}, {kWorldOrders}) +
           rule("subscribe", {"Move", "AgentReport", "Delivery"}, {kAnySender}) +
           rule("subscribe", {"AgentStatus"}, {kAnySender, kRelayPartition});
  if (identity == "relay")
    return rule("publish", {"Orders"}, {}) + rule("publish", {"Orders"}, {kWorldOrders}) +
           rule("publish", {"AgentStatus"}, {kRelayPartition}) +
           rule("subscribe", {"WorldTick", "RelayCheckpoint"}, {}) + rule("subscribe", {"HomeReports"}, {kAnySender});
  // An agent process: its own partitions, or every agent's (shared).
  std::string from = kAnySender, to = kAnyDelivery;
  if (identity != "agent") {
    const int first = std::stoi(identity.substr(6));  // "agent-F"
    from = emu::sender_partition(first);
    to = emu::delivery_partition(first);
  }
  return rule("publish", {"Move", "AgentStatus", "AgentReport", "HomeReports", "Delivery"}, {from}) +
         rule("subscribe", {"Setup", "Orders"}, {}) + rule("subscribe", {"Delivery", "Rejoin"}, {to});
}

void write_file(const fs::path& p, const std::string& text, bool secret = false) {
  write_text_file(p.string(), text, secret ? FileAccess::OwnerOnly : FileAccess::Default);
}

}  // namespace

std::string agent_identity(int first_id, bool shared) { return shared ? "agent" : "agent-" + std::to_string(first_id); }

IdentityFiles files_of(const std::string& dir, const std::string& identity) {
  const fs::path d(dir);
  return {(d / "ca.cert.pem").string(), (d / (identity + ".cert.pem")).string(),
          (d / (identity + ".key.pem")).string(), (d / "governance.p7s").string(),
          (d / (identity + ".permissions.p7s")).string()};
}

std::string agent_identity_in(const std::string& dir, int first_id) {
  const std::string own = agent_identity(first_id, false), shared = agent_identity(first_id, true);
  // Neither there: the error names the process's own.
  return !fs::exists(files_of(dir, own).cert) && fs::exists(files_of(dir, shared).cert) ? shared : own;
}

std::string governance_xml() {
  std::ostringstream o;
  o << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- antsar governance: only authenticated participants join; discovery,
     liveliness and every topic's metadata and data encrypted; every topic
     read- and write-controlled by the permissions. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )" << kDomains << R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
  return o.str();
}

std::string permissions_xml(const std::string& identity, const std::string& subject, const std::string& not_before,
                            const std::string& not_after) {
  std::ostringstream o;
  o << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" << identity << R"(">
      <subject_name>)" << subject << R"(</subject_name>
      <validity><not_before>)" << not_before << "</not_before><not_after>" << not_after << R"(</not_after></validity>
      <allow_rule>
        )" << kDomains << "\n"
    << rules_of(identity) << R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return o.str();
}

std::vector<std::string> write_certs(const std::string& dir, const CertsOptions& o, int64_t now) {
  if (o.agents < 1 || o.per_process < 1 || o.days < 1) throw std::invalid_argument("certs: agents, per_process and days must be >= 1");
  fs::create_directories(dir);
  const Validity v = validity_for_days(o.days, now);
  const Credential ca = make_ca("antsar CA", v);
  const fs::path d(dir);
  write_file(d / "ca.cert.pem", ca.cert_pem);
  write_file(d / "ca.key.pem", ca.key_pem, true);
  const std::string governance = governance_xml();
  write_file(d / "governance.xml", governance);
  write_file(d / "governance.p7s", sign_document(governance, ca));

  std::vector<std::string> names = {"world", "relay"};
  if (o.shared_agent) names.push_back(agent_identity(0, true));
  else
    for (int first = 0; first < o.agents; first += o.per_process) names.push_back(agent_identity(first, false));
  for (const std::string& name : names) {
    const Credential id = make_identity(ca, name, v);
    write_file(d / (name + ".cert.pem"), id.cert_pem);
    write_file(d / (name + ".key.pem"), id.key_pem, true);
    const std::string perms = permissions_xml(name, subject_of(id.cert_pem), iso_time(v.not_before), iso_time(v.not_after));
    write_file(d / (name + ".permissions.xml"), perms);
    write_file(d / (name + ".permissions.p7s"), sign_document(perms, ca));
  }
  return names;
}

void check_files(const IdentityFiles& f, int64_t now) {
  for (const std::string* p : {&f.ca, &f.cert, &f.key, &f.governance, &f.permissions})
    if (!fs::exists(*p)) throw PkiError(*p + ": missing (make the folder with antsar certs)");
  check_ca(f.ca, now);
  check_identity(f.ca, f.cert, f.key, now);
  check_signed_document(f.ca, f.governance, now);
  const std::string perms = check_signed_document(f.ca, f.permissions, now);
  // Cyclone compares the grant's subject with the certificate's; say so
  // here, with both names, rather than let it refuse without them.
  const std::string subject = subject_of_file(f.cert);
  const auto tag = [&](const std::string& name) {
    const std::string open = "<" + name + ">", close = "</" + name + ">";
    const auto b = perms.find(open);
    const auto e = b == std::string::npos ? b : perms.find(close, b);
    return e == std::string::npos ? std::string() : perms.substr(b + open.size(), e - b - open.size());
  };
  if (tag("subject_name") != subject)
    throw PkiError(f.permissions + ": permissions are for '" + tag("subject_name") + "', the certificate " + f.cert +
                   " is '" + subject + "'");
  // A folder made by another antsar may grant other topics or partitions
  // than this one's processes ask for (Cyclone would refuse an endpoint
  // without saying which rule is missing): its grant must hold this
  // build's rules for the identity, word for word.
  const std::string open = "<grant name=\"";
  const auto g = perms.find(open);
  const auto g_end = g == std::string::npos ? g : perms.find('"', g + open.size());
  std::string text = perms;
  std::erase(text, '\r');  // S/MIME's canonical line ends
  const auto holds_rules = [&] {
    try {
      return text.find(rules_of(perms.substr(g + open.size(), g_end - g - open.size()))) != std::string::npos;
    } catch (const std::exception&) {  // a grant name that is no identity of antsar's ("agent-x")
      return false;
    }
  };
  if (g_end == std::string::npos || !holds_rules())
    throw PkiError(f.permissions + ": its rules are not this antsar's (made by another version?): run antsar certs "
                   "again");
  const std::string after = tag("not_after");
  if (!after.empty() && after < iso_time(now))
    throw PkiError(f.permissions + ": permissions expired on " + after);
  const std::string before = tag("not_before");
  if (!before.empty() && before > iso_time(now))
    throw PkiError(f.permissions + ": permissions not valid before " + before);
}

}  // namespace antsar::security
