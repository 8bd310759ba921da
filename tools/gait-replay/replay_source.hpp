#pragma once

#include <gaitdds/msg/gaitdds.h>

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace gaitdds::tools {

// One sample to publish, at its time relative to the first (original timing).
struct ReplayEvent {
  double time_s = 0.0;
  std::variant<msg::ImuSample, msg::ContactSample, msg::ModeLabel> sample;
};

struct ReplaySource {
  std::vector<ReplayEvent> events;  // in time order
  std::string description;          // for the summary line
  std::size_t skipped = 0;          // samples left out: dropped (NaN) rows, undecodable messages
};

// A labelled recording (CSV + YAML): gait/imu from every row with finite IMU
// values (seq = row index, so a dropped row is a sequence gap), gait/contact
// from the force columns, gait/mode_label from button presses.
// device_id "" = the recording's own. Throws offline::formats::RecordingError.
[[nodiscard]] ReplaySource read_csv_source(const std::filesystem::path& path, const std::string& device_id);

// An MCAP recording of the recorder: its gait/imu, gait/contact and
// gait/mode_label messages with their original spacing (log time); the
// estimates in it are left out — replay is for regenerating them.
// Throws std::runtime_error naming the file.
[[nodiscard]] ReplaySource read_mcap_source(const std::filesystem::path& path);

}  // namespace gaitdds::tools
