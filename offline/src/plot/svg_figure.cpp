#include "gaitdds/offline/plot/svg_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "gaitdds/core/io/atomic_file.hpp"

namespace gaitdds::offline::plot {

namespace {

constexpr double kMarginLeftPx = 58.0;
constexpr double kMarginRightPx = 12.0;
constexpr double kMarginTopPx = 26.0;
constexpr double kMarginBottomPx = 36.0;
constexpr double kFigureTitlePx = 28.0;
constexpr double kLegendRowPx = 16.0;
constexpr double kLegendColumnPx = 118.0;  // beside the plotting area of a panel with labelled series

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

std::string tick_label(double v, double step) {
  char buffer[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buffer;
}

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void include(double v) {
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  [[nodiscard]] Range padded() const {
    if (!std::isfinite(low)) {
      return {0.0, 1.0};
    }
    if (high - low < 1e-12) {
      return {low - 1.0, high + 1.0};
    }
    return *this;
  }
};

// Maps data to pixels inside one panel's plotting area.
struct Frame {
  double left, top, width, height;
  Range x, y;
  [[nodiscard]] double px(double v) const { return left + (v - x.low) / (x.high - x.low) * width; }
  [[nodiscard]] double py(double v) const { return top + height - (v - y.low) / (y.high - y.low) * height; }
};

std::vector<Tick> y_ticks_of(const Panel& panel, const Range& y) {
  if (!panel.y_ticks.empty()) {
    return panel.y_ticks;
  }
  const auto values = nice_ticks(y.low, y.high, 5);
  const double step = values.size() > 1 ? values[1] - values[0] : 1.0;
  std::vector<Tick> ticks;
  for (const double v : values) {
    ticks.push_back({v, tick_label(v, step)});
  }
  return ticks;
}

void draw_axes(std::ostringstream& svg, const Frame& f, const Panel& panel) {
  svg << "<rect x=\"" << number(f.left) << "\" y=\"" << number(f.top) << "\" width=\"" << number(f.width)
      << "\" height=\"" << number(f.height) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const auto x_ticks = nice_ticks(f.x.low, f.x.high, 6);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  for (const double t : x_ticks) {
    svg << "<line x1=\"" << number(f.px(t)) << "\" y1=\"" << number(f.top) << "\" x2=\"" << number(f.px(t))
        << "\" y2=\"" << number(f.top + f.height) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << number(f.px(t)) << "\" y=\"" << number(f.top + f.height + 13) << "\" text-anchor=\"middle\">"
        << tick_label(t, x_step) << "</text>\n";
  }
  for (const Tick& t : y_ticks_of(panel, f.y)) {
    svg << "<line x1=\"" << number(f.left) << "\" y1=\"" << number(f.py(t.value)) << "\" x2=\""
        << number(f.left + f.width) << "\" y2=\"" << number(f.py(t.value)) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << number(f.left - 4) << "\" y=\"" << number(f.py(t.value) + 4) << "\" text-anchor=\"end\">"
        << escape(t.label) << "</text>\n";
  }
  svg << "<text x=\"" << number(f.left + f.width / 2) << "\" y=\"" << number(f.top - 8)
      << "\" text-anchor=\"middle\" font-weight=\"bold\">" << escape(panel.title) << "</text>\n"
      << "<text x=\"" << number(f.left + f.width / 2) << "\" y=\"" << number(f.top + f.height + 28)
      << "\" text-anchor=\"middle\">" << escape(panel.x_label) << "</text>\n"
      << "<text transform=\"translate(" << number(f.left - 44) << "," << number(f.top + f.height / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape(panel.y_label) << "</text>\n";
}

// Points of one unbroken piece of a line, reduced to what shows: per
// pixel column the first, lowest, highest and last point, in their order, so
// spikes survive while a long recording stays a small file.
class PolylineBuilder {
 public:
  void add(double x_px, double y_px) {
    const auto column = static_cast<long>(std::floor(x_px));
    if (!bucket_.empty() && column != column_) {
      flush_bucket();
    }
    column_ = column;
    bucket_.push_back({x_px, y_px});
  }
  [[nodiscard]] std::string take() {
    flush_bucket();
    std::string out;
    out.swap(points_);
    return out;
  }

 private:
  struct Point {
    double x, y;
  };
  void flush_bucket() {
    if (bucket_.empty()) {
      return;
    }
    const auto [low, high] =
        std::minmax_element(bucket_.begin(), bucket_.end(), [](const Point& a, const Point& b) { return a.y < b.y; });
    std::vector<std::size_t> keep{0, static_cast<std::size_t>(low - bucket_.begin()),
                                  static_cast<std::size_t>(high - bucket_.begin()), bucket_.size() - 1};
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (const std::size_t i : keep) {
      points_ += number(bucket_[i].x) + "," + number(bucket_[i].y) + " ";
    }
    bucket_.clear();
  }
  long column_ = 0;
  std::vector<Point> bucket_;
  std::string points_;
};

void draw_series(std::ostringstream& svg, const Frame& f, const Series& s) {
  const std::string style = "fill=\"none\" stroke=\"" + escape(s.colour) + "\" stroke-width=\"1.4\"" +
                            (s.dashed ? " stroke-dasharray=\"5,3\"" : "");
  PolylineBuilder line;
  const auto flush = [&] {
    const std::string points = line.take();
    if (!points.empty()) {
      svg << "<polyline " << style << " points=\"" << points << "\"/>\n";
    }
  };
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    line.add(f.px(s.x[i]), f.py(std::clamp(s.y[i], f.y.low, f.y.high)));
  }
  flush();
}

void draw_legend(std::ostringstream& svg, const Frame& f, const Panel& panel) {
  double y = f.top + 12;
  for (const Series& s : panel.series) {
    if (s.label.empty()) {
      continue;
    }
    const double x = f.left + f.width + 10;
    svg << "<line x1=\"" << number(x) << "\" y1=\"" << number(y - 4) << "\" x2=\"" << number(x + 18) << "\" y2=\""
        << number(y - 4) << "\" stroke=\"" << escape(s.colour) << "\" stroke-width=\"2\""
        << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << "/>\n"
        << "<text x=\"" << number(x + 22) << "\" y=\"" << number(y) << "\">" << escape(s.label) << "</text>\n";
    y += kLegendRowPx;
  }
}

}  // namespace

std::vector<double> nice_ticks(double low, double high, int approximate_count) {
  if (!(high > low) || approximate_count < 1) {
    return {low};
  }
  const double raw_step = (high - low) / approximate_count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = magnitude;
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    step = factor * magnitude;
    if (step >= raw_step) {
      break;
    }
  }
  std::vector<double> ticks;
  for (double t = std::ceil(low / step - 1e-9) * step; t <= high + step * 1e-9; t += step) {
    ticks.push_back(t);
  }
  return ticks;
}

std::string render_svg(const Figure& figure) {
  const int columns = std::max(1, figure.columns);
  const auto rows = static_cast<int>((figure.panels.size() + static_cast<std::size_t>(columns) - 1) /
                                     static_cast<std::size_t>(columns));
  const double width = columns * figure.panel_width_px;
  const double height = kFigureTitlePx + rows * figure.panel_height_px;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(width) << "\" height=\"" << number(height)
      << "\" viewBox=\"0 0 " << number(width) << " " << number(height)
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << number(width / 2) << "\" y=\"19\" text-anchor=\"middle\" font-size=\"14\">"
      << escape(figure.title) << "</text>\n";
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const Panel& panel = figure.panels[i];
    const double panel_left = static_cast<double>(static_cast<int>(i) % columns) * figure.panel_width_px;
    const double panel_top =
        kFigureTitlePx + static_cast<double>(static_cast<int>(i) / columns) * figure.panel_height_px;
    Range x;
    Range y;
    for (const Series& s : panel.series) {
      std::for_each(s.x.begin(), s.x.end(), [&](double v) { x.include(v); });
      std::for_each(s.y.begin(), s.y.end(), [&](double v) { y.include(v); });
    }
    if (panel.y_range) {
      y = {panel.y_range->first, panel.y_range->second};
    }
    const bool has_legend =
        std::any_of(panel.series.begin(), panel.series.end(), [](const Series& s) { return !s.label.empty(); });
    const Frame frame{panel_left + kMarginLeftPx,
                      panel_top + kMarginTopPx,
                      figure.panel_width_px - kMarginLeftPx - kMarginRightPx - (has_legend ? kLegendColumnPx : 0.0),
                      figure.panel_height_px - kMarginTopPx - kMarginBottomPx,
                      x.padded(),
                      y.padded()};
    draw_axes(svg, frame, panel);
    for (const Series& s : panel.series) {
      draw_series(svg, frame, s);
    }
    draw_legend(svg, frame, panel);
  }
  svg << "</svg>\n";
  return svg.str();
}

void write_svg(const Figure& figure, const std::filesystem::path& path) {
  const std::string text = render_svg(figure);
  io::write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace gaitdds::offline::plot
