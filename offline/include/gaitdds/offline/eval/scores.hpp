#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <ostream>
#include <vector>
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::eval {

// Error measures of the paper's Table II, plus RMSE and a confusion matrix.
struct Scores {
  std::size_t phase_samples = 0;
  double phase_mae_percent = 0.0;  // circular: |99 % − 1 %| = 2 %
  double phase_rmse_percent = 0.0;
  std::size_t slope_samples = 0;
  double slope_mae_deg = 0.0;
  double slope_rmse_deg = 0.0;
  // Stair samples (slope label ≠ 0) whose estimate has the label's sign.
  std::size_t slope_sign_samples = 0;
  double slope_sign_accuracy = 0.0;  // fraction in [0, 1]
  std::size_t mode_samples = 0;
  double accuracy = 0.0;  // fraction in [0, 1]
  // confusion[truth][predicted], indexed LW, SA, SD.
  std::array<std::array<std::size_t, 3>, 3> confusion{};
  // Per true mode, the share predicted as it (NaN without samples of it);
  // balanced accuracy is their mean over the modes that occur.
  std::array<double, 3> recall{};
  double balanced_accuracy = 0.0;
  // Labelled changes from one gait mode to another, and how long after each
  // the predicted mode first was the new one (median and 90th percentile;
  // NaN without changes). A change never followed before the label changed
  // again or the recording ended is counted as missed, not timed. An
  // estimator's count only the changes into SA or SD, followed when its slope
  // has come halfway to the stairs' labelled slope.
  std::size_t mode_changes = 0;
  std::size_t mode_changes_missed = 0;
  double mode_change_delay_median_ms = 0.0;
  double mode_change_delay_p90_ms = 0.0;
};

class ScoreAccumulator {
 public:
  void add_phase(double truth_percent, double estimate_percent);
  void add_slope(double truth_deg, double estimate_deg);
  void add_mode(std::size_t truth, std::size_t predicted);  // 0 LW, 1 SA, 2 SD
  // A labelled change of gait mode; nullopt: the prediction never followed it.
  void add_mode_change(std::optional<double> delay_ms);
  void merge(const ScoreAccumulator& other);
  [[nodiscard]] Scores scores() const;

 private:
  std::size_t phase_n_ = 0;
  double phase_abs_ = 0.0, phase_sq_ = 0.0;
  std::size_t slope_n_ = 0;
  double slope_abs_ = 0.0, slope_sq_ = 0.0;
  std::size_t slope_sign_n_ = 0, slope_sign_correct_ = 0;
  std::array<std::array<std::size_t, 3>, 3> confusion_{};
  std::vector<double> mode_change_delays_ms_;
  std::size_t mode_changes_missed_ = 0;
};

// One JSON object with every field of the scores (NaN as null).
void write_scores_json(std::ostream& out, const Scores& s);

}  // namespace gaitdds::offline::eval
