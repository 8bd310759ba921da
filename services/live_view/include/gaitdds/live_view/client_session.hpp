#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitdds/live_view/foxglove_protocol.hpp"

namespace gaitdds::live_view {

// What one client may cost the server (deploy/config/live_view.yaml, client_limits).
struct ClientLimits {
  std::size_t queue_messages = 2000;                    // waiting frames per client; beyond it the oldest is dropped
  double max_rate_hz = 0.0;                             // per subscription; 0 = every message
  std::int64_t slow_client_timeout_ns = 5'000'000'000;  // a queue full this long disconnects the client
  std::size_t socket_buffer_bytes = 256 * 1024;  // the kernel's send buffer and the WebSocket library's backlog, each

  void validate() const;  // throws std::invalid_argument "<field>: <problem>"
};

// Per-client counters, summed over clients for gait/status.
struct ClientCounters {
  std::uint64_t sent = 0;       // frames handed to the socket
  std::uint64_t dropped = 0;    // oldest frames dropped from a full queue
  std::uint64_t decimated = 0;  // left out by max_rate_hz
};

// A message-data frame waiting for its client's socket.
struct QueuedFrame {
  std::string bytes;
  std::uint32_t subscription_id = 0;
  std::int64_t taken_monotonic_ns = 0;  // when the DDS reader handed the sample over
};

// One connected client's subscriptions and its bounded queue of outgoing
// frames. Not thread-safe: the server's network thread owns it.
class ClientSession {
 public:
  ClientSession(std::vector<foxglove::Channel> channels, ClientLimits limits);

  // Applies subscribe/unsubscribe (an unsubscribed subscription's queued
  // frames are dropped unsent); returns the status messages to send back
  // (errors for unknown channels or subscriptions, unsupported operations).
  [[nodiscard]] std::vector<std::string> handle(const foxglove::ClientRequest& request);

  // A sample arrived on a channel (taken from DDS at taken_monotonic_ns):
  // queued as a message-data frame when this client subscribed to it and its
  // rate limit allows.
  void offer(std::uint32_t channel_id, std::uint64_t receive_time_ns, std::span<const std::uint8_t> payload,
             std::int64_t taken_monotonic_ns, std::int64_t now_monotonic_ns);
  // The next frame to send, oldest first.
  [[nodiscard]] std::optional<QueuedFrame> next_frame();

  // True when the queue has been full for longer than the slow-client timeout.
  [[nodiscard]] bool too_slow(std::int64_t now_monotonic_ns) const;
  [[nodiscard]] std::size_t queued() const { return queue_.size(); }
  [[nodiscard]] const ClientCounters& counters() const { return counters_; }
  [[nodiscard]] bool subscribes_to(std::uint32_t channel_id) const { return by_channel_.contains(channel_id); }

 private:
  struct ActiveSubscription {
    std::uint32_t id = 0;
    std::int64_t last_sent_ns = 0;
    bool sent_any = false;
  };

  std::vector<foxglove::Channel> channels_;
  ClientLimits limits_;
  std::map<std::uint32_t, ActiveSubscription> by_channel_;  // channel id → its subscription
  std::map<std::uint32_t, std::uint32_t> channel_of_;       // subscription id → channel id
  std::deque<QueuedFrame> queue_;
  std::optional<std::int64_t> full_since_ns_;
  ClientCounters counters_;
};

}  // namespace gaitdds::live_view
