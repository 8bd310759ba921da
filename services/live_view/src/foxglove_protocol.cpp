#include "gaitdds/live_view/foxglove_protocol.hpp"

#include <nlohmann/json.hpp>

namespace gaitdds::live_view::foxglove {

namespace {

using nlohmann::json;

std::uint32_t id_field(const json& object, const char* name) {
  const auto field = object.find(name);
  if (field == object.end() || !field->is_number_unsigned() || *field > json(UINT32_MAX)) {
    throw ProtocolError(std::string("'") + name + "' must be an unsigned 32-bit integer");
  }
  return field->get<std::uint32_t>();
}

const json& array_field(const json& object, const char* name) {
  const auto field = object.find(name);
  if (field == object.end() || !field->is_array()) {
    throw ProtocolError(std::string("'") + name + "' must be an array");
  }
  return *field;
}

}  // namespace

std::string server_info(std::string_view server_name, std::string_view session_id) {
  return json{{"op", "serverInfo"},
              {"name", server_name},
              {"capabilities", json::array()},
              {"supportedEncodings", json::array({"cdr"})},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise(const std::vector<Channel>& channels, std::string_view idl_text) {
  json list = json::array();
  for (const Channel& channel : channels) {
    list.push_back({{"id", channel.id},
                    {"topic", channel.topic},
                    {"encoding", "cdr"},
                    {"schemaName", channel.schema_name},
                    {"schema", idl_text},
                    {"schemaEncoding", "omgidl"}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string message_data(std::uint32_t subscription_id, std::uint64_t receive_time_ns,
                         std::span<const std::uint8_t> payload) {
  std::string frame(1 + 4 + 8 + payload.size(), '\0');
  frame[0] = 0x01;
  for (int i = 0; i < 4; ++i) {  // little-endian, as the protocol requires
    frame[static_cast<std::size_t>(1 + i)] = static_cast<char>((subscription_id >> (8 * i)) & 0xFFU);
  }
  for (int i = 0; i < 8; ++i) {
    frame[static_cast<std::size_t>(5 + i)] = static_cast<char>((receive_time_ns >> (8 * i)) & 0xFFU);
  }
  std::copy(payload.begin(), payload.end(), frame.begin() + 13);
  return frame;
}

ClientRequest parse_client_request(std::string_view text) {
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded() || !message.is_object()) {
    throw ProtocolError("not a JSON object");
  }
  const auto op = message.find("op");
  if (op == message.end() || !op->is_string()) {
    throw ProtocolError("no string 'op'");
  }
  ClientRequest request;
  request.op = op->get<std::string>();
  if (request.op == "subscribe") {
    request.kind = ClientRequest::Kind::kSubscribe;
    for (const json& entry : array_field(message, "subscriptions")) {
      if (!entry.is_object()) {
        throw ProtocolError("'subscriptions' must hold objects");
      }
      request.subscriptions.push_back({id_field(entry, "id"), id_field(entry, "channelId")});
    }
  } else if (request.op == "unsubscribe") {
    request.kind = ClientRequest::Kind::kUnsubscribe;
    for (const json& entry : array_field(message, "subscriptionIds")) {
      if (!entry.is_number_unsigned() || entry > json(UINT32_MAX)) {
        throw ProtocolError("'subscriptionIds' must hold unsigned 32-bit integers");
      }
      request.subscription_ids.push_back(entry.get<std::uint32_t>());
    }
  }
  return request;
}

}  // namespace gaitdds::live_view::foxglove
