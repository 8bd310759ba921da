#include "gaitdds/live_view/websocket_transport.hpp"

#define ASIO_STANDALONE
#include <asio.hpp>
#include <atomic>
#include <map>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace gaitdds::live_view {

namespace {
using WsServer = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;
}  // namespace

struct WebSocketTransport::Impl {
  Impl(const std::string& address, std::uint16_t port, TransportHandlers transport_handlers,
       std::chrono::milliseconds period, std::size_t send_buffer_bytes)
      : handlers(std::move(transport_handlers)), tick_period(period), timer(io) {
    server.clear_access_channels(websocketpp::log::alevel::all);
    server.clear_error_channels(websocketpp::log::elevel::all);
    server.init_asio(&io);
    server.set_reuse_addr(true);
    server.set_max_message_size(64 * 1024);  // clients only send small JSON requests
    // Once accepted (before, the socket is not open yet): a bounded kernel
    // buffer, so that a client that stops reading is noticed in seconds.
    server.set_tcp_post_init_handler([this, send_buffer_bytes](Handle h) {
      std::error_code error;
      WsServer::connection_ptr connection = server.get_con_from_hdl(h, error);
      if (error) {
        return;
      }
      asio::error_code ignored;  // a kernel that refuses keeps its default
      connection->get_raw_socket().set_option(asio::socket_base::send_buffer_size(static_cast<int>(send_buffer_bytes)),
                                              ignored);
      connection->get_raw_socket().set_option(asio::ip::tcp::no_delay(true), ignored);
    });
    server.set_validate_handler([this](Handle h) { return validate(h); });
    server.set_http_handler([this](Handle h) { serve_http(h); });
    server.set_open_handler([this](Handle h) { open(h); });
    server.set_close_handler([this](Handle h) { close(h); });
    server.set_fail_handler([this](Handle h) { close(h); });
    server.set_message_handler([this](Handle h, WsServer::message_ptr m) {
      const auto found = ids.find(h);
      if (found != ids.end()) {
        handlers.message(found->second, m->get_opcode() == websocketpp::frame::opcode::text, m->get_payload());
      }
    });
    std::error_code error;
    asio::error_code address_error;
    const asio::ip::address ip = asio::ip::make_address(address, address_error);
    if (address_error) {
      throw std::runtime_error("'" + address + "' is not an IP address");
    }
    server.listen(asio::ip::tcp::endpoint(ip, port), error);
    if (!error) {
      server.start_accept(error);
    }
    if (error) {
      throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " + error.message());
    }
    asio::error_code port_error;
    bound_port = server.get_local_endpoint(port_error).port();
    schedule_tick();
    thread = std::thread([this] { io.run(); });
  }

  bool validate(Handle h) {
    WsServer::connection_ptr connection = server.get_con_from_hdl(h);
    std::string chosen;
    const int refusal = handlers.accept(connection->get_resource(), connection->get_requested_subprotocols(), chosen);
    if (refusal != 0) {
      connection->set_status(static_cast<websocketpp::http::status_code::value>(refusal));
      return false;
    }
    connection->select_subprotocol(chosen);
    return true;
  }

  void serve_http(Handle h) {
    WsServer::connection_ptr connection = server.get_con_from_hdl(h);
    HttpReply reply = handlers.http(connection->get_request().get_method(), connection->get_resource());
    connection->set_status(static_cast<websocketpp::http::status_code::value>(reply.status));
    connection->append_header("Cache-Control", "no-store");
    connection->append_header("X-Content-Type-Options", "nosniff");
    if (!reply.content_type.empty()) {
      connection->append_header("Content-Type", reply.content_type);
    }
    connection->set_body(std::move(reply.body));
  }

  void open(Handle h) {
    const ConnectionId id = next_id++;
    ids[h] = id;
    handles[id] = h;
    handlers.opened(id);
  }

  void close(Handle h) {
    const auto found = ids.find(h);
    if (found == ids.end()) {
      return;
    }
    const ConnectionId id = found->second;
    handles.erase(id);
    ids.erase(found);
    handlers.closed(id);
  }

  [[nodiscard]] WsServer::connection_ptr connection_of(ConnectionId id) const {
    const auto found = handles.find(id);
    if (found == handles.end()) {
      return nullptr;
    }
    std::error_code error;
    WsServer::connection_ptr connection = server.get_con_from_hdl(found->second, error);
    return error ? nullptr : connection;
  }

  void schedule_tick() {
    timer.expires_after(tick_period);
    timer.async_wait([this](const std::error_code& error) {
      if (!error && !stopping) {
        handlers.tick();
        schedule_tick();
      }
    });
  }

  TransportHandlers handlers;
  std::chrono::milliseconds tick_period;
  asio::io_context io;
  mutable WsServer server;  // looking a connection up is not const in websocketpp
  asio::steady_timer timer;
  std::uint16_t bound_port = 0;
  ConnectionId next_id = 1;
  std::map<Handle, ConnectionId, std::owner_less<Handle>> ids;
  std::map<ConnectionId, Handle> handles;
  std::atomic<bool> stopping{false};
  std::thread thread;
};

WebSocketTransport::WebSocketTransport(const std::string& address, std::uint16_t port, TransportHandlers handlers,
                                       std::chrono::milliseconds tick_period, std::size_t socket_send_buffer_bytes)
    : impl_(std::make_unique<Impl>(address, port, std::move(handlers), tick_period, socket_send_buffer_bytes)) {}

WebSocketTransport::~WebSocketTransport() { stop(); }

void WebSocketTransport::send(ConnectionId connection, const std::string& data, bool binary) {
  if (WsServer::connection_ptr c = impl_->connection_of(connection)) {
    c->send(data, binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text);
  }
}

std::size_t WebSocketTransport::buffered_bytes(ConnectionId connection) const {
  const WsServer::connection_ptr c = impl_->connection_of(connection);
  return c ? c->get_buffered_amount() : 0;
}

bool WebSocketTransport::is_open(ConnectionId connection) const {
  const WsServer::connection_ptr c = impl_->connection_of(connection);
  return c && c->get_state() == websocketpp::session::state::open;
}

void WebSocketTransport::close(ConnectionId connection, std::uint16_t code, const std::string& reason) {
  if (WsServer::connection_ptr c = impl_->connection_of(connection)) {
    std::error_code error;
    c->close(code, reason, error);
  }
}

void WebSocketTransport::post(std::function<void()> work) {
  if (!impl_->stopping) {
    asio::post(impl_->io, std::move(work));
  }
}

std::uint16_t WebSocketTransport::port() const { return impl_->bound_port; }

void WebSocketTransport::stop() {
  Impl& impl = *impl_;
  if (impl.stopping.exchange(true)) {
    return;
  }
  asio::post(impl.io, [&impl] {
    std::error_code error;
    impl.server.stop_listening(error);
    impl.timer.cancel();
    for (const auto& [id, handle] : impl.handles) {
      impl.server.close(handle, websocketpp::close::status::going_away, "live_view stopping", error);
    }
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (std::chrono::steady_clock::now() < deadline && !impl.io.stopped()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  impl.io.stop();
  if (impl.thread.joinable()) {
    impl.thread.join();
  }
}

bool is_loopback_address(const std::string& address, bool& valid) {
  asio::error_code error;
  const asio::ip::address ip = asio::ip::make_address(address, error);
  valid = !error;
  return valid && ip.is_loopback();
}

}  // namespace gaitdds::live_view
