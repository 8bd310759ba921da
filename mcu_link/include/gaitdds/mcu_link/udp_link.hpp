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

// Frames in UDP datagrams (an Ethernet MCU, or gait-mcu-sim). Binds `local`;
// sends to `peer`, or, when no peer is configured, to whoever sent the last
// datagram. UDP has no connection, so the link is always up.
class UdpLink final : public ByteLink {
 public:
  // Throws LinkError when the socket cannot be created or bound.
  UdpLink(const UdpEndpoint& local, std::optional<UdpEndpoint> peer);
  ~UdpLink() override;

  ReadResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  WriteResult write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::uint64_t reconnects() const override { return 0; }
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
};

}  // namespace gaitdds::mcu_link
