#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gaitdds/live_view/client_session.hpp"
#include "gaitdds/live_view/foxglove_protocol.hpp"
#include "gaitdds/service/latency_window.hpp"

namespace gaitdds::live_view {

// Where and for whom the live view serves (deploy/config/live_view.yaml, server).
struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 8765;
  std::string token;  // required from every client when bind_address is not a loopback address
  std::filesystem::path web_dir;
  std::size_t max_clients = 8;
  ClientLimits limits;

  [[nodiscard]] bool loopback_only() const;
  void validate() const;  // throws std::invalid_argument "<field>: <problem>"
};

struct ServerStats {
  std::size_t clients = 0;
  ClientCounters counters;             // over every client since the start
  std::uint64_t slow_disconnects = 0;  // clients closed for not reading
  std::uint64_t refused = 0;           // connections and page requests without the token, or over max_clients
};

// The Foxglove WebSocket server and the built-in page on one port: HTTP GET
// serves the page's files, a WebSocket upgrade with subprotocol
// foxglove.websocket.v1 gets serverInfo, the channels, and what it
// subscribes to. It never accepts data from a client. One network thread;
// publish() only queues, so a slow client never blocks the caller. Of the
// latched channels it keeps the newest kLatchedKept messages, which a client
// gets first when it subscribes (a calibration published once, the status of
// every service).
class FoxgloveServer {
 public:
  static constexpr std::size_t kLatchedKept = 16;

  // Listens at once; throws std::runtime_error naming the address when it cannot.
  FoxgloveServer(const ServerOptions& options, std::vector<foxglove::Channel> channels, std::string idl_text);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  // Thread-safe: offers one sample, taken from DDS at taken_monotonic_ns, to
  // every client subscribed to the channel.
  void publish(std::uint32_t channel_id, std::uint64_t receive_time_ns, std::int64_t taken_monotonic_ns,
               std::vector<std::uint8_t> payload);
  // Thread-safe and cheap: whether any client subscribes to the channel now
  // (a latched channel always: its newest messages are kept).
  [[nodiscard]] bool wanted(std::uint32_t channel_id) const;
  [[nodiscard]] ServerStats stats() const;
  // From the DDS reader to a client's socket, per frame, since the last call.
  [[nodiscard]] service::LatencySummary take_latency();
  [[nodiscard]] std::uint16_t port() const;
  // Closes every connection and the listening socket; idempotent.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitdds::live_view
