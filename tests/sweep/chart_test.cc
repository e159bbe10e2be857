#include <gtest/gtest.h>

#include <cmath>

#include "launcher/sweep/svg_chart.h"
#include "tests/sweep/xml_check.h"

namespace antsar::sweep {
namespace {

using testing::xml_problem;

ChartData sample(const std::string& kind, bool log_y) {
  ChartData c;
  c.title = "Team steps <by> model & preset";
  c.x_label = "agents";
  c.y_label = "team steps";
  c.kind = kind;
  c.log_y = log_y;
  c.x = {"100", "200", "300"};
  c.x_values = {100, 200, 300};
  c.series = {{"iAA", {10, 200, 3000}, {8, 150, 2500}, {12, 250, 3500}},
              {"AA \"capped\"", {20, std::nan(""), 5000}, {15, std::nan(""), 4000}, {25, std::nan(""), 6000}}};
  c.note = "error bars: 95% CI";
  return c;
}

TEST(Chart, ValidXmlWithAxesLegendAndErrorBars) {
  for (const char* kind : {"lines", "bars"}) {
    for (bool log_y : {false, true}) {
      SCOPED_TRACE(std::string(kind) + (log_y ? " log" : ""));
      std::string svg = render_svg(sample(kind, log_y));
      EXPECT_EQ(xml_problem(svg), "");
      EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
      EXPECT_NE(svg.find("Team steps &lt;by&gt; model &amp; preset"), std::string::npos);
      EXPECT_NE(svg.find(">agents</text>"), std::string::npos);      // x label
      EXPECT_NE(svg.find("team steps"), std::string::npos);           // y label
      EXPECT_NE(svg.find(">iAA</text>"), std::string::npos);          // legend
      EXPECT_NE(svg.find(">AA &quot;capped&quot;</text>"), std::string::npos);
      EXPECT_NE(svg.find(">200</text>"), std::string::npos);          // an x tick
      EXPECT_NE(svg.find("<path d=\"M"), std::string::npos);          // error bars
    }
  }
}

TEST(Chart, EmptyAndDegenerateData) {
  ChartData c;
  c.title = "nothing";
  c.x = {"a"};
  c.series = {{"s", {std::nan("")}, {}, {}}};
  std::string svg = render_svg(c);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find("no data"), std::string::npos);
  c.series = {{"s", {5}, {5}, {5}}};
  EXPECT_EQ(xml_problem(render_svg(c)), "");
  c.series = {{"s", {-3}, {-4}, {-2}}};
  EXPECT_EQ(xml_problem(render_svg(c)), "");
}

TEST(Chart, NiceTicks) {
  EXPECT_EQ(nice_ticks(0, 10, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  auto t = nice_ticks(0, 0.37, 6);
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_LE(t.size(), 9u);
  EXPECT_GE(t.back(), 0.3);
  EXPECT_LE(t.back(), 0.37);
}

TEST(Chart, XmlCheckCatchesProblems) {
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg>a & b</svg>"), "");
  EXPECT_EQ(xml_problem("<svg a=\"x>y\"><g/></svg>\n"), "");
}

}  // namespace
}  // namespace antsar::sweep
