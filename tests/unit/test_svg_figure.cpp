#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/offline/plot/svg_figure.hpp"
#include "test_support.hpp"

namespace {

using namespace gaitdds::offline::plot;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

TEST(SvgFigure, TicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(nice_ticks(0.0, 100.0, 5), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  const auto ticks = nice_ticks(-2.7, 5.9, 5);
  EXPECT_DOUBLE_EQ(ticks.front(), -2.0);
  EXPECT_DOUBLE_EQ(ticks.back(), 4.0);
  EXPECT_DOUBLE_EQ(ticks[1] - ticks[0], 2.0);
}

TEST(SvgFigure, NaNBreaksALineAndTextIsEscaped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Figure figure;
  figure.title = "phase <truth> & estimate";
  figure.columns = 2;
  figure.panels.push_back(
      {"a", "t (s)", "%", {{"truth", {0, 1, 2, 3, 4}, {0, 10, nan, 30, 40}, "#000", false}}, {}, {}});
  figure.panels.push_back({"b", "", "", {{"", {0, 1}, {1, 1}, "#f00", true}}, std::pair{0.0, 2.0}, {}});
  const std::string svg = render_svg(figure);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0U);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 3U);  // two pieces of "truth", one flat line
  EXPECT_NE(svg.find("phase &lt;truth&gt; &amp; estimate"), std::string::npos);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 1U);  // the dashed line; its legend is empty
}

TEST(SvgFigure, NamedTicksReplaceNumbersAndLegendsStandBesideTheData) {
  Figure figure;
  figure.panel_width_px = 400.0;
  figure.panels.push_back({"mode",
                           "time (s)",
                           "mode",
                           {{"truth", {0, 10}, {0, 2}, "#000", false}},
                           std::pair{0.0, 2.0},
                           {{0.0, "LW"}, {1.0, "SA"}, {2.0, "SD"}}});
  const std::string svg = render_svg(figure);
  for (const char* label : {">LW<", ">SA<", ">SD<"}) {
    EXPECT_EQ(count(svg, label), 1U) << label;
  }
  EXPECT_EQ(count(svg, ">0.5<"), 0U);  // no numbered ticks on that axis
  // The plotting area's right edge, then the legend's text: to the right of it.
  const auto area = svg.find("<rect x=\"58.0\"");
  ASSERT_NE(area, std::string::npos);
  const double area_right = 58.0 + std::stod(svg.substr(svg.find("width=\"", area) + 7));
  const auto legend = svg.find(">truth</text>");
  ASSERT_NE(legend, std::string::npos);
  const auto x_at = svg.rfind("<text x=\"", legend);
  EXPECT_GT(std::stod(svg.substr(x_at + 9)), area_right);
}

class SvgFile : public gaitdds::test::TempDirTest {};

TEST_F(SvgFile, WritesTheFileOrNamesIt) {
  Figure figure;
  figure.panels.push_back({"a", "", "", {{"x", {0, 1}, {0, 1}, "#000", false}}, {}, {}});
  EXPECT_NO_THROW(write_svg(figure, dir_ / "f.svg"));
  std::ifstream in(dir_ / "f.svg");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), render_svg(figure));
  try {
    write_svg(figure, dir_ / "missing" / "f.svg");
    FAIL() << "no error for a missing folder";
  } catch (const gaitdds::core::io::FileWriteError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "f.svg");
  }
}

}  // namespace
