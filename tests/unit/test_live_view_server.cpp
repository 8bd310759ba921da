// FoxgloveServer over real loopback sockets: a minimal client written here
// (HTTP/1.1 and RFC 6455 frames) speaks to it as a browser or Foxglove would.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "gaitdds/live_view/foxglove_server.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "test_support.hpp"

using namespace gaitdds::live_view;
using nlohmann::json;

namespace {

struct Frame {
  int opcode = 0;
  std::string payload;
};

class RawClient {
 public:
  explicit RawClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
  }
  ~RawClient() { ::close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  [[nodiscard]] bool connected() const { return connected_; }

  // The whole response to one request (the server closes after it).
  std::string request(const std::string& method, const std::string& resource) {
    send_all(method + " " + resource + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
    std::string response;
    while (read_some(response)) {
    }
    return response;
  }

  // The status line of the server's answer to a WebSocket upgrade.
  std::string upgrade(const std::string& resource, const std::string& subprotocol) {
    std::string handshake = "GET " + resource +
                            " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                            "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n";
    if (!subprotocol.empty()) {
      handshake += "Sec-WebSocket-Protocol: " + subprotocol + "\r\n";
    }
    send_all(handshake + "\r\n");
    while (buffer_.find("\r\n\r\n") == std::string::npos) {
      if (!read_some(buffer_)) {
        break;
      }
    }
    const std::size_t end = buffer_.find("\r\n\r\n");
    const std::string head = buffer_.substr(0, end);
    buffer_.erase(0, end == std::string::npos ? buffer_.size() : end + 4);
    return head.substr(0, head.find("\r\n"));
  }

  // The next frame from the server (unmasked, as RFC 6455 requires of servers).
  std::optional<Frame> read_frame() {
    while (true) {
      if (buffer_.size() >= 2) {
        const auto byte = [this](std::size_t i) { return static_cast<unsigned char>(buffer_[i]); };
        std::size_t length = byte(1) & 0x7FU;
        std::size_t header = 2;
        if (length == 126 && buffer_.size() >= 4) {
          length = (std::size_t{byte(2)} << 8) | byte(3);
          header = 4;
        } else if (length == 127 && buffer_.size() >= 10) {
          length = 0;
          for (std::size_t i = 2; i < 10; ++i) {
            length = (length << 8) | byte(i);
          }
          header = 10;
        }
        if ((byte(1) & 0x7FU) < 126 || header > 2) {
          if (buffer_.size() >= header + length) {
            Frame frame{byte(0) & 0x0F, buffer_.substr(header, length)};
            buffer_.erase(0, header + length);
            return frame;
          }
        }
      }
      if (!read_some(buffer_)) {
        return std::nullopt;
      }
    }
  }

  void send_text(const std::string& text) {
    std::string frame{static_cast<char>(0x81)};
    if (text.size() < 126) {
      frame += static_cast<char>(0x80 | text.size());
    } else {
      frame += static_cast<char>(0x80 | 126);
      frame += static_cast<char>((text.size() >> 8) & 0xFF);
      frame += static_cast<char>(text.size() & 0xFF);
    }
    const char mask[4] = {0x12, 0x34, 0x56, 0x78};
    frame.append(mask, 4);
    for (std::size_t i = 0; i < text.size(); ++i) {
      frame += static_cast<char>(text[i] ^ mask[i % 4]);
    }
    send_all(frame);
  }

 private:
  void send_all(const std::string& data) {
    std::size_t sent = 0;
    while (sent < data.size()) {
      const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) {
        return;
      }
      sent += static_cast<std::size_t>(n);
    }
  }
  // False at the end of the stream or after 3 s without data.
  bool read_some(std::string& into) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 3000) <= 0) {
      return false;
    }
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
    if (n <= 0) {
      return false;
    }
    into.append(chunk, static_cast<std::size_t>(n));
    return true;
  }

  int fd_ = -1;
  bool connected_ = false;
  std::string buffer_;
};

