#include "downlink_monitor.hpp"

#include <array>
#include <chrono>
#include <stdexcept>

namespace gaitdds::mcu_sim {

std::int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

DownlinkMonitor::DownlinkMonitor(mcu_link::ByteLink& link, const std::optional<std::filesystem::path>& log_path,
                                 const std::optional<mcu_link::LinkKey>& key)
    : link_(link), decoder_([this](const mcu_link::Message& m) { on_message(m); }, key) {
  if (log_path) {
    log_.open(*log_path, std::ios::trunc);
    if (!log_) {
      throw std::runtime_error(log_path->string() + ": cannot write the downlink log");
    }
    log_.precision(9);  // float32 exactly
    log_ << "receive_monotonic_ns,device_index,valid,invalid_reasons,source_seq,phase_percent,slope_deg,mode,"
            "p_level,p_ascent,p_descent,age_us\n";
  }
  thread_ = std::thread([this] { run(); });
}

DownlinkMonitor::~DownlinkMonitor() { stop(); }

void DownlinkMonitor::stop() {
  if (!stopping_.exchange(true)) {
    thread_.join();
    log_.flush();
  }
}

void DownlinkMonitor::run() {
  std::array<std::uint8_t, 4096> buffer{};
  while (!stopping_) {
    const mcu_link::ReadResult result = link_.read(buffer, std::chrono::milliseconds(50));
    std::lock_guard lock(mutex_);
    decoder_.feed(std::span<const std::uint8_t>(buffer.data(), result.bytes));
  }
}

void DownlinkMonitor::on_message(const mcu_link::Message& message) {
  const auto* estimate = std::get_if<mcu_link::EstimateMessage>(&message);
  if (estimate == nullptr) {
    return;  // only estimates travel down
  }
  const mcu_link::EstimateMessage& e = *estimate;
  latest_ = e;
  if ((e.invalid_reasons & mcu_link::kInvalidWatchdog) != 0) {
    ++stats_.watchdog_frames;
  } else {
    stats_.answers.push_back(e);
    if (e.valid != 0) {
      ++stats_.answers_valid;
      stats_.valid_age_us.push_back(e.age_us);
    } else {
      ++stats_.answers_invalid;
    }
  }
  for (std::uint16_t bit = 1; bit != 0; bit = static_cast<std::uint16_t>(bit << 1)) {
    if ((e.invalid_reasons & bit) != 0) {
      ++stats_.invalid_reason_bits[bit];
    }
  }
  if (log_.is_open()) {
    log_ << monotonic_ns() << ',' << int{e.device_index} << ',' << int{e.valid} << ',' << e.invalid_reasons << ','
         << e.source_seq << ',' << e.phase_percent << ',' << e.slope_deg << ',' << int{e.mode} << ','
         << e.mode_probabilities[0] << ',' << e.mode_probabilities[1] << ',' << e.mode_probabilities[2] << ','
         << e.age_us << '\n';
  }
}

std::optional<mcu_link::EstimateMessage> DownlinkMonitor::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

DownlinkStats DownlinkMonitor::stats() {
  std::lock_guard lock(mutex_);
  DownlinkStats copy = stats_;
  copy.decoder = decoder_.counters();
  copy.last_decoder_error = decoder_.last_error();
  return copy;
}

}  // namespace gaitdds::mcu_sim
