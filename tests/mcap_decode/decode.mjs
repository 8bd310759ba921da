// Decodes a gaitdds MCAP recording with the official MCAP reader (@mcap/core)
// and Foxglove's OMG IDL parser and CDR decoder — what Foxglove itself uses —
// and compares every value with what was published: the IMU samples with the
// replayed CSV, the estimates with what Fast DDS decoded (check_recording's
// dump). Exit 0 when all agree, 1 otherwise.
// The file is read twice: record by record (McapStreamReader, what works on
// a file cut by a crash) and through its index (McapIndexedReader, what
// Foxglove uses to seek); both must give the same messages. A cut file given
// with --cut must still stream up to the cut.
// Usage: node decode.mjs RECORDING.mcap WALK.csv DECODED.csv [--cut CUT.mcap]
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const [mcapPath, walkPath, decodedPath, cutFlag, cutPath] = process.argv.slice(2);
if (!decodedPath) {
  console.error("usage: node decode.mjs RECORDING.mcap WALK.csv DECODED.csv");
  process.exit(2);
}

function readCsv(path) {
  const [header, ...lines] = readFileSync(path, "utf8").trim().split("\n");
  const names = header.split(",");
  return lines.map((line) => Object.fromEntries(line.split(",").map((v, i) => [names[i], v])));
}

const reader = new McapStreamReader();
reader.append(new Uint8Array(readFileSync(mcapPath)));
const schemas = new Map();
const channels = new Map();
const decoded = { "gait/imu": [], "gait/phase": [], "gait/mode": [] };
let messages = 0;
for (let record; (record = reader.nextRecord()); ) {
  if (record.type === "Schema") {
    if (record.encoding !== "omgidl") throw new Error(`schema ${record.name}: encoding ${record.encoding}`);
    schemas.set(record.id, record);
  } else if (record.type === "Channel") {
    const schema = schemas.get(record.schemaId);
    const definitions = parseIDL(new TextDecoder().decode(schema.data));
    channels.set(record.id, { topic: record.topic, reader: new MessageReader(schema.name, definitions) });
  } else if (record.type === "Message") {
    const channel = channels.get(record.channelId);
    const value = channel.reader.readMessage(record.data); // every message must decode
    messages += 1;
    if (decoded[channel.topic]) decoded[channel.topic].push(value);
  }
}
if (!reader.done()) throw new Error(`${mcapPath}: the MCAP reader did not reach a valid footer`);
console.log(`decoded ${messages} messages on ${channels.size} channels with @mcap/core + @foxglove/omgidl-serialization`);

const bytes = readFileSync(mcapPath);
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => new Uint8Array(bytes.subarray(Number(offset), Number(offset + length))),
};
const indexed = await McapIndexedReader.Initialize({ readable });
let indexedMessages = 0;
for await (const message of indexed.readMessages()) {
  channels.get(message.channelId).reader.readMessage(message.data);
  indexedMessages += 1;
}
console.log(
  `indexed reader: ${indexed.chunkIndexes.length} chunks, statistics say ${indexed.statistics?.messageCount} ` +
    `messages, read ${indexedMessages}`,
);
if (indexedMessages !== messages || Number(indexed.statistics?.messageCount) !== messages) {
  console.error("FAILED: the indexed reader does not see the same messages");
  process.exit(1);
}

if (cutFlag === "--cut") {
  const cutReader = new McapStreamReader();
  cutReader.append(new Uint8Array(readFileSync(cutPath)));
  let cutMessages = 0;
  for (let record; (record = cutReader.nextRecord()); ) cutMessages += record.type === "Message" ? 1 : 0;
  if (cutReader.done() || cutMessages === 0) {
    console.error(`FAILED: ${cutPath} should stream ${cutMessages > 0 ? "without a footer" : "some messages"}`);
    process.exit(1);
  }
  console.log(`cut file: ${cutMessages} messages stream up to the cut (no footer, as expected)`);
}

let failures = 0;
function expectEqual(what, actual, expected) {
  if (!Object.is(actual, expected)) {
    if (failures < 10) console.error(`MISMATCH ${what}: decoded ${actual}, expected ${expected}`);
    failures += 1;
  }
}

// IMU: every replayed row, bit for bit (CSV doubles are shortest round-trip).
const walk = readCsv(walkPath);
const axes = ["anterior", "proximal", "right"];
expectEqual("gait/imu count", decoded["gait/imu"].length, walk.length);
for (const imu of decoded["gait/imu"]) {
  const row = walk[imu.seq];
  expectEqual(`imu ${imu.seq} device_id`, imu.device_id, "right_shank");
  axes.forEach((axis, i) => {
    expectEqual(`imu ${imu.seq} acc ${axis}`, imu.acc_mps2[i], Number(row[`acc_${axis}_mps2`]));
    expectEqual(`imu ${imu.seq} gyro ${axis}`, imu.gyro_radps[i], Number(row[`gyro_${axis}_radps`]));
  });
}

// Estimates: the same values Fast DDS's generated types decoded.
const reference = readCsv(decodedPath);
const phases = reference.filter((r) => r.topic === "phase");
const modes = reference.filter((r) => r.topic === "mode");
expectEqual("gait/phase count", decoded["gait/phase"].length, phases.length);
expectEqual("gait/mode count", decoded["gait/mode"].length, modes.length);
decoded["gait/phase"].forEach((p, i) => {
  const r = phases[i];
  expectEqual(`phase ${i} source_seq`, p.source_seq, Number(r.source_seq));
  expectEqual(`phase ${i} phase_percent`, p.phase_percent, Number(r.phase_percent));
  expectEqual(`phase ${i} slope_deg`, p.slope_deg, Number(r.slope_deg));
  expectEqual(`phase ${i} status`, p.status, Number(r.status));
});
decoded["gait/mode"].forEach((m, i) => {
  const r = modes[i];
  expectEqual(`mode ${i} source_seq`, m.source_seq, Number(r.source_seq));
  expectEqual(`mode ${i} mode`, m.mode, Number(r.mode));
  ["p_lw", "p_sa", "p_sd"].forEach((k, j) => expectEqual(`mode ${i} ${k}`, m.probabilities[j], Number(r[k])));
  expectEqual(`mode ${i} status`, m.status, Number(r.status));
});

if (failures > 0) {
  console.error(`FAILED: ${failures} values differ`);
  process.exit(1);
}
console.log(
  `PASS: ${decoded["gait/imu"].length} IMU samples equal the replayed recording; ` +
    `${phases.length} phase and ${modes.length} mode estimates equal Fast DDS's decoding`,
);
