#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "gaitdds/live_view/client_session.hpp"
#include "gaitdds/live_view/foxglove_protocol.hpp"
#include "gaitdds/live_view/live_view_config.hpp"
#include "gaitdds/live_view/web_files.hpp"
#include "test_support.hpp"

using namespace gaitdds::live_view;
using gaitdds::test::expect_one_line_mentioning;
using nlohmann::json;

namespace {

const std::vector<foxglove::Channel> kChannels{{1, "gait/imu", "gaitdds::msg::ImuSample"},
                                               {2, "gait/phase", "gaitdds::msg::GaitPhaseEstimate"}};
const std::vector<std::uint8_t> kPayload{0x00, 0x01, 0x00, 0x00, 0xAB};

foxglove::ClientRequest subscribe(std::uint32_t id, std::uint32_t channel) {
  foxglove::ClientRequest r;
  r.kind = foxglove::ClientRequest::Kind::kSubscribe;
  r.op = "subscribe";
  r.subscriptions = {{id, channel}};
  return r;
}

std::uint32_t subscription_of(const std::string& frame) {
  std::uint32_t id = 0;
  for (int i = 0; i < 4; ++i) {
    id |= static_cast<std::uint32_t>(static_cast<unsigned char>(frame[static_cast<std::size_t>(1 + i)])) << (8 * i);
  }
  return id;
}

}  // namespace

