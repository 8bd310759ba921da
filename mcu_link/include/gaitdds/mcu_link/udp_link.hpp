#pragma once

#include <netinet/in.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <string>

#include "gaitdds/mcu_link/byte_link.hpp"

namespace gaitdds::mcu_link {

struct UdpEndpoint {
  std::string address;  // dotted IPv4
  std::uint16_t port = 0;
  [[nodiscard]] std::string to_string() const;
  // "127.0.0.1:5600"; throws LinkError quoting the text when malformed.
  [[nodiscard]] static UdpEndpoint parse(const std::string& text);
};

// Frames in UDP datagrams (an Ethernet MCU, or gait-mcu-sim). Binds `local`.
// With a `peer` (the MCU's address and port) it accepts datagrams only from
// there — others are counted and dropped — and sends only there; without
// one (development) it accepts anyone and answers whoever sent last. UDP
// has no connection, so the link is always up.
class UdpLink final : public ByteLink {
 public:
  // Throws LinkError when the socket cannot be created or bound.
  UdpLink(const UdpEndpoint& local, std::optional<UdpEndpoint> peer);
  ~UdpLink() override;

  ReadResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  WriteResult write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::uint64_t reconnects() const override { return 0; }
  [[nodiscard]] std::uint64_t foreign_datagrams() const override { return foreign_datagrams_; }
  [[nodiscard]] std::string last_foreign_sender() const override;
  [[nodiscard]] std::string describe() const override;
  // The port actually bound (useful when `local.port` was 0).
  [[nodiscard]] std::uint16_t local_port() const { return local_port_; }

 private:
  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  std::string local_text_;
  std::mutex peer_mutex_;
  std::optional<sockaddr_in> peer_;
  bool peer_configured_ = false;
  std::atomic<std::uint64_t> foreign_datagrams_{0};
  sockaddr_in last_foreign_{};  // read thread only
};

}  // namespace gaitdds::mcu_link
