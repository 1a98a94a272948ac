#pragma once
// The adapters of the two binary protocols: Xsens Xbus (IMU) and IBEO Lux (lidar).

#include <memory>

#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/xsens/xsens_parser.hpp"
#include "tests/drivers/ibeo/ibeo_test_frames.hpp"
#include "tests/drivers/xsens/xsens_test_util.hpp"
#include "tests/properties/parser_adapters.hpp"
#include "tests/properties/text_adapters.hpp"

namespace fsae::props {

struct XsensAdapter {
  using Parser = drivers::xsens::XsensParser;
  static constexpr const char* kName = "xsens";
  static constexpr bool kMessagesCarryOffsets = true;  // the stream offset of each message
  static constexpr bool kEmitsUnknown = false;         // unknown MIDs are counted only
  // A rejected frame is searched again from its second byte, so the next preamble is found.
  static constexpr std::size_t kLostAfterCorruption = 0;
  // PRE BID MID LEN CS: the shortest frame.
  static constexpr std::uint64_t kMinFrameBytes = 5;

  static std::unique_ptr<Parser> make() { return std::make_unique<Parser>(); }

  // MTData2 (packet counter = i, sample time fine = 100 i) and DeviceID replies (the ID = i)
  // in turn, built by the tests' own Xbus encoder (tests/drivers/xsens/xsens_test_util.hpp).
  static ValidStream valid_stream(std::size_t n) {
    namespace x = drivers::xsens;
    ValidStream s;
    for (std::size_t i = 0; i < n; ++i) {
      x::test::Bytes payload;
      if (i % 2 == 0) {
        x::test::Bytes counter;
        x::test::put16(counter, static_cast<std::uint16_t>(i));
        x::test::packet(payload, 0x1020, counter);
        x::test::Bytes fine;
        x::test::put32(fine, static_cast<std::uint32_t>(100 * i));
        x::test::packet(payload, 0x1060, fine);
        s.add(x::test::frame(x::mid::kMtData2, payload));
      } else {
        x::test::put32(payload, static_cast<std::uint32_t>(i));
        s.add(x::test::frame(x::mid::kDeviceId, payload));
      }
    }
    return s;
  }

  static void feed(Parser& p, std::span<const std::uint8_t> bytes, Tally& t) {
    p.feed(bytes, Sink{&t});
  }
  static void finish(Parser&, Tally&) {}

  // xbus.hpp: a byte is in an accepted frame (a message, a malformed or an unknown one), was
  // discarded, or is still buffered (less than one whole frame); an accepted frame is
  // 5 .. kMaxFrameBytes long. The parser does not expose its framer's buffer, so the bytes
  // not discarded are bounded with that buffer's possible size.
  static testing::AssertionResult accounting(const Parser& p, std::span<const std::uint8_t> fed,
                                             const Tally& t) {
    const auto& c = p.counters();
    if (auto r = common_accounting(c, fed.size(), t, kEmitsUnknown); !r) return r;
    const std::uint64_t kept = c.bytes - c.discarded_bytes;
    const std::uint64_t frames = c.frames + c.malformed + c.unknown;
    constexpr std::uint64_t kMax = drivers::xsens::kMaxFrameBytes;
    if (kept < kMinFrameBytes * frames || kept > kMax * frames + (kMax - 1)) {
      return testing::AssertionFailure() << kept << " bytes kept for " << frames
                                         << " accepted frames: " << drivers::to_string(c);
    }
    return testing::AssertionSuccess();
  }

