#pragma once

// C++17 on purpose: the one file that includes websocketpp (0.8.2, which
// does not compile as C++20) implements this interface, and nothing of
// websocketpp or asio leaks out of it.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gaitdds::live_view {

using ConnectionId = std::uint64_t;

struct HttpReply {
  int status = 200;
  std::string content_type;  // "" for none
  std::string body;
};

// What the transport asks its owner; every call runs on the network thread.
struct TransportHandlers {
  // A plain HTTP request.
  std::function<HttpReply(const std::string& method, const std::string& resource)> http;
  // A WebSocket upgrade: 0 accepts it with `chosen_subprotocol`, anything
  // else refuses it with that HTTP status.
  std::function<int(const std::string& resource, const std::vector<std::string>& subprotocols,
                    std::string& chosen_subprotocol)>
      accept;
  std::function<void(ConnectionId)> opened;
  std::function<void(ConnectionId)> closed;
  std::function<void(ConnectionId, bool is_text, const std::string& payload)> message;
  std::function<void()> tick;  // every tick period
};

// A WebSocket and HTTP server on one TCP port, on its own network thread.
class WebSocketTransport {
 public:
  // Listens at once; throws std::runtime_error naming the address when it cannot.
  // socket_send_buffer_bytes: SO_SNDBUF of every accepted connection.
  WebSocketTransport(const std::string& address, std::uint16_t port, TransportHandlers handlers,
                     std::chrono::milliseconds tick_period, std::size_t socket_send_buffer_bytes);
  ~WebSocketTransport();
  WebSocketTransport(const WebSocketTransport&) = delete;
  WebSocketTransport& operator=(const WebSocketTransport&) = delete;

  // Network thread only.
  void send(ConnectionId connection, const std::string& data, bool binary);
  // Bytes handed to send() that the socket has not taken yet; 0 for a closed connection.
  [[nodiscard]] std::size_t buffered_bytes(ConnectionId connection) const;
  [[nodiscard]] bool is_open(ConnectionId connection) const;
  void close(ConnectionId connection, std::uint16_t code, const std::string& reason);

  // Any thread.
  void post(std::function<void()> work);
  [[nodiscard]] std::uint16_t port() const;
  // Stops listening, closes every connection (one second for the closing
  // handshakes) and joins the network thread; idempotent.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// False with `valid` false when `address` is no IPv4/IPv6 address.
[[nodiscard]] bool is_loopback_address(const std::string& address, bool& valid);

}  // namespace gaitdds::live_view
