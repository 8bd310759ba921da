#include "gaitdds/live_view/foxglove_server.hpp"

#include <openssl/crypto.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <set>

#include "gaitdds/live_view/web_files.hpp"
#include "gaitdds/live_view/websocket_transport.hpp"
#include "gaitdds/service/host_clock.hpp"

namespace gaitdds::live_view {

namespace {

constexpr auto kTickPeriod = std::chrono::milliseconds(20);
constexpr std::uint16_t kClosePolicyViolation = 1008;

bool same_secret(const std::string& given, const std::string& expected) {
  return given.size() == expected.size() && CRYPTO_memcmp(given.data(), expected.data(), given.size()) == 0;
}

void add(ClientCounters& total, const ClientCounters& more) {
  total.sent += more.sent;
  total.dropped += more.dropped;
  total.decimated += more.decimated;
}

}  // namespace

bool ServerOptions::loopback_only() const {
  bool valid = false;
  return is_loopback_address(bind_address, valid);
}

void ServerOptions::validate() const {
  bool valid = false;
  const bool loopback = is_loopback_address(bind_address, valid);
  if (!valid) {
    throw std::invalid_argument("bind_address: '" + bind_address + "' is not an IPv4 or IPv6 address");
  }
  if (!loopback && token.size() < 16) {
    throw std::invalid_argument("token: bound to " + bind_address +
                                ", which is not loopback: a token of at least 16 characters is required");
  }
  if (max_clients < 1 || max_clients > 64) {
    throw std::invalid_argument("max_clients: must be in [1, 64]");
  }
  limits.validate();
}

// Everything in Impl runs on the transport's network thread, except what
// publish(), wanted(), stats() and take_latency() reach (atomics, mutexes, post).
struct FoxgloveServer::Impl {
  Impl(const ServerOptions& server_options, std::vector<foxglove::Channel> server_channels, std::string idl)
      : options(server_options),
        channels(std::move(server_channels)),
        idl_text(std::move(idl)),
        latched_channels(latched_of(channels)),
        latched_mask(mask_of(latched_channels)),
        web(server_options.web_dir),
        session_id(std::to_string(service::monotonic_ns())),
        transport(
            options.bind_address, options.port,
            TransportHandlers{
                [this](const std::string& method, const std::string& resource) { return serve_page(method, resource); },
                [this](const std::string& resource, const std::vector<std::string>& protocols, std::string& chosen) {
                  return accept(resource, protocols, chosen);
                },
                [this](ConnectionId id) { open(id); }, [this](ConnectionId id) { close(id); },
                [this](ConnectionId id, bool is_text, const std::string& payload) { receive(id, is_text, payload); },
                [this] { on_tick(); }},
            kTickPeriod, options.limits.socket_buffer_bytes) {}

  static std::set<std::uint32_t> latched_of(const std::vector<foxglove::Channel>& all) {
    std::set<std::uint32_t> latched;
    for (const foxglove::Channel& channel : all) {
      if (channel.latched) {
        latched.insert(channel.id);
      }
    }
    return latched;
  }
  static std::uint64_t mask_of(const std::set<std::uint32_t>& ids) {
    std::uint64_t mask = 0;
    for (const std::uint32_t id : ids) {
      mask |= std::uint64_t{1} << id;
    }
    return mask;
  }

  [[nodiscard]] bool token_ok(const std::string& resource) const {
    if (options.token.empty()) {
      return true;
    }
    const std::optional<std::string> given = query_parameter(resource, "token");
    return given && same_secret(*given, options.token);
  }

  int accept(const std::string& resource, const std::vector<std::string>& protocols, std::string& chosen) {
    if (!token_ok(resource)) {
      ++refused;
      return 401;
    }
    if (sessions.size() >= options.max_clients) {
      ++refused;
      return 503;
    }
    for (const std::string& protocol : protocols) {
      if (protocol == foxglove::kSubprotocol) {
        chosen = protocol;
        return 0;
      }
    }
    return 400;  // a client must ask for foxglove.websocket.v1
  }

