// node check_run_mcap.cjs RUN_DIR: reads RUN_DIR/run.mcap with the MCAP
// reference reader (@mcap/core), checks the file's structure (records, data
// section CRC, summary CRC and offsets, statistics), decodes every CDR message
// with its own ros2msg schema (@foxglove/rosmsg, @foxglove/rosmsg2-serialization)
// and every JSON message, and compares them with the run directory's
// trajectories.csv, run_info.json and landscapes.jsonl. Every CDR channel must
// carry rosbag2's "offered_qos_profiles" metadata (the YAML rosbag2_storage
// reads, enums as rmw integers) equal to the shoal_record_writer profile of
// $SHOAL_SOURCE/deploy/qos/shoal.xml, which those topics are published with.
// Exit 0 when all hold.
"use strict";
const fs = require("fs");
const path = require("path");
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");
const { crc32 } = require("@foxglove/crc");
const { parse: parseMessageDefinition } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const runDir = process.argv[2];
const file = path.join(runDir, "run.mcap");
const bytes = new Uint8Array(fs.readFileSync(file));
let failures = 0;
let checks = 0;
function check(ok, what) {
  checks++;
  if (!ok) {
    failures++;
    if (failures <= 20) console.error("FAIL: " + what);
  }
}

// 1. Every record, in order, through the streaming reader.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
const records = [];
for (let r; (r = stream.nextRecord()); ) records.push(r);
check(stream.done(), "the stream reader did not reach a valid footer and closing magic");
check(records[0]?.type === "Header", "first record is " + records[0]?.type + ", not Header");
check(records.at(-1)?.type === "Footer", "last record is not the Footer");
const dataEndIndex = records.findIndex((r) => r.type === "DataEnd");
check(dataEndIndex > 0, "no DataEnd record");
const dataRecords = records.slice(0, dataEndIndex);
const schemas = new Map();
const channels = new Map();
const messages = [];
for (const r of dataRecords) {
  if (r.type === "Schema") schemas.set(r.id, r);
  else if (r.type === "Channel") {
    check(r.schemaId === 0 || schemas.has(r.schemaId), `channel ${r.topic} before its schema`);
    channels.set(r.id, r);
  } else if (r.type === "Message") {
    check(channels.has(r.channelId), `message on channel ${r.channelId} before its Channel record`);
    messages.push(r);
  }
}

// 1b. rosbag2's offered QoS on every CDR channel, against the profile in shoal.xml.
// The YAML is a list of maps with one level of nested maps (rosbag2_storage qos.cpp).
function parseQosYaml(text) {
  const list = [];
  let item = null, nested = null;
  for (const line of text.split("\n")) {
    if (line.trim() === "") continue;
    const m = /^(- |  )?( *)([a-z_]+):(?: (.*))?$/.exec(line);
    if (!m) throw new Error("unexpected QoS YAML line: " + JSON.stringify(line));
    if (m[1] === "- ") { item = {}; list.push(item); nested = null; }
    if (!item) throw new Error("QoS YAML does not start with a list item");
    const value = m[4] === undefined ? undefined : m[4] === "true" ? true : m[4] === "false" ? false : Number(m[4]);
    if (m[2].length === 2 && nested) nested[m[3]] = value;
    else if (value === undefined) { nested = {}; item[m[3]] = nested; }
    else { item[m[3]] = value; nested = null; }
  }
  return list;
}
function recordWriterQos() {
  const source = process.env.SHOAL_SOURCE;
  check(Boolean(source), "SHOAL_SOURCE is not set: cannot read deploy/qos/shoal.xml");
  if (!source) return null;
  const xml = fs.readFileSync(path.join(source, "deploy/qos/shoal.xml"), "utf8");
  const profile = /<data_writer profile_name="shoal_record_writer">([\s\S]*?)<\/data_writer>/.exec(xml)?.[1] ?? "";
  const kind = (tag) => new RegExp(`<${tag}>\\s*<kind>(\\w+)</kind>`).exec(profile)?.[1];
  const history = kind("historyQos");
  const depth = Number(/<depth>(\d+)<\/depth>/.exec(profile)?.[1] ?? 0);
  const zero = { sec: 0, nsec: 0 };
  return {
    history: { KEEP_LAST: 1, KEEP_ALL: 2 }[history], depth: history === "KEEP_ALL" ? 0 : depth,
    reliability: { RELIABLE: 1, BEST_EFFORT: 2 }[kind("reliability")],
    durability: { TRANSIENT_LOCAL: 1, VOLATILE: 2 }[kind("durability")],
    deadline: zero, lifespan: zero, liveliness: 1, liveliness_lease_duration: zero,
    avoid_ros_namespace_conventions: false,
  };
}
const wantQos = recordWriterQos();
for (const c of channels.values()) {
  if (c.messageEncoding !== "cdr") continue;
  const text = c.metadata.get("offered_qos_profiles");
  check(text !== undefined, `${c.topic}: no offered_qos_profiles metadata`);
  if (text === undefined || !wantQos) continue;
  let got = null;
  try { got = parseQosYaml(text); } catch (e) { check(false, `${c.topic}: offered_qos_profiles: ${e.message}`); }
  check(got && got.length === 1 && JSON.stringify(got[0]) === JSON.stringify(wantQos),
        `${c.topic}: offered_qos_profiles ${JSON.stringify(got)} is not shoal_record_writer ${JSON.stringify(wantQos)}`);
}

