// The live view as its users meet it, while a walk is replayed through the
// services: Foxglove's own WebSocket client (@foxglove/ws-protocol) with
// Foxglove's OMG IDL parser and CDR decoder, and the built-in page in
// headless Chromium driven by puppeteer-core.
//   node live_clients.mjs URL OUT_DIR
// Writes OUT_DIR/live.jsonl (every decoded imu/phase/mode message, for
// compare_recording.mjs) and OUT_DIR/live-view.png. Exit 0 when every check
// passed, 1 otherwise.
import { writeFileSync } from "node:fs";
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: no named exports under Node
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import puppeteer from "puppeteer-core";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const [pageUrl, outDir] = process.argv.slice(2);
const MODES = ["LW", "SA", "SD"];
const DISPLAY_PERIOD_SAMPLES = 20; // the page redraws every 100 ms: 20 samples at 200 Hz
// The page and this client receive each sample at slightly different moments
// (two processes on two busy cores): up to 50 ms apart is not the page's lag.
const DELIVERY_SLACK_SAMPLES = 10;
const failures = [];
const check = (ok, text) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${text}`);
  if (!ok) failures.push(text);
};
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const jsonSafe = (value) => JSON.stringify(value, (k, v) => (typeof v === "bigint" ? v.toString() : v));

// ---- Foxglove's client ----
const wsUrl = pageUrl.replace(/^http/, "ws");
const client = new FoxgloveClient({ ws: new WebSocket(wsUrl, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
let serverInfo = null;
const channels = new Map(); // channel id → {topic, reader}
const subscriptions = new Map(); // subscription id → channel id
const received = new Map(); // topic → count
const live = []; // {topic, key, value}
const phaseBySeq = new Map();
const modeBySeq = new Map();
let latestPhaseSeq = -1;
let statusErrors = [];
let unsubscribedImuAt = null;
let imuAfterUnsubscribe = 0;

client.on("serverInfo", (info) => { serverInfo = info; });
client.on("status", (status) => statusErrors.push(status.message));
client.on("advertise", (advertised) => {
  for (const channel of advertised) {
    const definitions = parseIDL(channel.schema); // must parse, as in Foxglove
    channels.set(channel.id, { ...channel, reader: new MessageReader(channel.schemaName, definitions) });
  }
  for (const id of channels.keys()) subscriptions.set(client.subscribe(id), id);
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const channel = channels.get(subscriptions.get(subscriptionId));
  if (!channel) return;
  const value = channel.reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
  received.set(channel.topic, (received.get(channel.topic) ?? 0) + 1);
  if (channel.topic === "gait/imu") {
    if (unsubscribedImuAt !== null && performance.now() - unsubscribedImuAt > 500) imuAfterUnsubscribe += 1;
    live.push({ topic: channel.topic, key: `${value.device_id}/${value.seq}`, value: jsonSafe(value) });
  } else if (channel.topic === "gait/phase" || channel.topic === "gait/mode") {
    live.push({ topic: channel.topic, key: `${value.device_id}/${value.source_seq}`, value: jsonSafe(value) });
    if (value.device_id === "right_shank") {
      (channel.topic === "gait/phase" ? phaseBySeq : modeBySeq).set(value.source_seq, value);
      if (channel.topic === "gait/phase") latestPhaseSeq = Math.max(latestPhaseSeq, value.source_seq);
    }
  }
  if (timestamp <= 0n) failures.push("a message without a receive timestamp");
});
await new Promise((resolve, reject) => {
  client.on("open", resolve);
  client.on("error", reject);
});
await sleep(1000);
check(serverInfo !== null && serverInfo.name.includes("gaitdds"), `serverInfo: ${serverInfo?.name}`);
check(serverInfo?.capabilities.length === 0,
  `no capabilities advertised (no client publish, services or parameters): [${serverInfo?.capabilities}]`);
const topics = [...channels.values()].map((c) => c.topic).sort();
check(topics.join(" ") === "gait/calibration gait/contact gait/imu gait/mode gait/mode_label gait/phase gait/status",
  `advertised every gait topic: ${topics.join(", ")}`);
check([...channels.values()].every((c) => c.encoding === "cdr" && c.schemaEncoding === "omgidl"),
  "every channel is CDR with an OMG IDL schema, and every schema parsed with @foxglove/omgidl-parser");

// ---- unsubscribe and subscribe again ----
const imuSubscription = [...subscriptions.entries()].find(([, id]) => channels.get(id).topic === "gait/imu")[0];
client.unsubscribe(imuSubscription);
unsubscribedImuAt = performance.now();
const imuBefore = received.get("gait/imu");
await sleep(1500);
check(imuAfterUnsubscribe === 0, `no gait/imu message 0.5 s after unsubscribing (${imuAfterUnsubscribe})`);
const imuChannel = subscriptions.get(imuSubscription);
subscriptions.delete(imuSubscription);
unsubscribedImuAt = null;
subscriptions.set(client.subscribe(imuChannel), imuChannel);
await sleep(1000);
check(received.get("gait/imu") > imuBefore + 100, `gait/imu flows again after subscribing again`);

// ---- the page in a real browser ----
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const consoleErrors = [];
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1200 });
  page.on("console", (message) => { if (message.type() === "error") consoleErrors.push(message.text()); });
  page.on("pageerror", (error) => consoleErrors.push(error.message));
  await page.goto(pageUrl, { waitUntil: "load" });
  await page.waitForSelector('[data-device="right_shank"] .readout.phase[data-source-seq]', { timeout: 15000 });
  await page.waitForSelector('[data-device="right_shank"] .readout.phase[data-valid="true"]', { timeout: 15000 });
  let compared = 0;
  const lags = [];
  for (let i = 0; i < 10; i += 1) {
    await sleep(400);
    const shown = await page.$eval('[data-device="right_shank"]', (root) => ({
      phaseSeq: Number(root.querySelector(".readout.phase").dataset.sourceSeq),
      phaseValid: root.querySelector(".readout.phase").dataset.valid === "true",
      phase: root.querySelector(".readout.phase .value").textContent,
      modeSeq: Number(root.querySelector(".readout.mode").dataset.sourceSeq),
      modeValid: root.querySelector(".readout.mode").dataset.valid === "true",
      mode: root.querySelector(".readout.mode .value").textContent,
    }));
    const latest = latestPhaseSeq;
    const streamed = phaseBySeq.get(shown.phaseSeq);
    const streamedMode = modeBySeq.get(shown.modeSeq);
    if (!streamed || !streamedMode) {
      check(false, `the page shows seq ${shown.phaseSeq}/${shown.modeSeq}, which the Foxglove client never received`);
      continue;
    }
    if (shown.phaseValid) {
      check(shown.phase === streamed.phase_percent.toFixed(1),
        `page phase ${shown.phase} % = stream ${streamed.phase_percent.toFixed(1)} % (seq ${shown.phaseSeq})`);
    }
    if (shown.modeValid) {
      check(shown.mode === MODES[streamedMode.mode], `page mode ${shown.mode} = stream ${MODES[streamedMode.mode]}`);
    }
    lags.push(latest - shown.phaseSeq);
    compared += 1;
  }
  lags.sort((a, b) => a - b);
  const medianLag = lags[Math.floor(lags.length / 2)];
  check(compared >= 8, `compared the page with the stream ${compared} times`);
  check(medianLag <= DISPLAY_PERIOD_SAMPLES + DELIVERY_SLACK_SAMPLES,
    `the page lags the stream by ${medianLag} samples (median; max ${lags[lags.length - 1]}): within one display ` +
      `period (${DISPLAY_PERIOD_SAMPLES}) + ${DELIVERY_SLACK_SAMPLES} for the two clients' delivery`);
  const drawn = await page.$$eval('[data-device="right_shank"] canvas', (canvases) =>
    canvases.map((canvas) => {
      const { data } = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      let coloured = 0; // series strokes; grid, axes and text are grey
      for (let p = 0; p < data.length; p += 4) {
        const [r, g, b, a] = [data[p], data[p + 1], data[p + 2], data[p + 3]];
        if (a > 128 && Math.max(r, g, b) - Math.min(r, g, b) > 60) coloured += 1;
      }
      return coloured;
    }));
  check(drawn.length === 4 && drawn.every((n) => n > 500), `every plot has drawn series pixels: ${drawn.join(", ")}`);
  const rows = await page.$$eval("#services tbody tr", (trs) => trs.map((tr) => tr.dataset.service).sort());
  check(["classifier", "estimator", "live_view", "recorder"].every((s) => rows.includes(s)),
    `the status table lists ${rows.join(", ")}`);
  await page.screenshot({ path: `${outDir}/live-view.png`, fullPage: true });
  console.log(`screenshot: ${outDir}/live-view.png`);
} finally {
  await browser.close();
}
check(consoleErrors.length === 0, `no console errors in the page${consoleErrors.length ? ": " + consoleErrors.join("; ") : ""}`);

client.close();
check(statusErrors.length === 0, `no error status from the server${statusErrors.length ? ": " + statusErrors.join("; ") : ""}`);
console.log(`received: ${[...received.entries()].map(([t, n]) => `${t} ${n}`).join(", ")}`);
check((received.get("gait/phase") ?? 0) > 1000 && (received.get("gait/mode") ?? 0) > 1000,
  "received more than 1000 estimates of each kind");
writeFileSync(`${outDir}/live.jsonl`, live.map((m) => JSON.stringify(m)).join("\n") + "\n");
process.exit(failures.length === 0 ? 0 : 1);
