#pragma once

// Scores of answers the services gave in a live session (a recorded
// estimate table) against a labelled recording of the same samples, with the
// paper's protocol: only answers marked valid count, as only those reach the
// prosthesis; steady gait and transitions apart.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/formats/estimate_table.hpp"
#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::offline::eval {

// For each answer, the recording row at its time (within a quarter of a
// sample period), or nothing.
[[nodiscard]] std::vector<std::optional<std::size_t>> rows_of_answers(const formats::EstimateTable& table,
                                                                      const formats::Recording& recording);

struct RecordedAnswerScores {
  ModelScores phase;  // gait/phase answers marked valid: phase and slope
  ModelScores mode;   // gait/mode answers marked valid
  std::size_t answers = 0;
  std::size_t unmatched = 0;  // answers at a time the recording has no sample at
  std::array<std::size_t, formats::kEstimateStatusNames.size()> phase_status{}, mode_status{};
  // Steady-gait samples of the recording (labelled LW/SA/SD, not near a
  // change), and those with a valid answer of both kinds.
  std::size_t steady_gait_samples = 0;
  std::size_t steady_gait_answered_valid = 0;
};

[[nodiscard]] RecordedAnswerScores score_recorded_answers(const formats::EstimateTable& table,
                                                          const formats::Recording& recording,
                                                          std::size_t margin_samples);

}  // namespace gaitdds::offline::eval