TEST(FoxgloveProtocol, ServerInfoAdvertisesNoCapabilities) {
  const json info = json::parse(foxglove::server_info("gaitdds live_view", "s1"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_TRUE(info["capabilities"].empty());  // no publish, services, parameters
  EXPECT_EQ(info["supportedEncodings"], json::array({"cdr"}));
}

TEST(FoxgloveProtocol, AdvertiseCarriesTheIdlAsOmgidlSchema) {
  const json advertise = json::parse(foxglove::advertise(kChannels, "module gaitdds { };"));
  ASSERT_EQ(advertise["channels"].size(), 2U);
  const json& imu = advertise["channels"][0];
  EXPECT_EQ(imu["id"], 1);
  EXPECT_EQ(imu["topic"], "gait/imu");
  EXPECT_EQ(imu["encoding"], "cdr");
  EXPECT_EQ(imu["schemaEncoding"], "omgidl");
  EXPECT_EQ(imu["schemaName"], "gaitdds::msg::ImuSample");
  EXPECT_EQ(imu["schema"], "module gaitdds { };");
}

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionTimestampPayloadLittleEndian) {
  const std::string frame = foxglove::message_data(0x01020304, 0x1122334455667788ULL, kPayload);
  ASSERT_EQ(frame.size(), 13U + kPayload.size());
  EXPECT_EQ(frame[0], 0x01);
  EXPECT_EQ(subscription_of(frame), 0x01020304U);
  EXPECT_EQ(static_cast<unsigned char>(frame[5]), 0x88);
  EXPECT_EQ(static_cast<unsigned char>(frame[12]), 0x11);
  EXPECT_EQ(static_cast<unsigned char>(frame[17]), 0xAB);
}

TEST(FoxgloveProtocol, ParsesSubscribeAndUnsubscribe) {
  const auto s = foxglove::parse_client_request(
      R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":1},{"id":8,"channelId":2}]})");
  EXPECT_EQ(s.kind, foxglove::ClientRequest::Kind::kSubscribe);
  ASSERT_EQ(s.subscriptions.size(), 2U);
  EXPECT_EQ(s.subscriptions[1].id, 8U);
  EXPECT_EQ(s.subscriptions[1].channel_id, 2U);
  const auto u = foxglove::parse_client_request(R"({"op":"unsubscribe","subscriptionIds":[7]})");
  EXPECT_EQ(u.kind, foxglove::ClientRequest::Kind::kUnsubscribe);
  EXPECT_EQ(u.subscription_ids, std::vector<std::uint32_t>{7});
  EXPECT_EQ(foxglove::parse_client_request(R"({"op":"advertise","channels":[]})").kind,
            foxglove::ClientRequest::Kind::kUnsupported);
}

TEST(FoxgloveProtocol, MalformedRequestsAreProtocolErrors) {
  for (const char* bad : {"not json", "[1]", R"({"no":"op"})", R"({"op":"subscribe"})",
                          R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
                          R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":4294967296}]})",
                          R"({"op":"unsubscribe","subscriptionIds":["1"]})"}) {
    EXPECT_THROW((void)foxglove::parse_client_request(bad), foxglove::ProtocolError) << bad;
  }
}

TEST(ClientSession, SendsOnlyWhatWasSubscribedUntilUnsubscribed) {
  ClientSession session(kChannels, ClientLimits{});
  session.offer(1, 10, kPayload, 0, 0);
  EXPECT_FALSE(session.next_frame());
  EXPECT_TRUE(session.handle(subscribe(42, 1)).empty());
  session.offer(1, 10, kPayload, 0, 0);
  session.offer(2, 10, kPayload, 0, 0);  // not subscribed
  const auto frame = session.next_frame();
  ASSERT_TRUE(frame);
  EXPECT_EQ(subscription_of(frame->bytes), 42U);
  EXPECT_FALSE(session.next_frame());
  foxglove::ClientRequest unsubscribe;
  unsubscribe.kind = foxglove::ClientRequest::Kind::kUnsubscribe;
  unsubscribe.subscription_ids = {42};
  EXPECT_TRUE(session.handle(unsubscribe).empty());
  session.offer(1, 10, kPayload, 0, 0);
  EXPECT_FALSE(session.next_frame());
}

TEST(ClientSession, UnsubscribingDropsTheSubscriptionsQueuedFrames) {
  ClientSession session(kChannels, ClientLimits{});
  (void)session.handle(subscribe(1, 1));
  (void)session.handle(subscribe(2, 2));
  session.offer(1, 10, kPayload, 0, 0);
  session.offer(2, 10, kPayload, 0, 0);
  session.offer(1, 11, kPayload, 0, 0);
  foxglove::ClientRequest unsubscribe;
  unsubscribe.kind = foxglove::ClientRequest::Kind::kUnsubscribe;
  unsubscribe.subscription_ids = {1};
  EXPECT_TRUE(session.handle(unsubscribe).empty());
  ASSERT_EQ(session.queued(), 1U);  // a client never gets a frame of a subscription it ended
  EXPECT_EQ(subscription_of(session.next_frame()->bytes), 2U);
}

TEST(ClientSession, AnswersBadSubscriptionsWithErrorStatus) {
  ClientSession session(kChannels, ClientLimits{});
  const auto unknown = session.handle(subscribe(1, 99));
  ASSERT_EQ(unknown.size(), 1U);
  EXPECT_EQ(json::parse(unknown[0])["level"], 2);
  EXPECT_TRUE(session.handle(subscribe(1, 1)).empty());
  EXPECT_EQ(session.handle(subscribe(1, 2)).size(), 1U);  // id in use
  EXPECT_EQ(session.handle(subscribe(2, 1)).size(), 1U);  // channel already subscribed
  foxglove::ClientRequest publish;
  publish.op = "advertise";
  const auto refused = session.handle(publish);
  ASSERT_EQ(refused.size(), 1U);
  EXPECT_NE(json::parse(refused[0])["message"].get<std::string>().find("not supported"), std::string::npos);
}

TEST(ClientSession, FullQueueDropsTheOldestAndCountsAndAClientFullTooLongIsTooSlow) {
  ClientLimits limits;
  limits.queue_messages = 3;
  limits.slow_client_timeout_ns = 1'000'000'000;
  ClientSession session(kChannels, limits);
  (void)session.handle(subscribe(5, 1));
  for (std::uint64_t t = 1; t <= 5; ++t) {
    session.offer(1, t, kPayload, 0, 100);
  }
  EXPECT_EQ(session.queued(), 3U);
  EXPECT_EQ(session.counters().dropped, 2U);
  EXPECT_FALSE(session.too_slow(100 + 999'000'000));
  EXPECT_TRUE(session.too_slow(100 + 1'000'000'001));
  const auto oldest_kept = session.next_frame();
  ASSERT_TRUE(oldest_kept);
  EXPECT_EQ(static_cast<unsigned char>(oldest_kept->bytes[5]), 3);  // frames 1 and 2 were dropped
  EXPECT_FALSE(session.too_slow(100 + 2'000'000'000));              // it read: no longer stuck
  EXPECT_EQ(session.counters().sent, 1U);
}

TEST(ClientSession, RateLimitDecimatesPerSubscription) {
  ClientLimits limits;
  limits.max_rate_hz = 10.0;  // one per 100 ms
  ClientSession session(kChannels, limits);
  (void)session.handle(subscribe(1, 1));
  for (std::int64_t ms = 0; ms < 1000; ms += 5) {  // 200 Hz for 1 s
    session.offer(1, 0, kPayload, 0, ms * 1'000'000);
  }
  EXPECT_EQ(session.queued(), 10U);
  EXPECT_EQ(session.counters().decimated, 190U);
}

TEST(ClientLimits, RefusesNonsense) {
  ClientLimits limits;
  limits.queue_messages = 0;
  EXPECT_THROW(limits.validate(), std::invalid_argument);
  limits = ClientLimits{};
  limits.max_rate_hz = -1;
  EXPECT_THROW(limits.validate(), std::invalid_argument);
  limits = ClientLimits{};
  limits.socket_buffer_bytes = 100;
  EXPECT_THROW(limits.validate(), std::invalid_argument);
}

class WebFilesTest : public gaitdds::test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    std::filesystem::create_directories(dir_ / "dist");
    std::filesystem::create_directories(dir_ / "node_modules/x");
    std::ofstream(dir_ / "index.html") << "<html>page</html>";
    std::ofstream(dir_ / "dist/live-view.js") << "js";
    std::ofstream(dir_ / "node_modules/x/a.js") << "private";
    std::ofstream(dir_ / "notes.txt") << "text";
    std::ofstream(dir_ / ".hidden.js") << "hidden";
  }
};

TEST_F(WebFilesTest, ServesThePageAndNothingElse) {
  const WebFiles web(dir_);
  const auto index = web.get("/?token=abc");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->body, "<html>page</html>");
  EXPECT_EQ(index->content_type, "text/html; charset=utf-8");
  const auto script = web.get("/dist/live-view.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->content_type, "text/javascript; charset=utf-8");
  for (const char* refused : {"/../secret.html", "/dist/../../x.html", "/%2e%2e/x.html", "/node_modules/x/a.js",
                              "/notes.txt", "/.hidden.js", "/missing.js", "relative.html", "/%zz.html"}) {
    EXPECT_FALSE(web.get(refused)) << refused;
  }
  EXPECT_NE(web.missing_parts().find("uPlot.min.css"), std::string::npos);
}

TEST(QueryParameter, FindsAndDecodes) {
  EXPECT_EQ(query_parameter("/?token=a%2Bb+c&x=1", "token"), "a+b c");
  EXPECT_EQ(query_parameter("/?x=1&token=t", "token"), "t");
  EXPECT_FALSE(query_parameter("/?tokens=t", "token"));
  EXPECT_FALSE(query_parameter("/", "token"));
  EXPECT_FALSE(query_parameter("/?token=%4", "token"));
}

class LiveViewConfigTest : public gaitdds::test::TempDirTest {
 protected:
  std::string error_of(const std::string& text) {
    const auto path = dir_ / "live_view.yaml";
    std::ofstream(path) << text;
    try {
      (void)load_live_view_config(path);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(LiveViewConfigTest, TheShippedFileLoads) {
  const LiveViewConfig config = load_live_view_config(std::string(GAITDDS_DEPLOY_DIR) + "/config/live_view.yaml");
  EXPECT_EQ(config.server.bind_address, "127.0.0.1");
  EXPECT_EQ(config.server.port, 8765);
  EXPECT_TRUE(config.server.loopback_only());
  EXPECT_EQ(config.server.limits.queue_messages, 2000U);
  EXPECT_TRUE(std::filesystem::exists(config.server.web_dir / "index.html")) << config.server.web_dir;
}

TEST_F(LiveViewConfigTest, ErrorsNameTheFileAndField) {
  expect_one_line_mentioning(error_of("server:\n  bind_address: 0.0.0.0\n"), "server.token");
  expect_one_line_mentioning(error_of("server:\n  bind_address: 0.0.0.0\n  token: short\n"), "16 characters");
  EXPECT_EQ(error_of("server:\n  bind_address: 0.0.0.0\n  token: 0123456789abcdef\n"), "no error");
  expect_one_line_mentioning(error_of("server:\n  bind_address: localhost\n"), "server.bind_address");
  expect_one_line_mentioning(error_of("server:\n  port: 70000\n"), "server.port");
  expect_one_line_mentioning(error_of("server:\n  colour: red\n"), "colour");
  expect_one_line_mentioning(error_of("client_limits:\n  queue_messages: 0\n"), "client_limits.queue_messages");
  expect_one_line_mentioning(error_of("client_limits:\n  socket_buffer_kb: 1\n"), "client_limits.socket_buffer_kb");
  expect_one_line_mentioning(error_of("client_limits:\n  slow_client_timeout_s: .nan\n"),
                             "client_limits.slow_client_timeout_s");
  expect_one_line_mentioning(error_of("publish: true\n"), "live_view.yaml");
}
