// antsar_dds_probe: how long N processes on this host take to discover
// each other with the project's Cyclone configuration.
//
// For each N it forks N children (before creating any DDS entity itself).
// Each child waits for a common start signal, creates a participant, one
// topic, one writer and one reader, and reports (over a pipe) the moment
// its writer and its reader have both matched all N readers / writers
// (its own included), with its RSS and thread count. Children keep running
// until every child has reported (the others still have to match them),
// then the parent SIGKILLs and reaps each child by pid.
//
//   antsar_dds_probe [-n 10,50,100] [--domain 200] [--timeout 120]
//                    [--config FILE] [--unicast | --star] [--internal XML]
//                    [--domain-xml XML] [--loss PERMILLE] [--hb "100 ms"]
//                    [--print-config]
//   antsar_dds_probe --rtt K [--loss PERMILLE] [--hb "100 ms"] [--domain D]
//
// Output: one table row per N: N, seconds until all matched (the last
// child), median child, mean and max RSS per process (MB), threads.
// --rtt: K sequential reliable request/echo round trips between two
// processes (a lockstep tick in miniature), mean / median / p90 / max.
//
// Measured on the 2-core development machine (other work running at the
// same time, so +-30 %), idl/cyclonedds.xml as committed:
//
//      N  all matched  median   RSS/process  threads
//     10     0.03 s    0.02 s     5.0 MB        6
//     50     0.9  s    0.9  s     6.1 MB        6
//    100     3.1-4.4 s 2.8-3.7 s  7.5 MB        6
//
// For comparison at N = 100, same hour: lo multicast with Cyclone's
// defaults otherwise (delivery queue 256, heartbeat 100 ms) 9.7-11.3 s
// with 4-5e5 receive-buffer drops per run; --unicast (peers 127.0.0.1,
// otherwise tuned) 7.0 s; MultipleReceiveThreads true 30-60 % slower.
// --star (what antsar run uses: child 0 the hub, the others ask only its
// port and never discover each other), 2026-12-16: N = 10, 50, 100 all
// matched in 0.10, 0.63, 1.32 s; the same hour all-to-all multicast took
// 19.8 s for 100 (children are forked, not exec'd: no start-up cost here).
// --rtt 300 --loss 100: mean 177 ms / p90 1 s at heartbeat 500 ms,
// 16 ms / p90 0.1 s at 50 ms (what config_xml(loss > 0) uses); 0.05 ms
// without loss.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "launcher/dds/dds.h"
#include "launcher/dds/topics.h"

