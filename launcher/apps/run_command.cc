#include "launcher/apps/run_command.h"

#include <charconv>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "launcher/process/child_process.h"
#include "launcher/process/domain_claim.h"
#include "launcher/process/exit_codes.h"
#include "launcher/process/network.h"
#include "launcher/sim/scenario_options.h"
#include "launcher/security/pki.h"
#include "launcher/security/policy.h"
#include "launcher/sim/svg.h"
#include "world/text_file.h"

namespace antsar {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile sig_atomic_t g_stop = 0;
void on_signal(int sig) { g_stop = sig; }

struct RunSettings {
  std::string clock = "lockstep";
  int tick_ms = 100;
  int timeout_ms = 5000;
  int startup_ms = 120000;
  int per_process = 1;
  int domain = -1;
  double loss = 0, duplicate = 0;
  int delay_ms = 0, jitter_ms = 0;
  uint64_t fault_seed = 1;
  int dds_loss = 0;
  int dds_copies = 0;  // copies of each lockstep sample (0: ProcessOptions::auto_copies)
  std::vector<std::string> crashes;  // "AGENT@TICK"
  std::vector<std::string> stalls;   // "AGENT@TICK"
  std::vector<std::string> late;     // "AGENT@MS": its process starts MS ms after the others
  std::string json, svg, log_dir;
  bool quiet = false;
  int wall_timeout_s = 0;
  int heartbeat_ms = 0;
  int spdp_ms = 0;  // Cyclone SPDP interval (0: 250 ms with a relay restart to come, else 1 s under loss, else 5 s)
  std::string discovery = "star";
  std::string secure;  // DDS Security: the folder antsar certs wrote
  std::string roles = "all";  // which of the run's processes this launcher starts
  std::string interface_name = "lo";  // the one network interface of the run's DDS
  std::string peers;  // star: where the world and the relay are asked (empty: the interface's address)
  bool dry_run = false;  // check everything, print what would start, start nothing
  uint64_t run_id = 0;        // 0: one of its own (a run with every role here)
};

// "A-B" or "A" (whole numbers, A <= B < 65536): the pair, else nullopt.
std::optional<std::pair<int, int>> parse_agent_range(const std::string& v) {
  const auto dash = v.find('-');
  const std::string a = v.substr(0, dash), b = dash == std::string::npos ? a : v.substr(dash + 1);
  const auto whole = [](const std::string& x) {
    return !x.empty() && x.size() <= 5 && x.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!whole(a) || !whole(b)) return std::nullopt;
  const int lo = std::stoi(a), hi = std::stoi(b);
  if (lo > hi || hi > 65535) return std::nullopt;
  return std::make_pair(lo, hi);
}

// The parts of a run one launcher starts (--roles): the world, the relay,
// and the agent processes of ids agents_lo..agents_hi (none: lo > hi).
struct Roles {
  bool world = true, relay = true;
  int agents_lo = 0, agents_hi = -1;
  bool all = true;  // every part (agents_hi set to the team's last id)
};

// Parses "all" or a comma list of world, relay, agents and agents=A-B for a
// team of `agents` in processes of `per`: a range must be whole processes.
Roles parse_roles(const std::string& text, int agents, int per) {
  Roles r;
  r.agents_hi = agents - 1;
  if (text == "all") return r;
  r = Roles{false, false, 0, -1, false};
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    if (part == "world") r.world = true;
    else if (part == "relay") r.relay = true;
    else if (part == "agents") r.agents_lo = 0, r.agents_hi = agents - 1;
    else if (part.rfind("agents=", 0) == 0) {
      const auto f = parse_agent_range(part.substr(7));
      if (!f) throw std::invalid_argument("--roles " + part + ": expected agents=FIRST-LAST (or agents=ID)");
      r.agents_lo = f->first;
      r.agents_hi = f->second;
      if (r.agents_hi >= agents)
        throw std::invalid_argument("--roles " + part + ": no agent " + std::to_string(r.agents_hi) + " in a team of " +
                                    std::to_string(agents));
      if (r.agents_lo % per != 0 || ((r.agents_hi + 1) % per != 0 && r.agents_hi != agents - 1))
        throw std::invalid_argument("--roles " + part + ": not whole agent processes of " + std::to_string(per) +
                                    " agents (--agents-per-process)");
    } else {
      throw std::invalid_argument("--roles: unknown role '" + part + "' (world, relay, agents, agents=FIRST-LAST, or all)");
    }
  }
  r.all = r.world && r.relay && r.agents_lo == 0 && r.agents_hi == agents - 1;
  return r;
}

// A fault's target: AGENT@TICK.
struct AgentAtTick {
  int agent = 0;
  int64_t tick = 0;
};
// nullopt unless both are whole numbers, the agent 0..65535 and the tick >= 1.
std::optional<AgentAtTick> parse_agent_at_tick(const std::string& v);

// Writes a result JSON whole; a failure is said on stderr (the run's own
// outcome is the exit code).
void write_result(const std::string& path, const nlohmann::json& j) {
  try {
    write_text_file(path, j.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "antsar run: %s\n", e.what());
  }
}

// Adds what only the launcher sees (the children's CPU time and peak RSS) to
// the result JSON under emulation.launcher.
void add_process_figures(const std::string& json_file, const std::vector<Child>& kids, double wall) {
  std::ifstream in(json_file);
  if (!in) return;
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception&) {
    return;
  }
  double cpu = 0, rss_max = 0, rss_sum = 0, world_rss = 0;
  int agents = 0;
  for (const Child& c : kids) {
    const double t = c.usage.ru_utime.tv_sec + c.usage.ru_utime.tv_usec * 1e-6 + c.usage.ru_stime.tv_sec +
                     c.usage.ru_stime.tv_usec * 1e-6;
    cpu += t;
    const double mb = c.usage.ru_maxrss / 1024.0;
    if (c.name == "world") world_rss = mb;
    if (c.name.rfind("agents", 0) == 0) {
      rss_max = std::max(rss_max, mb);
      rss_sum += mb;
      ++agents;
    }
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  j["emulation"]["launcher"] = {{"wall_seconds", wall},
                                {"cpu_seconds", cpu},
                                {"cpu_share", wall > 0 ? cpu / (wall * cores) : 0.0},
                                {"cores", cores},
                                {"agent_process_rss_mb_max", rss_max},
                                {"agent_process_rss_mb_mean", agents ? rss_sum / agents : 0.0},
                                {"world_rss_mb", world_rss}};
  write_result(json_file, j);
}

