#include "figure.hpp"

#include <cmath>
#include <limits>

#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/eval/recorded_answers.hpp"

namespace gaitdds::tools {

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kTruthColour = "#222222";
constexpr const char* kAnswerColour = "#d62728";
constexpr std::array<const char*, 3> kModeColours{"#1f77b4", "#2ca02c", "#d62728"};

// The samples of [from_s, to_s] of a recording.
struct Stretch {
  std::size_t begin, end;
  std::vector<double> time_s;

  [[nodiscard]] std::vector<double> take(const std::vector<double>& per_sample) const {
    return {per_sample.begin() + static_cast<long>(begin), per_sample.begin() + static_cast<long>(end)};
  }
};

Stretch stretch_of(const formats::Recording& recording, double from_s, double to_s) {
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
  return stretch;
}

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

std::string model_name(const char* role, const NormalizedModel& m) {
  return std::string(role) + " " + (m.model->model_id.empty() ? "(no id)" : m.model->model_id);
}

void add_to_source(std::string& source, const std::string& part) { source += (source.empty() ? "" : ", ") + part; }

plot::Panel panel(std::string title, std::string y_label) {
  plot::Panel p;
  p.title = std::move(title);
  p.x_label = "time (s)";
  p.y_label = std::move(y_label);
  return p;
}

}  // namespace

FigureAnswers model_answers(const formats::Recording& recording, const FigureModels& models) {
  const std::size_t n = recording.size();
  FigureAnswers answers;
  if (models.estimator) {
    const auto p = eval::predict_recording(*models.estimator->model, recording, models.estimator->stats);
    answers.phase_percent = per_sample(n, p, [](const auto& c) { return signal::vector_to_phase({c(0), c(1)}); });
    answers.slope_deg = per_sample(n, p, [](const auto& c) { return static_cast<double>(c(2)); });
    add_to_source(answers.source, model_name("estimator", *models.estimator));
  }
  if (models.classifier) {
    const auto p = eval::predict_recording(*models.classifier->model, recording, models.classifier->stats);
    std::array<std::vector<double>, 3> probabilities;
    for (Eigen::Index m = 0; m < 3; ++m) {
      probabilities[static_cast<std::size_t>(m)] =
          per_sample(n, p, [m](const auto& c) { return static_cast<double>(c(m)); });
    }
    answers.mode_probabilities = std::move(probabilities);
    answers.mode = predicted_mode(n, p);
    add_to_source(answers.source, model_name("classifier", *models.classifier));
  }
  if (models.baseline) {
    const auto p = eval::predict_recording(*models.baseline->model, recording, models.baseline->stats);
    answers.baseline_mode = predicted_mode(n, p);
    add_to_source(answers.source, model_name("baseline", *models.baseline));
  }
  return answers;
}

FigureAnswers recorded_answers(const formats::Recording& recording, const formats::EstimateTable& table,
                               const std::string& source) {
  const std::size_t n = recording.size();
  FigureAnswers answers;
  answers.source = source;
  answers.mode_label = "services";
  answers.phase_percent.emplace(n, kNaN);
  answers.slope_deg.emplace(n, kNaN);
  answers.mode.emplace(n, kNaN);
  answers.mode_probabilities.emplace();
  for (std::vector<double>& p : *answers.mode_probabilities) {
    p.assign(n, kNaN);
  }
  const std::vector<std::optional<std::size_t>> rows = eval::rows_of_answers(table, recording);
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const formats::RecordedAnswer& a = table.rows[k];
    if (!rows[k]) {
      continue;
    }
    const std::size_t i = *rows[k];
    if (a.phase_valid()) {
      (*answers.phase_percent)[i] = a.phase_percent;
      (*answers.slope_deg)[i] = a.slope_deg;
    }
    if (a.mode_valid()) {
      (*answers.mode)[i] = a.mode;
      for (std::size_t m = 0; m < 3; ++m) {
        (*answers.mode_probabilities)[m][i] = a.probabilities[m];
      }
    }
  }
  return answers;
}

plot::Figure prediction_figure(const formats::Recording& recording, const std::string& name,
                               const FigureAnswers& answers, double from_s, double to_s) {
  const Stretch stretch = stretch_of(recording, from_s, to_s);
  plot::Figure figure;
  figure.title = name + " against the truth: " + answers.source;
  figure.columns = 1;
  figure.panel_width_px = 960.0;
  figure.panel_height_px = 170.0;

  if (answers.phase_percent) {
    plot::Panel phase = panel("gait phase (0 % at touchdown)", "gait phase (%)");
    phase.y_range = std::pair{0.0, 100.0};
    phase.series.push_back({"truth", stretch.time_s, stretch.take(recording.phase_percent), kTruthColour, false});
    phase.series.push_back({"estimate", stretch.time_s, stretch.take(*answers.phase_percent), kAnswerColour, false});
    figure.panels.push_back(std::move(phase));
  }
  if (answers.slope_deg) {
    plot::Panel slope = panel("stair slope (+ ascent, − descent)", "slope (°)");
    slope.series.push_back({"truth", stretch.time_s, stretch.take(recording.slope_deg), kTruthColour, false});
    slope.series.push_back({"estimate", stretch.time_s, stretch.take(*answers.slope_deg), kAnswerColour, false});
    figure.panels.push_back(std::move(slope));
  }
  if (answers.mode_probabilities) {
    plot::Panel probabilities = panel("mode probabilities (300 ms window)", "probability (0-1)");
    probabilities.y_range = std::pair{0.0, 1.0};
    for (std::size_t m = 0; m < 3; ++m) {
      probabilities.series.push_back({std::string("P(") + formats::to_string(static_cast<formats::ModeLabel>(m)) + ")",
                                      stretch.time_s, stretch.take((*answers.mode_probabilities)[m]), kModeColours[m],
                                      false});
    }
    figure.panels.push_back(std::move(probabilities));
  }
  std::vector<double> true_mode(recording.size());
  for (std::size_t i = 0; i < recording.size(); ++i) {
    true_mode[i] = mode_number(recording.mode[i]);
  }
  plot::Panel modes = panel("locomotion mode", "mode");
  modes.y_range = std::pair{-0.2, 2.2};
  modes.y_ticks = {{0.0, "LW"}, {1.0, "SA"}, {2.0, "SD"}};
  modes.series.push_back({"truth", stretch.time_s, stretch.take(true_mode), kTruthColour, false});
  if (answers.mode) {
    modes.series.push_back({answers.mode_label, stretch.time_s, stretch.take(*answers.mode), kAnswerColour, false});
  }
  if (answers.baseline_mode) {
    modes.series.push_back({"no history", stretch.time_s, stretch.take(*answers.baseline_mode), "#ff7f0e", true});
  }
  figure.panels.push_back(std::move(modes));
  return figure;
}

}  // namespace gaitdds::tools
