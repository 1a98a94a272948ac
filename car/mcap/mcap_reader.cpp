#include "car/mcap/mcap_reader.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "car/mcap/mcap_format.hpp"

namespace fsae::mcap {
namespace {

namespace fs = std::filesystem;
using Entries = std::vector<std::pair<std::uint64_t, std::uint64_t>>;  // log_time, offset

struct SeenChunk {
  std::uint64_t start_ns = 0, end_ns = 0, offset = 0, length = 0, index_length = 0;
  std::uint64_t records_bytes = 0;
  std::map<std::uint16_t, std::uint64_t> index_offsets;
};

std::map<std::string, std::string> string_map(Cursor& c) {
  const std::uint32_t n = c.u32();
  Cursor body(c.take(n), "map");
  std::map<std::string, std::string> m;
  while (body.left() > 0) {
    const std::string k(body.string());
    m[k] = std::string(body.string());
  }
  return m;
}

// Map<uint16, uint64>: channel id to a count or an offset.
std::map<std::uint16_t, std::uint64_t> id_map(Cursor& c, std::string_view what) {
  Cursor m(c.take(c.u32()), what);
  std::map<std::uint16_t, std::uint64_t> out;
  while (m.left() > 0) {
    const std::uint16_t id = m.u16();  // two statements: argument order is unspecified
    out[id] = m.u64();
  }
  return out;
}

class Parser {
 public:
  Parser(std::span<const std::uint8_t> bytes, std::string_view name, const MessageSink& sink)
      : name_(name), sink_(sink), bytes_(bytes) {
    r_.bytes = bytes_.size();
  }

  ReadResult run() {
    if (bytes_.size() < 8 || std::memcmp(bytes_.data(), kMagic, 8) != 0) {
      if (bytes_.size() < 8 && std::memcmp(bytes_.data(), kMagic, bytes_.size()) == 0) {
        r_.cut_short = "ends inside the leading magic";
        return r_;
      }
      fail(0, "no MCAP magic at the start");
    }
    std::size_t at = 8;
    bool in_summary = false, footer = false;
    std::uint64_t summary_start = 0;
    while (at < bytes_.size() && !footer) {
      if (bytes_.size() - at < kRecordPrefixBytes) {
        return cut(at, op_name(static_cast<Op>(bytes_[at])) + "'s length");
      }
      Cursor head(all().subspan(at, kRecordPrefixBytes), "record");
      const auto op = static_cast<Op>(head.u8());
      const std::uint64_t len = head.u64();
      if (len > bytes_.size() - at - kRecordPrefixBytes) return cut(at, op_name(op));
      const std::span<const std::uint8_t> content =
          all().subspan(at + kRecordPrefixBytes, static_cast<std::size_t>(len));
      if (op != Op::message_index) check_indexed(at);
      if (in_summary && summary_start == 0 && op != Op::footer) summary_start = at;
      switch (op) {
        case Op::header:
          if (at != 8) fail(at, "a second Header");
          break;
        case Op::schema:
          schema(content, at, in_summary);
          break;
        case Op::channel:
          channel(content, at, in_summary);
          break;
        case Op::chunk:
          if (in_summary) fail(at, "a Chunk in the summary section");
          chunk(content, at, at + kRecordPrefixBytes + len);
          break;
        case Op::message_index:
          message_index(content, at, kRecordPrefixBytes + len);
          break;
        case Op::metadata: {
          Cursor c(content, "Metadata");
          const std::string name(c.string());
          r_.metadata[name] = string_map(c);
          break;
        }
        case Op::data_end: {
          Cursor c(content, "Data End");
          const std::uint32_t want = c.u32();
          const std::uint32_t got = crc32(0, all().first(at));
          if (want != 0 && want != got) fail(at, "data section CRC32 differs");
          in_summary = true;
          break;
        }
        case Op::statistics:
          statistics(content);
          break;
        case Op::chunk_index:
          chunk_index(content, at);
          break;
        case Op::summary_offset:
        case Op::metadata_index:
        case Op::attachment_index:
          if (op == Op::summary_offset) ++r_.summary_offsets;
          break;
        case Op::footer:
          footer = true;
          this->footer(content, at, summary_start);
          break;
        case Op::message:
          fail(at, "a Message outside any chunk (not indexed)");
        case Op::attachment:
          break;
        default:
          fail(at, "unknown opcode " + std::to_string(static_cast<int>(op)));
      }
      at += kRecordPrefixBytes + static_cast<std::size_t>(len);
    }
    if (!footer) return cut(at, "the data section (no footer)");
    if (bytes_.size() - at < 8) return cut(at, "the trailing magic");
    if (std::memcmp(bytes_.data() + at, kMagic, 8) != 0 || bytes_.size() != at + 8) {
      fail(at, "no MCAP magic after the footer (or bytes after it)");
    }
    finish_checks();
    r_.complete = true;
    return r_;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw std::runtime_error(name_ + ": at byte " + std::to_string(at) + ": " + what);
  }
  ReadResult cut(std::size_t at, const std::string& inside) {
    r_.cut_short = "ends at byte " + std::to_string(bytes_.size()) + " inside " + inside +
                   " starting at byte " + std::to_string(at);
    return r_;
  }
  static std::string op_name(Op op) {
    switch (op) {
      case Op::chunk:
        return "a Chunk";
      case Op::message_index:
        return "a Message Index";
      case Op::footer:
        return "the Footer";
      default:
        return "a record of opcode " + std::to_string(static_cast<int>(op));
    }
  }