const std::vector<foxglove::Channel> kChannels{{1, "gait/imu", "gaitdds::msg::ImuSample"},
                                               {2, "gait/phase", "gaitdds::msg::GaitPhaseEstimate"},
                                               {3, "gait/status", "gaitdds::msg::ServiceStatus", true}};
constexpr const char* kToken = "0123456789abcdef";

class LiveViewServerTest : public gaitdds::test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    std::ofstream(dir_ / "index.html") << "<html>gait</html>";
  }
  std::unique_ptr<FoxgloveServer> start(const std::string& token = "", std::size_t max_clients = 8) {
    ServerOptions options;
    options.port = 0;  // any free port
    options.web_dir = dir_;
    options.token = token;
    options.max_clients = max_clients;
    return std::make_unique<FoxgloveServer>(options, kChannels, "module gaitdds { };");
  }
  // Opens a WebSocket, checks serverInfo and advertise, subscribes to `channel` as `subscription`.
  static void open_and_subscribe(RawClient& client, std::uint32_t subscription, std::uint32_t channel = 1) {
    ASSERT_NE(client.upgrade("/", foxglove::kSubprotocol).find(" 101 "), std::string::npos);
    const auto info = client.read_frame();
    ASSERT_TRUE(info);
    EXPECT_EQ(json::parse(info->payload)["op"], "serverInfo");
    const auto advertise = client.read_frame();
    ASSERT_TRUE(advertise);
    EXPECT_EQ(json::parse(advertise->payload)["channels"].size(), 3U);
    client.send_text(
        json{{"op", "subscribe"}, {"subscriptions", {{{"id", subscription}, {"channelId", channel}}}}}.dump());
  }
  // Publishes on channel 1 until a frame arrives (the subscription may not be processed yet).
  static std::optional<Frame> publish_until_received(FoxgloveServer& server, RawClient& client) {
    const std::vector<std::uint8_t> payload{0, 1, 0, 0, 42};
    for (int attempt = 0; attempt < 3; ++attempt) {
      for (int i = 0; i < 20; ++i) {
        server.publish(1, 123456789, gaitdds::service::monotonic_ns(), payload);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      if (auto frame = client.read_frame()) {
        return frame;
      }
    }
    return std::nullopt;
  }
};

}  // namespace

TEST_F(LiveViewServerTest, ServesThePageOverHttpAndNothingOutsideIt) {
  const auto server = start();
  RawClient page(server->port());
  ASSERT_TRUE(page.connected());
  const std::string response = page.request("GET", "/");
  EXPECT_EQ(response.rfind("HTTP/1.1 200", 0), 0U) << response;
  EXPECT_NE(response.find("<html>gait</html>"), std::string::npos);
  EXPECT_NE(response.find("X-Content-Type-Options: nosniff"), std::string::npos);
  RawClient outside(server->port());
  EXPECT_EQ(outside.request("GET", "/../test_support.hpp").rfind("HTTP/1.1 404", 0), 0U);
  RawClient post(server->port());
  EXPECT_EQ(post.request("POST", "/").rfind("HTTP/1.1 405", 0), 0U);
}

TEST_F(LiveViewServerTest, WithATokenRefusesPageAndWebSocketWithoutIt) {
  const auto server = start(kToken);
  RawClient no_token(server->port());
  EXPECT_EQ(no_token.request("GET", "/").rfind("HTTP/1.1 401", 0), 0U);
  RawClient wrong(server->port());
  EXPECT_EQ(wrong.request("GET", "/?token=0123456789abcdeX").rfind("HTTP/1.1 401", 0), 0U);
  RawClient right(server->port());
  EXPECT_EQ(right.request("GET", std::string("/?token=") + kToken).rfind("HTTP/1.1 200", 0), 0U);
  RawClient ws_no_token(server->port());
  EXPECT_NE(ws_no_token.upgrade("/", foxglove::kSubprotocol).find(" 401 "), std::string::npos);
  RawClient ws(server->port());
  EXPECT_NE(ws.upgrade(std::string("/?token=") + kToken, foxglove::kSubprotocol).find(" 101 "), std::string::npos);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // stats are refreshed by the network thread
  EXPECT_EQ(server->stats().refused, 3U);
}