std::optional<AgentAtTick> parse_agent_at_tick(const std::string& v) {
  const auto at = v.find('@');
  if (at == std::string::npos) return std::nullopt;
  AgentAtTick f;
  const char* end = v.data() + v.size();
  const auto a = std::from_chars(v.data(), v.data() + at, f.agent);
  const auto t = std::from_chars(v.data() + at + 1, end, f.tick);
  if (a.ec != std::errc() || a.ptr != v.data() + at || t.ec != std::errc() || t.ptr != end) return std::nullopt;
  if (f.agent < 0 || f.agent > 65535 || f.tick < 1) return std::nullopt;
  return f;
}

// One launcher's part of an emulation run, from its checks to its exit code:
// every check is made before anything starts (faults, identities, roles);
// then the run folder, the processes in stages (world, relay, agents), the
// watch over them (deaths told to the world, restarts, deadlines) and the
// ending (every child ended, the result or the reason, the folder).
class Launch {
 public:
  // Checks the run (throws std::invalid_argument naming the flag).
  Launch(const Scenario& scenario, const RunSettings& rs);
  // Starts the run's processes, watches them and returns the exit code.
  int run();

 private:
  // Agent processes started late (--late-start), when their time comes.
  struct Deferred {
    Clock::time_point at;
    std::string name;
    std::vector<std::string> args;
    std::string log;
    int first, last;
  };
  // `unit` names the number after @: a TICK (within max_ticks) or MS.
  std::vector<AgentAtTick> faults_of(const std::vector<std::string>& list, const char* flag,
                                     const char* unit = "TICK") const;
  void check_identities();
  int dry_run() const;
  void prepare();
  std::vector<std::string> with(const std::string& exe, const std::vector<std::string>& extra) const;
  bool stage(const std::string& name, std::vector<std::string> args, const std::string& log);
  void start();
  Deferred agent_process(int p) const;
  void spawn_child(const std::string& name, const std::vector<std::string>& args, const std::string& log, int first,
                   int last);
  void watch();
  void take_ended();
  void respawn(size_t k);
  int restarts_left(int first, int last);
  int relay_restarts_left() const;
  std::string refused_why(const Child& c) const;
  int died(const char* name, const std::string& role, int status) const;
  int finish();

  const Scenario& scenario_;
  const RunSettings& rs_;
  std::vector<AgentAtTick> crashes_, stalls_, late_;  // late_: (agent, milliseconds)
  int agents_, per_, processes_, heartbeat_ms_;
  std::string secure_dir_;
  Roles roles_;
  std::string address_;
  pid_t me_ = 0;
  DomainClaim claim_;
  int domain_ = -1;
  uint64_t run_id_ = 0;
  std::string dir_, scenario_file_, json_file_, summary_file_, logs_, bin_, deaths_file_;
  std::vector<std::string> common_;
  std::vector<Child> kids_;
  std::vector<Deferred> later_;
  bool started_all_ = false;
  Clock::time_point started_{};
  int world_status_ = -1, relay_status_ = -1;
  bool interrupted_ = false, timed_out_ = false, relay_died_ = false, stuck_ = false, world_died_ = false;
  std::string refused_;  // a secured process that refused its identity: the run does not start
  // Restart faults: how many times the process of agents first.. was
  // started again, and the children to start again now.
  std::map<int, int> respawned_;
  int relay_respawned_ = 0;  // relays started again (restart relay faults)
  std::vector<size_t> restart_;
};

Launch::Launch(const Scenario& scenario, const RunSettings& rs)
    : scenario_(scenario),
      rs_(rs),
      agents_(scenario.agents),
      per_(std::max(1, rs.per_process)),
      processes_((agents_ + per_ - 1) / per_),
      // Several agents per process mean few participants but large Delivery
      // samples: a short heartbeat repairs their lost fragments sooner (600
      // agents in 30 processes: 1.5 -> 4.7 ticks/s), while one process per
      // agent discovers faster with the shipped 500 ms (100 processes: 5.8
      // vs 9.3 s). Under --dds-loss the configuration's own fast repair
      // (1 ms) is faster.
      heartbeat_ms_(rs.heartbeat_ms > 0 ? rs.heartbeat_ms : (per_ > 1 && rs.dds_loss == 0 ? 50 : 0)) {
  (void)scenario_grid(scenario);  // a bad maze or cell fails here, with its reason
  // Faults name agents and ticks of this run: parsed and checked once,
  // before anything starts.
  crashes_ = faults_of(rs.crashes, "--crash");
  stalls_ = faults_of(rs.stalls, "--stall");
  late_ = faults_of(rs.late, "--late-start", "MS");
  check_identities();
  roles_ = parse_roles(rs.roles, agents_, per_);
  if (!roles_.all && (rs.domain < 0 || rs.run_id == 0))
    throw std::invalid_argument("--roles " + rs.roles +
                                ": a run split over launchers needs the same --domain and --run-id in every one");
}

