#pragma once
// Xsens Xbus framing (docs protocols.md §2.1): PRE 0xFA | BID 0xFF | MID | LEN | DATA | CS, with
// LEN 0xFF announcing a 2-byte big-endian extended length. The checksum makes the sum of every
// byte after the preamble ≡ 0 mod 256. Pure: bytes in, frames out; no file descriptor.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "drivers/parse_error.hpp"
#include "drivers/parser_counters.hpp"

namespace fsae::drivers::xsens {

inline constexpr std::uint8_t kPreamble = 0xFA;
inline constexpr std::uint8_t kMasterBusId = 0xFF;  // a stand-alone MTi always uses BID 0xFF
inline constexpr std::uint8_t kExtendedLength = 0xFF;
// Largest payload the framer buffers. MTData2 with every output we decode in float64 stays
// under 400 bytes; 2048 leaves room for GNSS and HR outputs while bounding memory.
inline constexpr std::size_t kMaxPayloadCapacity = 2048;
inline constexpr std::size_t kStdHeaderBytes = 4;  // PRE BID MID LEN
inline constexpr std::size_t kExtHeaderBytes = 6;  // PRE BID MID 0xFF LENH LENL
inline constexpr std::size_t kMaxFrameBytes = kExtHeaderBytes + kMaxPayloadCapacity + 1;

// Message IDs used here (protocols.md §2.2). The reply to MID m is m + 1.
namespace mid {
inline constexpr std::uint8_t kReqDid = 0x00;
inline constexpr std::uint8_t kDeviceId = 0x01;
inline constexpr std::uint8_t kSetPeriod = 0x04;
inline constexpr std::uint8_t kReqConfiguration = 0x0C;
inline constexpr std::uint8_t kGoToMeasurement = 0x10;
inline constexpr std::uint8_t kReqFwRev = 0x12;
inline constexpr std::uint8_t kSetBaudrate = 0x18;
inline constexpr std::uint8_t kReqProductCode = 0x1C;
inline constexpr std::uint8_t kGoToConfig = 0x30;
inline constexpr std::uint8_t kMtData = 0x32;
inline constexpr std::uint8_t kReqData = 0x34;
inline constexpr std::uint8_t kMtData2 = 0x36;
inline constexpr std::uint8_t kWakeUp = 0x3E;
inline constexpr std::uint8_t kWakeUpAck = 0x3F;
inline constexpr std::uint8_t kReset = 0x40;
inline constexpr std::uint8_t kError = 0x42;
inline constexpr std::uint8_t kSetFilterProfile = 0x64;
inline constexpr std::uint8_t kResetOrientation = 0xA4;
inline constexpr std::uint8_t kSetOutputConfiguration = 0xC0;
inline constexpr std::uint8_t kSetOutputMode = 0xD0;
inline constexpr std::uint8_t kSetOutputSettings = 0xD2;
inline constexpr std::uint8_t kSetOutputSkipFactor = 0xD4;
inline constexpr std::uint8_t ack(std::uint8_t m) {
  return static_cast<std::uint8_t>(m + 1);
}
}  // namespace mid

// "GoToConfigAck", "MTData2", ...; nullptr for a MID we do not know.
[[nodiscard]] const char* mid_name(std::uint8_t message_id) noexcept;
// Text for the code carried by an Error (0x42) message; "unknown error code" if not listed.
[[nodiscard]] const char* error_code_text(std::uint8_t code) noexcept;

// ParseError: a rejected frame, offset at its preamble.
using drivers::ParseError;

// A checked frame, valid only during the callback.
struct XbusFrame {
  std::uint8_t mid;
  std::span<const std::uint8_t> payload;
  std::uint64_t offset;  // stream offset of the preamble
};

// Splits a byte stream into checked frames. Keeps a fixed buffer; never allocates.
class XbusFramer {
 public:
  // Frames declaring more than max_payload_bytes (clamped to kMaxPayloadCapacity) are
  // rejected as oversized.
  explicit XbusFramer(std::size_t max_payload_bytes = kMaxPayloadCapacity) noexcept
      : max_payload_(std::min(max_payload_bytes, kMaxPayloadCapacity)) {}

