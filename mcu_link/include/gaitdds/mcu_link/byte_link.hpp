#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace gaitdds::mcu_link {

// A configuration or system error that makes a link unusable, e.g. a port
// that cannot be bound. A device that is merely absent is not an error: the
// link reports itself down and keeps trying.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Whether a whole frame went out. NotSent is a state of the world (no device,
// no peer yet, a full buffer), not an error: the caller counts it.
enum class [[nodiscard]] WriteResult{Sent, NotSent};

struct ReadResult {
  std::size_t bytes = 0;  // 0 on timeout or while the link is down
  bool link_up = true;
};

// A bidirectional byte stream to the MCU: a serial device or UDP datagrams.
// One thread reads; any thread may write (writes are whole frames).
class ByteLink {
 public:
  virtual ~ByteLink() = default;
  ByteLink() = default;
  ByteLink(const ByteLink&) = delete;
  ByteLink& operator=(const ByteLink&) = delete;

  // Waits up to `timeout` for bytes. While the link is down it tries to
  // reconnect and returns {0, false}.
  virtual ReadResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) = 0;
  // Sends all of `bytes`; NotSent when the link is down or the write failed.
  virtual WriteResult write(std::span<const std::uint8_t> bytes) = 0;
  // How often the link came back after going down.
  [[nodiscard]] virtual std::uint64_t reconnects() const = 0;
  // "serial /dev/ttyACM0 @ 921600" / "udp 0.0.0.0:5600 → 127.0.0.1:5601"
  [[nodiscard]] virtual std::string describe() const = 0;
  // Datagrams dropped because they came from another sender than the MCU
  // (a link that has senders), and the last such sender, "ADDR:PORT".
  [[nodiscard]] virtual std::uint64_t foreign_datagrams() const { return 0; }
  [[nodiscard]] virtual std::string last_foreign_sender() const { return {}; }
};

}  // namespace gaitdds::mcu_link