std::vector<AgentAtTick> Launch::faults_of(const std::vector<std::string>& list, const char* flag,
                                           const char* unit) const {
  const bool ticks = std::string(unit) == "TICK";
  std::vector<AgentAtTick> out;
  for (const std::string& c : list) {
    const auto f = parse_agent_at_tick(c);
    if (!f) throw std::invalid_argument(std::string(flag) + ": expected AGENT@" + unit + ", got '" + c + "'");
    if (f->agent >= agents_)
      throw std::invalid_argument(std::string(flag) + " " + c + ": no agent " + std::to_string(f->agent) +
                                  " in a team of " + std::to_string(agents_) + " (ids 0.." +
                                  std::to_string(agents_ - 1) + ")");
    if (ticks && f->tick > scenario_.max_ticks)
      throw std::invalid_argument(std::string(flag) + " " + c + ": tick " + std::to_string(f->tick) +
                                  " is past max_ticks " + std::to_string(scenario_.max_ticks));
    out.push_back(*f);
  }
  return out;
}

// Every identity the run needs, checked before anything starts: a bad one
// names its process, file and reason, and nothing runs.
void Launch::check_identities() {
  if (rs_.secure.empty()) return;
  secure_dir_ = fs::absolute(rs_.secure).string();
  const auto now = static_cast<int64_t>(std::time(nullptr));
  const auto check = [&](const std::string& process, const std::string& identity) {
    try {
      security::check_files(security::files_of(secure_dir_, identity), now);
    } catch (const security::PkiError& e) {
      throw std::invalid_argument("--secure: the " + process + " cannot join: " + e.what());
    }
  };
  check("world", "world");
  check("relay", "relay");
  for (int first = 0; first < agents_; first += per_)
    check("agent process " + std::to_string(first) + "-" + std::to_string(std::min(agents_, first + per_) - 1),
          security::agent_identity_in(secure_dir_, first));
}

// What this launcher would start; the interface is the host's where it will
// run (a container's, a node's), so it is not looked up here.
int Launch::dry_run() const {
  std::string parts;
  if (roles_.world) parts += "world, ";
  if (roles_.relay) parts += "relay, ";
  if (roles_.agents_lo <= roles_.agents_hi)
    parts += "agents " + std::to_string(roles_.agents_lo) + "-" + std::to_string(roles_.agents_hi) + " (" +
             std::to_string((roles_.agents_hi - roles_.agents_lo) / per_ + 1) + " processes), ";
  if (parts.size() >= 2) parts.resize(parts.size() - 2);  // the last ", "
  std::printf("antsar run --dry-run: would start %s of a run of %d agents in %d processes; domain %s; run id %s; "
              "interface %s; %s discovery%s%s\n",
              parts.empty() ? "nothing" : parts.c_str(), agents_, processes_,
              rs_.domain < 0 ? "the first free one" : std::to_string(rs_.domain).c_str(),
              rs_.run_id == 0 ? "its own" : std::to_string(rs_.run_id).c_str(), rs_.interface_name.c_str(),
              rs_.discovery.c_str(), rs_.peers.empty() ? "" : ", hubs asked at ", rs_.peers.c_str());
  return 0;
}

// The domain, the run id, the run folder and the arguments every process
// gets.
void Launch::prepare() {
  address_ = ipv4_of_interface(rs_.interface_name);  // throws, naming the interfaces there are
  me_ = getpid();
  // The launcher of the world holds the domain for the run; one that starts
  // only agents or the relay joins it (on this host or another).
  domain_ = rs_.domain;
  if (roles_.world) {
    claim_domain(claim_, rs_.domain);
    domain_ = claim_.domain();
  }
  run_id_ = rs_.run_id != 0 ? rs_.run_id
                            : (static_cast<uint64_t>(me_) << 32) ^
                                  static_cast<uint64_t>(Clock::now().time_since_epoch().count());
  char tmpl[] = "/tmp/antsar-run-XXXXXX";
  const char* dir_c = mkdtemp(tmpl);
  if (!dir_c) throw std::runtime_error("cannot create a run folder in /tmp");
  dir_ = dir_c;
  scenario_file_ = dir_ + "/scenario.toml";
  write_text_file(scenario_file_, scenario_toml(scenario_));
  json_file_ = rs_.json.empty() || rs_.json == "-" ? dir_ + "/result.json" : rs_.json;
  summary_file_ = dir_ + "/summary.txt";
  logs_ = rs_.log_dir.empty() ? dir_ : rs_.log_dir;
  if (!rs_.log_dir.empty()) fs::create_directories(rs_.log_dir);
  // An agent process that ends is written here ("first last") and the world
  // told by SIGUSR1: what the launcher sees is authoritative.
  deaths_file_ = dir_ + "/deaths";

  bin_ = self_dir();
  common_ = {"--scenario", scenario_file_, "--domain", std::to_string(domain_),
             "--run", std::to_string(run_id_), "--clock", rs_.clock,
             "--tick-ms", std::to_string(rs_.tick_ms), "--timeout-ms",
             std::to_string(rs_.timeout_ms), "--startup-ms", std::to_string(rs_.startup_ms),
             "--dds-loss", std::to_string(rs_.dds_loss), "--parent-pid", std::to_string(me_),
             "--processes", std::to_string(processes_), "--heartbeat-ms",
             std::to_string(heartbeat_ms_), "--discovery", rs_.discovery};
  if (!secure_dir_.empty()) common_.insert(common_.end(), {"--secure", secure_dir_});
  common_.insert(common_.end(), {"--interface", rs_.interface_name});
  // A relay started again hears of each agent process only at its next
  // SPDP (star discovery): with a relay restart to come, every 250 ms
  // instead of every 5 s.
  if (rs_.spdp_ms > 0) common_.insert(common_.end(), {"--spdp-ms", std::to_string(rs_.spdp_ms)});
  else if (relay_restarts_left() > 0) common_.insert(common_.end(), {"--spdp-ms", "250"});
  if (rs_.dds_copies > 0) common_.insert(common_.end(), {"--dds-copies", std::to_string(rs_.dds_copies)});
  if (!rs_.peers.empty()) common_.insert(common_.end(), {"--hub-address", rs_.peers});
  // Never by accident: a run off loopback says so first, quiet or not.
  if (rs_.interface_name != "lo")
    std::fprintf(stderr, "antsar run: DDS on interface %s (%s), not loopback; %s discovery%s%s\n",
                 rs_.interface_name.c_str(), address_.c_str(), rs_.discovery.c_str(),
                 rs_.discovery == "star" ? ", hubs asked at " : "",
                 rs_.discovery == "star" ? (rs_.peers.empty() ? address_ : rs_.peers).c_str() : "");
}

