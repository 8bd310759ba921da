#include "gaitdds/mcu_link/udp_link.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gaitdds::mcu_link {
namespace {

sockaddr_in to_sockaddr(const UdpEndpoint& endpoint) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(endpoint.port);
  if (::inet_pton(AF_INET, endpoint.address.c_str(), &address.sin_addr) != 1) {
    throw LinkError("UDP address '" + endpoint.address + "' is not a dotted IPv4 address");
  }
  return address;
}

}  // namespace

std::string UdpEndpoint::to_string() const { return address + ":" + std::to_string(port); }

UdpEndpoint UdpEndpoint::parse(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw LinkError("UDP endpoint '" + text + "' is not address:port");
  }
  const std::string port_text = text.substr(colon + 1);
  char* end = nullptr;
  const unsigned long port = std::strtoul(port_text.c_str(), &end, 10);
  if (*end != '\0' || port > 65535) {
    throw LinkError("UDP endpoint '" + text + "' has an invalid port");
  }
  UdpEndpoint endpoint{text.substr(0, colon), static_cast<std::uint16_t>(port)};
  to_sockaddr(endpoint);  // validates the address
  return endpoint;
}

UdpLink::UdpLink(const UdpEndpoint& local, std::optional<UdpEndpoint> peer) {
  const sockaddr_in local_address = to_sockaddr(local);
  if (peer) {
    peer_ = to_sockaddr(*peer);
    peer_configured_ = true;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    throw LinkError(std::string("cannot create a UDP socket: ") + std::strerror(errno));
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local_address), sizeof local_address) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw LinkError("cannot bind UDP " + local.to_string() + ": " + reason);
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  local_port_ = ntohs(bound.sin_port);
  local_text_ = local.address + ":" + std::to_string(local_port_);
}

UdpLink::~UdpLink() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

std::string UdpLink::describe() const {
  std::string text = "udp " + local_text_;
  if (peer_configured_) {
    char address[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &peer_->sin_addr, address, sizeof address);
    text += std::string(" -> ") + address + ":" + std::to_string(ntohs(peer_->sin_port));
  } else {
    text += " -> last sender";
  }
  return text;
}

ReadResult UdpLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  pollfd pfd{fd_, POLLIN, 0};
  if (::poll(&pfd, 1, static_cast<int>(timeout.count())) <= 0) {
    return {0, true};
  }
  sockaddr_in sender{};
  socklen_t length = sizeof sender;
  const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&sender), &length);
  if (n <= 0) {
    return {0, true};
  }
  if (!peer_configured_) {
    std::lock_guard lock(peer_mutex_);
    peer_ = sender;
  } else if (sender.sin_addr.s_addr != peer_->sin_addr.s_addr || sender.sin_port != peer_->sin_port) {
    last_foreign_ = sender;
    ++foreign_datagrams_;
    return {0, true};
  }
  return {static_cast<std::size_t>(n), true};
}

std::string UdpLink::last_foreign_sender() const {
  char address[INET_ADDRSTRLEN] = "";
  ::inet_ntop(AF_INET, &last_foreign_.sin_addr, address, sizeof address);
  return std::string(address) + ":" + std::to_string(ntohs(last_foreign_.sin_port));
}

WriteResult UdpLink::write(std::span<const std::uint8_t> bytes) {
  std::optional<sockaddr_in> peer;
  {
    std::lock_guard lock(peer_mutex_);
    peer = peer_;
  }
  if (!peer) {
    return WriteResult::NotSent;
  }
  const ssize_t n =
      ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&*peer), sizeof *peer);
  return n == static_cast<ssize_t>(bytes.size()) ? WriteResult::Sent : WriteResult::NotSent;
}

}  // namespace gaitdds::mcu_link
