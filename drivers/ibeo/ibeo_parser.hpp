#pragma once
// IBEO Lux stream parser (protocols.md §1.2): finds frames by the magic word, checks the declared
// payload size against a maximum, and decodes scans, objects, errors/warnings and command replies.
//
// Pure: bytes in, messages out (drivers/README.md). Bytes may arrive split anywhere. One buffer of
// 24 + max_payload_bytes and one message of each type are allocated by the constructor; feed()
// never touches the heap.
//
// Resynchronisation: after garbage or a rejected frame (oversized, malformed, truncated) the
// parser searches byte-wise for the next magic word, starting one byte after the rejected
// frame's magic, so a valid frame hidden inside a rejected one is still found. An oversized frame
// is never buffered: its bytes are searched through and discarded. A payload that contains the
// magic word is taken as a truncated frame followed by a new one and rejected; a genuine payload
// holds AF FE C0 C2 with odds of about 2^-32 per byte (in a scan it would need a point at 498 m).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>

#include "drivers/ibeo/ibeo_messages.hpp"
#include "drivers/parse_error.hpp"
#include "drivers/parser_counters.hpp"

namespace fsae::drivers::ibeo {

// ParseError: a rejected frame, offset at its magic word.
using drivers::ParseError;

// A scan of kScanPointCapacity points is 44 + 10 x 8192 = 81,964 bytes; 256 KiB also takes the
// largest plausible object list (128 objects x (58 + 4 x 34) bytes = 24,832 bytes) many times over.
inline constexpr std::size_t kDefaultMaxPayloadBytes = 262144;

class IbeoParser {
 public:
  explicit IbeoParser(std::size_t max_payload_bytes = kDefaultMaxPayloadBytes);

  // Sink overloads: (const IbeoScan&), (const IbeoObjectList&), (const IbeoErrorWarning&),
  // (const IbeoCommandReply&), (const ParseError&). Messages are valid during the call only.
  // Frames of other data types are counted in counters().unknown and skipped.
  template <class Sink>
  void feed(std::span<const std::uint8_t> bytes, Sink&& sink) {
    counters_.bytes += bytes.size();
    for (;;) {
      switch (step(bytes)) {
        case Event::none:
          return;
        case Event::scan:
          sink(std::as_const(*scan_));
          break;
        case Event::objects:
          sink(std::as_const(*objects_));
          break;
        case Event::error_warning:
          sink(std::as_const(error_warning_));
          break;
        case Event::reply:
          sink(std::as_const(reply_));
          break;
        case Event::error:
          sink(std::as_const(error_));
          break;
      }
    }
  }

  // Drops a partial frame (counted as discarded), e.g. when the TCP connection is re-made, so
  // the old frame's tail is not searched for in the new stream.
  void reset() noexcept;

  // The whole frame (header and payload, as received) of the message the sink is being given;
  // valid during the sink call only. The lidar reader captures these, so an IBEO capture holds
  // whole messages, IDC-style, rather than reads cut anywhere.
  [[nodiscard]] std::span<const std::uint8_t> current_frame() const noexcept {
    return {buf_.get() + frame_begin_, frame_size_};
  }

  [[nodiscard]] const ParserCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] std::size_t max_payload_bytes() const noexcept { return max_payload_; }
  // Bytes held for a frame not yet complete (also counted in counters().bytes).
  [[nodiscard]] std::size_t pending_bytes() const noexcept { return len_ - pos_; }

 private:
  enum class Event { none, scan, objects, error_warning, reply, error };

  // Consumes input as needed and returns the next event, or none once `bytes` is used up.
  Event step(std::span<const std::uint8_t>& bytes);
  void hunt();
  Event reject(const char* reason, std::uint64_t* counter);
  Event decode_frame(const IbeoHeader& header, std::span<const std::uint8_t> payload);

  std::size_t max_payload_;
  std::unique_ptr<std::uint8_t[]> buf_;  // kHeaderBytes + max_payload_
  std::size_t cap_;
  std::size_t len_ = 0;           // bytes held in buf_
  std::size_t pos_ = 0;           // first unprocessed byte in buf_
  std::uint64_t buf_offset_ = 0;  // stream offset of buf_[0]
  bool hunting_ = false;          // discarding bytes since the last resync was counted
  std::size_t frame_begin_ = 0;   // the frame last decoded: buf_[frame_begin_, + frame_size_)
  std::size_t frame_size_ = 0;
  ParserCounters counters_;
  std::unique_ptr<IbeoScan> scan_;
  std::unique_ptr<IbeoObjectList> objects_;
  IbeoErrorWarning error_warning_;
  IbeoCommandReply reply_;
  ParseError error_;
};

}  // namespace fsae::drivers::ibeo