std::vector<std::string> Launch::with(const std::string& exe, const std::vector<std::string>& extra) const {
  std::vector<std::string> a = {bin_ + "/" + exe};
  a.insert(a.end(), common_.begin(), common_.end());
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

void Launch::spawn_child(const std::string& name, const std::vector<std::string>& args, const std::string& log,
                         int first, int last) {
  Child c;
  c.name = name;
  c.pid = spawn(args, log);
  c.first = first;
  c.last = last;
  c.log = log;
  c.args = args;
  kids_.push_back(std::move(c));
}

// One stage: its process, then its participant up (its ready file).
bool Launch::stage(const std::string& name, std::vector<std::string> args, const std::string& log) {
  const std::string ready = dir_ + "/" + name + ".ready";
  args.insert(args.end(), {"--ready-file", ready});
  spawn_child(name, args, log, -1, -1);
  return await_ready(kids_.back(), ready, rs_.startup_ms, g_stop);
}

Launch::Deferred Launch::agent_process(int p) const {
  const int first = p * per_, last = std::min(agents_, first + per_) - 1;
  std::vector<std::string> a = {"--ids", std::to_string(first) + "-" + std::to_string(last), "--loss",
                                std::to_string(rs_.loss), "--delay",
                                std::to_string(rs_.delay_ms), "--jitter", std::to_string(rs_.jitter_ms),
                                "--duplicate", std::to_string(rs_.duplicate), "--fault-seed",
                                std::to_string(rs_.fault_seed)};
  auto add_fault = [&](const std::vector<AgentAtTick>& list, const char* flag) {
    for (const AgentAtTick& f : list)
      if (f.agent >= first && f.agent <= last) a.insert(a.end(), {flag, std::to_string(f.tick)});
  };
  add_fault(crashes_, "--crash-at-tick");
  add_fault(stalls_, "--stall-at-tick");
  int64_t delay_ms = 0;
  for (const AgentAtTick& f : late_)
    if (f.agent >= first && f.agent <= last) delay_ms = std::max(delay_ms, f.tick);
  return {Clock::now() + std::chrono::milliseconds(delay_ms),
          "agents " + std::to_string(first) + "-" + std::to_string(last), with("antsar-agent", a),
          logs_ + "/agents-" + std::to_string(p) + ".log", first, last};
}

// The world, then the relay, then the agents, each stage once the one
// before has its participant up: with star discovery they are the hubs the
// agent processes ask, and an agent that asks before a hub is there would
// wait for its next periodic announcement. The world's progress goes to
// our stderr; everything else to log files.
void Launch::start() {
  // Cyclone runs ~6 threads a process and glibc gives each its own malloc
  // arena; one arena keeps an agent process about 1 MB smaller.
  setenv("MALLOC_ARENA_MAX", "1", /*overwrite=*/0);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);

  std::vector<std::string> wargs = {"--json", json_file_, "--summary", summary_file_, "--agents-per-process",
                                    std::to_string(per_), "--deaths-file", deaths_file_};
  if (!rs_.svg.empty()) wargs.insert(wargs.end(), {"--svg", rs_.svg});
  if (!rs_.quiet) wargs.push_back("--progress");
  if ((!roles_.world || stage("world", with("antsar-world", wargs), rs_.quiet ? logs_ + "/world.log" : "")) &&
      (!roles_.relay ||
       stage("relay", with("antsar-relay", {"--agents-per-process", std::to_string(per_)}), logs_ + "/relay.log")))
    started_all_ = true;
  for (int p = 0; started_all_ && p < processes_; ++p) {
    Deferred d = agent_process(p);
    if (d.first < roles_.agents_lo || d.last > roles_.agents_hi) continue;  // another launcher's
    if (d.at > Clock::now()) later_.push_back(std::move(d));
    else spawn_child(d.name, d.args, d.log, d.first, d.last);
  }
  if (!rs_.quiet)
    std::fprintf(stderr, "antsar run: %d agents in %d processes, world, relay; domain %d; logs in %s%s%s\n", agents_,
                 processes_, domain_, logs_.c_str(), roles_.all ? "" : "; this launcher: ",
                 roles_.all ? "" : rs_.roles.c_str());
  started_ = Clock::now();
  if (!started_all_ && !g_stop) {
    const Child& c = kids_.back();  // the stage that did not come up
    if (!c.ended()) {
      std::fprintf(stderr, "antsar run: error: the %s did not start its DDS participant within --startup-ms (%d ms)\n",
                   c.name.c_str(), rs_.startup_ms);
      stuck_ = true;
    }
  }
}

std::string Launch::refused_why(const Child& c) const {
  const std::string why = c.log.empty() ? "" : last_said(c.log, "refused: ");
  return "the " + c.name + " refused to start" + (why.empty() ? " (see its output above)" : ": " + why);
}

// How many more times the process of agents first..last may be started
// again (one per restart fault that can name them).
int Launch::restarts_left(int first, int last) {
  int n = 0;
  for (const FaultSpec& f : scenario_.faults) {
    bool names = false;
    for (int a = first; a <= last; ++a) names = names || f.restarts(a);
    n += names;
  }
  return n - respawned_[first];
}

// How many more times the relay may be started again: one per restart
// relay fault, whatever ended it.
int Launch::relay_restarts_left() const {
  return count_of(scenario_.faults, FaultSpec::Kind::RestartRelay) - relay_respawned_;
}

