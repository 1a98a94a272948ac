#include "car/mcap/mcap_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "car/mcap/mcap_format.hpp"

namespace fsae::mcap {
namespace {

namespace fs = std::filesystem;

void put_string_map(std::vector<std::uint8_t>& out,
                    const std::map<std::string, std::string>& values) {
  std::vector<std::uint8_t> body;
  for (const auto& [k, v] : values) {
    put_string(body, k);
    put_string(body, v);
  }
  put_u32(out, static_cast<std::uint32_t>(body.size()));
  put_bytes(out, body);
}

// "<out>.<pid>.tmp": beside `out`, so the rename stays on one file system.
fs::path temp_path_for(const fs::path& out) {
  std::string name = out.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += ".tmp";
  return out.parent_path() / name;
}

}  // namespace

Writer::Writer(const fs::path& out, WriterOptions options)
    : out_(out), temp_(temp_path_for(out)), options_(std::move(options)) {
  if (options_.chunk_bytes == 0) throw std::invalid_argument("mcap: chunk size must be > 0");
  file_ = std::fopen(temp_.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error(temp_.string() + ": cannot create (" + std::strerror(errno) + ")");
  }
  std::vector<std::uint8_t> head(std::begin(kMagic), std::end(kMagic));
  std::vector<std::uint8_t> content;
  put_string(content, options_.profile);
  put_string(content, options_.library);
  record(head, static_cast<std::uint8_t>(Op::header), content);
  emit(head);
}

Writer::~Writer() {
  if (file_ != nullptr) std::fclose(file_);
  if (!finished_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void Writer::fail(const char* doing) {
  throw std::runtime_error(temp_.string() + ": " + doing + " failed (" + std::strerror(errno) +
                           ")");
}

void Writer::emit(std::span<const std::uint8_t> bytes, const std::uint32_t* known_crc) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) fail("write");
  data_crc_ = known_crc != nullptr ? crc32_combine(data_crc_, *known_crc, bytes.size())
                                   : crc32(data_crc_, bytes);
  offset_ += bytes.size();
}

void Writer::record(std::vector<std::uint8_t>& out, std::uint8_t op,
                    std::span<const std::uint8_t> content) {
  put_u8(out, op);
  put_u64(out, content.size());
  put_bytes(out, content);
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 std::span<const std::uint8_t> data) {
  if (totals_.messages > 0) throw std::logic_error("mcap: schemas go before the first message");
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::vector<std::uint8_t> content;
  put_u16(content, id);
  put_string(content, name);
  put_string(content, encoding);
  put_u32(content, static_cast<std::uint32_t>(data.size()));
  put_bytes(content, data);
  std::vector<std::uint8_t> rec;
  record(rec, static_cast<std::uint8_t>(Op::schema), content);
  emit(rec);
  schema_records_.push_back(std::move(rec));  // repeated in the summary
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  if (totals_.messages > 0) throw std::logic_error("mcap: channels go before the first message");
  if (schema_id > schema_records_.size()) throw std::logic_error("mcap: unknown schema id");
  const auto id = static_cast<std::uint16_t>(channel_records_.size() + 1);
  std::vector<std::uint8_t> content;
  put_u16(content, id);
  put_u16(content, schema_id);
  put_string(content, topic);
  put_string(content, message_encoding);
  put_string_map(content, metadata);
  std::vector<std::uint8_t> rec;
  record(rec, static_cast<std::uint8_t>(Op::channel), content);
  emit(rec);
  channel_records_.push_back(std::move(rec));
  sequence_.push_back(0);
  totals_.channel_messages[id] = 0;
  return id;
}

void Writer::add_metadata(const std::string& name,
                          const std::map<std::string, std::string>& values) {
  if (totals_.messages > 0) throw std::logic_error("mcap: metadata goes before the first message");
  std::vector<std::uint8_t> content;
  put_string(content, name);
  put_string_map(content, values);
  std::vector<std::uint8_t> rec;
  record(rec, static_cast<std::uint8_t>(Op::metadata), content);
  metadata_at_.emplace_back(name, offset_);
  metadata_lengths_.push_back(rec.size());
  emit(rec);
}

void Writer::write(std::uint16_t channel_id, std::uint64_t log_time_ns,
                   std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  if (channel_id == 0 || channel_id > channel_records_.size()) {
    throw std::logic_error("mcap: message on an unknown channel");
  }
  if (chunk_messages_ == 0) {
    chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  put_u8(chunk_, static_cast<std::uint8_t>(Op::message));
  put_u64(chunk_, 2 + 4 + 8 + 8 + data.size());
  put_u16(chunk_, channel_id);
  put_u32(chunk_, sequence_[channel_id - 1U]++);
  put_u64(chunk_, log_time_ns);
  put_u64(chunk_, publish_time_ns);
  put_bytes(chunk_, data);
  ++chunk_messages_;
  if (totals_.messages == 0) totals_.start_ns = totals_.end_ns = log_time_ns;
  totals_.start_ns = std::min(totals_.start_ns, log_time_ns);
  totals_.end_ns = std::max(totals_.end_ns, log_time_ns);
  ++totals_.messages;
  ++totals_.channel_messages[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) close_chunk();
}

void Writer::close_chunk() {
  if (chunk_messages_ == 0) return;
  ChunkIndex ci;
  ci.info.start_offset = offset_;
  ci.info.start_ns = chunk_start_ns_;
  ci.info.end_ns = chunk_end_ns_;
  ci.info.records_bytes = chunk_.size();
  ci.info.messages = chunk_messages_;
  scratch_.clear();
  put_u8(scratch_, static_cast<std::uint8_t>(Op::chunk));
  put_u64(scratch_, 8 + 8 + 8 + 4 + 4 + 8 + chunk_.size());
  put_u64(scratch_, chunk_start_ns_);
  put_u64(scratch_, chunk_end_ns_);
  const std::uint32_t records_crc = crc32(0, chunk_);
  put_u64(scratch_, chunk_.size());  // uncompressed_size
  put_u32(scratch_, records_crc);    // uncompressed_crc
  put_string(scratch_, "");          // no compression
  put_u64(scratch_, chunk_.size());  // records length
  emit(scratch_);
  emit(chunk_, &records_crc);
  ci.info.length = scratch_.size() + chunk_.size();
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    ci.index_offsets[channel] = offset_;
    scratch_.clear();
    put_u8(scratch_, static_cast<std::uint8_t>(Op::message_index));
    put_u64(scratch_, 2 + 4 + entries.size() * 16);
    put_u16(scratch_, channel);
    put_u32(scratch_, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, at] : entries) {
      put_u64(scratch_, t);
      put_u64(scratch_, at);
    }
    emit(scratch_);
  }
  ci.info.message_index_length = offset_ - index_start;
  if (std::fflush(file_) != 0) fail("flush");  // the chunk is on disk if we die now
  chunks_.push_back(ci);
  ++totals_.chunks;
  chunk_.clear();
  chunk_index_.clear();
  chunk_messages_ = 0;
  if (on_chunk) on_chunk(ci.info);
}

