#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

// The server side of the Foxglove WebSocket protocol, subprotocol
// foxglove.websocket.v1 (https://github.com/foxglove/ws-protocol, docs/spec.md),
// as far as a read-only server needs it: the JSON messages the live view
// sends and the client requests it answers. No sockets here.
namespace gaitdds::live_view::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

// One topic the server offers: its DDS topic and IDL type.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;
  std::string schema_name;  // e.g. "gaitdds::msg::ImuSample"
  bool latched = false;     // a new subscriber first gets the newest messages the server kept
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

// serverInfo: no capabilities (nothing to publish, no services, no
// parameters), CDR the only encoding.
[[nodiscard]] std::string server_info(std::string_view server_name, std::string_view session_id);
// advertise: every channel with encoding "cdr", schemaEncoding "omgidl" and
// the whole IDL text as its schema.
[[nodiscard]] std::string advertise(const std::vector<Channel>& channels, std::string_view idl_text);
[[nodiscard]] std::string status(StatusLevel level, std::string_view message);

// Binary "message data" (opcode 0x01): subscription id, receive time, payload.
[[nodiscard]] std::string message_data(std::uint32_t subscription_id, std::uint64_t receive_time_ns,
                                       std::span<const std::uint8_t> payload);

struct Subscription {
  std::uint32_t id = 0;
  std::uint32_t channel_id = 0;
};

// A client's text message, parsed.
struct ClientRequest {
  enum class Kind { kSubscribe, kUnsubscribe, kUnsupported };
  Kind kind = Kind::kUnsupported;
  std::string op;                               // as sent, for the reply to an unsupported one
  std::vector<Subscription> subscriptions;      // kSubscribe
  std::vector<std::uint32_t> subscription_ids;  // kUnsubscribe
};

// A message that is not JSON, has no "op", or whose fields have the wrong type.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] ClientRequest parse_client_request(std::string_view text);

}  // namespace gaitdds::live_view::foxglove
