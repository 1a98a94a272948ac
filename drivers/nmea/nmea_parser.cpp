// Frame completion for the NMEA stream parser: checksum, decode, counters.
#include "drivers/nmea/nmea_parser.hpp"

namespace fsae::drivers::nmea {
namespace {

int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;  // lower case accepted on input (§3.1)
  return -1;
}

}  // namespace

const char* to_string(AckFlag flag) noexcept {
  switch (flag) {
    case AckFlag::invalid:
      return "invalid";
    case AckFlag::unsupported:
      return "unsupported";
    case AckFlag::failed:
      return "failed";
    case AckFlag::success:
      return "success";
  }
  return "?";
}

const char* to_string(ErrorReason reason) noexcept {
  switch (reason) {
    case ErrorReason::bad_checksum:
      return "bad checksum";
    case ErrorReason::missing_checksum:
      return "missing checksum";
    case ErrorReason::malformed:
      return "malformed";
    case ErrorReason::oversized:
      return "oversized";
    case ErrorReason::truncated:
      return "truncated";
  }
  return "?";
}

Parser::Parser() : Parser(nmea_section().defaults()) {}

Parser::Parser(const NmeaParams& params)
    : lenient_checksum_(params.lenient_checksum),
      // '$' and CR LF count towards the limit but are not buffered.
      limit_(static_cast<std::size_t>(params.max_sentence_chars) - 3U) {}

void Parser::finish() noexcept {
  const std::string_view text(buffer_.data(), length_);
  std::string_view content = text;
  if (star_ != kNoStar) {
    content = text.substr(0, star_);
    const std::string_view digits = text.substr(star_ + 1);
    const int hi = digits.size() == 2 ? hex_value(digits[0]) : -1;
    const int lo = digits.size() == 2 ? hex_value(digits[1]) : -1;
    if (hi < 0 || lo < 0 || xor_checksum(content) != hi * 16 + lo) {
      ++counters_.checksum_errors;
      fail(ErrorReason::bad_checksum);
      return;
    }
  } else if (!lenient_checksum_) {
    ++counters_.checksum_errors;
    fail(ErrorReason::missing_checksum);
    return;
  }
  pending_ = decode_sentence(content);
  if (auto* error = std::get_if<ParseError>(&pending_)) {
    error->offset = frame_offset_;
    ++counters_.malformed;
  } else if (std::holds_alternative<Unknown>(pending_)) {
    ++counters_.unknown;
  } else {
    ++counters_.frames;
  }
}

}  // namespace fsae::drivers::nmea
