// Reads a seahold run.mcap with @mcap/core (an independent MCAP reader) and compares it with
// the run's timeseries.csv: every record parses with its CRCs checked, the indexed reader (summary,
// chunk and message indexes) finds every message, and /timeseries and /vehicle/pose agree with
// the CSV row by row. Usage: node read_mcap.js RUN_DIR [--images]. Exit 0 when all agree.
"use strict";
const fs = require("fs");
const path = require("path");
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");

function fail(msg) {
  console.error("read_mcap: " + msg);
  process.exit(1);
}

function close(a, b, what) {
  if (!(Math.abs(a - b) <= 1e-8 * Math.abs(b) + 1e-12)) fail(`${what}: mcap ${a} != csv ${b}`);
}

async function main() {
  const dir = process.argv[2];
  const wantImages = process.argv.includes("--images");
  const bytes = fs.readFileSync(path.join(dir, "run.mcap"));

  // 1. Every record, CRCs validated (chunks, data end, summary).
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(bytes);
  const kinds = {};
  const streamed = [];
  const schemas = new Map(), channels = new Map();
  for (let r; (r = stream.nextRecord()); ) {
    kinds[r.type] = (kinds[r.type] || 0) + 1;
    if (r.type === "Schema") schemas.set(r.id, r);
    if (r.type === "Channel") channels.set(r.id, r);
    if (r.type === "Message") streamed.push(r);
  }
  if (!stream.done()) fail("the stream reader did not reach the end magic");
  for (const k of ["Header", "Schema", "Channel", "Message", "MessageIndex", "ChunkIndex", "Statistics", "DataEnd", "SummaryOffset", "Footer"])
    if (!kinds[k]) fail(`no ${k} record (records: ${JSON.stringify(kinds)})`);

  // 2. The indexed reader: summary, statistics and chunk indexes.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const indexed = await McapIndexedReader.Initialize({ readable });
  if (indexed.chunkIndexes.length === 0) fail("no chunk index in the summary");
  if (Number(indexed.statistics.messageCount) !== streamed.length)
    fail(`statistics count ${indexed.statistics.messageCount} != ${streamed.length} messages`);
  const byTopic = {};
  for await (const m of indexed.readMessages({ validateCrcs: true })) {
    const ch = indexed.channelsById.get(m.channelId);
    const schema = indexed.schemasById.get(ch.schemaId);
    if (ch.messageEncoding !== "json" || schema.encoding !== "jsonschema") fail(`${ch.topic}: not json/jsonschema`);
    JSON.parse(new TextDecoder().decode(schema.data));
    (byTopic[ch.topic] = byTopic[ch.topic] || []).push({ t: m.logTime, msg: JSON.parse(new TextDecoder().decode(m.data)), schema: schema.name });
  }
  const indexedCount = Object.values(byTopic).reduce((n, v) => n + v.length, 0);
  if (indexedCount !== streamed.length) fail(`indexed reader read ${indexedCount} messages, stream ${streamed.length}`);

  // 3. Compare with timeseries.csv.
  const lines = fs.readFileSync(path.join(dir, "timeseries.csv"), "utf8").trim().split("\n");
  const header = lines[0].split(",");
  const rows = lines.slice(1).map((l) => l.split(",").map(Number));
  const ts = byTopic["/timeseries"] || [];
  if (ts.length !== rows.length) fail(`/timeseries has ${ts.length} messages, timeseries.csv ${rows.length} rows`);
  const poses = byTopic["/vehicle/pose"] || [];
  if (poses.length !== rows.length) fail(`/vehicle/pose has ${poses.length} messages, timeseries.csv ${rows.length} rows`);
  const col = (name) => { const i = header.indexOf(name); if (i < 0) fail(`no column ${name}`); return i; };
  for (let k = 0; k < rows.length; ++k) {
    const m = ts[k].msg;
    if (Object.keys(m).length !== header.length) fail(`/timeseries message ${k} has ${Object.keys(m).length} fields, csv ${header.length}`);
    header.forEach((name, i) => close(m[name], rows[k][i], `row ${k} ${name}`));
    close(Number(ts[k].t) / 1e9, rows[k][col("t_s")], `row ${k} log time`);
    const p = poses[k].msg.pose;
    if (poses[k].schema !== "foxglove.PoseInFrame") fail("/vehicle/pose is not foxglove.PoseInFrame");
    close(p.position.x, rows[k][col("x_m")], `row ${k} pose x`);
    close(p.position.y, rows[k][col("y_m")], `row ${k} pose y`);
    close(p.position.z, rows[k][col("z_m")], `row ${k} pose z`);
    // ZYX Euler angles of the quaternion (core/rotation.hpp's convention).
    const { x, y, z, w } = p.orientation;
    const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
    const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    const tol = (a, b, what) => { if (Math.abs(a - b) > 1e-7) fail(`${what}: ${a} != ${b}`); };
    tol(roll, rows[k][col("roll_rad")], `row ${k} roll`);
    tol(pitch, rows[k][col("pitch_rad")], `row ${k} pitch`);
    tol(yaw, rows[k][col("yaw_rad")], `row ${k} yaw`);
  }
  const est = byTopic["/estimate/pose"] || [];
  const fresh = rows.filter((r) => r[col("fresh_measurement")] === 1).length;
  if (est.length === 0 || est.length > rows.length) fail(`/estimate/pose has ${est.length} messages for ${rows.length} rows (${fresh} fresh)`);
  const feats = byTopic["/camera/features"] || [];
  if (feats.length === 0 || feats[0].schema !== "foxglove.ImageAnnotations") fail("no foxglove.ImageAnnotations on /camera/features");
  if (wantImages) {
    const imgs = byTopic["/camera/image"] || [];
    if (imgs.length !== rows.length) fail(`/camera/image has ${imgs.length} messages, csv ${rows.length} rows`);
    for (const im of imgs) {
      const data = Buffer.from(im.msg.data, "base64");
      if (im.schema !== "foxglove.CompressedImage" || im.msg.format !== "jpeg" || data[0] !== 0xff || data[1] !== 0xd8)
        fail("/camera/image is not a foxglove.CompressedImage holding a JPEG");
    }
  }
  console.log(`read_mcap: ${streamed.length} messages in ${indexed.chunkIndexes.length} chunks; ` +
              `${rows.length} rows of timeseries.csv match /timeseries and /vehicle/pose; ` +
              Object.entries(byTopic).map(([k, v]) => `${k} ${v.length}`).join(", "));
}

main().catch((e) => fail(e.stack || String(e)));
