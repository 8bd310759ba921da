#include "gaitdds/offline/eval/estimate_check_rates.hpp"

#include <cmath>
#include <map>

#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/training/dataset.hpp"

namespace gaitdds::offline::eval {

void CheckCounts::merge(const CheckCounts& other) {
  answers += other.answers;
  refused += other.refused;
  by_bit.merge(other.by_bit.counts());
  phase_vector_norms.insert(phase_vector_norms.end(), other.phase_vector_norms.begin(), other.phase_vector_norms.end());
  top_probabilities.insert(top_probabilities.end(), other.top_probabilities.begin(), other.top_probabilities.end());
  passed.merge(other.passed);
  refused_scores.merge(other.refused_scores);
  for (std::size_t k = 0; k < by_disagreement.size(); ++k) {
    by_disagreement[k] += other.by_disagreement[k];
  }
  disagreeing.merge(other.disagreeing);
}

namespace {

void count(CheckCounts& counts, std::uint16_t failed) {
  ++counts.answers;
  if (failed == 0) {
    return;
  }
  ++counts.refused;
  counts.by_bit.add(failed);
}

// Column of each sample index in a batch of predictions.
std::map<std::size_t, Eigen::Index> columns_by_sample(const RecordingPredictions& p) {
  std::map<std::size_t, Eigen::Index> columns;
  for (std::size_t c = 0; c < p.sample_indices.size(); ++c) {
    columns.emplace(p.sample_indices[c], static_cast<Eigen::Index>(c));
  }
  return columns;
}

void add_scores(ScoreAccumulator& scores, const formats::Recording& recording, std::size_t i, const BatchAnswer& a) {
  if (std::isfinite(recording.phase_percent[i])) {
    scores.add_phase(recording.phase_percent[i], a.phase.phase_percent);
  }
  if (std::isfinite(recording.slope_deg[i])) {
    scores.add_slope(recording.slope_deg[i], a.phase.slope_deg);
  }
  scores.add_mode(static_cast<std::size_t>(recording.mode[i]), static_cast<std::size_t>(a.mode.mode));
}

}  // namespace

BatchAnswer batch_answer(const nn::MatrixX<float>& phase_outputs, Eigen::Index phase_column,
                         const nn::MatrixX<float>& mode_outputs, Eigen::Index mode_column,
                         const online::EstimateBounds& bounds) {
  BatchAnswer a;
  const double x = phase_outputs(0, phase_column), y = phase_outputs(1, phase_column);
  a.phase = {signal::vector_to_phase({x, y}), x, y, static_cast<double>(phase_outputs(2, phase_column))};
  Eigen::Index best = 0;
  mode_outputs.col(mode_column).maxCoeff(&best);
  const auto p = mode_outputs.col(mode_column);
  a.mode = {static_cast<int>(best), {p(0), p(1), p(2)}};
  a.failed_checks = static_cast<std::uint16_t>(online::check_phase_estimate(a.phase, bounds) |
                                               online::check_mode_estimate(a.mode, bounds));
  return a;
}

CheckRates estimate_check_rates(const model::Model& estimator, const model::Model& classifier,
                                const formats::Recording& recording, const signal::NormalizationStats& estimator_stats,
                                const signal::NormalizationStats& classifier_stats, std::size_t margin_samples,
                                const online::EstimateBounds& bounds) {
  const RecordingPredictions phase = predict_recording(estimator, recording, estimator_stats);
  const RecordingPredictions mode = predict_recording(classifier, recording, classifier_stats);
  const std::map<std::size_t, Eigen::Index> mode_columns = columns_by_sample(mode);
  const std::vector<bool> near = training::near_mode_change(recording.mode, margin_samples);
  CheckRates rates;
  for (std::size_t c = 0; c < phase.sample_indices.size(); ++c) {
    const std::size_t i = phase.sample_indices[c];
    const auto m = mode_columns.find(i);
    if (m == mode_columns.end() || !formats::is_gait_mode(recording.mode[i])) {
      continue;
    }
    const BatchAnswer a = batch_answer(phase.outputs, static_cast<Eigen::Index>(c), mode.outputs, m->second, bounds);
    CheckCounts& counts = near[i] ? rates.transitions : rates.steady;
    count(counts, a.failed_checks);
    counts.phase_vector_norms.push_back(std::hypot(a.phase.phase_x, a.phase.phase_y));
    counts.top_probabilities.push_back(a.mode.probabilities[static_cast<std::size_t>(a.mode.mode)]);
    std::vector<ScoreAccumulator*> scored{a.failed_checks == 0 ? &counts.passed : &counts.refused_scores};
    if (a.failed_checks == 0) {
      const online::ModeSlopeDisagreement kind =
          online::mode_slope_disagreement(a.mode.mode, a.phase.slope_deg, bounds);
      ++counts.by_disagreement[static_cast<std::size_t>(kind)];
      if (kind != online::ModeSlopeDisagreement::kNone) {
        scored.push_back(&counts.disagreeing);
      }
    }
    for (ScoreAccumulator* scores : scored) {
      add_scores(*scores, recording, i, a);
    }
  }
  return rates;
}

}  // namespace gaitdds::offline::eval
