#pragma once
// Pure NMEA 0183 stream parser (drivers/README.md conventions): bytes in, messages out, split
// anywhere. GGA, RMC, VTG, GSA, GSV and GST from any talker (matched on the 3-letter type),
// plus MTK's $PMTK001 acknowledgement. Fixed buffers; nothing is allocated after construction.
//
// Framing: a sentence starts at '$' and ends after the two hex digits that follow its first
// '*' (so it is emitted without waiting for CR LF), or at CR/LF when it has no '*'. Bytes
// outside a sentence other than CR/LF are discarded (counted, one resync per run up to the next
// '$'). A '$' or a non-printable byte inside a sentence ends it as `truncated` (counted as
// malformed); a sentence longer than max_sentence_chars is `oversized` and the rest of its line
// is discarded.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "drivers/nmea/nmea_messages.hpp"
#include "drivers/nmea/nmea_params.hpp"
#include "drivers/parser_counters.hpp"

namespace fsae::drivers::nmea {

struct Unknown {};  // a well-formed sentence of a type this parser does not decode
using Decoded = std::variant<Unknown, ParseError, Gga, Rmc, Vtg, Gsa, Gsv, Gst, PmtkAck>;

// Decodes the text between '$' and '*' (checksum already handled), e.g. "GPGGA,145243.000,...".
// Pure; errors carry offset 0. Exposed for tests and the fuzzer.
[[nodiscard]] Decoded decode_sentence(std::string_view content) noexcept;

// XOR of every character of `content` (the text strictly between '$' and '*').
[[nodiscard]] constexpr std::uint8_t xor_checksum(std::string_view content) noexcept {
  std::uint8_t sum = 0;
  for (const char c : content) sum = static_cast<std::uint8_t>(sum ^ static_cast<std::uint8_t>(c));
  return sum;
}

class Parser {
 public:
  static constexpr std::size_t kBufferChars = 128;  // nmea_params.cpp: max_sentence_chars <= 128

  Parser();  // the declared defaults of nmea_section()
  explicit Parser(const NmeaParams& params);

  // Sink is called with each Gga, Rmc, Vtg, Gsa, Gsv, Gst, PmtkAck and ParseError.
  template <class Sink>
  void feed(std::span<const std::uint8_t> bytes, Sink&& sink) {
    for (const std::uint8_t b : bytes) {
      if (consume(b)) {
        std::visit(
            [&](const auto& m) {
              if constexpr (!std::is_same_v<std::remove_cvref_t<decltype(m)>, Unknown>) sink(m);
            },
            pending_);
      }
    }
  }

  [[nodiscard]] const ParserCounters& counters() const noexcept { return counters_; }

  // A new stream starts here (a device's start-up has finished): a part sentence is dropped
  // and stream offsets count from 0 again, so a replay of the capture that begins at this
  // point sees the same sentences with the same offsets. Counters and parameters are kept.
  void reset() noexcept {
    state_ = State::idle;
    discarding_ = false;
    length_ = 0;
    star_ = kNoStar;
    position_ = 0;
    frame_offset_ = 0;
  }

 private:
  enum class State : std::uint8_t { idle, frame, skip };

  // True when pending_ holds a finished frame.
  bool consume(std::uint8_t b) noexcept {
    ++counters_.bytes;
    const std::uint64_t offset = position_++;
    switch (state_) {
      case State::idle:
        if (b == '$') {
          start_frame(offset);
        } else if (b != '\r' && b != '\n') {
          discard();
        }
        return false;
      case State::skip:
        if (b == '$') {
          start_frame(offset);
        } else if (b == '\r' || b == '\n') {
          state_ = State::idle;
        } else {
          ++counters_.discarded_bytes;
        }
        return false;
      case State::frame:
        break;
    }
    if (b == '\r' || b == '\n') {
      state_ = State::idle;
      finish();
      return true;
    }
    if (b == '$' || b < 0x20 || b > 0x7E) {
      fail(ErrorReason::truncated);
      ++counters_.malformed;
      if (b == '$') {
        start_frame(offset);
      } else {
        state_ = State::idle;
        discard();
      }
      return true;
    }
    if (length_ == limit_) {
      fail(ErrorReason::oversized);
      ++counters_.oversized;
      ++counters_.resyncs;
      ++counters_.discarded_bytes;
      state_ = State::skip;
      return true;
    }
    buffer_[length_] = static_cast<char>(b);
    ++length_;
    if (b == '*' && star_ == kNoStar) star_ = length_ - 1;
    if (star_ != kNoStar && length_ == star_ + 3) {
      state_ = State::idle;
      finish();
      return true;
    }
    return false;
  }

  void start_frame(std::uint64_t offset) noexcept {
    state_ = State::frame;
    frame_offset_ = offset;
    length_ = 0;
    star_ = kNoStar;
    discarding_ = false;
  }
  void discard() noexcept {
    if (!discarding_) {
      discarding_ = true;
      ++counters_.resyncs;
    }
    ++counters_.discarded_bytes;
  }
  void fail(ErrorReason reason) noexcept { pending_ = ParseError{reason, frame_offset_, 0}; }
  void finish() noexcept;  // checksum, decode and count the buffered frame into pending_

  static constexpr std::size_t kNoStar = static_cast<std::size_t>(-1);

  bool lenient_checksum_;
  std::size_t limit_;  // characters after '$', excluding CR LF
  State state_ = State::idle;
  bool discarding_ = false;
  std::size_t length_ = 0;
  std::size_t star_ = kNoStar;
  std::uint64_t position_ = 0;
  std::uint64_t frame_offset_ = 0;
  ParserCounters counters_;
  Decoded pending_;
  std::array<char, kBufferChars> buffer_{};
};

}  // namespace fsae::drivers::nmea