WriterTotals Writer::finish() {
  close_chunk();
  std::vector<std::uint8_t> content, out;
  put_u32(content, data_crc_);
  record(out, static_cast<std::uint8_t>(Op::data_end), content);
  emit(out);

  // The summary is built in memory so its CRC covers exactly what is written.
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> s;
  std::vector<std::pair<Op, std::pair<std::uint64_t, std::uint64_t>>> groups;
  const auto group = [&](Op op, std::size_t from) {
    if (s.size() > from) groups.push_back({op, {summary_start + from, s.size() - from}});
  };
  std::size_t from = s.size();
  for (const auto& r : schema_records_) put_bytes(s, r);
  group(Op::schema, from);
  from = s.size();
  for (const auto& r : channel_records_) put_bytes(s, r);
  group(Op::channel, from);

  from = s.size();
  content.clear();
  put_u64(content, totals_.messages);
  put_u16(content, static_cast<std::uint16_t>(schema_records_.size()));
  put_u32(content, static_cast<std::uint32_t>(channel_records_.size()));
  put_u32(content, 0);  // attachments
  put_u32(content, static_cast<std::uint32_t>(metadata_at_.size()));
  put_u32(content, static_cast<std::uint32_t>(chunks_.size()));
  put_u64(content, totals_.start_ns);
  put_u64(content, totals_.end_ns);
  put_u32(content, static_cast<std::uint32_t>(totals_.channel_messages.size() * 10));
  for (const auto& [channel, n] : totals_.channel_messages) {
    put_u16(content, channel);
    put_u64(content, n);
  }
  record(s, static_cast<std::uint8_t>(Op::statistics), content);
  group(Op::statistics, from);

  from = s.size();
  for (std::size_t k = 0; k < metadata_at_.size(); ++k) {
    content.clear();
    put_u64(content, metadata_at_[k].second);
    put_u64(content, metadata_lengths_[k]);
    put_string(content, metadata_at_[k].first);
    record(s, static_cast<std::uint8_t>(Op::metadata_index), content);
  }
  group(Op::metadata_index, from);

  from = s.size();
  for (const ChunkIndex& c : chunks_) {
    content.clear();
    put_u64(content, c.info.start_ns);
    put_u64(content, c.info.end_ns);
    put_u64(content, c.info.start_offset);
    put_u64(content, c.info.length);
    put_u32(content, static_cast<std::uint32_t>(c.index_offsets.size() * 10));
    for (const auto& [channel, at] : c.index_offsets) {
      put_u16(content, channel);
      put_u64(content, at);
    }
    put_u64(content, c.info.message_index_length);
    put_string(content, "");
    put_u64(content, c.info.records_bytes);  // compressed_size: stored as is
    put_u64(content, c.info.records_bytes);
    record(s, static_cast<std::uint8_t>(Op::chunk_index), content);
  }
  group(Op::chunk_index, from);

  const std::uint64_t summary_offset_start = summary_start + s.size();
  for (const auto& [op, where] : groups) {
    content.clear();
    put_u8(content, static_cast<std::uint8_t>(op));
    put_u64(content, where.first);
    put_u64(content, where.second);
    record(s, static_cast<std::uint8_t>(Op::summary_offset), content);
  }
  put_u8(s, static_cast<std::uint8_t>(Op::footer));
  put_u64(s, kFooterContentBytes);
  put_u64(s, summary_start);
  put_u64(s, summary_offset_start);
  put_u32(s, crc32(0, s));  // from the summary's start through summary_offset_start
  put_bytes(s, kMagic);
  emit(s);

  if (std::fflush(file_) != 0) fail("flush");
  if (::fsync(::fileno(file_)) != 0) fail("fsync");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    fail("close");
  }
  file_ = nullptr;
  std::error_code ec;
  fs::rename(temp_, out_, ec);
  if (ec) {
    throw std::runtime_error(out_.string() + ": cannot rename " + temp_.string() + " over it (" +
                             ec.message() + ")");
  }
  finished_ = true;
  totals_.bytes = offset_;
  return totals_;
}

}  // namespace fsae::mcap
