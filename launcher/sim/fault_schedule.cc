#include "launcher/sim/fault_schedule.h"

#include "world/seeds.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <random>

namespace antsar {
namespace {

constexpr int64_t kMaxTick = (int64_t{1} << 31) - 1;
constexpr int kMaxMs = 3600 * 1000;

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> w;
  std::string cur;
  for (const char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) w.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) w.push_back(std::move(cur));
  return w;
}

bool whole(std::string_view t, int64_t lo, int64_t hi, int64_t& out) {
  int64_t v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || v < lo || v > hi) return false;
  out = v;
  return true;
}

bool real(std::string_view t, double lo, double hi, double& out) {
  double v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v) || v < lo || v > hi) return false;
  out = v;
  return true;
}

// The shortest text that reads back as v.
std::string fmt(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v == 0.0 ? 0.0 : v);
  return std::string(b, r.ptr);
}

// Reads one fault's words; `fail` throws with the reason.
class Reader {
 public:
  Reader(std::vector<std::string> w, int index) : w_(std::move(w)), index_(index) {}
  bool done() const { return at_ >= w_.size(); }
  const std::string& next(const char* what) {
    if (done()) fail(std::string("ends where ") + what + " should come");
    return w_[at_++];
  }
  bool take(std::string_view word) {
    if (!done() && w_[at_] == word) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(std::string_view word) {
    const std::string& got = next(std::string(word).c_str());
    if (got != word) fail("expected '" + std::string(word) + "', got '" + got + "'");
  }
  // A tick; "at" ticks count from 1 (the first tick), a window may start at 0.
  int64_t tick(const char* what) {
    const std::string& t = next(what);
    const int64_t lo = std::string_view(what) == "at" ? 1 : 0;
    int64_t v = 0;
    if (!whole(t, lo, kMaxTick, v))
      fail(std::string(what) + " must be a tick " + std::to_string(lo) + ".." + std::to_string(kMaxTick) + ", got '" + t + "'");
    return v;
  }
  int millis(const char* what) {
    std::string t = next(what);
    if (t.size() > 2 && t.compare(t.size() - 2, 2, "ms") == 0) t.resize(t.size() - 2);
    int64_t v = 0;
    if (!whole(t, 0, kMaxMs, v)) fail(std::string(what) + " must be milliseconds 0.." + std::to_string(kMaxMs) + " (e.g. 500ms), got '" + t + "'");
    return static_cast<int>(v);
  }
  double probability(const char* what) {
    const std::string& t = next(what);
    double v = 0;
    if (!real(t, 0.0, 1.0, v)) fail(std::string(what) + " must be a probability 0..1, got '" + t + "'");
    return v;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw FaultError("fault " + std::to_string(index_) + ": " + why);
  }

 private:
  std::vector<std::string> w_;
  size_t at_ = 0;
  int index_;
};

void read_process(Reader& r, FaultSpec& f) {
  const std::string& p = r.next("a process (world, relay or agent N)");
  if (p == "world") {
    f.process = FaultSpec::Process::World;
  } else if (p == "relay") {
    f.process = FaultSpec::Process::Relay;
  } else if (p == "agent") {
    f.process = FaultSpec::Process::Agent;
    int64_t id = 0;
    const std::string& t = r.next("an agent id");
    if (!whole(t, 0, 65534, id)) r.fail("agent id must be 0..65534, got '" + t + "'");
    f.agent = static_cast<int>(id);
  } else {
    r.fail("expected world, relay or agent N, got '" + p + "'");
  }
}

// "3,7" into f.agents; `what` says what was expected.
void read_ids(Reader& r, const std::string& who, const char* what, FaultSpec& f) {
  std::string_view rest = who;
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    int64_t id = 0;
    if (!whole(rest.substr(0, comma), 0, 65534, id)) r.fail(std::string(what) + ", got '" + who + "'");
    f.agents.push_back(static_cast<int>(id));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
}

void read_when(Reader& r, FaultSpec& f) {
  r.expect("at");
  if (r.take("discovery")) {
    f.when = FaultSpec::When::Discovery;
  } else if (r.take("closure")) {
    f.when = FaultSpec::When::Closure;
  } else {
    f.when = FaultSpec::When::Tick;
    f.tick = r.tick("at");
  }
}

// "rect=X0,Y0,X1,Y1" into f's rectangle.
void read_rect(Reader& r, const std::string& g, FaultSpec& f) {
  std::vector<int> v;
  std::string_view rest = std::string_view(g).substr(5);
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    int64_t x = 0;
    if (!whole(rest.substr(0, comma), 0, 65535, x)) r.fail("a rectangle's cells must be 0..65535, got '" + g + "'");
    v.push_back(static_cast<int>(x));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  if (v.size() != 4 || v[0] > v[2] || v[1] > v[3]) r.fail("rect must be X0,Y0,X1,Y1 with X0 <= X1, Y0 <= Y1, got '" + g + "'");
  f.x0 = v[0], f.y0 = v[1], f.x1 = v[2], f.y1 = v[3];
}

FaultSpec parse_one(std::string_view text, int index) {
  Reader r(words(text), index);
  FaultSpec f;
  const std::string kind = r.next("a kind (kill, restart, pause, loss or cut)");
  if (kind == "restart") {
    f.kind = FaultSpec::Kind::Restart;
    const std::string& who = r.next("whom to restart (ids like 3,7, dead, or relay)");
    if (who == "relay") {
      f.kind = FaultSpec::Kind::RestartRelay;
      f.process = FaultSpec::Process::Relay;
    } else if (who != "dead") read_ids(r, who, "agents must be ids 0..65534 separated by commas, dead, or relay", f);
    read_when(r, f);
  } else if (kind == "kill") {
    const std::string& who = r.next("whom to kill (ids like 3,7, a share like 30%, relay or world)");
    if (who == "world" || who == "relay") {
      f.kind = FaultSpec::Kind::KillProcess;
      f.process = who == "world" ? FaultSpec::Process::World : FaultSpec::Process::Relay;
      r.expect("at");
      f.tick = r.tick("at");
    } else {
      f.kind = FaultSpec::Kind::KillAgents;
      if (who.back() == '%') {
        double pct = 0;
        if (!real(std::string_view(who).substr(0, who.size() - 1), 0.0, 100.0, pct) || pct <= 0)
          r.fail("share must be a percentage in (0, 100], got '" + who + "'");
        f.share = pct / 100.0;
      } else {
        read_ids(r, who, "agents must be ids 0..65534 separated by commas, or a share like 30%", f);
      }
      read_when(r, f);
    }
  } else if (kind == "pause") {
    f.kind = FaultSpec::Kind::Pause;
    read_process(r, f);
    r.expect("at");
    f.tick = r.tick("at");
    r.expect("for");
    f.ms = r.millis("for");
    if (f.ms == 0) r.fail("a pause must last at least 1 ms");
  } else if (kind == "loss") {
    f.kind = FaultSpec::Kind::Loss;
    f.loss = r.probability("loss");
    while (!r.done()) {
      if (r.take("delay")) f.delay_ms = r.millis("delay");
      else if (r.take("jitter")) f.jitter_ms = r.millis("jitter");
      else if (r.take("duplicate")) f.duplicate = r.probability("duplicate");
      else break;
    }
    r.expect("from");
    f.tick = r.tick("from");
    r.expect("to");
    f.until = r.tick("to");
    if (f.until <= f.tick) r.fail("the window must end after it starts (from " + std::to_string(f.tick) + " to " + std::to_string(f.until) + ")");
    if (r.take("in")) {
      const std::string g = r.next("a region (rect=X0,Y0,X1,Y1)");
      if (g.rfind("rect=", 0) != 0) r.fail("a loss region is rect=X0,Y0,X1,Y1, got '" + g + "'");
      f.cut = 'r';
      read_rect(r, g, f);
    }
  } else if (kind == "cut") {
    f.kind = FaultSpec::Kind::Cut;
    const std::string g = r.next("where (x=N, y=N or rect=X0,Y0,X1,Y1)");
    const auto num = [&](std::string_view t) {
      int64_t v = 0;
      if (!whole(t, 0, 65535, v)) r.fail("a cut's cells must be 0..65535, got '" + g + "'");
      return static_cast<int>(v);
    };
    if (g.rfind("x=", 0) == 0 || g.rfind("y=", 0) == 0) {
      f.cut = g[0];
      f.at = num(std::string_view(g).substr(2));
    } else if (g.rfind("rect=", 0) == 0) {
      f.cut = 'r';
      read_rect(r, g, f);
    } else {
      r.fail("a cut is x=N, y=N or rect=X0,Y0,X1,Y1, got '" + g + "'");
    }
    r.expect("from");
    f.tick = r.tick("from");
    r.expect("to");
    f.until = r.tick("to");
    if (f.until <= f.tick) r.fail("the window must end after it starts (from " + std::to_string(f.tick) + " to " + std::to_string(f.until) + ")");
  } else {
    r.fail("unknown kind '" + kind + "' (kill, restart, pause, loss or cut)");
  }
  if (!r.done()) r.fail("unexpected '" + r.next("") + "' after the fault");
  return f;
}

const char* when_text(const FaultSpec& f) {
  return f.when == FaultSpec::When::Discovery ? "discovery" : "closure";
}

std::string process_text(const FaultSpec& f) {
  switch (f.process) {
    case FaultSpec::Process::World: return "world";
    case FaultSpec::Process::Relay: return "relay";
    case FaultSpec::Process::Agent: return "agent " + std::to_string(f.agent);
  }
  return "?";
}

}  // namespace