  void schema(std::span<const std::uint8_t> content, std::size_t at, bool summary) {
    Cursor c(content, "Schema");
    const std::uint16_t id = c.u16();
    ReadSchema s;
    s.name = c.string();
    s.encoding = c.string();
    const auto data = c.take(c.u32());
    s.data.assign(data.begin(), data.end());
    if (id == 0) fail(at, "a Schema with id 0");
    const auto it = r_.schemas.find(id);
    if (it != r_.schemas.end()) {
      if (it->second.name != s.name || it->second.data != s.data) {
        fail(at, "Schema " + std::to_string(id) + " differs from its earlier copy");
      }
    } else if (summary) {
      fail(at, "the summary has Schema " + std::to_string(id) + " the data section lacks");
    }
    r_.schemas[id] = std::move(s);
  }

  void channel(std::span<const std::uint8_t> content, std::size_t at, bool summary) {
    Cursor c(content, "Channel");
    const std::uint16_t id = c.u16();
    ReadChannel ch;
    ch.schema_id = c.u16();
    ch.topic = c.string();
    ch.message_encoding = c.string();
    ch.metadata = string_map(c);
    if (ch.schema_id != 0 && r_.schemas.count(ch.schema_id) == 0) {
      fail(at, "Channel " + ch.topic + " names schema " + std::to_string(ch.schema_id) +
                   " before any Schema record of it");
    }
    const auto it = r_.channels.find(id);
    if (it != r_.channels.end() &&
        (it->second.topic != ch.topic || it->second.metadata != ch.metadata)) {
      fail(at, "Channel " + std::to_string(id) + " differs from its earlier copy");
    }
    if (it == r_.channels.end() && summary) {
      fail(at, "the summary has Channel " + std::to_string(id) + " the data section lacks");
    }
    r_.channels[id] = std::move(ch);
  }

  void chunk(std::span<const std::uint8_t> content, std::size_t at, std::size_t end) {
    Cursor c(content, "Chunk");
    SeenChunk seen;
    seen.start_ns = c.u64();
    seen.end_ns = c.u64();
    const std::uint64_t size = c.u64();
    const std::uint32_t crc = c.u32();
    const std::string compression(c.string());
    const std::uint64_t n = c.u64();
    if (!compression.empty()) fail(at, "a chunk compressed with '" + compression + "'");
    if (n != c.left() || n != size) fail(at, "Chunk sizes disagree with its length");
    const auto records = c.take(static_cast<std::size_t>(n));
    if (crc != 0 && crc32(0, records) != crc) fail(at, "Chunk CRC32 differs");
    seen.offset = at;
    seen.length = end - at;
    seen.records_bytes = n;
    pending_.clear();
    std::vector<ReadMessage> messages;
    std::size_t k = 0;
    std::uint64_t lo = UINT64_MAX, hi = 0;
    while (k < records.size()) {
      Cursor h(records.subspan(k), "record in a chunk");
      const auto op = static_cast<Op>(h.u8());
      const std::uint64_t len = h.u64();
      Cursor body(h.take(static_cast<std::size_t>(len)), "record in a chunk");
      if (op == Op::message) {
        ReadMessage m;
        m.channel_id = body.u16();
        m.sequence = body.u32();
        m.log_time_ns = body.u64();
        m.publish_time_ns = body.u64();
        m.data = body.take(body.left());
        if (r_.channels.count(m.channel_id) == 0) {
          fail(at, "a message on channel " + std::to_string(m.channel_id) + " never defined");
        }
        pending_[m.channel_id].emplace_back(m.log_time_ns, k);
        lo = std::min(lo, m.log_time_ns);
        hi = std::max(hi, m.log_time_ns);
        messages.push_back(m);
      } else if (op != Op::schema && op != Op::channel) {
        fail(at, "a record of opcode " + std::to_string(static_cast<int>(op)) + " in a chunk");
      }
      k += kRecordPrefixBytes + static_cast<std::size_t>(len);
    }
    if (!messages.empty() && (lo != seen.start_ns || hi != seen.end_ns)) {
      fail(at, "Chunk start/end times are not its messages' earliest and latest");
    }
    // Whole and checked: only now are its messages handed out.
    for (const ReadMessage& m : messages) {
      ++r_.channel_messages[m.channel_id];
      if (sink_) sink_(m);
    }
    r_.messages += messages.size();
    ++r_.chunks;
    chunks_.push_back(seen);
    index_open_ = true;
  }

