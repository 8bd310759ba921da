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
  for (std::size_t i = 0; i < by_bit.size(); ++i) {
    by_bit[i] += other.by_bit[i];
  }
  phase_vector_norms.insert(phase_vector_norms.end(), other.phase_vector_norms.begin(), other.phase_vector_norms.end());
  top_probabilities.insert(top_probabilities.end(), other.top_probabilities.begin(), other.top_probabilities.end());
  passed.merge(other.passed);
  refused_scores.merge(other.refused_scores);
}

namespace {

void count(CheckCounts& counts, std::uint16_t failed) {
  ++counts.answers;
  if (failed == 0) {
    return;
  }
  ++counts.refused;
  for (std::size_t bit = 0; bit < counts.by_bit.size(); ++bit) {
    if ((failed & (1U << bit)) != 0) {
      ++counts.by_bit[bit];
    }
  }
}

// Column of each sample index in a batch of predictions.
std::map<std::size_t, Eigen::Index> columns_by_sample(const RecordingPredictions& p) {
  std::map<std::size_t, Eigen::Index> columns;
  for (std::size_t c = 0; c < p.sample_indices.size(); ++c) {
    columns.emplace(p.sample_indices[c], static_cast<Eigen::Index>(c));
  }
  return columns;
}

}  // namespace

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
    const auto pc = static_cast<Eigen::Index>(c);
    const double x = phase.outputs(0, pc), y = phase.outputs(1, pc);
    const std::uint16_t phase_failed = online::check_phase_estimate(
        {signal::vector_to_phase({x, y}), x, y, static_cast<double>(phase.outputs(2, pc))}, bounds);
    Eigen::Index best = 0;
    mode.outputs.col(m->second).maxCoeff(&best);
    const auto p = mode.outputs.col(m->second);
    const std::uint16_t mode_failed = online::check_mode_estimate({static_cast<int>(best), {p(0), p(1), p(2)}}, bounds);
    CheckCounts& counts = near[i] ? rates.transitions : rates.steady;
    count(counts, phase_failed | mode_failed);
    counts.phase_vector_norms.push_back(std::hypot(x, y));
    counts.top_probabilities.push_back(p(best));
    ScoreAccumulator& scores = (phase_failed | mode_failed) == 0 ? counts.passed : counts.refused_scores;
    if (std::isfinite(recording.phase_percent[i])) {
      scores.add_phase(recording.phase_percent[i], signal::vector_to_phase({x, y}));
    }
    if (std::isfinite(recording.slope_deg[i])) {
      scores.add_slope(recording.slope_deg[i], phase.outputs(2, pc));
    }
    scores.add_mode(static_cast<std::size_t>(recording.mode[i]), static_cast<std::size_t>(best));
  }
  return rates;
}

}  // namespace gaitdds::offline::eval