 private:
  struct Sink {
    Tally* t;
    void operator()(const drivers::xsens::XsensData& m) const {
      t->message(1, m.packet_counter * 1'000'000LL + m.sample_time_fine, m.stream_offset);
    }
    void operator()(const drivers::xsens::XsensReply& m) const {
      std::int64_t id = 0;
      for (std::size_t i = 0; i < 4 && i < m.payload_size; ++i) id = id << 8 | m.payload[i];
      t->message(2, m.mid * 1LL << 32 | id, m.stream_offset);
    }
    void operator()(const drivers::ParseError& e) const {
      t->error(reason_kind(e.reason), e.offset);
    }
  };
};

struct IbeoAdapter {
  using Parser = drivers::ibeo::IbeoParser;
  static constexpr const char* kName = "ibeo";
  static constexpr bool kMessagesCarryOffsets = true;  // the stream offset of each message
  static constexpr bool kEmitsUnknown = false;         // unknown data types are counted only
  // A rejected frame is searched again from the byte after its magic word.
  static constexpr std::size_t kLostAfterCorruption = 0;
  // A small limit, as the fuzz target uses: a corrupted size field then waits at most this
  // long for its payload, so the streams here stay short.
  static constexpr std::size_t kMaxPayloadBytes = 1024;  // frames here are under 100 bytes
  static constexpr std::uint64_t kHeaderBytes = 24;

  static std::unique_ptr<Parser> make() { return std::make_unique<Parser>(kMaxPayloadBytes); }

  // Scans (scan number = i) and error/warning messages (error word = i) in turn, built by the
  // tests' own frame writer (tests/drivers/ibeo/ibeo_test_frames.hpp).
  static ValidStream valid_stream(std::size_t n) {
    namespace it = drivers::ibeo::test;
    ValidStream s;
    for (std::size_t i = 0; i < n; ++i) {
      if (i % 2 == 0) {
        s.add(it::frame(0x2202, it::scan_payload(it::small_scan(static_cast<unsigned>(i)))));
      } else {
        s.add(it::frame(0x2030, it::error_payload(static_cast<unsigned>(i), 0, 0, 0)));
      }
    }
    return s;
  }

  static void feed(Parser& p, std::span<const std::uint8_t> bytes, Tally& t) {
    p.feed(bytes, Sink{&t, &p});
  }
  static void finish(Parser&, Tally&) {}

  // ibeo_parser.hpp: a byte is in a decoded frame (its size is current_frame() during the
  // sink call) or a skipped one of an unknown type (24 .. 24 + max bytes), was discarded while
  // hunting or rejecting, or is pending.
  static testing::AssertionResult accounting(const Parser& p, std::span<const std::uint8_t> fed,
                                             const Tally& t) {
    const auto& c = p.counters();
    if (auto r = common_accounting(c, fed.size(), t, kEmitsUnknown); !r) return r;
    if (c.checksum_errors != 0) {
      return testing::AssertionFailure()
             << "IBEO frames carry no checksum, yet " << drivers::to_string(c);
    }
    const std::uint64_t pending = p.pending_bytes();
    if (c.discarded_bytes + pending + t.frame_bytes > c.bytes) {
      return testing::AssertionFailure()
             << "discarded + pending " << pending << " + in frames " << t.frame_bytes
             << " exceed the bytes: " << drivers::to_string(c);
    }
    const std::uint64_t skipped = c.bytes - c.discarded_bytes - pending - t.frame_bytes;
    if (skipped < kHeaderBytes * c.unknown ||
        skipped > (kHeaderBytes + kMaxPayloadBytes) * c.unknown) {
      return testing::AssertionFailure()
             << skipped << " bytes unaccounted for with " << c.unknown
             << " frames of unknown type: pending " << pending << ", in frames " << t.frame_bytes
             << ", " << drivers::to_string(c);
    }
    return testing::AssertionSuccess();
  }

 private:
  struct Sink {
    Tally* t;
    const Parser* p;
    void frame() const { t->frame_bytes += p->current_frame().size(); }
    void operator()(const drivers::ibeo::IbeoScan& m) const {
      frame();
      t->message(1, m.scan_number * 100'000LL + m.point_count, m.header.stream_offset);
    }
    void operator()(const drivers::ibeo::IbeoObjectList& m) const {
      frame();
      t->message(2, m.object_count, m.header.stream_offset);
    }
    void operator()(const drivers::ibeo::IbeoErrorWarning& m) const {
      frame();
      t->message(3, m.error_register_1, m.header.stream_offset);
    }
    void operator()(const drivers::ibeo::IbeoCommandReply& m) const {
      frame();
      t->message(4, m.command_id, m.header.stream_offset);
    }
    void operator()(const drivers::ParseError& e) const {
      t->error(reason_kind(e.reason), e.offset);
    }
  };
};

}  // namespace fsae::props
