#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "gaitdds/mcu_link/frame_codec.hpp"
#include "gaitdds/mcu_link/pseudo_terminal.hpp"
#include "gaitdds/mcu_link/serial_link.hpp"
#include "gaitdds/mcu_link/udp_link.hpp"
#include "test_support.hpp"

using namespace gaitdds::mcu_link;
using namespace std::chrono_literals;
using Bytes = std::vector<std::uint8_t>;

namespace {

// Reads from `link` until `count` bytes arrived or two seconds passed.
Bytes read_bytes(ByteLink& link, std::size_t count) {
  Bytes out;
  std::array<std::uint8_t, 256> buffer{};
  const auto give_up = std::chrono::steady_clock::now() + 2s;
  while (out.size() < count && std::chrono::steady_clock::now() < give_up) {
    const ReadResult r = link.read(buffer, 20ms);
    out.insert(out.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(r.bytes));
  }
  return out;
}

// Reads until the link reports itself down (or two seconds passed).
bool goes_down(ByteLink& link) {
  std::array<std::uint8_t, 256> buffer{};
  const auto give_up = std::chrono::steady_clock::now() + 2s;
  while (std::chrono::steady_clock::now() < give_up) {
    if (!link.read(buffer, 20ms).link_up) {
      return true;
    }
  }
  return false;
}

const Bytes kFrame = encode_frame(ImuSampleMessage{.device_index = 0, .seq = 9, .acc_counts = {1, 0, 2}});

class PtyLinkTest : public gaitdds::test::TempDirTest {};

}  // namespace

TEST_F(PtyLinkTest, BytesTravelBothWaysUnchanged) {
  PseudoTerminal mcu((dir_ / "mcu").string());
  SerialLink bridge((dir_ / "mcu").string(), 921600, 20ms);
  ASSERT_TRUE(bridge.is_open());
  // Raw mode: 0x00, 0x0A (LF), 0x0D (CR), 0x03 (Ctrl-C), 0x11 (XON) pass untouched.
  const Bytes tricky = {0x00, 0x0A, 0x0D, 0x03, 0x11, 0x13, 0x7F, 0xFF};
  ASSERT_EQ(mcu.write(tricky), WriteResult::Sent);
  ASSERT_EQ(mcu.write(kFrame), WriteResult::Sent);
  Bytes expected = tricky;
  expected.insert(expected.end(), kFrame.begin(), kFrame.end());
  EXPECT_EQ(read_bytes(bridge, expected.size()), expected);
  ASSERT_EQ(bridge.write(kFrame), WriteResult::Sent);
  EXPECT_EQ(read_bytes(mcu, kFrame.size()), kFrame);
}

TEST_F(PtyLinkTest, ReconnectsWhenTheDeviceDisappearsAndReturns) {
  const std::string path = (dir_ / "mcu").string();
  auto mcu = std::make_unique<PseudoTerminal>(path);
  SerialLink bridge(path, 921600, 20ms);
  ASSERT_TRUE(bridge.is_open());
  mcu.reset();  // the cable is pulled
  EXPECT_TRUE(goes_down(bridge));
  EXPECT_EQ(bridge.write(kFrame), WriteResult::NotSent);
  mcu = std::make_unique<PseudoTerminal>(path);      // plugged in again (a new pty behind the same path)
  ASSERT_EQ(mcu->write(kFrame), WriteResult::Sent);  // before the bridge reopens: stale, flushed on open
  std::this_thread::sleep_for(50ms);
  const auto give_up = std::chrono::steady_clock::now() + 2s;
  std::array<std::uint8_t, 64> buffer{};
  while (!bridge.is_open() && std::chrono::steady_clock::now() < give_up) {
    (void)bridge.read(buffer, 20ms);
  }
  ASSERT_TRUE(bridge.is_open());
  EXPECT_EQ(bridge.reconnects(), 1U);
  const Bytes fresh = encode_frame(ImuSampleMessage{.seq = 10});
  ASSERT_EQ(mcu->write(fresh), WriteResult::Sent);
  EXPECT_EQ(read_bytes(bridge, fresh.size()), fresh);
}

TEST_F(PtyLinkTest, AMissingDeviceIsDownNotAnError) {
  SerialLink bridge((dir_ / "absent").string(), 115200, 20ms);
  EXPECT_FALSE(bridge.is_open());
  std::array<std::uint8_t, 16> buffer{};
  EXPECT_FALSE(bridge.read(buffer, 10ms).link_up);
}

TEST(SerialLink, AnUnsupportedBaudRateIsAConfigurationError) {
  EXPECT_THROW(SerialLink("/dev/null", 12345), LinkError);
}

TEST(UdpLink, DatagramsOnLoopbackAndRepliesToTheLastSender) {
  UdpLink bridge(UdpEndpoint::parse("127.0.0.1:0"), std::nullopt);
  UdpLink mcu(UdpEndpoint::parse("127.0.0.1:0"), UdpEndpoint{"127.0.0.1", bridge.local_port()});
  EXPECT_EQ(bridge.write(kFrame), WriteResult::NotSent) << "no peer known yet";
  ASSERT_EQ(mcu.write(kFrame), WriteResult::Sent);
  EXPECT_EQ(read_bytes(bridge, kFrame.size()), kFrame);
  ASSERT_EQ(bridge.write(kFrame), WriteResult::Sent);
  EXPECT_EQ(read_bytes(mcu, kFrame.size()), kFrame);
}

TEST(UdpLink, MalformedEndpointsAndBusyPortsAreErrors) {
  EXPECT_THROW((void)UdpEndpoint::parse("localhost"), LinkError);
  EXPECT_THROW((void)UdpEndpoint::parse("127.0.0.1:99999"), LinkError);
  EXPECT_THROW((void)UdpEndpoint::parse("300.1.1.1:5600"), LinkError);
  UdpLink first(UdpEndpoint::parse("127.0.0.1:0"), std::nullopt);
  EXPECT_THROW(UdpLink(UdpEndpoint{"127.0.0.1", first.local_port()}, std::nullopt), LinkError);
}