namespace {

using antsar::dds::ConfigOptions;
using antsar::dds::Participant;
using antsar::dds::Qos;
using antsar::dds::Reader;
using antsar::dds::Topic;
using antsar::dds::Writer;

struct Report {  // < PIPE_BUF: written atomically
  int32_t index;
  int32_t ok;  // 1: matched all, 0: timed out, -1: error
  int64_t done_ns;  // CLOCK_MONOTONIC (system-wide)
  int64_t start_ns;
  int64_t rss_kb;
  int32_t threads;
  int32_t pad;
};

int64_t mono_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void self_status(int64_t& rss_kb, int32_t& threads) {
  std::ifstream f("/proc/self/status");
  std::string line;
  rss_kb = 0;
  threads = 0;
  while (std::getline(f, line)) {
    if (line.rfind("VmRSS:", 0) == 0) rss_kb = std::atoll(line.c_str() + 6);
    if (line.rfind("Threads:", 0) == 0) threads = std::atoi(line.c_str() + 8);
  }
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::runtime_error("config has no '" + from + "'");
  s.replace(pos, from.size(), to);
  return s;
}

// The documented unicast alternative: no multicast, participant indices,
// peer 127.0.0.1 (port probing over indices 0..max).
std::string unicast_variant(std::string xml, int n) {
  xml = replace_once(xml, "<AllowMulticast>true</AllowMulticast>", "<AllowMulticast>false</AllowMulticast>");
  xml = replace_once(xml, R"(multicast="true")", R"(multicast="false")");
  xml = replace_once(xml, "<ParticipantIndex>none</ParticipantIndex>",
                     "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>" +
                         std::to_string(n + 5) +
                         "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>");
  // Unicast ports are 7400 + gain * domain + 10 + 2 * index: restore the
  // standard gain so indices up to 115 stay within the domain's range
  // (then use a domain id <= 101 to stay below the ephemeral ports).
  xml = replace_once(xml, "<DomainGain>100</DomainGain>", "<DomainGain>250</DomainGain>");
  return xml;
}

// A child matches `n` readers and writers (its own included), then reports;
// ready_fd >= 0 (a star's hub): one byte there once its participant exists.
[[noreturn]] void child_main(int index, int n, dds_domainid_t domain, const std::string& xml,
                             int go_fd, int report_fd, double timeout_s, int ready_fd = -1) {
  Report r{};
  r.index = index;
  char c;
  while (read(go_fd, &c, 1) < 0 && errno == EINTR) {
  }  // EOF: the parent closed the write end: start
  close(go_fd);
  r.start_ns = mono_ns();
  try {
    Participant p(domain, xml);
    if (ready_fd >= 0) {
      (void)!write(ready_fd, "r", 1);
      close(ready_fd);
    }
    Topic<antsar_Move> t(p, "antsar_probe");
    const Qos q = Qos().reliable().keep_last(1);
    Writer<antsar_Move> w(p, t, q);
    Reader<antsar_Move> rd(p, t, q);
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                               std::chrono::duration<double>(timeout_s));
    auto nap = std::chrono::milliseconds(1);
    r.ok = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (w.matched().current >= static_cast<uint32_t>(n) &&
          rd.matched().current >= static_cast<uint32_t>(n)) {
        r.ok = 1;
        break;
      }
      std::this_thread::sleep_for(nap);
      nap = std::min(nap * 2, std::chrono::milliseconds(10));
    }
    r.done_ns = mono_ns();
    self_status(r.rss_kb, r.threads);
    (void)!write(report_fd, &r, sizeof r);
    for (;;) ::pause();  // keep serving the others until SIGKILLed
  } catch (const std::exception& e) {
    std::fprintf(stderr, "child %d: %s\n", index, e.what());
    r.ok = -1;
    r.done_ns = mono_ns();
    (void)!write(report_fd, &r, sizeof r);
  }
  for (;;) ::pause();
}

struct Row {
  int n = 0;
  int reported = 0, ok = 0;
  double all_s = -1, median_s = -1, max_start_s = 0;
  double rss_mean_mb = 0, rss_max_mb = 0;
  int threads = 0;
};

// hub_xml non-empty: star discovery, child 0 the hub (started first and
// waited for), the others asking only it; the hub must match all n, each
// other child 2 (itself and the hub).
Row run(int n, dds_domainid_t domain, const std::string& xml, double timeout_s, const std::string& hub_xml = "") {
  int go[2], rep[2];
  if (pipe(go) != 0 || pipe(rep) != 0) throw std::runtime_error("pipe");
  std::vector<pid_t> pids;
  std::fflush(nullptr);
  const bool star = !hub_xml.empty();
  if (star) {
    int hub_go[2], ready[2];
    if (pipe(hub_go) != 0 || pipe(ready) != 0) throw std::runtime_error("pipe");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork");
    if (pid == 0) {
      close(hub_go[1]);
      close(ready[0]);
      close(go[0]);
      close(go[1]);
      close(rep[0]);
      child_main(0, n, domain, hub_xml, hub_go[0], rep[1], timeout_s, ready[1]);
    }
    pids.push_back(pid);
    close(hub_go[0]);
    close(hub_go[1]);  // the hub starts now
    close(ready[1]);
    pollfd pfd{ready[0], POLLIN, 0};
    char c;
    if (poll(&pfd, 1, 10000) <= 0 || read(ready[0], &c, 1) != 1) std::fprintf(stderr, "probe: the hub did not start\n");
    close(ready[0]);
  }
  for (int i = star ? 1 : 0; i < n; ++i) {
    const pid_t pid = fork();
    if (pid < 0) {
      std::perror("fork");
      break;
    }
    if (pid == 0) {
      close(go[1]);
      close(rep[0]);
      child_main(i, star ? 2 : n, domain, xml, go[0], rep[1], timeout_s);
    }
    pids.push_back(pid);
  }
  close(go[0]);
  close(rep[1]);
  const int64_t t0 = mono_ns();
  close(go[1]);  // start signal: every child's read() returns EOF

  std::vector<Report> reports;
  const int64_t deadline = t0 + static_cast<int64_t>((timeout_s + 10) * 1e9);
  while (static_cast<int>(reports.size()) < static_cast<int>(pids.size())) {
    const int64_t left_ms = (deadline - mono_ns()) / 1000000;
    if (left_ms <= 0) break;
    pollfd pfd{rep[0], POLLIN, 0};
    const int pr = poll(&pfd, 1, static_cast<int>(std::min<int64_t>(left_ms, 1000)));
    if (pr < 0 && errno == EINTR) continue;
    if (pr <= 0) continue;
    Report r;
    const ssize_t got = read(rep[0], &r, sizeof r);
    if (got == static_cast<ssize_t>(sizeof r))
      reports.push_back(r);
    else if (got == 0)
      break;  // all children gone
  }
  close(rep[0]);
  for (pid_t pid : pids) kill(pid, SIGKILL);
  for (pid_t pid : pids) {
    int st;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
  }

  Row row;
  row.n = n;
  row.reported = static_cast<int>(reports.size());
  std::vector<double> done;
  double rss_sum = 0;
  for (const Report& r : reports) {
    if (r.ok == 1) {
      ++row.ok;
      done.push_back((r.done_ns - t0) * 1e-9);
    }
    row.max_start_s = std::max(row.max_start_s, (r.start_ns - t0) * 1e-9);
    rss_sum += r.rss_kb / 1024.0;
    row.rss_max_mb = std::max(row.rss_max_mb, r.rss_kb / 1024.0);
    row.threads = std::max(row.threads, static_cast<int>(r.threads));
  }
  if (!reports.empty()) row.rss_mean_mb = rss_sum / reports.size();
  std::sort(done.begin(), done.end());
  if (row.ok == n) row.all_s = done.back();
  if (!done.empty()) row.median_s = done[done.size() / 2];
  return row;
}

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> r;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ',')) r.push_back(std::stoi(x));
  return r;
}