// The children that ended since the last look, each judged.
void Launch::take_ended() {
  for (auto& c : kids_) {
    if (c.done || !c.reap(WNOHANG)) continue;
    const bool clean = WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
    if (WIFEXITED(c.status) && WEXITSTATUS(c.status) == kRefusedExit) {
      refused_ = refused_why(c);
      break;
    }
    if (c.name == "world") {
      world_status_ = c.status;
    } else if (c.name == "relay" && !clean && relay_restarts_left() > 0) {
      // A restart relay fault: a new relay takes up from the state the
      // world kept (the world hears of it first, so that it hands it over).
      if (!rs_.quiet) std::fprintf(stderr, "antsar run: the relay ended (%s)\n", describe(c.status).c_str());
      std::ofstream(deaths_file_, std::ios::app) << "relay\n";
      if (roles_.world && !kids_[0].done) kill(kids_[0].pid, SIGUSR1);
      restart_.push_back(&c - kids_.data());
    } else if (c.name == "relay" && !clean) {
      // Nothing can close the chain without it: the run ends now, not at
      // the world's deadline.
      relay_status_ = c.status;
      relay_died_ = true;
    } else if (c.first >= 0 && !clean) {
      // An agent process that fails has died: the world hears it now (a
      // clean exit comes only after the world's last tick).
      std::ofstream(deaths_file_, std::ios::app) << c.first << " " << c.last << "\n";
      if (roles_.world && !kids_[0].done) kill(kids_[0].pid, SIGUSR1);  // kids_[0] is the world
      if (!rs_.quiet) std::fprintf(stderr, "antsar run: %s ended (%s)\n", c.name.c_str(), describe(c.status).c_str());
      if (restarts_left(c.first, c.last) > 0) restart_.push_back(&c - kids_.data());
    }
  }
}

// A restart fault to come for its agents: the process starts again at once
// and waits in standby until the world admits its agents (the fault's tick
// is the world's to judge). Its one-off faults are not given again.
void Launch::respawn(size_t k) {
  kids_[k].replaced = true;
  const Child old = kids_[k];
  if (old.name == "relay") {
    ++relay_respawned_;
    std::vector<std::string> args = old.args;
    args.insert(args.end(), {"--resume", std::to_string(relay_respawned_)});
    spawn_child(old.name, args, old.log, old.first, old.last);
    kids_.back().args = old.args;
    if (!rs_.quiet) std::fprintf(stderr, "antsar run: relay started again (a relay restart is scheduled)\n");
    return;
  }
  ++respawned_[old.first];
  std::vector<std::string> args;
  for (size_t i = 0; i < old.args.size(); ++i) {
    if (old.args[i] == "--crash-at-tick" || old.args[i] == "--stall-at-tick") {
      ++i;
      continue;
    }
    args.push_back(old.args[i]);
  }
  args.push_back("--rejoin");
  spawn_child(old.name, args, old.log, old.first, old.last);
  kids_.back().args = old.args;  // a later restart starts from the first command line
  if (!rs_.quiet) std::fprintf(stderr, "antsar run: %s started again (a restart is scheduled)\n", old.name.c_str());
}