// 2. Footer, DataEnd CRC, and the summary through the indexed reader (which checks the summary CRC).
const footer = records.at(-1);
const summaryStart = Number(footer.summaryStart);
check(summaryStart > 0, "footer has no summary_start");
const dataEndAt = summaryStart - 13;  // opcode + length + crc32
check(bytes[dataEndAt] === 0x0f, "the record before summary_start is not DataEnd");
const dataEnd = records[dataEndIndex];
check(dataEnd.dataSectionCrc !== 0, "DataEnd carries no CRC");
check(crc32(bytes.subarray(0, dataEndAt)) === dataEnd.dataSectionCrc, "DataEnd CRC does not match the data section");
check(footer.summaryCrc !== 0, "Footer carries no summary CRC");

async function main() {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const indexed = await McapIndexedReader.Initialize({ readable });
  check(indexed.channelsById.size === channels.size, "summary channel count differs from the data section");
  for (const [id, c] of channels) {
    const s = indexed.channelsById.get(id);
    check(s && s.topic === c.topic && s.schemaId === c.schemaId && s.messageEncoding === c.messageEncoding,
          `summary copy of channel ${id} differs`);
  }
  check(indexed.schemasById.size === schemas.size, "summary schema count differs");
  const stats = indexed.statistics;
  check(stats !== undefined, "no Statistics record");
  check(stats.messageCount === BigInt(messages.length), `statistics say ${stats.messageCount} messages, file has ${messages.length}`);
  check(stats.channelCount === channels.size, "statistics channel count");
  const times = messages.map((m) => m.logTime);
  const minTime = times.reduce((a, b) => (b < a ? b : a));
  const maxTime = times.reduce((a, b) => (b > a ? b : a));
  check(stats.messageStartTime === minTime && stats.messageEndTime === maxTime, "statistics time range");
  for (const [id] of channels) {
    const n = messages.filter((m) => m.channelId === id).length;
    check((stats.channelMessageCounts.get(id) ?? 0n) === BigInt(n), `statistics count of channel ${id}`);
  }
  const offsetOpcodes = [...indexed.summaryOffsetsByOpcode.keys()].sort((a, b) => a - b);
  check(JSON.stringify(offsetOpcodes) === JSON.stringify([3, 4, 11]), "summary offsets for " + offsetOpcodes);
  for (const [opcode, o] of indexed.summaryOffsetsByOpcode) {
    check(bytes[Number(o.groupStart)] === opcode, `summary offset of opcode ${opcode} points at a ${bytes[Number(o.groupStart)]} record`);
  }
  for (let k = 1; k < messages.length; k++) {
    check(messages[k].logTime >= messages[k - 1].logTime, "messages are not in log time order at " + k);
  }

  // 3. Decode every message with its channel's schema.
  const decoded = new Map();  // topic -> [{logTime, value}]
  const readers = new Map();
  for (const m of messages) {
    const c = channels.get(m.channelId);
    const s = schemas.get(c.schemaId);
    let value;
    if (c.messageEncoding === "cdr") {
      check(s.encoding === "ros2msg" && s.name.startsWith("shoal_msgs/msg/"), `schema of ${c.topic}: ${s.encoding} ${s.name}`);
      if (!readers.has(s.id)) {
        const defs = parseMessageDefinition(new TextDecoder().decode(s.data), { ros2: true });
        readers.set(s.id, { reader: new MessageReader(defs), defs });
      }
      const { reader } = readers.get(s.id);
      value = reader.readMessage(m.data);
      check(!reader.lastReadHadTrailingBytes(), `${c.topic}: payload longer than its schema (seq ${m.sequence})`);
    } else {
      check(c.messageEncoding === "json" && s.encoding === "jsonschema", `${c.topic}: encoding ${c.messageEncoding}`);
      value = JSON.parse(new TextDecoder().decode(m.data));
    }
    if (!decoded.has(c.topic)) decoded.set(c.topic, []);
    decoded.get(c.topic).push({ logTime: m.logTime, value, schema: s.name });
  }
  const constants = (schemaName, type) => {
    for (const { defs } of readers.values()) {
      const d = defs.find((x) => x.name === type || x.name === "shoal_msgs/" + type);
      if (d) return Object.fromEntries(d.definitions.filter((f) => f.isConstant).map((f) => [f.name, f.value]));
    }
    return {};
  };

  // 4. RunInfo against run_info.json.
  const info = JSON.parse(fs.readFileSync(path.join(runDir, "run_info.json"), "utf8"));
  const runMsgs = decoded.get("/shoal/world/run") ?? [];
  check(runMsgs.length === 1, `${runMsgs.length} RunInfo messages`);
  const ri = runMsgs[0]?.value ?? {};
  check(ri.scenario_name === info.scenario_name, "RunInfo.scenario_name");
  check(ri.seed === BigInt(info.seed), "RunInfo.seed");
  check(ri.arena?.width === info.arena_width && ri.arena?.height === info.arena_height, "RunInfo.arena");
  check(ri.dt_s === info.dt_s && ri.safe_distance === info.safe_distance && ri.robot_radius === info.robot_radius,
        "RunInfo dt_s / safe_distance / robot_radius");
  check(JSON.stringify(Array.from(ri.robot_ids ?? [])) === JSON.stringify(info.robot_ids), "RunInfo.robot_ids");
  check(ri.obstacles?.length === info.obstacles.length &&
        info.obstacles.every((o, k) => ri.obstacles[k].x === o.x && ri.obstacles[k].radius === o.radius &&
                                      ri.obstacles[k].vx === o.vx && ri.obstacles[k].bounce === o.bounce),
        "RunInfo.obstacles");
  check(ri.threats?.length === info.threats.length &&
        info.threats.every((t, k) => ri.threats[k].x === t.x && ri.threats[k].appear_at_s === t.appear_at_s),
        "RunInfo.threats");
  check(ri.method === info.method, "RunInfo.method");

  // 5. WorldState and the scene against trajectories.csv, row by row.
  const states = decoded.get("/shoal/world/state") ?? [];
  // the observer's trajectories.csv prints t with 10 significant digits (0.30000000000000004 as 0.3);
  // both sides are compared at that precision
  const csvTime = (t) => Number(t.toPrecision(10));
  const byTime = new Map(states.map((s) => [csvTime(s.value.time_s), s]));
  const scenes = new Map((decoded.get("/shoal/scene") ?? []).map((s) => [s.logTime, s.value]));
  const rc = constants("RobotState", "RobotState");
  const modeValue = { align: rc.MODE_ALIGN, escape: rc.MODE_ESCAPE, follow: rc.MODE_FOLLOW };
  check(rc.MODE_ALIGN === 0 && rc.MODE_ESCAPE === 1 && rc.MODE_FOLLOW === 2, "RobotState MODE_* constants");
  const lines = fs.readFileSync(path.join(runDir, "trajectories.csv"), "utf8").trim().split("\n");
  const header = lines[0].split(",");
  const col = Object.fromEntries(header.map((h, k) => [h, k]));
  const csvTimes = new Set();
  let rows = 0;
  for (const line of lines.slice(1)) {
    const f = line.split(",");
    const t = Number(f[col.t]);
    csvTimes.add(t);
    const id = Number(f[col.id]);
    const s = byTime.get(csvTime(t));
    check(s !== undefined, `no WorldState at t=${t}`);
    if (!s) continue;
    check(s.logTime === BigInt(Math.round(t * 1e9)), `WorldState at t=${t} logged at ${s.logTime}`);
    const r = s.value.robots.find((x) => x.id === id);
    check(r !== undefined, `robot ${id} missing at t=${t}`);
    if (!r) continue;
    rows++;
    check(r.x === Number(f[col.x]) && r.y === Number(f[col.y]), `robot ${id} at t=${t}: (${r.x},${r.y}) vs csv (${f[col.x]},${f[col.y]})`);
    check(r.heading === Number(f[col.heading]) && r.speed === Number(f[col.speed]), `robot ${id} heading/speed at t=${t}`);
    check(r.mode === modeValue[f[col.mode]], `robot ${id} mode at t=${t}: ${r.mode} vs ${f[col.mode]}`);
    check(r.hierarchy === Number(f[col.hierarchy]), `robot ${id} hierarchy at t=${t}`);
    check(r.alpha_attraction === Number(f[col.alpha_A]), `robot ${id} alpha_A at t=${t}`);
    const scene = scenes.get(s.logTime);
    const e = scene?.entities.find((x) => x.id === "robot_" + id);
    const p = e?.spheres?.[0]?.pose?.position;
    check(p && p.x === r.x && p.y === r.y && e.frame_id === "arena", `scene robot_${id} at t=${t}`);
  }
  check(rows > 0 && rows === lines.length - 1, `matched ${rows} of ${lines.length - 1} trajectory rows`);
  check(states.length === csvTimes.size, `${states.length} WorldState messages for ${csvTimes.size} CSV times`);
  check(states.every((s) => s.schema === "shoal_msgs/msg/WorldState"), "WorldState schema name");
  const lastScene = scenes.get(states.at(-1)?.logTime);
  check(lastScene?.entities.filter((x) => x.id.startsWith("obstacle_")).length === info.obstacles.length,
        "scene obstacles");
  const tEnd = states.at(-1)?.value.time_s ?? 0;
  const appeared = info.threats.filter((t) => t.appear_at_s <= tEnd + 1e-9).length;
  check(lastScene?.entities.filter((x) => x.id.startsWith("threat_")).length === appeared, "scene threats that appeared");

  // 6. Debug frames and grids against landscapes.jsonl.
  const landscapesFile = path.join(runDir, "landscapes.jsonl");
  if (fs.existsSync(landscapesFile)) {
    const frames = fs.readFileSync(landscapesFile, "utf8").trim().split("\n").map((l) => JSON.parse(l));
    let matched = 0;
    for (const fr of frames) {
      const debug = (decoded.get(`/shoal/agent_${fr.id}/debug`) ?? []).find((d) => d.value.step === BigInt(fr.step));
      check(debug !== undefined, `no DebugFrame for robot ${fr.id} step ${fr.step}`);
      if (!debug) continue;
      const v = debug.value;
      check(v.robot_id === fr.id && v.width === fr.width && v.height === fr.height && v.cell_size === fr.cell_size &&
            v.origin_x === fr.origin_x, `DebugFrame header of robot ${fr.id} step ${fr.step}`);
      check(v.activity.length === fr.activity.length && fr.activity.every((a, k) => v.activity[k] === a),
            `DebugFrame activity of robot ${fr.id} step ${fr.step}`);
      const grid = (decoded.get(`/shoal/agent_${fr.id}/landscape`) ?? []).find((g) => g.logTime === debug.logTime);
      const raw = grid ? Buffer.from(grid.value.data, "base64") : Buffer.alloc(0);
      const cells = new Float64Array(raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.length));
      check(grid && grid.value.column_count === fr.width && cells.length === fr.activity.length &&
            fr.activity.every((a, k) => cells[k] === a), `Grid of robot ${fr.id} step ${fr.step}`);
      matched++;
    }
    check(matched === frames.length, `matched ${matched} of ${frames.length} landscapes`);
  }

  console.log(`run.mcap: ${records.length} records, ${channels.size} channels, ${messages.length} messages ` +
              `(${[...decoded.keys()].join(", ")}); ${checks} checks, ${failures} failed`);
  process.exit(failures === 0 ? 0 : 1);
}
main().catch((e) => {
  console.error("FAIL: " + (e.stack ?? e));
  process.exit(1);
});
