#include "gaitdds/live_view/client_session.hpp"

#include <algorithm>
#include <stdexcept>

namespace gaitdds::live_view {

void ClientLimits::validate() const {
  if (queue_messages < 1 || queue_messages > 1'000'000) {
    throw std::invalid_argument("queue_messages: must be in [1, 1000000]");
  }
  if (!(max_rate_hz >= 0.0) || max_rate_hz > 10'000.0) {
    throw std::invalid_argument("max_rate_hz: must be in [0, 10000] (0 = every message)");
  }
  if (socket_buffer_bytes < 4096 || socket_buffer_bytes > 64 * 1024 * 1024) {
    throw std::invalid_argument("socket_buffer_kb: must be in [4, 65536]");
  }
  if (slow_client_timeout_ns < 100'000'000) {
    throw std::invalid_argument("slow_client_timeout_s: must be >= 0.1");
  }
}

ClientSession::ClientSession(std::vector<foxglove::Channel> channels, ClientLimits limits)
    : channels_(std::move(channels)), limits_(limits) {}

std::vector<std::string> ClientSession::handle(const foxglove::ClientRequest& request) {
  using foxglove::StatusLevel;
  std::vector<std::string> replies;
  switch (request.kind) {
    case foxglove::ClientRequest::Kind::kSubscribe:
      for (const foxglove::Subscription& s : request.subscriptions) {
        const bool known = std::any_of(channels_.begin(), channels_.end(),
                                       [&](const foxglove::Channel& c) { return c.id == s.channel_id; });
        if (!known) {
          replies.push_back(
              foxglove::status(StatusLevel::kError, "subscribe: no channel " + std::to_string(s.channel_id)));
        } else if (channel_of_.contains(s.id)) {
          replies.push_back(foxglove::status(StatusLevel::kError,
                                             "subscribe: subscription id " + std::to_string(s.id) + " is in use"));
        } else if (by_channel_.contains(s.channel_id)) {
          replies.push_back(foxglove::status(
              StatusLevel::kError, "subscribe: channel " + std::to_string(s.channel_id) + " is already subscribed"));
        } else {
          by_channel_[s.channel_id] = ActiveSubscription{s.id, 0, false};
          channel_of_[s.id] = s.channel_id;
        }
      }
      break;
    case foxglove::ClientRequest::Kind::kUnsubscribe:
      for (const std::uint32_t id : request.subscription_ids) {
        const auto found = channel_of_.find(id);
        if (found == channel_of_.end()) {
          replies.push_back(
              foxglove::status(StatusLevel::kWarning, "unsubscribe: no subscription " + std::to_string(id)));
          continue;
        }
        by_channel_.erase(found->second);
        channel_of_.erase(found);
        std::erase_if(queue_, [id](const QueuedFrame& frame) { return frame.subscription_id == id; });
      }
      break;
    case foxglove::ClientRequest::Kind::kUnsupported:
      replies.push_back(
          foxglove::status(StatusLevel::kError, "'" + request.op + "' is not supported: this server only serves data"));
      break;
  }
  return replies;
}

void ClientSession::offer(std::uint32_t channel_id, std::uint64_t receive_time_ns,
                          std::span<const std::uint8_t> payload, std::int64_t taken_monotonic_ns,
                          std::int64_t now_monotonic_ns) {
  const auto found = by_channel_.find(channel_id);
  if (found == by_channel_.end()) {
    return;
  }
  ActiveSubscription& subscription = found->second;
  if (limits_.max_rate_hz > 0.0 && subscription.sent_any &&
      static_cast<double>(now_monotonic_ns - subscription.last_sent_ns) < 1e9 / limits_.max_rate_hz) {
    ++counters_.decimated;
    return;
  }
  subscription.sent_any = true;
  subscription.last_sent_ns = now_monotonic_ns;
  if (queue_.size() >= limits_.queue_messages) {
    queue_.pop_front();
    ++counters_.dropped;
    if (!full_since_ns_) {
      full_since_ns_ = now_monotonic_ns;
    }
  }
  queue_.push_back(
      {foxglove::message_data(subscription.id, receive_time_ns, payload), subscription.id, taken_monotonic_ns});
}

std::optional<QueuedFrame> ClientSession::next_frame() {
  if (queue_.empty()) {
    return std::nullopt;
  }
  QueuedFrame frame = std::move(queue_.front());
  queue_.pop_front();
  full_since_ns_.reset();
  ++counters_.sent;
  return frame;
}

bool ClientSession::too_slow(std::int64_t now_monotonic_ns) const {
  return full_since_ns_ && now_monotonic_ns - *full_since_ns_ > limits_.slow_client_timeout_ns;
}

}  // namespace gaitdds::live_view