// Until the world ends (or the relay dies, a start-up failed, a signal or
// the wall-clock timeout came); without the world here, until all this
// launcher started has ended (the agents and the relay end with the
// world's last tick).
void Launch::watch() {
  const auto part_done = [&] {
    return !roles_.world && later_.empty() &&
           std::all_of(kids_.begin(), kids_.end(), [](const Child& c) { return c.done; });
  };
  while (world_status_ < 0 && !relay_died_ && !stuck_ && refused_.empty() && !part_done()) {
    std::erase_if(later_, [&](const Deferred& d) {
      if (Clock::now() < d.at) return false;
      spawn_child(d.name, d.args, d.log, d.first, d.last);
      return true;
    });
    if (g_stop) {
      interrupted_ = true;
      break;
    }
    if (rs_.wall_timeout_s > 0 && Clock::now() - started_ > std::chrono::seconds(rs_.wall_timeout_s)) {
      timed_out_ = true;
      break;
    }
    take_ended();
    for (const size_t k : restart_) respawn(k);
    restart_.clear();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// A process whose death ends the run (the relay, a killed world): a result
// that says so, written like the world's, with the logs kept; exit 1.
int Launch::died(const char* name, const std::string& role, int status) const {
  std::fprintf(stderr, "antsar run: the %s died (%s); the run ends: %s died\n", name, describe(status).c_str(),
               role.c_str());
  const nlohmann::json j = {{"ok", false},
                            {"found", false},
                            {"reason", role + " died"},
                            {"emulation", {{role + "_status", describe(status)}}}};
  write_result(json_file_, j);
  if (rs_.json == "-") std::cout << j.dump(2) << "\n";
  return 1;
}

// Every child ended, then the exit code and what the user is shown.
int Launch::finish() {
  // Give the others a moment to finish their reports, then end them all.
  end_children(kids_, std::chrono::milliseconds(world_status_ >= 0 ? 3000 : 500));
  int code;
  bool never_started = false;  // its logs are kept
  if (!refused_.empty()) {
    std::fprintf(stderr, "antsar run: error: %s; every process ended\n", refused_.c_str());
    code = 2;
  } else if (relay_died_) {
    code = died("relay", "relay", relay_status_);
  } else if (stuck_) {
    code = 2;
  } else if (interrupted_ || timed_out_) {
    std::fprintf(stderr, "antsar run: %s; every process ended\n",
                 interrupted_ ? "interrupted" : "wall-clock timeout (--wall-timeout)");
    code = interrupted_ ? 130 : 1;
  } else if (!roles_.world) {
    int failed = 0, replaced = 0;
    for (const Child& c : kids_) {
      replaced += c.replaced;
      failed += !c.replaced && !(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0);
    }
    std::fprintf(stderr, "antsar run: --roles %s: %zu process(es) ended, %d of them not cleanly%s%s\n",
                 rs_.roles.c_str(), kids_.size() - static_cast<size_t>(replaced), failed,
                 replaced ? (" (and " + std::to_string(replaced) + " ended by a fault and started again)").c_str() : "",
                 failed ? "; see their logs" : "");
    code = failed ? 1 : 0;
  } else if (WIFSIGNALED(world_status_) && WTERMSIG(world_status_) == SIGKILL) {
    // Killed (a fault of the schedule, or from outside), as for the relay.
    world_died_ = true;
    code = died("world-server", "world", world_status_);
  } else if (!WIFEXITED(world_status_) || WEXITSTATUS(world_status_) > 1) {
    // Its own error line, if its output went to a file.
    const std::string why = rs_.quiet ? last_said(logs_ + "/world.log", "error: ") : "";
    const std::string where = rs_.quiet ? logs_ + "/world.log" : "its output above";
    if (WIFEXITED(world_status_) && WEXITSTATUS(world_status_) == kNotAllReadyExit) {
      // Not an error of antsar's: a process (a host) that never came.
      std::fprintf(stderr, "antsar run: the run never started%s%s; see %s\n", why.empty() ? "" : ": ", why.c_str(),
                   where.c_str());
      code = 1;
      never_started = true;
    } else {
      std::fprintf(stderr, "antsar run: error: the world-server failed (%s)%s%s; see %s\n",
                   describe(world_status_).c_str(), why.empty() ? "" : ": ", why.c_str(), where.c_str());
      code = 2;
    }
  } else {
    code = WEXITSTATUS(world_status_);
    add_process_figures(json_file_, kids_, std::chrono::duration<double>(Clock::now() - started_).count());
    if (!rs_.quiet && rs_.json != "-") std::cout << slurp(summary_file_);
    if (rs_.json == "-") std::cout << slurp(json_file_);
    if (!rs_.quiet && !rs_.svg.empty() && rs_.json != "-") std::cout << "picture:  " << rs_.svg << "\n";
  }
  // A run that failed for a scenario reason (exit 1) is an ordinary result;
  // the folder (with the logs, unless --log-dir has them) is kept only when
  // something broke.
  if (code <= 1 && !relay_died_ && !world_died_ && !never_started) fs::remove_all(dir_);
  else std::fprintf(stderr, "antsar run: run folder kept: %s\n", dir_.c_str());
  return code;
}

int Launch::run() {
  if (rs_.dry_run) return dry_run();
  prepare();
  start();
  watch();
  return finish();
}

int run_emulation(const Scenario& scenario, const RunSettings& rs) { return Launch(scenario, rs).run(); }

struct BenchSettings {
  std::vector<int> agents = {10, 25, 50, 100};
  int ticks = 300;
  int per_process = 1;
  std::string preset = "M1";
  int timeout_ms = 30000;
  int heartbeat_ms = 0;
  std::string discovery = "star";
  int repeat = 3;
  int domain = -1;  // every run's DDS domain (-1: the first free one)
  bool secure = false;  // DDS Security, with identities made for each row
};

// Bytes the loopback interface has carried so far (received; on lo every
// byte sent is received once), or -1 if /proc/net/dev does not say.
double loopback_bytes() {
  std::ifstream f("/proc/net/dev");
  for (std::string line; std::getline(f, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    name.erase(0, name.find_first_not_of(' '));
    if (name != "lo") continue;
    std::istringstream in(line.substr(colon + 1));
    double bytes = -1;
    in >> bytes;
    return bytes;
  }
  return -1;
}

// The machine's 1-minute load average (-1 if unknown): beside each row, so
// figures from different days can be compared.
double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = -1;
  return (f >> l) ? l : -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// One run of the emulation for `n` agents: its figures, or nullopt (and
// the exit code) if it failed.
struct BenchFigures {
  double discovery = 0, ticks_per_s = 0, cpu = 0, rss = 0, msgs = 0, neighbours = 0, samples = 0, wire = 0;
  int procs = 0, hovers = 0;
};
std::optional<BenchFigures> bench_once(const BenchSettings& b, int n, int& code) {
  Scenario s;
  s.preset = b.preset;
  s.agents = n;
  s.radio.walls = WallModel::Penetrable;
  s.max_ticks = b.ticks;
  RunSettings rs;
  rs.quiet = true;
  rs.per_process = b.per_process;
  rs.timeout_ms = b.timeout_ms;
  rs.heartbeat_ms = b.heartbeat_ms;
  rs.discovery = b.discovery;
  rs.domain = b.domain;
  char tmpl[] = "/tmp/antsar-bench-XXXXXX";
  const char* d = mkdtemp(tmpl);
  if (!d) throw std::runtime_error("cannot create a folder in /tmp");
  rs.json = std::string(d) + "/result.json";
  if (b.secure) {
    security::CertsOptions c;
    c.agents = n;
    c.per_process = b.per_process;
    security::write_certs(std::string(d) + "/certs", c, static_cast<int64_t>(std::time(nullptr)));
    rs.secure = std::string(d) + "/certs";
  }
  const double lo_before = loopback_bytes();
  code = run_emulation(s, rs);
  const double lo_bytes = loopback_bytes() - lo_before;
  std::ifstream in(rs.json);
  nlohmann::json j;
  const bool ok = code <= 1 && in && (in >> j) && j.contains("emulation") && j["emulation"].contains("processes");
  fs::remove_all(d);
  if (!ok) return std::nullopt;  // e.g. the relay died: a result without the emulation's figures
  const auto& e = j["emulation"];
  const double ticks = j["ticks"].get<double>();
  BenchFigures f;
  f.procs = e["processes"].get<int>();
  f.discovery = e["discovery_seconds"].get<double>();
  f.ticks_per_s = e["ticks_per_second"].get<double>();
  f.cpu = 100 * e["launcher"]["cpu_share"].get<double>();
  f.rss = e["launcher"]["agent_process_rss_mb_max"].get<double>();
  f.msgs = e["medium_samples_out"].get<double>() / (n * ticks);
  f.neighbours = e["mean_radio_neighbours"].get<double>();
  f.samples = e["deliveries"].get<double>() / (f.procs * ticks);
  f.hovers = e["hovers"].get<int>();
  f.wire = lo_before < 0 ? 0 : lo_bytes / (n * ticks);
  return f;
}

// Runs the emulation b.repeat times per team size for a fixed number of
// ticks and prints one table row of medians each.
int bench_emulation(const BenchSettings& b) {
  std::printf("# antsar bench-emulation: preset %s, penetrable walls, iAA, %d lockstep ticks, %d agent(s) per process, "
              "%s discovery, %s, median of %d run(s) per row\n",
              b.preset.c_str(), b.ticks, b.per_process, b.discovery.c_str(),
              b.secure ? "DDS Security on (authenticated, access-controlled, encrypted)" : "no DDS Security", b.repeat);
  std::printf("%7s %6s %12s %8s %14s %6s %12s %12s %12s %12s %12s %7s %6s\n", "agents", "procs", "discovery_s",
              "ticks/s", "ticks/s_range", "cpu%", "rss_mb/proc", "msgs/agent/t", "neighbours", "samples/p/t",
              "lo_B/agent/t", "hovers", "load");
  std::fflush(stdout);
  int failures = 0;
  for (int n : b.agents) {
    const double load = load_average();
    std::vector<BenchFigures> runs;
    for (int k = 0; k < b.repeat; ++k) {
      int code = 0;
      if (auto f = bench_once(b, n, code)) {
        runs.push_back(*f);
      } else {
        std::printf("%7d  run %d of %d failed (exit %d)\n", n, k + 1, b.repeat, code);
        ++failures;
      }
    }
    if (runs.empty()) continue;
    auto med = [&](double BenchFigures::*field) {
      std::vector<double> v;
      for (const auto& r : runs) v.push_back(r.*field);
      return median(v);
    };
    double lo = runs[0].ticks_per_s, hi = lo;
    int hovers = 0;
    for (const auto& r : runs) {
      lo = std::min(lo, r.ticks_per_s);
      hi = std::max(hi, r.ticks_per_s);
      hovers += r.hovers;
    }
    char range[32];
    std::snprintf(range, sizeof range, "%.1f-%.1f", lo, hi);
    std::printf("%7d %6d %12.2f %8.1f %14s %6.0f %12.1f %12.2f %12.2f %12.2f %12.0f %7d %6.2f\n", n, runs[0].procs,
                med(&BenchFigures::discovery), med(&BenchFigures::ticks_per_s), range, med(&BenchFigures::cpu),
                med(&BenchFigures::rss), med(&BenchFigures::msgs), med(&BenchFigures::neighbours),
                med(&BenchFigures::samples), med(&BenchFigures::wire), hovers, load);
    std::fflush(stdout);
  }
  std::printf("# discovery_s: start of the world until every agent and the relay matched; ticks/s: lockstep ticks\n"
              "# after that (median; ticks/s_range: slowest-fastest run); cpu%%: CPU of all processes over wall time\n"
              "# x cores; rss_mb/proc: peak RSS of the largest agent process; msgs/agent/t: pheromone messages\n"
              "# delivered per agent per tick (next to the mean number of radio neighbours); samples/p/t: DDS\n"
              "# Delivery samples per agent process per tick; lo_B/agent/t: bytes the loopback interface carried\n"
              "# during the whole run (discovery and handshakes included, and anything else on lo) per agent per\n"
              "# tick; hovers: moves that missed the lockstep deadline, all\n"
              "# runs (0 means every run is the deterministic one); load: 1-minute load average before the row.\n");
  return failures ? 1 : 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("bench-emulation",
                                 "Measure the DDS emulation at several team sizes and print a table");
  auto b = std::make_shared<BenchSettings>();
  cmd->add_option("--agents", b->agents, "team sizes, e.g. 10,25,50,100")->delimiter(',')->capture_default_str();
  cmd->add_option("--ticks", b->ticks, "lockstep ticks per run")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--agents-per-process", b->per_process, "agents sharing one process")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--preset", b->preset, "maze preset")->capture_default_str();
  cmd->add_option("--timeout-ms", b->timeout_ms, "lockstep timeout")->capture_default_str();
  cmd->add_option("--heartbeat-ms", b->heartbeat_ms, "Cyclone heartbeat interval, ms (0: the shipped config's)");
  cmd->add_option("--domain", b->domain, "DDS domain id of every run (default: the first free one)")
      ->check(CLI::Range(0, 230));
  cmd->add_option("--repeat", b->repeat, "runs per team size (the row shows medians)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--discovery", b->discovery, "star (agents discover only the world and the relay) or multicast")
      ->check(CLI::IsMember({"star", "multicast"}))->capture_default_str();
  cmd->add_flag("--secure", b->secure, "DDS Security on, with identities made for each run (antsar certs)");
  cmd->callback([b, exit_code] { *exit_code = bench_emulation(*b); });
}

void add_run_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "run", "Run one scenario as a multi-process emulation over Cyclone DDS (world, relay, one process per agent)");
  // Built-in defaults that finish in seconds on two cores (one process per
  // agent): the paper's 8 x 8 benchmark maze, 50 agents, penetrable walls.
  // Every other key keeps SPEC's default; flags and --scenario override.
  Scenario defaults;
  defaults.preset = "B8";
  defaults.agents = 50;
  defaults.radio.walls = WallModel::Penetrable;
  cmd->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a later flag wins
  auto opts = std::make_shared<ScenarioOptions>(*cmd, defaults);
  cmd->footer("Defaults differ from antsar sim's: --preset B8 --agents 50 --walls penetrable.");
  auto rs = std::make_shared<RunSettings>();
  // A smaller default team than sim: one process per agent on 2 cores.
  cmd->add_option("--clock", rs->clock, "lockstep (deterministic) or free (wall-clock ticks)")
      ->check(CLI::IsMember({"lockstep", "free"}))->capture_default_str();
  cmd->add_option("--tick-ms", rs->tick_ms, "free-run tick period, ms")->check(CLI::Range(1, 60000))->capture_default_str();
  cmd->add_option("--timeout-ms", rs->timeout_ms, "lockstep: wait this long for a missing move or message, then hover")
      ->check(CLI::Range(1, 3600000))->capture_default_str();
  cmd->add_option("--startup-ms", rs->startup_ms, "wait this long for every process to be discovered")
      ->check(CLI::Range(1, 3600000))->capture_default_str();
  cmd->add_option("--agents-per-process", rs->per_process, "agents sharing one process and participant")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--domain", rs->domain,
                  "DDS domain id (default: the first from 1 + pid % 200 that no other run on this host holds)")
      ->check(CLI::Range(0, 230));
  cmd->add_option("--loss", rs->loss, "pheromone message loss probability (transport layer)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--delay", rs->delay_ms, "pheromone message delay, ms")->check(CLI::Range(0, 600000));
  cmd->add_option("--jitter", rs->jitter_ms, "pheromone delay jitter, +- ms")->check(CLI::Range(0, 600000));
  cmd->add_option("--duplicate", rs->duplicate, "pheromone duplicate probability")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--fault-seed", rs->fault_seed, "seed of the fault decisions")->capture_default_str();
  cmd->add_option("--dds-loss", rs->dds_loss, "Cyclone Internal/Test/XmitLossiness: per mille of all packets")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--dds-copies", rs->dds_copies,
                  "copies of each lockstep sample (moves, views, pheromone batches, deliveries, orders): the "
                  "main one and best-effort ones beside it, the first to arrive taken (0: 1 without --dds-loss, "
                  "else the fewest, at least 2, that all lose a sample at most 1% of the time: 2 up to 100 per "
                  "mille, 3 to 215, 4 to 316)")
      ->check(CLI::Range(0, 8));
  const auto agent_at_tick = [](const std::string& v) -> std::string {
    return parse_agent_at_tick(v) ? "" : "expected AGENT@TICK (whole numbers, AGENT < 65536, TICK >= 1), got '" + v + "'";
  };
  cmd->add_option("--crash", rs->crashes, "SIGKILL the process of AGENT at TICK (AGENT@TICK; repeatable)")
      ->check(agent_at_tick)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--stall", rs->stalls, "the process of AGENT stays silent past the deadline at TICK (repeatable)")
      ->check(agent_at_tick)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--late-start", rs->late,
                  "start the process of AGENT MS milliseconds after the others (AGENT@MS; repeatable): it must "
                  "still be matched within --startup-ms")
      ->check([](const std::string& v) -> std::string {
        return parse_agent_at_tick(v) ? "" : "expected AGENT@MS (whole numbers, AGENT < 65536, MS >= 1), got '" + v + "'";
      })
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--json", rs->json, "write the result JSON to FILE, or - for stdout");
  cmd->add_option("--svg", rs->svg, "draw the final state to FILE");
  cmd->add_option("--log-dir", rs->log_dir, "keep every process's log in this folder");
  cmd->add_option("--wall-timeout", rs->wall_timeout_s, "give up after this many seconds (0: never)");
  cmd->add_option("--discovery", rs->discovery,
                  "star: agent processes discover only the world and the relay (O(N)); multicast: every process "
                  "every other (O(N^2))")
      ->check(CLI::IsMember({"star", "multicast"}))->capture_default_str();
  cmd->add_option("--heartbeat-ms", rs->heartbeat_ms,
                  "Cyclone heartbeat interval, ms (0: 500 ms with one agent per process, else 50 ms; under "
                  "--dds-loss 1 ms for agent processes, 5 ms for the world and the relay)")
      ->check(CLI::Range(0, 60000));
  cmd->add_option("--spdp-ms", rs->spdp_ms,
                  "Cyclone SPDP interval, ms (0: 250 ms with a relay restart to come, else 1 s under --dds-loss, "
                  "else 5 s)")
      ->check(CLI::Range(0, 60000));
  cmd->add_option("--roles", rs->roles,
                  "the parts of the run this launcher starts: all, or a comma list of world, relay, agents, "
                  "agents=FIRST-LAST (whole agent processes); the others are started by other launchers, on this "
                  "host or others, with the same scenario flags, --domain and --run-id")
      ->capture_default_str();
  cmd->add_option("--interface", rs->interface_name,
                  "the network interface of the run's DDS (default lo); another one is for a run across hosts, "
                  "and the run says so in its first line")
      ->capture_default_str();
  cmd->add_option("--peers", rs->peers,
                  "star discovery: the host(s) of the world and the relay, comma-separated (IPv4 or names; default "
                  "the interface's own address)");
  cmd->add_flag("--dry-run", rs->dry_run,
                "check the scenario, roles, faults and identities, print what this launcher would start, start "
                "nothing");
  cmd->add_option("--run-id", rs->run_id, "the run's id, the same in every launcher of a run split by --roles")
      ->check(CLI::Range(uint64_t{1}, std::numeric_limits<uint64_t>::max()));
  cmd->add_option("--secure", rs->secure,
                  "DDS Security for every process: authentication, access control and encryption with the "
                  "identities in DIR (make them with antsar certs DIR)")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--quiet,-q", rs->quiet, "no progress, no summary");
  cmd->callback([opts, rs, exit_code] {
    Scenario s = opts->resolve();
    *exit_code = run_emulation(s, *rs);
  });
}

}  // namespace antsar
