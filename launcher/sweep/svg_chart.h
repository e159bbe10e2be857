// Charts written directly as SVG (no gnuplot): grouped bars or lines with
// markers, 95% CI error bars, labelled axes with ticks, a legend. The output
// is standalone, valid XML that opens in any browser.
#pragma once

#include <string>
#include <vector>

namespace antsar::sweep {

struct ChartSeries {
  std::string name;
  std::vector<double> y;       // one per x category; NaN = no data
  std::vector<double> lo, hi;  // error bar ends (NaN = none); empty = none
};

struct ChartData {
  std::string title, x_label, y_label;
  std::string kind = "lines";      // "lines" or "bars"
  std::vector<std::string> x;      // category labels
  std::vector<double> x_values;    // numeric positions for lines (empty: categorical)
  std::vector<ChartSeries> series;
  bool log_y = false;
  std::string note;                // small text under the plot (e.g. "error bars: 95% CI")
};

std::string render_svg(const ChartData& chart);

// Escapes &, <, >, " and ' for XML text and attributes.
std::string xml_escape(const std::string& s);

// "Nice" tick positions covering [lo, hi] (about `target` of them).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace antsar::sweep
