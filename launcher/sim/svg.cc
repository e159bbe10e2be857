#include "launcher/sim/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace antsar {
namespace {

// Pixels per cell: about 600 px across, whatever the maze size.
thread_local int kPx = 12;
void scale_for(const Grid& g) { kPx = std::clamp(600 / std::max(g.width(), g.height()), 4, 32); }

void header(std::ostringstream& o, const Grid& g, int extra_h) {
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << g.width() * kPx << "\" height=\""
    << g.height() * kPx + extra_h << "\" viewBox=\"0 0 " << g.width() * kPx << ' ' << g.height() * kPx + extra_h
    << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
}

void walls(std::ostringstream& o, const Grid& g) {
  o << "<g fill=\"#2b2b2b\">\n";
  for (int y = 0; y < g.height(); ++y) {
    // One rect per horizontal run of wall cells keeps files small.
    for (int x = 0; x < g.width();) {
      if (g.open({x, y})) {
        ++x;
        continue;
      }
      int end = x;
      while (end < g.width() && !g.open({end, y})) ++end;
      o << "<rect x=\"" << x * kPx << "\" y=\"" << y * kPx << "\" width=\"" << (end - x) * kPx << "\" height=\""
        << kPx << "\"/>\n";
      x = end;
    }
  }
  o << "</g>\n";
}

void marker(std::ostringstream& o, Cell c, const char* fill, const char* label) {
  o << "<rect x=\"" << c.x * kPx + 1 << "\" y=\"" << c.y * kPx + 1 << "\" width=\"" << kPx - 2 << "\" height=\""
    << kPx - 2 << "\" fill=\"" << fill << "\" stroke=\"#000\" stroke-width=\"1\"/>\n<text x=\""
    << c.x * kPx + kPx / 2 << "\" y=\"" << c.y * kPx + kPx - 3
    << "\" font-family=\"sans-serif\" font-size=\"9\" text-anchor=\"middle\" fill=\"#fff\">" << label
    << "</text>\n";
}

std::string heat_colour(double t) {  // t in [0,1]: pale yellow -> red
  const int r = 255, g = static_cast<int>(240 - 200 * t), b = static_cast<int>(170 - 170 * t);
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, std::clamp(g, 0, 255), std::clamp(b, 0, 255));
  return buf;
}

}  // namespace

std::string maze_svg(const Grid& g) {
  scale_for(g);
  std::ostringstream o;
  header(o, g, 0);
  walls(o, g);
  marker(o, g.base(), "#1f6fd1", "S");
  marker(o, g.target(), "#d11f1f", "T");
  o << "</svg>\n";
  return o.str();
}

std::string run_svg(const Grid& g, const RunResult& r) {
  scale_for(g);
  std::ostringstream o;
  header(o, g, 34);
  uint32_t most = 1;
  for (uint32_t v : r.visits) most = std::max(most, v);
  for (int i = 0; i < g.size() && i < static_cast<int>(r.visits.size()); ++i) {
    if (r.visits[i] == 0) continue;
    const Cell c = g.cell(i);
    const double t = std::log1p(r.visits[i]) / std::log1p(most);
    o << "<rect x=\"" << c.x * kPx << "\" y=\"" << c.y * kPx << "\" width=\"" << kPx << "\" height=\"" << kPx
      << "\" fill=\"" << heat_colour(t) << "\"/>\n";
  }
  walls(o, g);
  marker(o, g.base(), "#1f6fd1", "S");
  marker(o, g.target(), "#d11f1f", "T");
  // Agents by state: moving (green dots), stopped by the relay but not on
  // the route (orange squares), released (blue dots); route relays are
  // drawn with the route below.
  auto state_of = [&](size_t i) {
    return i < r.final_states.size() ? r.final_states[i] : AgentState::Searching;
  };
  const std::pair<AgentState, const char*> kDots[] = {{AgentState::Searching, "#00a050"},
                                                      {AgentState::Returning, "#1f6fd1"},
                                                      {AgentState::Home, "#1f6fd1"}};
  for (const auto& [state, fill] : kDots) {
    o << "<g fill=\"" << fill << "\" fill-opacity=\"0.8\">\n";
    for (size_t i = 0; i < r.final_positions.size(); ++i) {
      if (state_of(i) != state) continue;
      const Cell c = r.final_positions[i];
      o << "<circle cx=\"" << c.x * kPx + kPx / 2 << "\" cy=\"" << c.y * kPx + kPx / 2 << "\" r=\"" << kPx / 4
        << "\"/>\n";
    }
    o << "</g>\n";
  }
  o << "<g fill=\"#f08c00\" stroke=\"#000\" stroke-width=\"0.5\">\n";
  for (size_t i = 0; i < r.final_positions.size(); ++i) {
    const AgentState st = state_of(i);
    const bool on_route =
        std::find(r.phase2.route.begin(), r.phase2.route.end(), static_cast<int>(i)) != r.phase2.route.end();
    if (on_route || (st != AgentState::Stopped && st != AgentState::Holding)) continue;
    const Cell c = r.final_positions[i];
    o << "<rect x=\"" << c.x * kPx + kPx / 6 << "\" y=\"" << c.y * kPx + kPx / 6 << "\" width=\""
      << kPx - kPx / 3 << "\" height=\"" << kPx - kPx / 3 << "\"/>\n";
  }
  o << "</g>\n";
  if (!r.phase2.route_cells.empty()) {
    o << "<polyline fill=\"none\" stroke=\"#7a1fd1\" stroke-width=\"2.5\" points=\"";
    for (Cell c : r.phase2.route_cells) o << c.x * kPx + kPx / 2 << ',' << c.y * kPx + kPx / 2 << ' ';
    o << g.base().x * kPx + kPx / 2 << ',' << g.base().y * kPx + kPx / 2 << "\"/>\n";
    for (Cell c : r.phase2.route_cells)
      o << "<circle cx=\"" << c.x * kPx + kPx / 2 << "\" cy=\"" << c.y * kPx + kPx / 2 << "\" r=\"" << kPx / 3
        << "\" fill=\"#7a1fd1\"/>\n";
  }
  o << "<text x=\"4\" y=\"" << g.height() * kPx + 14 << "\" font-family=\"sans-serif\" font-size=\"12\">"
    << (r.ok ? "ok" : "failed: " + r.reason) << "; " << r.ticks << " ticks, found at " << r.phase1.ticks << ", "
    << r.phase2.hops << " hops, " << r.phase2.stopped << " stopped</text>\n<text x=\"4\" y=\"" << g.height() * kPx + 29
    << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#555\">heat: visits; green: moving; "
       "orange: stopped off the route; purple: relay route; blue: released</text>\n</svg>\n";
  return o.str();
}

}  // namespace antsar
