#include "gaitdds/offline/eval/scores.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitdds/core/signal/gait_phase.hpp"

namespace gaitdds::offline::eval {

void ScoreAccumulator::add_phase(double truth_percent, double estimate_percent) {
  const double error = signal::circular_phase_error(truth_percent, estimate_percent);
  ++phase_n_;
  phase_abs_ += error;
  phase_sq_ += error * error;
}

void ScoreAccumulator::add_slope(double truth_deg, double estimate_deg) {
  const double error = estimate_deg - truth_deg;
  ++slope_n_;
  slope_abs_ += std::abs(error);
  slope_sq_ += error * error;
  if (truth_deg != 0.0) {
    ++slope_sign_n_;
    slope_sign_correct_ += (estimate_deg > 0.0) == (truth_deg > 0.0) ? 1U : 0U;
  }
}

void ScoreAccumulator::add_mode(std::size_t truth, std::size_t predicted) {
  if (truth > 2 || predicted > 2) {
    throw std::out_of_range("mode index must be 0 (LW), 1 (SA) or 2 (SD)");
  }
  ++confusion_[truth][predicted];
}

void ScoreAccumulator::add_mode_change(std::optional<double> delay_ms) {
  if (delay_ms) {
    mode_change_delays_ms_.push_back(*delay_ms);
  } else {
    ++mode_changes_missed_;
  }
}

void ScoreAccumulator::merge(const ScoreAccumulator& other) {
  phase_n_ += other.phase_n_;
  phase_abs_ += other.phase_abs_;
  phase_sq_ += other.phase_sq_;
  slope_n_ += other.slope_n_;
  slope_abs_ += other.slope_abs_;
  slope_sq_ += other.slope_sq_;
  slope_sign_n_ += other.slope_sign_n_;
  slope_sign_correct_ += other.slope_sign_correct_;
  for (std::size_t t = 0; t < 3; ++t) {
    for (std::size_t p = 0; p < 3; ++p) {
      confusion_[t][p] += other.confusion_[t][p];
    }
  }
  mode_change_delays_ms_.insert(mode_change_delays_ms_.end(), other.mode_change_delays_ms_.begin(),
                                other.mode_change_delays_ms_.end());
  mode_changes_missed_ += other.mode_changes_missed_;
}

namespace {

// The q-quantile (nearest rank) of `values`; NaN when empty.
double quantile(std::vector<double> values, double q) {
  if (values.empty()) {
    return std::nan("");
  }
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  const auto k = static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(rank, 1, values.size()) - 1);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

}  // namespace

Scores ScoreAccumulator::scores() const {
  const auto mean = [](double sum, std::size_t n) { return n == 0 ? std::nan("") : sum / static_cast<double>(n); };
  Scores s;
  s.phase_samples = phase_n_;
  s.phase_mae_percent = mean(phase_abs_, phase_n_);
  s.phase_rmse_percent = std::sqrt(mean(phase_sq_, phase_n_));
  s.slope_samples = slope_n_;
  s.slope_mae_deg = mean(slope_abs_, slope_n_);
  s.slope_rmse_deg = std::sqrt(mean(slope_sq_, slope_n_));
  s.slope_sign_samples = slope_sign_n_;
  s.slope_sign_accuracy = mean(static_cast<double>(slope_sign_correct_), slope_sign_n_);
  s.confusion = confusion_;
  std::size_t correct = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    correct += confusion_[k][k];
    for (std::size_t p = 0; p < 3; ++p) {
      s.mode_samples += confusion_[k][p];
    }
  }
  s.accuracy = mean(static_cast<double>(correct), s.mode_samples);
  double recall_sum = 0.0;
  std::size_t modes_present = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t of_mode = confusion_[k][0] + confusion_[k][1] + confusion_[k][2];
    s.recall[k] = mean(static_cast<double>(confusion_[k][k]), of_mode);
    if (of_mode > 0) {
      recall_sum += s.recall[k];
      ++modes_present;
    }
  }
  s.balanced_accuracy = mean(recall_sum, modes_present);
  s.mode_changes = mode_change_delays_ms_.size() + mode_changes_missed_;
  s.mode_changes_missed = mode_changes_missed_;
  s.mode_change_delay_median_ms = quantile(mode_change_delays_ms_, 0.5);
  s.mode_change_delay_p90_ms = quantile(mode_change_delays_ms_, 0.9);
  return s;
}

void write_scores_json(std::ostream& out, const Scores& s) {
  const auto value = [](double v) { return std::isnan(v) ? std::string("null") : std::to_string(v); };
  out << "{\"phase_samples\": " << s.phase_samples << ", \"phase_mae_percent\": " << value(s.phase_mae_percent)
      << ", \"phase_rmse_percent\": " << value(s.phase_rmse_percent) << ", \"slope_samples\": " << s.slope_samples
      << ", \"slope_mae_deg\": " << value(s.slope_mae_deg) << ", \"slope_rmse_deg\": " << value(s.slope_rmse_deg)
      << ", \"slope_sign_samples\": " << s.slope_sign_samples
      << ", \"slope_sign_accuracy\": " << value(s.slope_sign_accuracy) << ", \"mode_samples\": " << s.mode_samples
      << ", \"accuracy\": " << value(s.accuracy) << ", \"balanced_accuracy\": " << value(s.balanced_accuracy)
      << ", \"recall\": [" << value(s.recall[0]) << ", " << value(s.recall[1]) << ", " << value(s.recall[2])
      << "], \"confusion\": [";
  for (std::size_t t = 0; t < 3; ++t) {
    out << (t ? ", " : "") << "[" << s.confusion[t][0] << ", " << s.confusion[t][1] << ", " << s.confusion[t][2] << "]";
  }
  out << "], \"mode_changes\": " << s.mode_changes << ", \"mode_changes_missed\": " << s.mode_changes_missed
      << ", \"mode_change_delay_median_ms\": " << value(s.mode_change_delay_median_ms)
      << ", \"mode_change_delay_p90_ms\": " << value(s.mode_change_delay_p90_ms) << "}";
}

}  // namespace gaitdds::offline::eval
