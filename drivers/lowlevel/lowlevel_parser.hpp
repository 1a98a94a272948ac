#pragma once
// Arduino -> host line parser for the low-level link (research/original-system.md §2.4).
//
// Pure: bytes in, messages out; no file descriptor, no clock, no allocation after
// construction. Lines end in '\n'; one '\r' before it is dropped, so CR LF and LF both work.
// Each line is one of:
//   "ACK<S|B|A|R><value>"  -> Ack          "ER<0..6>"          -> ErrorReport
//   "Finished booting"     -> Booted       status lines, blank -> Status (one per block)
//   other printable text   -> UnknownLine (counted as unknown: ENA:/INA: debug prints etc.)
// A line with control or non-ASCII bytes, or an ACK/ER/status line with bad content, is
// malformed; a line longer than kMaxLineBytes is oversized and skipped up to the next '\n'
// (that is the resynchronisation). Both emit a ParseError and are counted.
//
// Status blocks: the fields of consecutive status lines are merged and the block is emitted at
// the blank line that ends it, or earlier when any other line arrives or a field repeats (a
// lost blank line). Missing lines just leave their bits out of Status::present.
//
// The sink is called as sink(const Ack&), sink(const ErrorReport&), sink(const Booted&),
// sink(const Status&), sink(const UnknownLine&) and sink(const ParseError&).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/lowlevel/lowlevel_messages.hpp"
#include "drivers/parser_counters.hpp"

namespace fsae::drivers::lowlevel {

class Parser {
 public:
  template <class Sink>
  void feed(std::span<const std::uint8_t> bytes, Sink&& sink) {
    for (const std::uint8_t byte : bytes) {
      ++counters_.bytes;
      ++offset_;
      if (byte == '\n') {
        end_line(sink);
      } else if (length_ < sizeof line_) {
        line_[length_++] = static_cast<char>(byte);
      } else {
        overflowed_ = true;  // keep skipping until the '\n'
        ++overflow_bytes_;
      }
    }
  }

  // Emits a status block still waiting for its blank line (end of a capture, port closed).
  template <class Sink>
  void finish(Sink&& sink) {
    if (pending_.lines == 0) return;
    ++counters_.frames;
    sink(pending_);
    pending_ = Status{};
  }

  [[nodiscard]] const ParserCounters& counters() const noexcept { return counters_; }

  // A new stream starts here (the port was reopened): a part line and a part status block are
  // dropped, offsets restart at 0; counters are kept.
  void reset() noexcept {
    length_ = 0;
    overflowed_ = false;
    overflow_bytes_ = 0;
    offset_ = 0;
    pending_ = Status{};
  }

  // What one complete line produced: possibly a finished status block (emitted first), then
  // at most one other item.
  struct Outcome {
    enum class Kind : std::uint8_t { none, ack, error, boot, unknown, parse_error };
    bool status_done = false;
    Kind kind = Kind::none;
    Status status;
    Ack ack;
    ErrorReport error;
    UnknownLine unknown;
    ParseError parse_error;
  };
  // One line without its '\n' (a trailing '\r' is still there); `start` is its stream offset.
  // Public for tests; feed() is the normal entry point.
  void process_line(std::string_view line, std::uint64_t start, bool oversized, Outcome& out);

 private:
  template <class Sink>
  void end_line(Sink& sink) {
    // +1: the '\n' itself is already counted in offset_.
    const std::uint64_t start = offset_ - length_ - overflow_bytes_ - 1;
    process_line(std::string_view(line_, length_), start, overflowed_, outcome_);
    length_ = 0;
    overflowed_ = false;
    overflow_bytes_ = 0;
    if (outcome_.status_done) sink(static_cast<const Status&>(outcome_.status));
    switch (outcome_.kind) {
      case Outcome::Kind::none:
        break;
      case Outcome::Kind::ack:
        sink(static_cast<const Ack&>(outcome_.ack));
        break;
      case Outcome::Kind::error:
        sink(static_cast<const ErrorReport&>(outcome_.error));
        break;
      case Outcome::Kind::boot:
        sink(Booted{});
        break;
      case Outcome::Kind::unknown:
        sink(static_cast<const UnknownLine&>(outcome_.unknown));
        break;
      case Outcome::Kind::parse_error:
        sink(static_cast<const ParseError&>(outcome_.parse_error));
        break;
    }
  }

  void flush_pending(Outcome& out);

  // kMaxLineBytes of text plus the '\r' of a CR LF ending.
  char line_[kMaxLineBytes + 1] = {};
  std::size_t length_ = 0;
  bool overflowed_ = false;
  std::uint64_t overflow_bytes_ = 0;
  std::uint64_t offset_ = 0;
  Status pending_;
  Outcome outcome_;
  ParserCounters counters_;
};

}  // namespace fsae::drivers::lowlevel
