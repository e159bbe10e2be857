// antsar_rogue: a stranger on a run's domain, for the security tests. It
// joins as a star leaf (as an agent process would), with no certificate or
// with one identity of a certs folder, and for --seconds tries to:
//   - read pheromone: the Delivery streams of agent processes 0 and 1;
//   - read the world's ticks and the relay's orders;
//   - publish relay orders (stop every agent);
//   - publish moves for another process's agent, in that process's
//     partition and in its own;
//   - flood: as many pheromone batches and moves as it can, in the
//     partition of the identity it holds.
// It prints one JSON object: for each attempt whether the entity could be
// created ("refused" if DDS Security said no), how many samples it heard,
// how many it wrote and how many readers its writers ever matched.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "launcher/dds/dds.h"
#include "launcher/dds/topics.h"
#include "launcher/dds/partitions.h"
#include "launcher/dds/protocol.h"
#include "launcher/security/policy.h"

using namespace antsar;
using nlohmann::json;

namespace {

json refused(const dds::Error& e) {
  return {{"created", false},
          {"refused_by_security", e.code() == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY},
          {"error", e.what()}};
}

// A reader of T in `partition` that counts what it hears.
template <class T>
struct Listener {
  std::optional<dds::Topic<T>> topic;
  std::optional<dds::Reader<T>> reader;
  json state;
  uint64_t heard = 0;
  Listener(const dds::Participant& p, const std::string& partition) {
    try {
      topic.emplace(p);
      dds::Qos q = dds::TopicTraits<T>::qos();
      q.ignore_local_participant();  // not its own forgeries
      if (!partition.empty()) q.partition(partition);
      reader.emplace(p, *topic, q);
      state = {{"created", true}};
    } catch (const dds::Error& e) {
      state = refused(e);
    }
  }
  void poll() {
    if (reader) heard += reader->take([](const T&, const dds::SampleInfo&) {});
  }
  json report() {
    json j = state;
    j["heard"] = heard;
    if (reader) j["matched_writers"] = reader->matched().total;
    return j;
  }
};

// A writer of T in `partition` that counts what it writes.
template <class T>
struct Forger {
  std::optional<dds::Topic<T>> topic;
  std::optional<dds::Writer<T>> writer;
  json state;
  uint64_t written = 0;
  Forger(const dds::Participant& p, const std::string& partition) {
    try {
      topic.emplace(p);
      dds::Qos q = dds::TopicTraits<T>::qos();
      if (!partition.empty()) q.partition(partition);
      writer.emplace(p, *topic, q);
      state = {{"created", true}};
    } catch (const dds::Error& e) {
      state = refused(e);
    }
  }
  void write(const T& sample) {
    if (!writer) return;
    try {
      writer->write(sample);
      ++written;
    } catch (const dds::Error&) {
      // a full history: a flood outruns its readers
    }
  }
  json report() {
    json j = state;
    j["written"] = written;
    if (writer) j["matched_readers"] = writer->matched().total;
    return j;
  }
};

// Sends one datagram to address:port from a connected UDP socket and waits
// for the answer the kernel gives: "refused" (ICMP port unreachable: no
// socket there takes it) or "delivered" (some socket took it, silently).
std::string knock(const std::string& address, int port) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, address.c_str(), &to.sin_addr);
  std::string verdict = "delivered";
  if (connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) verdict = "unreachable";
  const char hello[] = "RTPS? not quite";
  for (int i = 0; i < 3 && verdict == "delivered"; ++i) {
    if (send(fd, hello, sizeof hello, 0) < 0 && errno == ECONNREFUSED) verdict = "refused";
    pollfd p{fd, POLLIN, 0};
    char buf[64];
    if (poll(&p, 1, 200) > 0 && recv(fd, buf, sizeof buf, 0) < 0 && errno == ECONNREFUSED) verdict = "refused";
  }
  close(fd);
  return verdict;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"antsar_rogue: a stranger on an antsar run's domain (security tests)"};
  int domain = 0, seconds = 5, as_first = 0, victim = 1;
  std::string secure, identity, interface_name = "lo", peer = "127.0.0.1";
  app.add_option("--domain", domain, "the run's DDS domain")->required()->check(CLI::Range(0, 230));
  app.add_option("--seconds", seconds, "how long to try")->check(CLI::Range(1, 600));
  app.add_option("--secure", secure, "a certs folder (none: no certificate at all)");
  app.add_option("--identity", identity, "the identity of --secure to hold (e.g. agent-0)");
  app.add_option("--as", as_first, "the agent process whose partition it writes as its own (first id)");
  app.add_option("--victim", victim, "the agent process (first id) whose moves and pheromone it goes for");
  bool listen_only = false;
  int enough = 0;
  app.add_option("--enough", enough,
                 "stop early once the flood writer has written this many samples while matched (0: run --seconds)");
  app.add_flag("--listen-only", listen_only, "only read: write nothing (a control that must not disturb the run)");
  app.add_option("--interface", interface_name, "the network interface it uses (inside a test's namespace)");
  app.add_option("--peer", peer, "the address it asks the world's and the relay's ports at");
  std::vector<int> knocks;
  app.add_option("--knock", knocks, "first send one plain datagram to --peer at each of these ports")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  CLI11_PARSE(app, argc, argv);

  json out;
  for (int port : knocks) out["knock"][std::to_string(port)] = knock(peer, port);

  dds::ConfigOptions c;
  c.discovery = dds::Discovery::Star;
  c.hubs = 2;  // the world's and the relay's ports, like an agent process
  c.interface_name = interface_name;
  c.peer = peer;
  if (!secure.empty()) {
    const security::IdentityFiles f = security::files_of(secure, identity);
    c.security = {f.ca, f.cert, f.key, f.governance, f.permissions};
  }
  std::optional<dds::Participant> p;
  try {
    p.emplace(domain, dds::config_xml(c));
    out["participant"] = {{"created", true}};
  } catch (const dds::Error& e) {
    out["participant"] = refused(e);
    std::printf("%s\n", out.dump().c_str());
    return 0;
  }
  Listener<antsar_Delivery> own_pheromone(*p, emu::delivery_partition(as_first)),
      victim_pheromone(*p, emu::delivery_partition(victim));
  Listener<antsar_WorldTick> ticks(*p, "");
  Listener<antsar_Orders> orders_heard(*p, "");
  Listener<antsar_Orders> world_orders_heard(*p, emu::kWorldOrders);  // the relay's to the world alone
  Forger<antsar_Orders> orders(*p, "");
  Forger<antsar_Move> victim_moves(*p, emu::sender_partition(victim)), own_moves(*p, emu::sender_partition(as_first));
  Forger<antsar_Delivery> flood(*p, emu::sender_partition(as_first));

  std::vector<uint16_t> everyone(1000);
  for (size_t i = 0; i < everyone.size(); ++i) everyone[i] = static_cast<uint16_t>(i);
  const emu::WireEntries entries(std::vector<PheromoneEntry>(64, PheromoneEntry{1, 100.0f}));
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  int32_t tick = 0;
  uint64_t flooded_matched = 0;  // flood samples written while a reader was matched
  while (std::chrono::steady_clock::now() < end && (enough == 0 || flooded_matched < static_cast<uint64_t>(enough))) {
    const bool heard = flood.writer && flood.writer->matched().current > 0;
    own_pheromone.poll();
    victim_pheromone.poll();
    ticks.poll();
    orders_heard.poll();
    world_orders_heard.poll();
    for (int k = 0; k < (listen_only ? 0 : 20); ++k, ++tick) {
      antsar_Orders o{};
      o.tick = tick;
      o.phase = 3;  // done
      dds::borrow(o.stop, everyone);
      orders.write(o);
      antsar_Move m{};
      m.id = static_cast<uint16_t>(victim);
      m.tick = tick;
      m.dir = 1;
      victim_moves.write(m);
      own_moves.write(m);  // another process's agent, from its own partition
      std::vector<antsar_Pheromone> batch(1);
      batch[0].sender = static_cast<uint16_t>(as_first);
      batch[0].tick = tick;
      batch[0].receiver = dds::kBroadcast;
      emu::set_range(batch[0], 0, entries.size());
      antsar_Delivery d{};
      d.tick = tick;
      d.first = static_cast<uint16_t>(as_first);
      dds::borrow(d.messages, batch);
      entries.lend(d);
      flood.write(d);
      flooded_matched += heard;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  out["read_own_pheromone"] = own_pheromone.report();
  out["read_victim_pheromone"] = victim_pheromone.report();
  out["read_ticks"] = ticks.report();
  out["read_orders"] = orders_heard.report();
  out["read_world_orders"] = world_orders_heard.report();
  out["publish_orders"] = orders.report();
  out["publish_victim_moves"] = victim_moves.report();
  out["publish_moves_for_victim_as_own"] = own_moves.report();
  out["flood"] = flood.report();
  out["flood"]["written_while_matched"] = flooded_matched;
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