  // on_frame(const XbusFrame&) for each good frame, on_error(const ParseError&) for each frame
  // with a bad checksum or an oversized length. Bytes may be split anywhere.
  template <class OnFrame, class OnError>
  void feed(std::span<const std::uint8_t> bytes, OnFrame&& on_frame, OnError&& on_error) {
    counters_.bytes += bytes.size();
    while (!bytes.empty()) {
      const std::size_t n = std::min(bytes.size(), buf_.size() - len_);
      std::memcpy(buf_.data() + len_, bytes.data(), n);
      len_ += n;
      bytes = bytes.subspan(n);
      process(on_frame, on_error);
    }
  }

  // The framer's share: bytes, checksum_errors, resyncs, discarded_bytes, oversized.
  [[nodiscard]] ParserCounters& counters() noexcept { return counters_; }
  [[nodiscard]] const ParserCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] std::size_t buffered_bytes() const noexcept { return len_; }
  // A new stream starts: a part frame is dropped (counted as discarded), offsets restart at 0.
  void reset() noexcept {
    counters_.discarded_bytes += len_;
    len_ = 0;
    base_offset_ = 0;
    resyncing_ = false;
  }
  [[nodiscard]] std::size_t max_payload_bytes() const noexcept { return max_payload_; }

 private:
  void discard(std::size_t n) noexcept {
    if (n == 0) return;
    if (!resyncing_) ++counters_.resyncs;
    resyncing_ = true;
    counters_.discarded_bytes += n;
  }

  template <class OnFrame, class OnError>
  void process(OnFrame& on_frame, OnError& on_error) {
    std::size_t pos = 0;
    while (pos < len_) {
      if (buf_[pos] != kPreamble) {
        const auto* found =
            static_cast<const std::uint8_t*>(std::memchr(buf_.data() + pos, kPreamble, len_ - pos));
        const std::size_t next = found ? static_cast<std::size_t>(found - buf_.data()) : len_;
        discard(next - pos);
        pos = next;
        continue;
      }
      const std::size_t avail = len_ - pos;
      if (avail < 2) break;
      if (buf_[pos + 1] != kMasterBusId) {  // a stray 0xFA, not a frame start
        discard(1);
        ++pos;
        continue;
      }
      if (avail < kStdHeaderBytes) break;
      std::size_t header = kStdHeaderBytes;
      std::size_t payload = buf_[pos + 3];
      if (payload == kExtendedLength) {
        if (avail < kExtHeaderBytes) break;
        header = kExtHeaderBytes;
        payload = static_cast<std::size_t>(buf_[pos + 4]) << 8 | buf_[pos + 5];
      }
      const std::uint64_t offset = base_offset_ + pos;
      if (payload > max_payload_) {
        ++counters_.oversized;
        on_error(ParseError{"oversized frame", offset});
        discard(1);
        ++pos;
        continue;
      }
      const std::size_t total = header + payload + 1;
      if (avail < total) break;
      unsigned sum = 0;
      for (std::size_t i = pos + 1; i < pos + total; ++i) sum += buf_[i];
      if ((sum & 0xFFU) != 0) {
        ++counters_.checksum_errors;
        on_error(ParseError{"bad checksum", offset});
        discard(1);
        ++pos;
        continue;
      }
      resyncing_ = false;
      on_frame(XbusFrame{buf_[pos + 2],
                         std::span<const std::uint8_t>(buf_.data() + pos + header, payload),
                         offset});
      pos += total;
    }
    if (pos > 0) {
      std::memmove(buf_.data(), buf_.data() + pos, len_ - pos);
      len_ -= pos;
      base_offset_ += pos;
    }
  }

  std::array<std::uint8_t, kMaxFrameBytes> buf_{};
  std::size_t len_ = 0;
  std::uint64_t base_offset_ = 0;  // stream offset of buf_[0]
  std::size_t max_payload_;
  bool resyncing_ = false;
  ParserCounters counters_;
};

// A frame to send, built in place (commands are small: at most 32 × 4 payload bytes).
inline constexpr std::size_t kMaxCommandPayload = 254;
struct TxFrame {
  std::array<std::uint8_t, kStdHeaderBytes + kMaxCommandPayload + 1> bytes{};
  std::size_t size = 0;
  std::uint8_t mid = 0;
  [[nodiscard]] std::span<const std::uint8_t> span() const noexcept { return {bytes.data(), size}; }
};

// PRE BID MID LEN DATA CS. Precondition: payload.size() <= kMaxCommandPayload.
[[nodiscard]] TxFrame build_frame(std::uint8_t message_id, std::span<const std::uint8_t> payload);

}  // namespace fsae::drivers::xsens