// --rtt: the child echoes every Command on "antsar_probe_ping" back on
// "antsar_probe_pong"; the parent times K sequential round trips.
int rtt(int k, dds_domainid_t domain, const std::string& xml) {
  const Qos q = Qos().reliable(DDS_SECS(1)).keep_all();
  int ready[2];
  if (pipe(ready) != 0) return 1;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    try {
      Participant p(domain, xml);
      Topic<antsar_Move> tping(p, "antsar_probe_ping"), tpong(p, "antsar_probe_pong");
      Reader<antsar_Move> in(p, tping, q);
      Writer<antsar_Move> out(p, tpong, q);
      (void)!write(ready[1], "R", 1);
      for (;;) {
        in.wait_for(std::chrono::seconds(1));
        in.take([&](const antsar_Move& c, const antsar::dds::SampleInfo&) { out.write(c); });
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "echo child: %s\n", e.what());
    }
    _exit(1);
  }
  close(ready[1]);
  char c;
  (void)!read(ready[0], &c, 1);
  close(ready[0]);
  int rc = 0;
  {
    Participant p(domain, xml);
    Topic<antsar_Move> tping(p, "antsar_probe_ping"), tpong(p, "antsar_probe_pong");
    Writer<antsar_Move> out(p, tping, q);
    Reader<antsar_Move> in(p, tpong, q);
    if (!out.wait_for_readers(1, std::chrono::seconds(30)) ||
        !in.wait_for_writers(1, std::chrono::seconds(30))) {
      std::fprintf(stderr, "rtt: no match\n");
      rc = 1;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      std::vector<double> ms;
      for (int i = 0; i < k; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        out.write(antsar_Move{0, 0, i, 0, 0.0, 0});
        bool got = false;
        while (!got && in.wait_for(std::chrono::seconds(10)))
          in.take([&](const antsar_Move& x, const antsar::dds::SampleInfo&) { got = got || x.tick == i; });
        if (!got) {
          std::fprintf(stderr, "rtt: round %d lost\n", i);
          rc = 1;
          break;
        }
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      if (!ms.empty()) {
        double sum = 0;
        for (double x : ms) sum += x;
        std::sort(ms.begin(), ms.end());
        std::printf("%6s %10s %10s %10s %10s\n", "rounds", "mean_ms", "median_ms", "p90_ms", "max_ms");
        std::printf("%6zu %10.2f %10.2f %10.2f %10.2f\n", ms.size(), sum / ms.size(), ms[ms.size() / 2],
                    ms[ms.size() * 9 / 10], ms.back());
      }
    }
  }
  kill(pid, SIGKILL);
  int st;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return rc;
}