TEST_F(LiveViewServerTest, RefusesAWebSocketWithoutTheFoxgloveSubprotocol) {
  const auto server = start();
  RawClient client(server->port());
  EXPECT_NE(client.upgrade("/", "").find(" 400 "), std::string::npos);
}

TEST_F(LiveViewServerTest, SubscribedClientGetsMessageDataFrames) {
  const auto server = start();
  EXPECT_FALSE(server->wanted(1));  // nobody subscribes: the live view need not serialise channel 1
  RawClient client(server->port());
  open_and_subscribe(client, 9);
  const auto frame = publish_until_received(*server, client);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(server->wanted(1));
  EXPECT_FALSE(server->wanted(2));
  EXPECT_EQ(frame->opcode, 2);  // binary
  ASSERT_EQ(frame->payload.size(), 13U + 5U);
  EXPECT_EQ(frame->payload[0], 0x01);
  EXPECT_EQ(frame->payload[1], 9);
  EXPECT_EQ(frame->payload[17], 42);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const ServerStats stats = server->stats();
  EXPECT_EQ(stats.clients, 1U);
  EXPECT_GE(stats.counters.sent, 1U);
  EXPECT_GT(server->take_latency().count, 0U);
}

TEST_F(LiveViewServerTest, ALateSubscriberToALatchedChannelGetsTheNewestMessagesKept) {
  const auto server = start();
  EXPECT_TRUE(server->wanted(3));  // latched: kept even while nobody watches
  for (std::uint8_t i = 0; i < FoxgloveServer::kLatchedKept + 4; ++i) {
    server->publish(3, 1000 + i, gaitdds::service::monotonic_ns(), {0, 1, 0, 0, i});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the network thread has kept them
  RawClient client(server->port());
  open_and_subscribe(client, 5, 3);
  for (std::size_t i = 4; i < FoxgloveServer::kLatchedKept + 4; ++i) {  // the oldest four were not kept
    const auto frame = client.read_frame();
    ASSERT_TRUE(frame) << "message " << i;
    EXPECT_EQ(frame->payload[1], 5);
    EXPECT_EQ(static_cast<std::size_t>(frame->payload[17]), i);
  }
}

TEST_F(LiveViewServerTest, ABadRequestIsAnsweredWithAnErrorStatus) {
  const auto server = start();
  RawClient client(server->port());
  ASSERT_NE(client.upgrade("/", foxglove::kSubprotocol).find(" 101 "), std::string::npos);
  (void)client.read_frame();  // serverInfo
  (void)client.read_frame();  // advertise
  client.send_text("{\"op\":\"subscribe\"}");
  const auto reply = client.read_frame();
  ASSERT_TRUE(reply);
  const json status = json::parse(reply->payload);
  EXPECT_EQ(status["op"], "status");
  EXPECT_EQ(status["level"], 2);
}

TEST_F(LiveViewServerTest, RefusesClientsBeyondMaxClients) {
  const auto server = start("", 1);
  RawClient first(server->port());
  ASSERT_NE(first.upgrade("/", foxglove::kSubprotocol).find(" 101 "), std::string::npos);
  (void)first.read_frame();
  RawClient second(server->port());
  EXPECT_NE(second.upgrade("/", foxglove::kSubprotocol).find(" 503 "), std::string::npos);
}

TEST_F(LiveViewServerTest, CannotListenOnAPortInUse) {
  const auto server = start();
  ServerOptions options;
  options.port = server->port();
  options.web_dir = dir_;
  options.bind_address = "127.0.0.1";
  // Linux refuses a second listener on a port even with SO_REUSEADDR (only SO_REUSEPORT would share it).
  try {
    FoxgloveServer second(options, kChannels, "");
    ADD_FAILURE() << "a second server listened on port " << server->port();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1"), std::string::npos) << e.what();
  }
}
