// The Foxglove WebSocket connection: subscribes to every channel the live
// view advertises and hands each message, decoded from CDR with the
// channel's OMG IDL schema (as Foxglove decodes it), to onMessage(topic, value).
import { FoxgloveClient } from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

export function connect(url, { onMessage, onState }) {
  const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const channels = new Map(); // subscription id → {topic, reader}
  const parsedSchemas = new Map(); // schema text → definitions
  client.on("open", () => onState("open", "connected"));
  client.on("close", (event) => onState("closed", `disconnected (${event.code ?? ""} ${event.reason ?? ""})`));
  client.on("error", () => onState("closed", "connection error"));
  client.on("status", (status) => console.warn(`live_view: ${status.message}`));
  client.on("advertise", (advertised) => {
    for (const channel of advertised) {
      if (channel.encoding !== "cdr" || channel.schemaEncoding !== "omgidl") continue;
      if (!parsedSchemas.has(channel.schema)) parsedSchemas.set(channel.schema, parseIDL(channel.schema));
      const reader = new MessageReader(channel.schemaName, parsedSchemas.get(channel.schema));
      channels.set(client.subscribe(channel.id), { topic: channel.topic, reader });
    }
  });
  client.on("message", ({ subscriptionId, data }) => {
    const channel = channels.get(subscriptionId);
    if (!channel) return;
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    onMessage(channel.topic, channel.reader.readMessage(bytes));
  });
  return client;
}