void usage() {
  std::fprintf(stderr,
               "usage: antsar_dds_probe [-n 10,50,100] [--domain 200] [--timeout 120]\n"
               "       [--config FILE] [--unicast | --star] [--internal XML] [--domain-xml XML]\n"
               "       [--loss PERMILLE] [--hb \"100 ms\"] [--print-config]\n"
               "       antsar_dds_probe --rtt K [--loss PERMILLE] [--hb \"100 ms\"] [--domain D]\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> ns{10, 50, 100};
  dds_domainid_t domain = 200;
  bool domain_given = false;
  double timeout_s = 120;
  std::string config_file, internal, domain_xml, hb;
  bool unicast = false, print_config = false, star = false;
  int loss = 0, rtt_rounds = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-n") ns = parse_list(next());
    else if (a == "--domain") domain = std::stoi(next()), domain_given = true;
    else if (a == "--timeout") timeout_s = std::stod(next());
    else if (a == "--config") config_file = next();
    else if (a == "--unicast") unicast = true;
    else if (a == "--star") star = true;
    else if (a == "--internal") internal = next();
    else if (a == "--domain-xml") domain_xml = next();
    else if (a == "--print-config") print_config = true;
    else if (a == "--loss") loss = std::stoi(next());
    else if (a == "--hb") hb = next();
    else if (a == "--rtt") rtt_rounds = std::stoi(next());
    else {
      usage();
      return 2;
    }
  }

  if (rtt_rounds > 0) {
    ConfigOptions o;
    o.permille_loss = loss;
    o.heartbeat_interval = hb;
    o.extra_internal_xml = internal;
    o.extra_domain_xml = domain_xml;
    std::printf("# antsar_dds_probe --rtt: loss %d permille, heartbeat %s\n", loss,
                hb.empty() ? "default" : hb.c_str());
    return rtt(rtt_rounds, domain, antsar::dds::config_xml(o));
  }
  if (unicast && !domain_given) domain = 60;
  std::printf("# antsar_dds_probe: %u cores, config %s%s\n", std::thread::hardware_concurrency(),
              config_file.empty() ? "embedded idl/cyclonedds.xml" : config_file.c_str(),
              unicast ? " (unicast variant)" : star ? " (star: child 0 the hub, the others ask only it)" : "");
  std::printf("%6s %10s %10s %10s %10s %8s %8s\n", "N", "all_s", "median_s", "rss_mb", "rss_max", "threads",
              "matched");
  std::fflush(stdout);
  int failures = 0;
  for (size_t k = 0; k < ns.size(); ++k) {
    const int n = ns[k];
    std::string xml;
    if (!config_file.empty()) {
      std::ifstream f(config_file);
      std::stringstream s;
      s << f.rdbuf();
      xml = s.str();
    } else {
      ConfigOptions o;
      o.extra_internal_xml = internal;
      o.extra_domain_xml = domain_xml;
      o.permille_loss = loss;
      o.heartbeat_interval = hb;
      xml = antsar::dds::config_xml(o);
    }
    if (unicast) xml = unicast_variant(xml, n);
    std::string hub_xml;
    if (star) {  // what antsar run uses: launcher/dds/config.h, Discovery::Star
      ConfigOptions o;
      o.extra_internal_xml = internal;
      o.extra_domain_xml = domain_xml;
      o.permille_loss = loss;
      o.heartbeat_interval = hb;
      o.discovery = antsar::dds::Discovery::Star;
      o.hubs = 1;
      o.hub_index = 0;
      hub_xml = antsar::dds::config_xml(o);
      o.hub_index = -1;
      xml = antsar::dds::config_xml(o);
    }
    if (print_config && k == 0) std::printf("%s\n", xml.c_str());
    // A fresh domain id per run: no stale peers from the previous one.
    const Row row = run(n, domain + static_cast<dds_domainid_t>(k), xml, timeout_s, hub_xml);
    char all[32];
    if (row.all_s >= 0)
      std::snprintf(all, sizeof all, "%.2f", row.all_s);
    else
      std::snprintf(all, sizeof all, ">%.0f", timeout_s);
    std::printf("%6d %10s %10.2f %10.1f %10.1f %8d %5d/%d\n", row.n, all, row.median_s, row.rss_mean_mb,
                row.rss_max_mb, row.threads, row.ok, row.n);
    std::fflush(stdout);
    if (row.ok != n) ++failures;
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  return failures == 0 ? 0 : 1;
}
