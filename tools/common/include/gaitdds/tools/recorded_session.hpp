#pragma once

// The recorder's MCAP files of one session, decoded, and turned into the
// labelled-recording format (one device, labels empty) or into the table of
// the services' answers. gait-export writes them; gait-personalize trains on
// them.
#include <gaitdds/msg/gaitdds.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gaitdds/offline/formats/estimate_table.hpp"
#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::tools {

struct RecordedSession {
  std::vector<msg::ImuSample> imu;                                              // in recorded order
  std::map<std::pair<std::string, std::uint32_t>, msg::ContactSample> contact;  // by (device, seq)
  std::vector<msg::ModeLabel> presses;
  std::vector<msg::GaitPhaseEstimate> phase;
  std::vector<msg::ModeEstimate> mode;
  std::size_t undecodable = 0;
};

// Reads the files in order. A file cut by a crash gives the messages before
// the cut, and `warn` is told "<path>: <why>; using the N messages before it".
[[nodiscard]] RecordedSession read_recorded_session(const std::vector<std::string>& paths,
                                                    const std::function<void(const std::string&)>& warn);

// `requested` if the session has it; else the only device; throws
// std::runtime_error naming the devices when there are several or none.
[[nodiscard]] std::string choose_device(const RecordedSession& session, const std::string& requested);

// "left" or "right" from a device id that starts with it (e.g. "left_shank"), "" otherwise.
[[nodiscard]] std::string side_of_device_id(const std::string& device_id);

// One IMU sample of a device: its sequence number and the bridge's receipt
// time, which every answer to it carries too (seq alone repeats after an MCU
// restart).
using SampleKey = std::pair<std::uint32_t, std::int64_t>;
using SampleTimes = std::map<SampleKey, double>;  // the sample's row time in the exported recording

// One row per sample of the device in recorded order; missing sequence
// numbers (up to 1 s) become NaN rows, as the format asks. Time is the MCU's
// clock; after an MCU restart it continues from the host clock. Foot force
// columns only if the session has gait/contact, the button column only if it
// has gait/mode_label; the labels are empty (gait-label adds them).
[[nodiscard]] offline::formats::Recording to_recording(const RecordedSession& session, const std::string& device,
                                                       double sample_rate_hz, SampleTimes& time_of_sample);

// The answers to each sample of the device, both halves in one row, at the
// sample's time in the exported recording.
[[nodiscard]] offline::formats::EstimateTable to_estimate_table(const RecordedSession& session,
                                                                const std::string& device,
                                                                const SampleTimes& time_of_sample);

}  // namespace gaitdds::tools
