#include "figure.hpp"

#include <cmath>
#include <limits>

#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"

namespace gaitdds::tools {

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kTruthColour = "#222222";
constexpr std::array<const char*, 3> kModeColours{"#1f77b4", "#2ca02c", "#d62728"};

// Per-sample series over the chosen stretch; samples without an answer are NaN (gaps).
struct Stretch {
  std::size_t begin, end;
  std::vector<double> time_s;

  [[nodiscard]] std::vector<double> take(const std::vector<double>& per_sample) const {
    return {per_sample.begin() + static_cast<long>(begin), per_sample.begin() + static_cast<long>(end)};
  }
};

// One value per recording sample from a model's answers, NaN where it gave none.
template <typename Value>
std::vector<double> per_sample(std::size_t samples, const eval::RecordingPredictions& p, Value value) {
  std::vector<double> out(samples, kNaN);
  for (std::size_t row = 0; row < p.sample_indices.size(); ++row) {
    out[p.sample_indices[row]] = value(p.outputs.col(static_cast<Eigen::Index>(row)));
  }
  return out;
}

double mode_number(formats::ModeLabel m) { return formats::is_gait_mode(m) ? static_cast<double>(m) : kNaN; }

std::vector<double> predicted_mode(std::size_t samples, const eval::RecordingPredictions& p) {
  return per_sample(samples, p, [](const auto& column) {
    Eigen::Index best = 0;
    column.maxCoeff(&best);
    return static_cast<double>(best);
  });
}

}  // namespace

plot::Figure prediction_figure(const formats::Recording& recording, const std::string& name, const FigureModels& models,
                               double from_s, double to_s) {
  const std::size_t n = recording.size();
  Stretch stretch{0, 0, {}};
  while (stretch.begin < n && recording.time_s[stretch.begin] < from_s) {
    ++stretch.begin;
  }
  stretch.end = stretch.begin;
  while (stretch.end < n && recording.time_s[stretch.end] <= to_s) {
    ++stretch.end;
  }
  stretch.time_s = stretch.take(recording.time_s);

  plot::Figure figure;
  figure.title = name + ": estimates against the truth (as the paper's Figures 3 and 4)";
  figure.columns = 1;
  figure.panel_width_px = 900.0;
  figure.panel_height_px = 170.0;
  const auto panel = [&](std::string title, std::string y_label) {
    plot::Panel p;
    p.title = std::move(title);
    p.x_label = "time (s)";
    p.y_label = std::move(y_label);
    return p;
  };

  if (models.estimator) {
    const auto p = eval::predict_recording(*models.estimator->model, recording, models.estimator->stats);
    plot::Panel phase = panel("gait phase", "%");
    phase.y_range = std::pair{0.0, 100.0};
    phase.series.push_back({"truth", stretch.time_s, stretch.take(recording.phase_percent), kTruthColour, false});
    phase.series.push_back({"estimate", stretch.time_s,
                            stretch.take(per_sample(n, p,
                                                    [](const auto& c) {
                                                      return signal::vector_to_phase({c(0), c(1)});
                                                    })),
                            "#d62728", false});
    figure.panels.push_back(std::move(phase));
    plot::Panel slope = panel("stair slope (+ ascent, − descent)", "°");
    slope.series.push_back({"truth", stretch.time_s, stretch.take(recording.slope_deg), kTruthColour, false});
    slope.series.push_back({"estimate", stretch.time_s,
                            stretch.take(per_sample(n, p, [](const auto& c) { return static_cast<double>(c(2)); })),
                            "#d62728", false});
    figure.panels.push_back(std::move(slope));
  }

  std::vector<double> true_mode(n);
  for (std::size_t i = 0; i < n; ++i) {
    true_mode[i] = mode_number(recording.mode[i]);
  }
  plot::Panel modes = panel("locomotion mode (0 LW, 1 SA, 2 SD)", "mode");
  modes.y_range = std::pair{-0.2, 2.2};
  modes.series.push_back({"truth", stretch.time_s, stretch.take(true_mode), kTruthColour, false});
  if (models.classifier) {
    const auto p = eval::predict_recording(*models.classifier->model, recording, models.classifier->stats);
    plot::Panel probabilities = panel("classifier probabilities (300 ms window)", "probability");
    probabilities.y_range = std::pair{0.0, 1.0};
    for (Eigen::Index m = 0; m < 3; ++m) {
      probabilities.series.push_back(
          {std::string("P(") + formats::to_string(static_cast<formats::ModeLabel>(m)) + ")", stretch.time_s,
           stretch.take(per_sample(n, p, [m](const auto& c) { return static_cast<double>(c(m)); })),
           kModeColours[static_cast<std::size_t>(m)], false});
    }
    figure.panels.push_back(std::move(probabilities));
    modes.series.push_back({"classifier", stretch.time_s, stretch.take(predicted_mode(n, p)), "#d62728", false});
  }
  if (models.baseline) {
    const auto p = eval::predict_recording(*models.baseline->model, recording, models.baseline->stats);
    modes.series.push_back({"no history", stretch.time_s, stretch.take(predicted_mode(n, p)), "#ff7f0e", true});
  }
  figure.panels.push_back(std::move(modes));
  return figure;
}

}  // namespace gaitdds::tools