  void message_index(std::span<const std::uint8_t> content, std::size_t at, std::uint64_t len) {
    if (!index_open_) fail(at, "a Message Index not right after a chunk");
    Cursor c(content, "Message Index");
    const std::uint16_t channel = c.u16();
    Cursor list(c.take(c.u32()), "Message Index");
    Entries got;
    while (list.left() > 0) {
      const std::uint64_t t = list.u64();  // two statements: argument order is unspecified
      got.emplace_back(t, list.u64());
    }
    const auto it = pending_.find(channel);
    if (it == pending_.end() || it->second != got) {
      fail(at, "Message Index of channel " + std::to_string(channel) +
                   " does not list exactly the chunk's messages of it");
    }
    pending_.erase(it);
    chunks_.back().index_offsets[channel] = at;
    chunks_.back().index_length += len;
  }

  // After a chunk's indexes: every channel in it had one.
  void check_indexed(std::size_t at) {
    if (!index_open_) return;
    index_open_ = false;
    if (!pending_.empty()) {
      fail(at, "channel " + std::to_string(pending_.begin()->first) +
                   " has messages in the chunk before this record but no Message Index");
    }
  }

  void statistics(std::span<const std::uint8_t> content) {
    Cursor c(content, "Statistics");
    ReadStatistics& s = r_.statistics;
    s.message_count = c.u64();
    s.schema_count = c.u16();
    s.channel_count = c.u32();
    s.attachment_count = c.u32();
    s.metadata_count = c.u32();
    s.chunk_count = c.u32();
    s.start_ns = c.u64();
    s.end_ns = c.u64();
    s.channel_messages = id_map(c, "Statistics");
    r_.has_statistics = true;
  }

  void chunk_index(std::span<const std::uint8_t> content, std::size_t at) {
    Cursor c(content, "Chunk Index");
    SeenChunk x;
    x.start_ns = c.u64();
    x.end_ns = c.u64();
    x.offset = c.u64();
    x.length = c.u64();
    x.index_offsets = id_map(c, "Chunk Index");
    x.index_length = c.u64();
    (void)c.string();
    const std::uint64_t compressed = c.u64();
    x.records_bytes = c.u64();
    const std::size_t k = static_cast<std::size_t>(r_.chunk_indexes++);
    if (k >= chunks_.size()) fail(at, "a Chunk Index for a chunk the file does not have");
    const SeenChunk& s = chunks_[k];
    if (x.offset != s.offset || x.length != s.length || x.start_ns != s.start_ns ||
        x.end_ns != s.end_ns || x.index_offsets != s.index_offsets ||
        x.index_length != s.index_length || x.records_bytes != s.records_bytes ||
        compressed != s.records_bytes) {
      fail(at, "Chunk Index " + std::to_string(k) + " does not describe the chunk at byte " +
                   std::to_string(s.offset));
    }
  }

  void footer(std::span<const std::uint8_t> content, std::size_t at, std::uint64_t start) {
    Cursor c(content, "Footer");
    const std::uint64_t summary_start = c.u64();
    (void)c.u64();
    const std::uint32_t want = c.u32();
    if (summary_start != start) fail(at, "Footer's summary_start is not the summary's start");
    if (summary_start != 0 && want != 0) {
      const std::size_t through = at + kRecordPrefixBytes + 16;
      const auto covered =
          all().subspan(static_cast<std::size_t>(summary_start), through - summary_start);
      if (crc32(0, covered) != want) fail(at, "summary CRC32 differs");
    }
  }

  void finish_checks() {
    if (r_.chunk_indexes != 0 && r_.chunk_indexes != chunks_.size()) {
      fail(0, std::to_string(chunks_.size()) + " chunks but " + std::to_string(r_.chunk_indexes) +
                  " Chunk Indexes");
    }
    if (!r_.has_statistics) return;
    const ReadStatistics& s = r_.statistics;
    std::map<std::uint16_t, std::uint64_t> counted = r_.channel_messages;
    for (const auto& [id, ch] : r_.channels) counted.try_emplace(id, 0);
    if (s.message_count != r_.messages || s.chunk_count != r_.chunks ||
        s.channel_count != r_.channels.size() || s.schema_count != r_.schemas.size() ||
        s.metadata_count != r_.metadata.size() || s.channel_messages != counted) {
      fail(0, "Statistics differ from the file's records (" + std::to_string(s.message_count) +
                  " messages stated, " + std::to_string(r_.messages) + " found)");
    }
  }

  [[nodiscard]] std::span<const std::uint8_t> all() const noexcept { return bytes_; }

  std::string name_;
  const MessageSink& sink_;
  std::span<const std::uint8_t> bytes_;
  ReadResult r_;
  std::vector<SeenChunk> chunks_;
  std::map<std::uint16_t, Entries> pending_;
  bool index_open_ = false;
};

}  // namespace

ReadResult read_mcap(std::span<const std::uint8_t> bytes, std::string_view name,
                     const MessageSink& on_message) {
  return Parser(bytes, name, on_message).run();
}

ReadResult read_mcap(const fs::path& file, const MessageSink& on_message) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  return read_mcap(bytes, file.string(), on_message);
}

}  // namespace fsae::mcap
