// An independent reader of fsae-mcap's output: npm @mcap/core (Foxglove's own TypeScript
// library) reads OUT.mcap with its McapStreamReader (every record, CRCs validated, fed in
// small pieces as a download would be) and its McapIndexedReader (footer, summary, chunk and
// message indexes), and both must agree with EXPECTED.json (written by the C++ test from what
// fsae-mcap reported): the topics, their schemas and encodings, each topic's message count.
//   node check_mcap.mjs OUT.mcap EXPECTED.json      exit 0: all agree; 1: the differences
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { open, readFile } from "node:fs/promises";

const [file, expectedFile] = process.argv.slice(2);
if (!file || !expectedFile) {
  console.error("usage: node check_mcap.mjs OUT.mcap EXPECTED.json");
  process.exit(2);
}
const expected = JSON.parse(await readFile(expectedFile, "utf8"));
const failures = [];
let checks = 0;
const check = (ok, what) => {
  checks += 1;
  if (!ok) failures.push(what);
};

// 1. The stream reader, 64 KiB at a time.
const bytes = await readFile(file);
const stream = new McapStreamReader({ validateCrcs: true });
const streamCounts = new Map();
const streamChannels = new Map();
const streamSchemas = new Map();
const kinds = new Map();
for (let at = 0; at < bytes.length; at += 65536) {
  stream.append(bytes.subarray(at, Math.min(bytes.length, at + 65536)));
  for (let r; (r = stream.nextRecord()); ) {
    kinds.set(r.type, (kinds.get(r.type) ?? 0) + 1);
    if (r.type === "Schema") streamSchemas.set(r.id, r);
    if (r.type === "Channel") streamChannels.set(r.id, r);
    if (r.type === "Message") {
      const topic = streamChannels.get(r.channelId).topic;
      streamCounts.set(topic, (streamCounts.get(topic) ?? 0) + 1);
    }
  }
}
check(stream.done(), "stream reader: not done at the end of the file (footer and magic)");
check((kinds.get("DataEnd") ?? 0) === 1, "stream reader: one Data End record");
check((kinds.get("Statistics") ?? 0) === 1, "stream reader: one Statistics record");
check((kinds.get("ChunkIndex") ?? 0) === expected.chunks, `stream reader: ${kinds.get("ChunkIndex")} chunk indexes, expected ${expected.chunks}`);

// 2. The indexed reader, through the summary.
const handle = await open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buf = new Uint8Array(Number(size));
    await handle.read(buf, 0, Number(size), Number(offset));
    return buf;
  },
};
const indexed = await McapIndexedReader.Initialize({ readable });
check(indexed.chunkIndexes.length === expected.chunks, `indexed reader: ${indexed.chunkIndexes.length} chunks, expected ${expected.chunks}`);
check(indexed.statistics !== undefined, "indexed reader: no statistics");
check(Number(indexed.statistics?.messageCount) === expected.messages, `indexed reader: statistics say ${indexed.statistics?.messageCount} messages, expected ${expected.messages}`);
const indexedCounts = new Map();
let last = -1n;
let ordered = true;
const firstJson = new Map();
for await (const m of indexed.readMessages()) {
  const ch = indexed.channelsById.get(m.channelId);
  indexedCounts.set(ch.topic, (indexedCounts.get(ch.topic) ?? 0) + 1);
  if (m.logTime < last) ordered = false;
  last = m.logTime;
  if (ch.messageEncoding === "json" && !firstJson.has(ch.topic)) {
    firstJson.set(ch.topic, JSON.parse(new TextDecoder().decode(m.data)));
  }
}
check(ordered, "indexed reader: messages not in log_time order");
await handle.close();

// 3. Both against what fsae-mcap said it wrote.
const channelsByTopic = new Map([...indexed.channelsById.values()].map((c) => [c.topic, c]));
for (const [topic, want] of Object.entries(expected.topics)) {
  const ch = channelsByTopic.get(topic);
  check(ch !== undefined, `${topic}: no such channel`);
  if (!ch) continue;
  check(ch.messageEncoding === want.message_encoding, `${topic}: encoding ${ch.messageEncoding}, expected ${want.message_encoding}`);
  const schema = indexed.schemasById.get(ch.schemaId);
  const schemaName = schema ? schema.name : "";
  check(schemaName === want.schema, `${topic}: schema '${schemaName}', expected '${want.schema}'`);
  if (schema) {
    check(schema.encoding === "jsonschema", `${topic}: schema encoding ${schema.encoding}`);
    const js = JSON.parse(new TextDecoder().decode(schema.data));
    check(js.title === want.schema, `${topic}: JSON Schema titled ${js.title}`);
  }
  const streamSchema = streamSchemas.get(ch.schemaId);
  check(ch.schemaId === 0 || streamSchema?.name === schemaName, `${topic}: the stream's schema differs`);
  check((indexedCounts.get(topic) ?? 0) === want.count, `${topic}: indexed reader read ${indexedCounts.get(topic) ?? 0} messages, expected ${want.count}`);
  check((streamCounts.get(topic) ?? 0) === want.count, `${topic}: stream reader read ${streamCounts.get(topic) ?? 0} messages, expected ${want.count}`);
  check(Number(indexed.statistics?.channelMessageCounts.get(ch.id) ?? -1) === want.count, `${topic}: statistics count differs`);
  const first = firstJson.get(topic);
  if (want.count > 0 && want.message_encoding === "json") {
    check(first !== undefined, `${topic}: no JSON message decoded`);
    for (const field of want.fields ?? []) check(first && field in first, `${topic}: first message lacks '${field}'`);
  }
}
check(channelsByTopic.size === Object.keys(expected.topics).length, `${channelsByTopic.size} channels, expected ${Object.keys(expected.topics).length}`);

for (const f of failures) console.log(`FAIL ${f}`);
console.log(`@mcap/core: ${Object.keys(expected.topics).length} topics, ${expected.messages} messages, ${expected.chunks} chunks`);
console.log(`${checks - failures.length} passed, ${failures.length} failed`);
process.exit(failures.length === 0 ? 0 : 1);
