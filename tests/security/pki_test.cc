// The files of a secured run: what antsar certs writes verifies with the
// same checks every process makes, and each kind of bad file is refused
// with a message naming the file and the reason.
#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <fstream>

#include "launcher/security/pki.h"
#include "launcher/security/policy.h"

namespace antsar::security {
namespace {

namespace fs = std::filesystem;

const int64_t kNow = 1800000000;  // 2027-01-15

std::string fresh_dir(const std::string& name) {
  const std::string d = testing::TempDir() + "pki_" + name;
  fs::remove_all(d);
  return d;
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::trunc) << text; }
std::string get(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The reason check_files gives for f, or "" if it passes.
std::string refusal(const IdentityFiles& f, int64_t now = kNow) {
  try {
    check_files(f, now);
    return "";
  } catch (const PkiError& e) {
    return e.what();
  }
}

// A certs folder for 4 agents, 2 per process; returns the CA.
Credential folder(const std::string& d) {
  CertsOptions o;
  o.agents = 4;
  o.per_process = 2;
  o.days = 10;
  EXPECT_EQ(write_certs(d, o, kNow), (std::vector<std::string>{"world", "relay", "agent-0", "agent-2"}));
  return {get(d + "/ca.cert.pem"), get(d + "/ca.key.pem")};
}

TEST(Certs, EveryIdentityOfTheFolderPassesTheChecks) {
  const std::string d = fresh_dir("ok");
  folder(d);
  for (const char* who : {"world", "relay", "agent-0", "agent-2"}) EXPECT_EQ(refusal(files_of(d, who)), "") << who;
  EXPECT_EQ(agent_identity_in(d, 2), "agent-2");
  EXPECT_EQ(agent_identity_in(d, 4), "agent-4");  // not made: its own name, for the error
  EXPECT_EQ(fs::status(d + "/agent-0.key.pem").permissions() & fs::perms::others_read, fs::perms::none);
  EXPECT_EQ(subject_of(get(d + "/relay.cert.pem")), "O=antsar,CN=relay");
}

TEST(Certs, ASharedAgentIdentityServesEveryProcess) {
  const std::string d = fresh_dir("shared");
  CertsOptions o;
  o.agents = 6;
  o.shared_agent = true;
  EXPECT_EQ(write_certs(d, o, kNow), (std::vector<std::string>{"world", "relay", "agent"}));
  EXPECT_EQ(agent_identity_in(d, 4), "agent");
  EXPECT_EQ(refusal(files_of(d, "agent")), "");
}

TEST(Certs, ExpiredAndNotYetValidCertificatesAreRefused) {
  const std::string d = fresh_dir("dates");
  const IdentityFiles f = files_of(d, "agent-0");
  folder(d);
  // Past the folder's 10 days, the CA is the first to go.
  EXPECT_EQ(refusal(f, kNow + 11 * 86400).rfind(f.ca + ": CA certificate expired on ", 0), 0u)
      << refusal(f, kNow + 11 * 86400);
  EXPECT_EQ(refusal(f, kNow - 7200).rfind(f.ca + ": CA certificate not valid before ", 0), 0u)
      << refusal(f, kNow - 7200);
  // A certificate of its own that ended yesterday, under a CA valid now.
  const Credential ca{get(f.ca), get(d + "/ca.key.pem")};
  const Credential old = make_identity(ca, "agent-0", {kNow - 3 * 86400, kNow - 86400});
  put(f.cert, old.cert_pem);
  put(f.key, old.key_pem);
  EXPECT_EQ(refusal(f).rfind(f.cert + ": certificate expired on ", 0), 0u) << refusal(f);
  // And one that starts tomorrow.
  const Credential later = make_identity(ca, "agent-0", {kNow + 86400, kNow + 2 * 86400});
  put(f.cert, later.cert_pem);
  put(f.key, later.key_pem);
  EXPECT_EQ(refusal(f).rfind(f.cert + ": certificate not valid before ", 0), 0u) << refusal(f);
}

TEST(Certs, ACertificateOfAnotherCaIsRefused) {
  const std::string d = fresh_dir("other_ca");
  const IdentityFiles f = files_of(d, "world");
  folder(d);
  const Credential stranger = make_ca("stranger CA", validity_for_days(10, kNow));
  const Credential forged = make_identity(stranger, "world", validity_for_days(10, kNow));
  put(f.cert, forged.cert_pem);
  put(f.key, forged.key_pem);
  EXPECT_EQ(refusal(f), f.cert + ": certificate not signed by the CA in " + f.ca);
}

TEST(Certs, AKeyThatIsNotTheCertificatesIsRefused) {
  const std::string d = fresh_dir("key");
  const IdentityFiles f = files_of(d, "relay");
  folder(d);
  put(f.key, get(files_of(d, "world").key));
  EXPECT_EQ(refusal(f), f.key + ": private key does not match the certificate " + f.cert);
  // The same from a certificate issued for another key.
  const Credential ca{get(f.ca), get(d + "/ca.key.pem")};
  const Credential odd = make_identity_with_key(ca, "relay", validity_for_days(10, kNow), get(files_of(d, "world").key));
  put(f.cert, odd.cert_pem);
  put(f.key, odd.key_pem);
  EXPECT_EQ(refusal(f), f.key + ": private key does not match the certificate " + f.cert);
}

TEST(Certs, PermissionsOfAnotherIdentityOrTamperedAreRefused) {
  const std::string d = fresh_dir("perms");
  const IdentityFiles f = files_of(d, "agent-2");
  folder(d);
  const std::string own = get(f.permissions);
  // agent-0's permissions, validly signed, in agent-2's place.
  put(f.permissions, get(files_of(d, "agent-0").permissions));
  EXPECT_EQ(refusal(f), f.permissions + ": permissions are for 'O=antsar,CN=agent-0', the certificate " + f.cert +
                            " is 'O=antsar,CN=agent-2'");
  // agent-2's own, with one partition changed after signing.
  std::string text = own;
  const auto at = text.find("<partition>p2</partition>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 25, "<partition>p*</partition>");
  put(f.permissions, text);
  EXPECT_EQ(refusal(f).rfind(f.permissions + ": signature does not verify against the CA in " + f.ca, 0), 0u)
      << refusal(f);
  fs::remove(f.governance);
  EXPECT_EQ(refusal(f), f.governance + ": missing (make the folder with antsar certs)");
}

// A folder from another antsar: validly signed, for the right subject,
// but its grant lacks a rule this build's processes need (here the
// relay's Orders to the world alone, partition w). Refused by name, not
// left to Cyclone's silent refusal of the endpoint.
TEST(Certs, PermissionsWithoutThisBuildsRulesAreRefusedByName) {
  const std::string d = fresh_dir("stale");
  const Credential ca = folder(d);
  const IdentityFiles f = files_of(d, "relay");
  std::string old = get(d + "/relay.permissions.xml");
  const std::string rule = "<partition>w</partition>";
  const auto at = old.find(rule);
  ASSERT_NE(at, std::string::npos) << old;
  old.replace(at, rule.size(), "<partition>x</partition>");
  put(f.permissions, sign_document(old, ca));
  EXPECT_EQ(refusal(f), f.permissions + ": its rules are not this antsar's (made by another version?): run antsar "
                                        "certs again");
  EXPECT_EQ(refusal(files_of(d, "world")), "") << "the other identities are untouched";
  // A grant named for no identity of antsar's: the same refusal, no throw of another kind.
  std::string odd = get(d + "/relay.permissions.xml");
  odd.replace(odd.find("<grant name=\"relay\">"), 20, "<grant name=\"agent-x\">");
  put(f.permissions, sign_document(odd, ca));
  EXPECT_EQ(refusal(f), f.permissions + ": its rules are not this antsar's (made by another version?): run antsar "
                                        "certs again");
}

TEST(Policy, AnAgentProcessMayWriteOnlyInItsOwnPartition) {
  const std::string p = permissions_xml("agent-2", "O=antsar,CN=agent-2", "2027-01-01T00:00:00", "2027-02-01T00:00:00");
  EXPECT_NE(p.find("<subject_name>O=antsar,CN=agent-2</subject_name>"), std::string::npos);
  // One publish rule, in p2 only; deliveries from a2 only; nothing else.
  const auto pub = p.find("<publish>"), sub = p.find("<subscribe>");
  ASSERT_NE(pub, std::string::npos);
  EXPECT_EQ(p.find("<publish>", pub + 1), std::string::npos);
  const std::string publish = p.substr(pub, sub - pub);
  EXPECT_NE(publish.find("<partition>p2</partition>"), std::string::npos);
  EXPECT_EQ(publish.find("antsar_Orders"), std::string::npos);
  EXPECT_NE(p.find("<partition>a2</partition>"), std::string::npos);
  EXPECT_EQ(p.find("<partition>p*</partition>"), std::string::npos);
  EXPECT_NE(p.find("<default>DENY</default>"), std::string::npos);
  // Only the relay publishes orders.
  for (const char* who : {"world", "agent"}) {
    const std::string q = permissions_xml(who, "CN=x", "a", "b");
    EXPECT_EQ(q.substr(0, q.find("<subscribe>")).find("antsar_Orders"), std::string::npos) << who;
  }
  EXPECT_NE(permissions_xml("relay", "CN=x", "a", "b").find("<topic>antsar_Orders</topic>"), std::string::npos);
}

// Under loss every lockstep stream has a twin topic of copies
// (launcher/dds/copies.h): allowed wherever its topic is, or the copies'
// endpoints of a secure lossy run could not be made.
TEST(Policy, TheCopiesTwinTopicsGoWithTheirTopics) {
  const std::string agent = permissions_xml("agent-2", "CN=x", "a", "b");
  const std::string publish = agent.substr(0, agent.find("<subscribe>"));
  for (const char* t : {"Move", "Delivery", "HomeReports"})
    EXPECT_NE(publish.find(std::string("<topic>antsar_") + t + "_copy</topic>"), std::string::npos) << t;
  const std::string relay = permissions_xml("relay", "CN=x", "a", "b");
  for (const char* t : {"Orders", "WorldTick", "HomeReports"})
    EXPECT_NE(relay.find(std::string("<topic>antsar_") + t + "_copy</topic>"), std::string::npos) << t;
  EXPECT_EQ(agent.find("antsar_AgentReport_copy"), std::string::npos) << "reports have no copies";
}

}  // namespace
}  // namespace antsar::security
