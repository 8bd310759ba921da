#pragma once

// The services' answers for one device as a CSV table
// (docs/recorder.md#recorded-estimates): what gait-export --estimates writes
// from a recording and gait-eval --recorded-estimates scores against labels.
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitdds::offline::formats {

// The status names of the estimate topics (gait/phase, gait/mode), lower case.
inline constexpr std::array<const char*, 7> kEstimateStatusNames = {
    "unknown", "fault", "calibrating", "not_walking", "input_gap", "implausible", "valid"};

// One sample's answers; a half the recording did not hold has an empty status.
struct RecordedAnswer {
  double time_s = 0.0;  // the MCU's clock at the sample (source_mcu_time_us)
  std::uint32_t seq = 0;
  double phase_percent = 0.0, phase_x = 0.0, phase_y = 0.0, slope_deg = 0.0;
  std::string phase_status;
  std::uint16_t phase_failed_checks = 0;
  int mode = -1;  // 0 LW, 1 SA, 2 SD; -1 without a gait/mode answer
  std::array<double, 3> probabilities{};
  std::string mode_status;
  std::uint16_t mode_failed_checks = 0;
  double answer_age_ms = 0.0;  // the later half's publish time − the sample's arrival at the bridge

  [[nodiscard]] bool phase_valid() const { return phase_status == "valid"; }
  [[nodiscard]] bool mode_valid() const { return mode_status == "valid"; }
};

struct EstimateTable {
  std::vector<RecordedAnswer> rows;  // in sample order
};

class EstimateTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws core::io::FileWriteError naming the file.
void write_estimate_table(const EstimateTable& table, const std::filesystem::path& csv_path);

// Throws EstimateTableError naming the file, line and column.
[[nodiscard]] EstimateTable read_estimate_table(const std::filesystem::path& csv_path);

}  // namespace gaitdds::offline::formats