bool FaultSpec::inside(int x, int y) const {
  return cut != 'r' || (x >= x0 && x <= x1 && y >= y0 && y <= y1);
}

bool FaultSpec::cuts(int ax, int ay, int bx, int by) const {
  if (cut == 'x') return (ax < at) != (bx < at);
  if (cut == 'y') return (ay < at) != (by < at);
  const auto in = [this](int x, int y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; };
  return in(ax, ay) != in(bx, by);
}

bool FaultSpec::due(int64_t at_tick, bool discovered_now, bool closed_now) const {
  if (kind == Kind::Loss || kind == Kind::Cut) return false;
  if (when == When::Tick) return at_tick == tick;
  return when == When::Discovery ? discovered_now : closed_now;
}

std::vector<FaultSpec> parse_faults(std::string_view text) {
  std::vector<FaultSpec> out;
  int index = 0;
  while (true) {
    const size_t semi = text.find(';');
    const std::string_view one = text.substr(0, semi);
    if (!words(one).empty()) out.push_back(parse_one(one, ++index));
    if (semi == std::string_view::npos) break;
    text.remove_prefix(semi + 1);
  }
  return out;
}

std::string format_fault(const FaultSpec& f) {
  std::string s;
  switch (f.kind) {
    case FaultSpec::Kind::KillAgents:
    case FaultSpec::Kind::Restart: {
      s = f.kind == FaultSpec::Kind::Restart ? "restart " : "kill ";
      if (f.kind == FaultSpec::Kind::Restart && f.agents.empty()) {
        s += "dead";
      } else if (f.agents.empty()) {
        s += fmt(std::round(f.share * 100.0 * 1e9) / 1e9) + "%";  // 7%, not 7.000000000000001%
      } else {
        for (size_t k = 0; k < f.agents.size(); ++k) s += (k ? "," : "") + std::to_string(f.agents[k]);
      }
      s += " at ";
      s += f.when == FaultSpec::When::Tick ? std::to_string(f.tick) : when_text(f);
      break;
    }
    case FaultSpec::Kind::KillProcess:
      s = "kill " + process_text(f) + " at " + std::to_string(f.tick);
      break;
    case FaultSpec::Kind::RestartRelay:
      s = std::string("restart relay at ") + (f.when == FaultSpec::When::Tick ? std::to_string(f.tick) : when_text(f));
      break;
    case FaultSpec::Kind::Pause:
      s = "pause " + process_text(f) + " at " + std::to_string(f.tick) + " for " + std::to_string(f.ms) + "ms";
      break;
    case FaultSpec::Kind::Cut:
      s = "cut ";
      if (f.cut == 'r')
        s += "rect=" + std::to_string(f.x0) + "," + std::to_string(f.y0) + "," + std::to_string(f.x1) + "," + std::to_string(f.y1);
      else
        s += std::string(1, f.cut) + "=" + std::to_string(f.at);
      s += " from " + std::to_string(f.tick) + " to " + std::to_string(f.until);
      break;
    case FaultSpec::Kind::Loss:
      s = "loss " + fmt(f.loss);
      if (f.delay_ms) s += " delay " + std::to_string(f.delay_ms) + "ms";
      if (f.jitter_ms) s += " jitter " + std::to_string(f.jitter_ms) + "ms";
      if (f.duplicate > 0) s += " duplicate " + fmt(f.duplicate);
      s += " from " + std::to_string(f.tick) + " to " + std::to_string(f.until);
      if (f.cut == 'r')
        s += " in rect=" + std::to_string(f.x0) + "," + std::to_string(f.y0) + "," + std::to_string(f.x1) + "," + std::to_string(f.y1);
      break;
  }
  return s;
}

