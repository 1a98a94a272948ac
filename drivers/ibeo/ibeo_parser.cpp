#include "drivers/ibeo/ibeo_parser.hpp"

#include <cassert>
#include <cstring>

#include "drivers/ibeo/ibeo_payload.hpp"
#include "drivers/ibeo/ibeo_wire.hpp"

namespace fsae::drivers::ibeo {
namespace {

constexpr std::uint8_t kMagicBytes[4] = {0xAF, 0xFE, 0xC0, 0xC2};

// Index of the first full magic word in [p, p+n), or of a trailing partial match (the bytes that
// may yet become one), or n.
std::size_t find_magic(const std::uint8_t* p, std::size_t n) {
  std::size_t i = 0;
  while (i < n) {
    const void* hit = std::memchr(p + i, kMagicBytes[0], n - i);
    if (hit == nullptr) return n;
    i = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - p);
    const std::size_t have = n - i < 4 ? n - i : 4;
    if (std::memcmp(p + i, kMagicBytes, have) == 0) return i;
    ++i;
  }
  return n;
}

bool contains_magic(const std::uint8_t* p, std::size_t n) {
  const std::size_t i = find_magic(p, n);
  return n - i >= 4;
}

}  // namespace

IbeoParser::IbeoParser(std::size_t max_payload_bytes)
    : max_payload_(max_payload_bytes),
      buf_(std::make_unique<std::uint8_t[]>(kHeaderBytes + max_payload_bytes)),
      cap_(kHeaderBytes + max_payload_bytes),
      scan_(std::make_unique<IbeoScan>()),
      objects_(std::make_unique<IbeoObjectList>()) {}

void IbeoParser::reset() noexcept {
  counters_.discarded_bytes += len_ - pos_;
  buf_offset_ += len_;
  len_ = 0;
  pos_ = 0;
  hunting_ = false;
}

void IbeoParser::hunt() {
  const std::size_t start = find_magic(buf_.get() + pos_, len_ - pos_);
  if (start == 0) return;
  if (!hunting_) {
    hunting_ = true;
    ++counters_.resyncs;
  }
  counters_.discarded_bytes += start;
  pos_ += start;
}

IbeoParser::Event IbeoParser::reject(const char* reason, std::uint64_t* counter) {
  ++*counter;
  error_ = {reason, buf_offset_ + pos_};
  // Search again from the byte after this frame's magic word; that byte starts a new resync.
  ++pos_;
  ++counters_.discarded_bytes;
  ++counters_.resyncs;
  hunting_ = true;
  return Event::error;
}

IbeoParser::Event IbeoParser::step(std::span<const std::uint8_t>& bytes) {
  for (;;) {
    hunt();
    const std::size_t avail = len_ - pos_;
    if (avail >= kHeaderBytes) {
      const std::uint8_t* h = buf_.get() + pos_;
      const std::uint32_t size = be32(h + 8);
      if (size > max_payload_) return reject("oversized frame", &counters_.oversized);
      if (avail >= kHeaderBytes + size) {
        IbeoHeader header;
        header.stream_offset = buf_offset_ + pos_;
        header.previous_size_bytes = be32(h + 4);
        header.payload_size_bytes = size;
        header.device_id = h[13];
        header.data_type = be16(h + 14);
        header.sent_time_unix_ns = ntp64_to_unix_ns(be64(h + 16));
        const std::span<const std::uint8_t> payload(h + kHeaderBytes, size);
        if (contains_magic(payload.data(), payload.size())) {
          return reject("truncated frame: magic word inside the payload", &counters_.malformed);
        }
        const Event event = decode_frame(header, payload);
        if (event == Event::error) return event;
        hunting_ = false;
        frame_begin_ = pos_;
        frame_size_ = kHeaderBytes + size;
        pos_ += kHeaderBytes + size;
        if (event != Event::none) {
          ++counters_.frames;
          return event;
        }
        continue;  // unknown type: skipped
      }
    }
    if (bytes.empty()) return Event::none;
    // Move the partial frame (at most 24 + max_payload_ bytes) to the front, then top up.
    if (pos_ > 0) {
      std::memmove(buf_.get(), buf_.get() + pos_, len_ - pos_);
      len_ -= pos_;
      buf_offset_ += pos_;
      pos_ = 0;
    }
    assert(len_ < cap_ && "a frame that fits the buffer was not consumed");
    const std::size_t take = bytes.size() < cap_ - len_ ? bytes.size() : cap_ - len_;
    std::memcpy(buf_.get() + len_, bytes.data(), take);
    len_ += take;
    bytes = bytes.subspan(take);
  }
}

IbeoParser::Event IbeoParser::decode_frame(const IbeoHeader& header,
                                           std::span<const std::uint8_t> payload) {
  const char* reason = nullptr;
  Event event = Event::none;
  switch (header.data_type) {
    case data_type::kScan:
      reason = decode_scan(header, payload, *scan_);
      event = Event::scan;
      break;
    case data_type::kObjects:
      reason = decode_objects(header, payload, *objects_);
      event = Event::objects;
      break;
    case data_type::kErrorWarning:
      reason = decode_error_warning(header, payload, error_warning_);
      event = Event::error_warning;
      break;
    case data_type::kCommandReply:
      reason = decode_command_reply(header, payload, reply_);
      event = Event::reply;
      break;
    default:
      ++counters_.unknown;
      return Event::none;
  }
  if (reason != nullptr) return reject(reason, &counters_.malformed);
  return event;
}

}  // namespace fsae::drivers::ibeo
