#pragma once
// The Xsens parser: Xbus frames in, XsensData / XsensReply / ParseError out (drivers/README.md
// conventions). Pure and allocation-free; the reader thread sets rx_time_ns.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>

#include "drivers/parser_counters.hpp"
#include "drivers/xsens/mtdata.hpp"
#include "drivers/xsens/xbus.hpp"
#include "drivers/xsens/xsens_messages.hpp"

namespace fsae::drivers::xsens {

struct XsensParserConfig {
  // Legacy MTData carries no self-description: the parser must know what the device was told.
  LegacyOutputConfig legacy;
  std::size_t max_payload_bytes = kMaxPayloadCapacity;  // longer frames count as oversized
};

class XsensParser {
 public:
  explicit XsensParser(const XsensParserConfig& config = {}) noexcept
      : framer_(config.max_payload_bytes), layout_(legacy_layout(config.legacy)) {}

  // The sink is called as sink(const XsensData&), sink(const XsensReply&) and
  // sink(const ParseError&). Bytes may be split anywhere.
  template <class Sink>
  void feed(std::span<const std::uint8_t> bytes, Sink&& sink) {
    framer_.feed(
        bytes, [&](const XbusFrame& frame) { on_frame(frame, sink); },
        [&](const ParseError& error) { sink(error); });
  }

  // After the configurator changes the legacy output mode.
  void set_legacy_output(const LegacyOutputConfig& legacy) noexcept {
    layout_ = legacy_layout(legacy);
  }
  [[nodiscard]] const LegacyLayout& legacy_layout_in_use() const noexcept { return layout_; }

  [[nodiscard]] ParserCounters counters() const noexcept { return framer_.counters(); }
  // A new stream starts here (the configurator has finished): framing and stream offsets are
  // cleared; counters and the legacy layout in use are kept.
  void reset() noexcept { framer_.reset(); }
  // MTData2 packets skipped because their data ID is not decoded here.
  [[nodiscard]] std::uint64_t unknown_data_ids() const noexcept { return unknown_data_ids_; }

 private:
  template <class Sink>
  void on_frame(const XbusFrame& frame, Sink& sink) {
    ParserCounters& c = framer_.counters();
    if (frame.mid == mid::kMtData || frame.mid == mid::kMtData2) {
      XsensData data{};
      data.stream_offset = frame.offset;
      const char* reason = frame.mid == mid::kMtData
                               ? decode_legacy_mtdata(frame.payload, layout_, data)
                               : decode_mtdata2(frame.payload, data);
      if (reason) {
        ++c.malformed;
        sink(ParseError{reason, frame.offset});
        return;
      }
      unknown_data_ids_ += data.unknown_packets;
      ++c.frames;
      sink(static_cast<const XsensData&>(data));
      return;
    }
    if (mid_name(frame.mid) == nullptr) {
      ++c.unknown;
      return;
    }
    XsensReply reply{};
    reply.stream_offset = frame.offset;
    reply.mid = frame.mid;
    reply.payload_size = static_cast<std::uint16_t>(frame.payload.size());
    std::memcpy(reply.payload.data(), frame.payload.data(),
                std::min(frame.payload.size(), reply.payload.size()));
    ++c.frames;
    sink(static_cast<const XsensReply&>(reply));
  }

  XbusFramer framer_;
  LegacyLayout layout_;
  std::uint64_t unknown_data_ids_ = 0;
};

}  // namespace fsae::drivers::xsens
