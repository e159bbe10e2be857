#include "launcher/sweep/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace antsar::sweep {

namespace {

const char* kPalette[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                          "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
constexpr int kPaletteSize = 10;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string tick_label(double v, double step) {
  char buf[32];
  if (std::fabs(v) < step * 1e-9) v = 0;
  double a = std::fabs(v);
  if (a != 0 && (a >= 1e6 || a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else if (step >= 1 || v == 0) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    // Enough decimals to show the step itself (0.25 needs two, not one).
    int decimals = 0;
    for (double scaled = step; decimals < 6; ++decimals, scaled *= 10)
      if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') out += ' ';
        else out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    out.push_back(lo);
    return out;
  }
  double raw = (hi - lo) / std::max(1, target - 1);
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) out.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return out;
}

std::string render_svg(const ChartData& c) {
  // The legend's column widens the canvas for long series names (about 7 px
  // a character at 12 px): a fault schedule names a series in full.
  size_t longest = 0;
  for (const auto& sr : c.series) longest = std::max(longest, sr.name.size());
  const double mr = std::max(190.0, 44.0 + 7.0 * static_cast<double>(longest));
  const double W = 570 + mr, H = 460;
  const double ml = 84, mt = 48, mb = 70;
  const double pw = W - ml - mr, ph = H - mt - mb;
  const size_t nx = c.x.size();
  const size_t ns = c.series.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Data range.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](double v) {
    if (!std::isfinite(v)) return;
    if (c.log_y && v <= 0) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (auto& s : c.series) {
    for (double v : s.y) take(v);
    for (double v : s.lo) take(v);
    for (double v : s.hi) take(v);
  }
  // Non-negative means (counts, shares, energies): the axis starts at 0 and
  // an error bar reaching below it is clipped there.
  bool nonneg_means = true;
  for (auto& s : c.series)
    for (double v : s.y)
      if (std::isfinite(v) && v < 0) nonneg_means = false;
  if (!c.log_y && nonneg_means && std::isfinite(lo) && lo < 0) lo = 0;
  bool empty = !std::isfinite(lo);
  if (empty) { lo = c.log_y ? 1 : 0; hi = c.log_y ? 10 : 1; }

  std::vector<double> ticks;
  double y0, y1;  // axis range (in log10 units when log_y)
  if (c.log_y) {
    y0 = std::floor(std::log10(lo));
    y1 = std::ceil(std::log10(hi));
    if (y1 <= y0) y1 = y0 + 1;
    for (double e = y0; e <= y1 + 1e-9; e += 1) ticks.push_back(e);
  } else {
    if (lo >= 0) lo = 0;                    // non-negative data: start at 0
    if (hi <= 0 && lo < 0) hi = 0;
    if (hi == lo) hi = lo + 1;
    double pad = (hi - lo) * 0.05;
    ticks = nice_ticks(lo, hi + pad, 6);
    y0 = std::min(lo, ticks.front());
    y1 = std::max(hi + pad, ticks.back());
    if (ticks.back() < hi + pad) {
      double step = ticks.size() > 1 ? ticks[1] - ticks[0] : (hi - lo);
      ticks.push_back(ticks.back() + step);
      y1 = ticks.back();
    } else {
      y1 = ticks.back();
    }
  }
  auto ymap = [&](double v) {
    double t = c.log_y ? std::log10(std::max(v, std::pow(10.0, y0))) : v;
    t = std::clamp(t, y0, y1);
    return mt + ph - (t - y0) / (y1 - y0) * ph;
  };

  // X positions.
  bool numeric_x = c.kind == "lines" && c.x_values.size() == nx && nx >= 2;
  double xmin = 0, xmax = 1;
  if (numeric_x) {
    xmin = *std::min_element(c.x_values.begin(), c.x_values.end());
    xmax = *std::max_element(c.x_values.begin(), c.x_values.end());
    if (xmax <= xmin) numeric_x = false;
  }
  auto xcenter = [&](size_t i) {
    if (numeric_x) {
      double pad = 0.06 * pw;
      return ml + pad + (c.x_values[i] - xmin) / (xmax - xmin) * (pw - 2 * pad);
    }
    return ml + (i + 0.5) * pw / std::max<size_t>(nx, 1);
  };

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << ' ' << H << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n";
  // The title is centred on the canvas and shrinks to fit its width (a bold
  // sans-serif letter is about 0.6 em wide).
  const double title_size =
      std::clamp((W - 20.0) / (0.6 * std::max<size_t>(c.title.size(), 1)), 9.0, 16.0);
  o << "<text x=\"" << num(W / 2.0) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"" << num(title_size)
    << "\" font-weight=\"bold\">" << xml_escape(c.title) << "</text>\n";

  // Grid lines and y ticks.
  o << "<g font-size=\"11\" fill=\"#333\">\n";
  for (double t : ticks) {
    double yy = c.log_y ? mt + ph - (t - y0) / (y1 - y0) * ph : ymap(t);
    o << "<line x1=\"" << num(ml) << "\" y1=\"" << num(yy) << "\" x2=\"" << num(ml + pw) << "\" y2=\""
      << num(yy) << "\" stroke=\"#e5e5e5\"/>\n";
    o << "<line x1=\"" << num(ml - 5) << "\" y1=\"" << num(yy) << "\" x2=\"" << num(ml) << "\" y2=\""
      << num(yy) << "\" stroke=\"#333\"/>\n";
    std::string label = c.log_y ? tick_label(std::pow(10.0, t), 1)
                                : tick_label(t, ticks.size() > 1 ? ticks[1] - ticks[0] : 1);
    o << "<text x=\"" << num(ml - 8) << "\" y=\"" << num(yy + 4) << "\" text-anchor=\"end\">"
      << xml_escape(label) << "</text>\n";
  }
  // X ticks.
  for (size_t i = 0; i < nx; ++i) {
    double xx = xcenter(i);
    o << "<line x1=\"" << num(xx) << "\" y1=\"" << num(mt + ph) << "\" x2=\"" << num(xx) << "\" y2=\""
      << num(mt + ph + 5) << "\" stroke=\"#333\"/>\n";
    o << "<text x=\"" << num(xx) << "\" y=\"" << num(mt + ph + 19) << "\" text-anchor=\"middle\">"
      << xml_escape(c.x[i]) << "</text>\n";
  }
  o << "</g>\n";
  // Axes.
  o << "<line x1=\"" << num(ml) << "\" y1=\"" << num(mt) << "\" x2=\"" << num(ml) << "\" y2=\""
    << num(mt + ph) << "\" stroke=\"#333\"/>\n";
  o << "<line x1=\"" << num(ml) << "\" y1=\"" << num(mt + ph) << "\" x2=\"" << num(ml + pw)
    << "\" y2=\"" << num(mt + ph) << "\" stroke=\"#333\"/>\n";
  o << "<text x=\"" << num(ml + pw / 2) << "\" y=\"" << num(H - 26)
    << "\" text-anchor=\"middle\" font-size=\"13\">" << xml_escape(c.x_label) << "</text>\n";
  o << "<text transform=\"translate(18," << num(mt + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">"
    << xml_escape(c.y_label + (c.log_y ? " (log scale)" : "")) << "</text>\n";
  if (!c.note.empty())
    o << "<text x=\"" << num(W - 8) << "\" y=\"" << num(H - 8)
      << "\" text-anchor=\"end\" font-size=\"10\" fill=\"#666\">" << xml_escape(c.note) << "</text>\n";
  if (empty)
    o << "<text x=\"" << num(ml + pw / 2) << "\" y=\"" << num(mt + ph / 2)
      << "\" text-anchor=\"middle\" font-size=\"14\" fill=\"#999\">no data</text>\n";

  auto at = [&](const std::vector<double>& v, size_t i) { return i < v.size() ? v[i] : nan; };
  auto error_bar = [&](double xx, double l, double h, const char* color, double cap) {
    if (!std::isfinite(l) || !std::isfinite(h)) return;
    double a = ymap(l), b = ymap(h);
    o << "<path d=\"M" << num(xx) << ' ' << num(a) << "V" << num(b) << "M" << num(xx - cap) << ' '
      << num(a) << "H" << num(xx + cap) << "M" << num(xx - cap) << ' ' << num(b) << "H"
      << num(xx + cap) << "\" stroke=\"" << color << "\" stroke-width=\"1.3\" fill=\"none\"/>\n";
  };

  // Data.
  o << "<g>\n";
  if (c.kind == "bars") {
    double gw = pw / std::max<size_t>(nx, 1);
    double bw = gw * 0.8 / std::max<size_t>(ns, 1);
    double base = c.log_y ? mt + ph : ymap(0);
    for (size_t s = 0; s < ns; ++s) {
      const char* color = kPalette[s % kPaletteSize];
      for (size_t i = 0; i < nx; ++i) {
        double v = at(c.series[s].y, i);
        double x0 = ml + i * gw + gw * 0.1 + s * bw;
        if (!std::isfinite(v) || (c.log_y && v <= 0)) {
          // No successful run here: say so rather than leave a silent gap.
          o << "<text x=\"" << num(x0 + bw * 0.46) << "\" y=\"" << num(base - 4)
            << "\" text-anchor=\"middle\" font-size=\"9\" fill=\"" << color << "\">n/a</text>\n";
          continue;
        }
        double yy = ymap(v);
        double top = std::min(yy, base), h = std::fabs(base - yy);
        o << "<rect x=\"" << num(x0) << "\" y=\"" << num(top) << "\" width=\"" << num(bw * 0.92)
          << "\" height=\"" << num(h) << "\" fill=\"" << color << "\"><title>"
          << xml_escape(c.series[s].name + " @ " + c.x[i] + ": " + tick_label(v, 0.001))
          << "</title></rect>\n";
        error_bar(x0 + bw * 0.46, at(c.series[s].lo, i), at(c.series[s].hi, i), "#222",
                  std::min(6.0, bw * 0.3));
      }
    }
  } else {
    for (size_t s = 0; s < ns; ++s) {
      const char* color = kPalette[s % kPaletteSize];
      double dodge = (static_cast<double>(s) - (ns - 1) / 2.0) * 3.0;
      std::string path;
      bool pen = false;
      for (size_t i = 0; i < nx; ++i) {
        double v = at(c.series[s].y, i);
        if (!std::isfinite(v) || (c.log_y && v <= 0)) {
          pen = false;
          continue;
        }
        path += pen ? 'L' : 'M';
        path += num(xcenter(i) + dodge);
        path += ' ';
        path += num(ymap(v));
        pen = true;
      }
      if (!path.empty())
        o << "<path d=\"" << path << "\" stroke=\"" << color
          << "\" stroke-width=\"2\" fill=\"none\"/>\n";
      for (size_t i = 0; i < nx; ++i) {
        double v = at(c.series[s].y, i);
        if (!std::isfinite(v) || (c.log_y && v <= 0)) continue;
        double xx = xcenter(i) + dodge;
        error_bar(xx, at(c.series[s].lo, i), at(c.series[s].hi, i), color, 4);
        o << "<circle cx=\"" << num(xx) << "\" cy=\"" << num(ymap(v)) << "\" r=\"3.5\" fill=\""
          << color << "\"><title>"
          << xml_escape(c.series[s].name + " @ " + c.x[i] + ": " + tick_label(v, 0.001))
          << "</title></circle>\n";
      }
    }
  }
  o << "</g>\n";

  // Legend.
  if (ns > 0) {
    double lx = ml + pw + 16, ly = mt + 6;
    o << "<g font-size=\"12\">\n";
    for (size_t s = 0; s < ns; ++s) {
      const char* color = kPalette[s % kPaletteSize];
      double yy = ly + s * 20;
      if (c.kind == "bars")
        o << "<rect x=\"" << num(lx) << "\" y=\"" << num(yy) << "\" width=\"14\" height=\"12\" fill=\""
          << color << "\"/>\n";
      else
        o << "<line x1=\"" << num(lx) << "\" y1=\"" << num(yy + 6) << "\" x2=\"" << num(lx + 14)
          << "\" y2=\"" << num(yy + 6) << "\" stroke=\"" << color << "\" stroke-width=\"2\"/>"
          << "<circle cx=\"" << num(lx + 7) << "\" cy=\"" << num(yy + 6) << "\" r=\"3.5\" fill=\""
          << color << "\"/>\n";
      o << "<text x=\"" << num(lx + 20) << "\" y=\"" << num(yy + 11) << "\">"
        << xml_escape(c.series[s].name) << "</text>\n";
    }
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace antsar::sweep
