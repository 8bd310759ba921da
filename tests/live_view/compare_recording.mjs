// What the live view served equals what the recorder wrote: every imu, phase
// and mode message the Foxglove client decoded is compared, field for field,
// with the recorder's MCAP message of the same topic, device and sequence
// number. Then: the live view's CPU with a stalled client against none; from
// the recorded gait/status the estimator's and the classifier's deadline
// misses in each window (reported), and the live view's own count of dropped
// frames and closed clients.
//   node compare_recording.mjs RECORDING.mcap LIVE.jsonl PHASES.json
import { readFileSync } from "node:fs";
import { McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const [mcapPath, livePath, phasesPath] = process.argv.slice(2);
const failures = [];
const check = (ok, text) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${text}`);
  if (!ok) failures.push(text);
};
const jsonSafe = (value) => JSON.stringify(value, (k, v) => (typeof v === "bigint" ? v.toString() : v));

const reader = new McapStreamReader();
reader.append(new Uint8Array(readFileSync(mcapPath)));
const schemas = new Map();
const channels = new Map();
const recorded = new Map(); // "topic key" → JSON of the message
const statuses = []; // every recorded gait/status
for (let record; (record = reader.nextRecord()); ) {
  if (record.type === "Schema") schemas.set(record.id, record);
  if (record.type === "Channel") {
    const schema = schemas.get(record.schemaId);
    channels.set(record.id, {
      topic: record.topic,
      reader: new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))),
    });
  }
  if (record.type === "Message") {
    const channel = channels.get(record.channelId);
    const value = channel.reader.readMessage(record.data);
    if (channel.topic === "gait/imu") recorded.set(`${channel.topic} ${value.device_id}/${value.seq}`, jsonSafe(value));
    if (channel.topic === "gait/phase" || channel.topic === "gait/mode") {
      recorded.set(`${channel.topic} ${value.device_id}/${value.source_seq}`, jsonSafe(value));
    }
    if (channel.topic === "gait/status") statuses.push(value);
  }
}

const live = readFileSync(livePath, "utf8").trim().split("\n").map((line) => JSON.parse(line));
let matched = 0;
let differing = 0;
for (const message of live) {
  const other = recorded.get(`${message.topic} ${message.key}`);
  if (other === undefined) continue;
  if (other === message.value) {
    matched += 1;
  } else {
    differing += 1;
    if (differing <= 3) console.log(`differs: ${message.topic} ${message.key}\n  live     ${message.value}\n  recorded ${other}`);
  }
}
check(differing === 0, `${matched} live messages equal the recorded ones field for field, ${differing} differ`);
check(matched >= live.length * 0.95, `${matched} of ${live.length} live messages found in the recording (>= 95 %)`);

// Deadline misses in a window of wall-clock time, from the cumulative counter.
const phases = JSON.parse(readFileSync(phasesPath, "utf8"));
function misses(service, [fromNs, toNs]) {
  const of = statuses.filter((s) => s.service_name === service).map((s) => [BigInt(s.host_time_ns), s.deadline_misses]);
  const at = (t) => of.filter(([time]) => time <= t).pop()?.[1] ?? 0n;
  return Number(at(BigInt(toNs)) - at(BigInt(fromNs)));
}
for (const service of ["estimator", "classifier"]) {
  const quiet = misses(service, phases.quiet);
  const stalled = misses(service, phases.stalled);
  const watched = misses(service, phases.watched);
  console.log(`${service} deadline misses: ${quiet} with no client, ${stalled} with a stalled client, ` +
    `${watched} with the Foxglove client and the page in Chromium (windows of ${phases.seconds.join(", ")} s)`);
}
const [cpuQuiet, cpuStalled] = phases.live_view_cpu_percent;
check(cpuStalled <= cpuQuiet + 5,
  `a stalled client costs the live view ${(cpuStalled - cpuQuiet).toFixed(1)} % of a core (<= 5): ${cpuStalled} % vs ${cpuQuiet} %`);
const viewStatus = statuses.filter((s) => s.service_name === "live_view").pop();
console.log(`live_view's last status: dropped ${viewStatus?.samples_rejected}, "${viewStatus?.message}"`);
check(viewStatus !== undefined && viewStatus.samples_rejected > 0n, "the live view counted the frames it dropped");
check(/\b1 slow clients closed/.test(viewStatus?.message ?? ""), "the live view closed the stalled client");
process.exit(failures.length === 0 ? 0 : 1);
