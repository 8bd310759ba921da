#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::plot {

// One line in a panel. NaN values leave a gap (e.g. gait phase while standing).
struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string colour = "#1f77b4";
  bool dashed = false;
};

// A labelled position on the y axis, e.g. 0 "LW" for a mode panel.
struct Tick {
  double value;
  std::string label;
};

struct Panel {
  std::string title;
  std::string x_label;  // with its unit, e.g. "time (s)"
  std::string y_label;
  std::vector<Series> series;
  std::optional<std::pair<double, double>> y_range;  // default: the data's range
  std::vector<Tick> y_ticks;                         // default: round numbers
};

// A grid of panels, filled row by row, rendered as a self-contained SVG that
// browsers, GitHub and Inkscape show as it is. Legends stand to the right of
// each panel's plotting area, never over the data.
struct Figure {
  std::string title;
  int columns = 1;
  double panel_width_px = 360.0;
  double panel_height_px = 190.0;
  std::vector<Panel> panels;
};

[[nodiscard]] std::string render_svg(const Figure& figure);

// Writes the SVG atomically; throws io::FileWriteError naming the file.
void write_svg(const Figure& figure, const std::filesystem::path& path);

// Round tick positions (1, 2 or 5 × 10ⁿ apart) covering [low, high].
[[nodiscard]] std::vector<double> nice_ticks(double low, double high, int approximate_count);

}  // namespace gaitdds::offline::plot