  HttpReply serve_page(const std::string& method, const std::string& resource) {
    if (method != "GET") {
      return {405, "text/plain", "only GET\n"};
    }
    if (!token_ok(resource)) {
      ++refused;
      return {401, "text/plain", "a token is required: open this page as /?token=...\n"};
    }
    std::optional<WebFile> file = web.get(resource);
    if (!file) {
      const std::string missing = web.missing_parts();
      return {404, "text/plain",
              missing.empty() ? "not found\n"
                              : "the page is not built (missing " + missing + "): run scripts/install-deps.sh\n"};
    }
    return {200, file->content_type, std::move(file->body)};
  }

  void open(ConnectionId id) {
    sessions.emplace(id, ClientSession(channels, options.limits));
    transport.send(id, foxglove::server_info("gaitdds live_view", session_id), false);
    transport.send(id, foxglove::advertise(channels, idl_text), false);
    spdlog::info("client connected ({} now)", sessions.size());
  }

  void close(ConnectionId id) {
    const auto found = sessions.find(id);
    if (found == sessions.end()) {
      return;
    }
    add(closed_counters, found->second.counters());
    sessions.erase(found);
    slow.erase(id);
    update_demand();
    spdlog::info("client disconnected ({} now)", sessions.size());
    update_stats();
  }

  void receive(ConnectionId id, bool is_text, const std::string& payload) {
    const auto found = sessions.find(id);
    if (found == sessions.end()) {
      return;
    }
    if (!is_text) {
      transport.send(id, foxglove::status(foxglove::StatusLevel::kError, "this server accepts no client data"), false);
      return;
    }
    try {
      const foxglove::ClientRequest request = foxglove::parse_client_request(payload);
      ClientSession& session = found->second;
      const std::set<std::uint32_t> before = subscribed_channels(session);
      for (const std::string& reply : session.handle(request)) {
        transport.send(id, reply, false);
      }
      for (const std::uint32_t channel : subscribed_channels(session)) {
        if (!before.contains(channel)) {
          send_kept(session, channel);
        }
      }
      update_demand();
      drain();
    } catch (const foxglove::ProtocolError& e) {
      transport.send(id, foxglove::status(foxglove::StatusLevel::kError, std::string("bad request: ") + e.what()),
                     false);
    }
  }

  [[nodiscard]] std::set<std::uint32_t> subscribed_channels(const ClientSession& session) const {
    std::set<std::uint32_t> subscribed;
    for (const foxglove::Channel& channel : channels) {
      if (session.subscribes_to(channel.id)) {
        subscribed.insert(channel.id);
      }
    }
    return subscribed;
  }

  // A new subscription to a latched channel: the messages kept of it, oldest first.
  void send_kept(ClientSession& session, std::uint32_t channel_id) {
    const auto kept_of = kept.find(channel_id);
    if (kept_of == kept.end()) {
      return;
    }
    const std::int64_t now = service::monotonic_ns();
    for (const KeptMessage& message : kept_of->second) {
      session.offer(channel_id, message.receive_time_ns, message.payload, now, now);
    }
  }

  void offer(std::uint32_t channel_id, std::uint64_t receive_time_ns, std::int64_t taken_ns,
             std::vector<std::uint8_t> payload) {
    const std::int64_t now = service::monotonic_ns();
    for (auto& [id, session] : sessions) {
      if (!slow.contains(id)) {  // a client being closed gets nothing more
        session.offer(channel_id, receive_time_ns, payload, taken_ns, now);
      }
    }
    drain();
    if (latched_channels.contains(channel_id)) {
      std::deque<KeptMessage>& history = kept[channel_id];
      history.push_back({receive_time_ns, std::move(payload)});
      if (history.size() > FoxgloveServer::kLatchedKept) {
        history.pop_front();
      }
    }
  }

  // Hands queued frames to the sockets that are keeping up.
  void drain() {
    for (auto& [id, session] : sessions) {
      if (!transport.is_open(id)) {
        continue;
      }
      // More than this waiting in the library: the frames stay in the client's bounded queue.
      while (transport.buffered_bytes(id) < options.limits.socket_buffer_bytes) {
        const std::optional<QueuedFrame> frame = session.next_frame();
        if (!frame) {
          break;
        }
        transport.send(id, frame->bytes, true);
        latency.add(static_cast<double>(service::monotonic_ns() - frame->taken_monotonic_ns) / 1000.0);
      }
    }
  }

