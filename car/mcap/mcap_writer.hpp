#pragma once
// An MCAP file writer (mcap.dev/spec): schemas, channels and metadata at the head of the data
// section, messages in uncompressed chunks of about `chunk_bytes`, each chunk followed by one
// Message Index per channel it holds, then Data End (with the data section's CRC32), a summary
// section (schemas, channels, statistics, metadata indexes, chunk indexes, and the summary
// offsets that find each group) and the footer with the summary's CRC32.
//
// Atomic: everything goes to "<out>.<pid>.tmp" beside `out`, renamed over `out` by finish()
// after an fsync. Each chunk and its indexes are flushed to the temp file as they close, so a
// writer killed mid-run leaves a temp file that a streaming reader reads up to its last whole
// chunk. A writer destroyed without finish() (an exception on the way) removes its temp file:
// `out` is never half-written and a previous `out` stays as it was.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace fsae::mcap {

struct WriterOptions {
  std::size_t chunk_bytes = 1 << 20;  // a chunk closes once its records reach this size
  std::string profile;                // "" : no well-known profile (ours is not ROS)
  std::string library = "fsae-mcap";
};

struct ChunkInfo {                             // a closed chunk, as its Chunk Index says
  std::uint64_t start_offset = 0, length = 0;  // the Chunk record, opcode included
  std::uint64_t message_index_length = 0;      // the Message Index records after it
  std::uint64_t start_ns = 0, end_ns = 0;      // its messages' earliest and latest log_time
  std::uint64_t records_bytes = 0;
  std::uint64_t messages = 0;
};

struct WriterTotals {
  std::uint64_t messages = 0, chunks = 0, bytes = 0;  // bytes: the whole file once finished
  std::uint64_t start_ns = 0, end_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_messages;  // every channel, zero counts too
};

class Writer {
 public:
  // Creates the temp file and writes the magic and the Header record. Throws
  // std::runtime_error naming the temp path and errno's text when it cannot be created;
  // std::invalid_argument for a chunk size of 0.
  Writer(const std::filesystem::path& out, WriterOptions options);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Before the first message (std::logic_error after it). Ids count from 1.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           std::span<const std::uint8_t> data);
  // schema_id 0: a schema-less channel.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& values);

  // Appends one message to the open chunk (closing it once full). Sequence numbers count per
  // channel from 0. Throws std::runtime_error naming the temp file when a write fails.
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data);

  // Closes the last chunk, writes the summary and footer, fsyncs and renames over `out`.
  WriterTotals finish();

  // Called after each chunk and its message indexes are flushed to the temp file.
  std::function<void(const ChunkInfo&)> on_chunk;

  [[nodiscard]] const std::filesystem::path& temp_path() const noexcept { return temp_; }
  [[nodiscard]] const WriterTotals& totals() const noexcept { return totals_; }

 private:
  struct ChunkIndex {
    ChunkInfo info;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  // To the file; counts the offset and the data section's CRC (known_crc: the bytes' own).
  void emit(std::span<const std::uint8_t> bytes, const std::uint32_t* known_crc = nullptr);
  void record(std::vector<std::uint8_t>& out, std::uint8_t op,
              std::span<const std::uint8_t> content);
  void close_chunk();
  void fail(const char* doing);

  std::filesystem::path out_, temp_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  bool finished_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<std::vector<std::uint8_t>> schema_records_, channel_records_;
  std::vector<std::pair<std::string, std::uint64_t>> metadata_at_;  // name, offset
  std::vector<std::uint64_t> metadata_lengths_;
  std::vector<std::uint32_t> sequence_;  // per channel id - 1
  std::vector<std::uint8_t> chunk_, scratch_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0, chunk_messages_ = 0;
  std::vector<ChunkIndex> chunks_;
  WriterTotals totals_;
};

}  // namespace fsae::mcap
