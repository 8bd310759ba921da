#include "gaitdds/offline/eval/recorded_answers.hpp"

#include <algorithm>
#include <cmath>

#include "gaitdds/offline/training/dataset.hpp"

namespace gaitdds::offline::eval {

namespace {

std::size_t status_index(const std::string& status) {
  const auto* name = std::find(formats::kEstimateStatusNames.begin(), formats::kEstimateStatusNames.end(), status);
  return name == formats::kEstimateStatusNames.end()
             ? 0
             : static_cast<std::size_t>(name - formats::kEstimateStatusNames.begin());
}

}  // namespace

std::vector<std::optional<std::size_t>> rows_of_answers(const formats::EstimateTable& table,
                                                        const formats::Recording& recording) {
  const double tolerance_s = 0.25 / recording.metadata.sample_rate_hz;
  const std::vector<double>& t = recording.time_s;
  std::vector<std::optional<std::size_t>> rows;
  rows.reserve(table.rows.size());
  for (const formats::RecordedAnswer& a : table.rows) {
    const auto at = std::lower_bound(t.begin(), t.end(), a.time_s - tolerance_s);
    rows.push_back(at != t.end() && std::abs(*at - a.time_s) <= tolerance_s
                       ? std::optional<std::size_t>(static_cast<std::size_t>(at - t.begin()))
                       : std::nullopt);
  }
  return rows;
}

RecordedAnswerScores score_recorded_answers(const formats::EstimateTable& table, const formats::Recording& recording,
                                            std::size_t margin_samples) {
  const std::vector<bool> near = training::near_mode_change(recording.mode, margin_samples);
  const std::vector<std::optional<std::size_t>> rows = rows_of_answers(table, recording);
  RecordedAnswerScores s;
  s.answers = table.rows.size();
  std::vector<bool> answered_valid(recording.size(), false);
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const formats::RecordedAnswer& a = table.rows[k];
    ++s.phase_status[status_index(a.phase_status)];
    ++s.mode_status[status_index(a.mode_status)];
    if (!rows[k]) {
      ++s.unmatched;
      continue;
    }
    const std::size_t i = *rows[k];
    const formats::ModeLabel label = recording.mode[i];
    answered_valid[i] = a.phase_valid() && a.mode_valid();
    // As evaluate_model: phase and slope wherever they are labelled in gait
    // or unlabelled time, the mode only where the label is a gait mode.
    if (a.phase_valid() && (formats::is_gait_mode(label) || label == formats::ModeLabel::Unlabelled)) {
      ScoreAccumulator& target = near[i] ? s.phase.transitions : s.phase.steady;
      if (!std::isnan(recording.phase_percent[i])) {
        target.add_phase(recording.phase_percent[i], a.phase_percent);
      }
      if (!std::isnan(recording.slope_deg[i])) {
        target.add_slope(recording.slope_deg[i], a.slope_deg);
      }
    }
    if (a.mode_valid() && formats::is_gait_mode(label) && a.mode >= 0 && a.mode < 3) {
      (near[i] ? s.mode.transitions : s.mode.steady)
          .add_mode(static_cast<std::size_t>(label), static_cast<std::size_t>(a.mode));
    }
  }
  for (std::size_t i = 0; i < recording.size(); ++i) {
    if (formats::is_gait_mode(recording.mode[i]) && !near[i]) {
      ++s.steady_gait_samples;
      s.steady_gait_answered_valid += answered_valid[i] ? 1U : 0U;
    }
  }
  return s;
}

}  // namespace gaitdds::offline::eval
