// The built-in page of the live_view service: connects back to the server
// it came from over the Foxglove WebSocket protocol and draws every device.
import { connect } from "./connection.js";
import { DeviceView } from "./device-view.js";
import { StatusTable } from "./status-table.js";

const DISPLAY_PERIOD_MS = 100;
const devices = new Map();
const statusTable = new StatusTable(document.querySelector("#services tbody"));
const counts = { messages: 0, since: performance.now() };

function device(deviceId) {
  let view = devices.get(deviceId);
  if (!view) {
    document.getElementById("no-devices").hidden = true;
    view = new DeviceView(deviceId, document.getElementById("devices"));
    devices.set(deviceId, view);
  }
  return view;
}

function onMessage(topic, value) {
  counts.messages += 1;
  switch (topic) {
    case "gait/imu": device(value.device_id).addImu(value); break;
    case "gait/phase": device(value.device_id).addPhase(value); break;
    case "gait/mode": device(value.device_id).addMode(value); break;
    case "gait/mode_label": device(value.device_id).addLabel(value); break;
    case "gait/status": statusTable.add(value); break;
    default: break;
  }
}

function onState(state, text) {
  const badge = document.getElementById("connection");
  badge.dataset.state = state;
  badge.textContent = text;
}

const params = new URLSearchParams(location.search);
const url = new URL("/", location.href);
url.protocol = location.protocol === "https:" ? "wss:" : "ws:";
if (params.has("token")) url.searchParams.set("token", params.get("token"));
connect(url.toString(), { onMessage, onState });

window.addEventListener("resize", () => {
  for (const view of devices.values()) view.resize();
});

setInterval(() => {
  for (const view of devices.values()) view.render();
  const now = performance.now();
  if (now - counts.since >= 1000) {
    document.getElementById("rates").textContent =
      `${((counts.messages * 1000) / (now - counts.since)).toFixed(0)} messages/s`;
    counts.messages = 0;
    counts.since = now;
  }
}, DISPLAY_PERIOD_MS);