  void on_tick() {
    drain();
    const std::int64_t now = service::monotonic_ns();
    for (auto& [id, session] : sessions) {
      if (session.too_slow(now) && slow.insert(id).second) {
        ++slow_disconnects;
        spdlog::warn("closing a client that has not read for {:.1f} s ({} frames dropped)",
                     static_cast<double>(options.limits.slow_client_timeout_ns) / 1e9, session.counters().dropped);
        transport.close(id, kClosePolicyViolation, "not reading: too slow");
      }
    }
    update_stats();
  }

  void update_demand() {
    std::uint64_t channels_wanted = 0;
    for (const auto& [id, session] : sessions) {
      for (const foxglove::Channel& channel : channels) {
        if (channel.id < 64 && session.subscribes_to(channel.id)) {
          channels_wanted |= std::uint64_t{1} << channel.id;
        }
      }
    }
    demand = channels_wanted | latched_mask;
  }

  void update_stats() {
    ServerStats now;
    now.clients = sessions.size();
    now.counters = closed_counters;
    for (const auto& [id, session] : sessions) {
      add(now.counters, session.counters());
    }
    now.slow_disconnects = slow_disconnects;
    now.refused = refused;
    std::lock_guard lock(stats_mutex);
    latest = now;
  }

  struct KeptMessage {
    std::uint64_t receive_time_ns = 0;
    std::vector<std::uint8_t> payload;
  };

  ServerOptions options;
  std::vector<foxglove::Channel> channels;
  std::string idl_text;
  std::set<std::uint32_t> latched_channels;
  std::uint64_t latched_mask = 0;                         // bit i: channel i is latched
  std::map<std::uint32_t, std::deque<KeptMessage>> kept;  // latched channel → its newest messages
  WebFiles web;
  std::string session_id;
  std::map<ConnectionId, ClientSession> sessions;
  std::set<ConnectionId> slow;  // closing for not reading
  ClientCounters closed_counters;
  std::uint64_t slow_disconnects = 0;
  std::uint64_t refused = 0;
  mutable std::mutex stats_mutex;
  ServerStats latest;
  service::LatencyWindow latency;
  std::atomic<std::uint64_t> demand{latched_mask};  // bit i: a client subscribes to channel i, or it is latched
  WebSocketTransport transport;                     // last: its thread calls into the members above
};

namespace {
std::vector<foxglove::Channel> checked(std::vector<foxglove::Channel> channels) {
  for (const foxglove::Channel& channel : channels) {
    if (channel.id >= 64) {  // the demand bit mask
      throw std::invalid_argument("channel ids must be below 64, got " + std::to_string(channel.id));
    }
  }
  return channels;
}
}  // namespace

FoxgloveServer::FoxgloveServer(const ServerOptions& options, std::vector<foxglove::Channel> channels,
                               std::string idl_text)
    : impl_(std::make_unique<Impl>(options, checked(std::move(channels)), std::move(idl_text))) {}

FoxgloveServer::~FoxgloveServer() { stop(); }

void FoxgloveServer::publish(std::uint32_t channel_id, std::uint64_t receive_time_ns, std::int64_t taken_monotonic_ns,
                             std::vector<std::uint8_t> payload) {
  impl_->transport.post(
      [impl = impl_.get(), channel_id, receive_time_ns, taken_monotonic_ns, bytes = std::move(payload)]() mutable {
        impl->offer(channel_id, receive_time_ns, taken_monotonic_ns, std::move(bytes));
      });
}

service::LatencySummary FoxgloveServer::take_latency() { return impl_->latency.take(); }

bool FoxgloveServer::wanted(std::uint32_t channel_id) const {
  return channel_id < 64 && ((impl_->demand.load(std::memory_order_relaxed) >> channel_id) & 1U) != 0;
}

ServerStats FoxgloveServer::stats() const {
  std::lock_guard lock(impl_->stats_mutex);
  return impl_->latest;
}

std::uint16_t FoxgloveServer::port() const { return impl_->transport.port(); }

void FoxgloveServer::stop() { impl_->transport.stop(); }

}  // namespace gaitdds::live_view
