#pragma once
// A small, strict MCAP reader: for fsae-mcap's own checks (`fsae-mcap --check`) and the tests.
// It reads a file front to back as a streaming reader does and checks what the writer claims:
// every chunk's CRC32 and size, that each Message Index lists exactly the chunk's messages of
// its channel (time and offset), the data section's CRC32, the summary's CRC32, that the
// Statistics' counts and the Chunk Indexes equal what the data section holds, the trailing
// magic. A chunk's messages are handed out only once the whole chunk is read and its CRC holds,
// so a file cut short (a writer killed mid-run) yields exactly its complete chunks.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fsae::mcap {

struct ReadSchema {
  std::string name, encoding;
  std::vector<std::uint8_t> data;
};
struct ReadChannel {
  std::uint16_t schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};
struct ReadMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0, publish_time_ns = 0;
  std::span<const std::uint8_t> data;  // valid during the callback only
};
struct ReadStatistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t start_ns = 0, end_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_messages;
};

struct ReadResult {
  bool complete = false;  // through the footer and the trailing magic, every check held
  std::string cut_short;  // for an incomplete file: where and inside what it ends
  std::uint64_t chunks = 0, messages = 0, bytes = 0;
  std::map<std::uint16_t, ReadSchema> schemas;
  std::map<std::uint16_t, ReadChannel> channels;
  std::map<std::uint16_t, std::uint64_t> channel_messages;  // counted in the chunks
  std::map<std::string, std::map<std::string, std::string>> metadata;
  bool has_statistics = false;
  ReadStatistics statistics;  // as the summary states it (checked against the counts)
  std::uint64_t chunk_indexes = 0, summary_offsets = 0;
};

using MessageSink = std::function<void(const ReadMessage&)>;

// Throws std::runtime_error naming the file, the offset and what is wrong for a file that is
// corrupt (a bad CRC, an index that does not match, a record of unknown opcode, a count that
// differs). A file that merely ends early is no error: complete = false and cut_short says
// where.
ReadResult read_mcap(const std::filesystem::path& file, const MessageSink& on_message = {});
// The same on bytes already in memory (parsing apart from the file: a fuzzer, a download);
// `name` is what the errors call them.
ReadResult read_mcap(std::span<const std::uint8_t> bytes, std::string_view name,
                     const MessageSink& on_message = {});

}  // namespace fsae::mcap
