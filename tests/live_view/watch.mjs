// Watches the live view as a user would, for bench/latency/run.sh --live-view:
// Foxglove's client subscribed to every channel, and the page open in
// headless Chromium (unless --no-page: as from another computer), for
// SECONDS. Prints what the client received.
//   node watch.mjs URL SECONDS [--no-page]
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: no named exports under Node
import puppeteer from "puppeteer-core";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
const [pageUrl, secondsText, pageFlag] = process.argv.slice(2);
const withPage = pageFlag !== "--no-page";
const client = new FoxgloveClient({
  ws: new WebSocket(pageUrl.replace(/^http/, "ws"), [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
});
let messages = 0;
const topicOf = new Map(); // subscription id → topic
const perTopic = new Map();
client.on("advertise", (channels) => channels.forEach((channel) => topicOf.set(client.subscribe(channel.id), channel.topic)));
client.on("message", ({ subscriptionId }) => {
  messages += 1;
  const topic = topicOf.get(subscriptionId);
  perTopic.set(topic, (perTopic.get(topic) ?? 0) + 1);
});
const browser = withPage
  ? await puppeteer.launch({
      executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
      headless: true,
      args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
    })
  : null;
if (browser) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1200 });
  await page.goto(pageUrl, { waitUntil: "load" });
}
console.log(`watching: a Foxglove client subscribed to every channel${browser ? ", and the page in Chromium" : ""}`);
await new Promise((resolve) => setTimeout(resolve, Number(secondsText) * 1000));
await browser?.close();
client.close();
console.log(`watched ${secondsText} s: the Foxglove client received ${messages} messages`);
for (const [topic, count] of [...perTopic.entries()].sort()) console.log(`${topic} ${(count / Number(secondsText)).toFixed(0)} /s`);
