#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitdds/core/signal/mounting.hpp"
#include "gaitdds/core/signal/sagittal_sample.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::formats {

// Per-sample locomotion label. NotWalking covers standing, sitting, turning on
// the spot...; Unlabelled means nobody said.
enum class ModeLabel : std::uint8_t {
  LevelWalking = 0,
  StairAscent = 1,
  StairDescent = 2,
  NotWalking = 3,
  Unlabelled = 4
};
[[nodiscard]] const char* to_string(ModeLabel mode);  // "LW", "SA", "SD", "NW", ""
[[nodiscard]] std::optional<ModeLabel> parse_mode_label(std::string_view text);
[[nodiscard]] inline bool is_gait_mode(ModeLabel m) { return m <= ModeLabel::StairDescent; }

struct RecordingMetadata {
  std::string device_id;
  std::string side;  // "left" or "right"
  std::string subject;
  double sample_rate_hz = 200.0;
  std::string source;               // free text: device, tool and seed, import ...
  signal::MountingConfig mounting;  // how the sensor sat; the CSV holds shank-frame values already
};

// A labelled recording of one device (docs/recording-format.md). Vectors are
// in the shank frame of docs/conventions.md. Unknown labels are NaN
// (phase, slope) or ModeLabel::Unlabelled.
struct Recording {
  RecordingMetadata metadata;
  std::vector<double> time_s;
  std::vector<signal::Vec3> acc_mps2;
  std::vector<signal::Vec3> gyro_radps;
  // Foot force sensors, empty if the recording has none.
  std::vector<double> heel_force, ball_force, toe_force;
  std::vector<double> phase_percent;
  std::vector<double> slope_deg;
  std::vector<ModeLabel> mode;
  // Presses of the hand-held mode button: the chosen mode at the sample of a
  // press, Unlabelled elsewhere; empty if the recording has no button column.
  std::vector<ModeLabel> button;
  // Columns the reader did not know and skipped, for the caller to report.
  std::vector<std::string> ignored_columns;

  [[nodiscard]] std::size_t size() const { return time_s.size(); }
  [[nodiscard]] bool has_contact() const { return !heel_force.empty(); }
  [[nodiscard]] std::vector<signal::SagittalSample> sagittal() const;
  // Throws std::invalid_argument if the columns differ in length.
  void validate() const;
};

// "<file>:<line>[:<column>]: <problem>" — one line.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The metadata file that belongs to a CSV: walk.csv → walk.yaml.
[[nodiscard]] std::filesystem::path metadata_path_for(const std::filesystem::path& csv_path);

// Writes <csv_path> and its metadata file. Throws RecordingError.
void write_recording(const Recording& recording, const std::filesystem::path& csv_path);
// Reads and validates both files. Throws RecordingError naming file, line and column.
[[nodiscard]] Recording read_recording(const std::filesystem::path& csv_path);

}  // namespace gaitdds::offline::formats
