#include "gaitdds/offline/eval/mode_slope_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace gaitdds::offline::eval {

std::vector<ModeSlopeAnswer> answer_mode_and_slope(std::span<const model::Model> classifiers,
                                                   const signal::NormalizationStats& classifier_stats,
                                                   std::span<const model::Model> estimators,
                                                   const signal::NormalizationStats& estimator_stats,
                                                   const formats::Recording& recording, std::size_t margin_samples,
                                                   std::size_t mode_smoothing_samples) {
  const LabelledPredictions modes =
      predict_labelled(classifiers, recording, classifier_stats, margin_samples, mode_smoothing_samples);
  const LabelledPredictions slopes = predict_labelled(estimators, recording, estimator_stats, margin_samples, 1);
  std::unordered_map<std::size_t, float> slope_of_sample;
  const std::vector<std::size_t>& slope_samples = slopes.labelled.windows.sample_indices;
  for (std::size_t row = 0; row < slope_samples.size(); ++row) {
    slope_of_sample.emplace(slope_samples[row], slopes.outputs(2, static_cast<Eigen::Index>(row)));
  }
  std::vector<ModeSlopeAnswer> answers;
  const std::vector<std::size_t>& samples = modes.labelled.windows.sample_indices;
  std::size_t previous_sample = std::numeric_limits<std::size_t>::max();
  for (std::size_t row = 0; row < samples.size(); ++row) {
    const auto slope = slope_of_sample.find(samples[row]);
    if (slope == slope_of_sample.end()) {
      continue;  // the estimator's window is not ready yet
    }
    const auto c = static_cast<Eigen::Index>(row);
    answers.push_back({modes.labelled.mode[row],
                       modes.labelled.near_mode_change[row],
                       !answers.empty() && samples[row] == previous_sample + 1,
                       {modes.outputs(0, c), modes.outputs(1, c), modes.outputs(2, c)},
                       slope->second});
    previous_sample = samples[row];
  }
  return answers;
}

std::size_t SlopeLikelihood::bin(float slope_deg) {
  const float clamped = std::clamp(slope_deg, -static_cast<float>(kRangeDeg), static_cast<float>(kRangeDeg));
  return static_cast<std::size_t>(std::lround(clamped) + kRangeDeg);
}

void SlopeLikelihood::add(formats::ModeLabel truth, float slope_deg) {
  if (!formats::is_gait_mode(truth) || !std::isfinite(slope_deg)) {
    return;
  }
  const auto mode = static_cast<std::size_t>(truth);
  ++counts_[mode][bin(slope_deg)];
  ++totals_[mode];
}

void SlopeLikelihood::merge(const SlopeLikelihood& other) {
  for (std::size_t m = 0; m < 3; ++m) {
    for (std::size_t b = 0; b < kBins; ++b) {
      counts_[m][b] += other.counts_[m][b];
    }
    totals_[m] += other.totals_[m];
  }
}

double SlopeLikelihood::log_likelihood(std::size_t mode, float slope_deg) const {
  if (!std::isfinite(slope_deg)) {
    return -std::log(static_cast<double>(kBins));  // the same for every mode: no evidence either way
  }
  return std::log(static_cast<double>(counts_[mode][bin(slope_deg)] + 1) / static_cast<double>(totals_[mode] + kBins));
}

SlopeLikelihood steady_slope_likelihood(std::span<const ModeSlopeAnswer> answers) {
  SlopeLikelihood likelihood;
  for (const ModeSlopeAnswer& a : answers) {
    if (!a.near_mode_change) {
      likelihood.add(a.label, a.slope_deg);
    }
  }
  return likelihood;
}

std::size_t fused_mode(const ModeSlopeAnswer& answer, const SlopeLikelihood& likelihood) {
  constexpr double kSmallestProbability = 1e-6;  // a network's 0 is "very unlikely", not "impossible"
  std::size_t best = 0;
  double best_score = -std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < 3; ++m) {
    const double score = std::log(std::max<double>(answer.probabilities[m], kSmallestProbability)) +
                         likelihood.log_likelihood(m, answer.slope_deg);
    if (score > best_score) {
      best_score = score;
      best = m;
    }
  }
  return best;
}

ModelScores score_fused_modes(std::span<const ModeSlopeAnswer> answers, const SlopeLikelihood& likelihood,
                              double sample_period_ms) {
  std::vector<ModeDecision> decisions;
  decisions.reserve(answers.size());
  for (const ModeSlopeAnswer& a : answers) {
    decisions.push_back({a.label, a.near_mode_change, a.follows_previous, fused_mode(a, likelihood)});
  }
  return score_mode_decisions(decisions, sample_period_ms);
}

std::vector<ModelScores> score_fused_modes_by_subject(
    const std::vector<std::vector<ModeSlopeAnswer>>& answers_by_subject, double sample_period_ms) {
  std::vector<SlopeLikelihood> own;
  for (const auto& answers : answers_by_subject) {
    own.push_back(steady_slope_likelihood(answers));
  }
  std::vector<ModelScores> scores;
  for (std::size_t k = 0; k < answers_by_subject.size(); ++k) {
    SlopeLikelihood others;
    for (std::size_t j = 0; j < own.size(); ++j) {
      if (j != k) {
        others.merge(own[j]);
      }
    }
    scores.push_back(score_fused_modes(answers_by_subject[k], others, sample_period_ms));
  }
  return scores;
}

}  // namespace gaitdds::offline::eval
