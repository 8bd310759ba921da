#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include "gaitdds/mcu_link/byte_link.hpp"

namespace gaitdds::mcu_link {

// A serial device (USB CDC, UART, or a pseudo-terminal) in raw 8N1 mode.
// When the device disappears (unplugged, EIO, hang-up) the link goes down
// and reopens the same path once it exists again.
class SerialLink final : public ByteLink {
 public:
  // Throws LinkError if `baud_rate` is not a rate termios supports.
  SerialLink(std::string device_path, unsigned baud_rate,
             std::chrono::milliseconds reconnect_interval = std::chrono::milliseconds(200));
  ~SerialLink() override;

  ReadResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  WriteResult write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::uint64_t reconnects() const override { return reconnects_; }
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }

 private:
  bool try_open();
  void close_device();

  std::string path_;
  unsigned baud_rate_;
  unsigned speed_code_;
  std::chrono::milliseconds reconnect_interval_;
  std::chrono::steady_clock::time_point next_open_attempt_{};
  std::atomic<int> fd_{-1};
  std::mutex write_mutex_;
  std::uint64_t opens_ = 0;
  std::atomic<std::uint64_t> reconnects_{0};
};

}  // namespace gaitdds::mcu_link
