#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "gaitdds/mcu_link/byte_link.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"

namespace gaitdds::mcu_sim {

// CLOCK_MONOTONIC in ns: the time base of both logs (uplink sends, downlink receipts).
std::int64_t monotonic_ns();

struct DownlinkStats {
  std::uint64_t answers_valid = 0;    // answers to a sample that may be acted on
  std::uint64_t answers_invalid = 0;  // answers to a sample that must not
  std::uint64_t watchdog_frames = 0;  // "do not act" repeats while the estimates are late or gone
  std::map<std::uint16_t, std::uint64_t> invalid_reason_bits;  // bit → frames carrying it
  std::vector<double> valid_age_us;
  std::vector<mcu_link::EstimateMessage> answers;  // every non-watchdog frame, in arrival order
  mcu_link::DecoderCounters decoder;
  const char* last_decoder_error = "";
};

// The MCU's receive side: decodes the bridge's downlink frames on its own
// thread, keeps the newest, counts them and optionally logs each one (CSV).
class DownlinkMonitor {
 public:
  // With `key`, only authenticated downlink frames (protocol version 2) are taken.
  DownlinkMonitor(mcu_link::ByteLink& link, const std::optional<std::filesystem::path>& log_path,
                  const std::optional<mcu_link::LinkKey>& key);
  ~DownlinkMonitor();
  DownlinkMonitor(const DownlinkMonitor&) = delete;
  DownlinkMonitor& operator=(const DownlinkMonitor&) = delete;

  void stop();
  [[nodiscard]] std::optional<mcu_link::EstimateMessage> latest() const;
  [[nodiscard]] DownlinkStats stats();

 private:
  void run();
  void on_message(const mcu_link::Message& message);

  mcu_link::ByteLink& link_;
  std::ofstream log_;
  mutable std::mutex mutex_;
  mcu_link::FrameDecoder decoder_;
  std::optional<mcu_link::EstimateMessage> latest_;
  DownlinkStats stats_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace gaitdds::mcu_sim