std::string format_faults(const std::vector<FaultSpec>& faults) {
  std::string s;
  for (const FaultSpec& f : faults) s += (s.empty() ? "" : "; ") + format_fault(f);
  return s;
}

std::vector<int> fault_agents(const FaultSpec& f, int agents, uint64_t seed, int index) {
  if (!f.about_agents() || agents <= 0) return {};
  std::vector<int> ids;
  if (!f.agents.empty() || f.kind == FaultSpec::Kind::Restart) {
    for (int a : f.agents)
      if (a < agents) ids.push_back(a);
  } else {
    // A Fisher-Yates draw from SplitMix64 values: the same in every build
    // (std::shuffle's use of its generator is the library's choice).
    ids.resize(agents);
    std::iota(ids.begin(), ids.end(), 0);
    uint64_t x = fault_pick_state(seed, index);
    const auto next = [&x] {
      uint64_t z = (x += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return z ^ (z >> 31);
    };
    for (int i = agents - 1; i > 0; --i) std::swap(ids[i], ids[next() % static_cast<uint64_t>(i + 1)]);
    ids.resize(static_cast<size_t>(std::llround(f.share * agents)));
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::string check_faults(const std::vector<FaultSpec>& faults, int agents) {
  for (size_t k = 0; k < faults.size(); ++k) {
    const FaultSpec& f = faults[k];
    const std::string where = "fault " + std::to_string(k + 1) + ": ";
    for (int a : f.agents)
      if (a >= agents) return where + "agent " + std::to_string(a) + " is not in a team of " + std::to_string(agents);
    if (f.process == FaultSpec::Process::Agent && f.agent >= agents &&
        (f.kind == FaultSpec::Kind::Pause || f.kind == FaultSpec::Kind::KillProcess))
      return where + "agent " + std::to_string(f.agent) + " is not in a team of " + std::to_string(agents);
  }
  return "";
}

}  // namespace antsar
