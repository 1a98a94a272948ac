#pragma once
// The adapters of the two text protocols: NMEA 0183 (GPS) and the Arduino's low-level lines.

#include <cstdio>
#include <memory>
#include <type_traits>

#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "tests/properties/parser_adapters.hpp"

namespace fsae::props {

// A stable number for an error's reason text, so fingerprints compare reasons too.
inline int reason_kind(const char* reason) {
  std::uint32_t h = 2166136261U;  // FNV-1a
  for (const char* p = reason; *p != '\0'; ++p) {
    h = (h ^ static_cast<std::uint8_t>(*p)) * 16777619U;
  }
  return static_cast<int>(h & 0x7FFFFFFFU);
}

struct NmeaAdapter {
  using Parser = drivers::nmea::Parser;
  static constexpr const char* kName = "nmea";
  static constexpr bool kMessagesCarryOffsets = false;  // the stream offset of each message
  static constexpr bool kEmitsUnknown = false;          // unknown sentence types are counted only
  // A '$' starts a sentence wherever it comes, so nothing after the damaged sentence is lost.
  static constexpr std::size_t kLostAfterCorruption = 0;

  static std::unique_ptr<Parser> make() { return std::make_unique<Parser>(); }

  // "$<body>*HH\r\n", the XOR checksum computed here.
  static std::string sentence(const std::string& body) {
    unsigned x = 0;
    for (const char c : body) x ^= static_cast<unsigned char>(c);
    char hex[3];
    std::snprintf(hex, sizeof hex, "%02X", x);
    return "$" + body + "*" + hex + "\r\n";
  }

  // GGA and RMC in turn, message i stamped i seconds after midnight (tag = time of day, ns).
  static ValidStream valid_stream(std::size_t n) {
    ValidStream s;
    for (std::size_t i = 0; i < n; ++i) {
      char hms[16];
      std::snprintf(hms, sizeof hms, "%02zu%02zu%02zu.000", i / 3600 % 24, i / 60 % 60, i % 60);
      const std::string t(hms);
      s.add(i % 2 == 0
                ? sentence("GPGGA," + t + ",3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,,")
                : sentence("GPRMC," + t + ",A,3401.9764,N,11744.8274,W,0.00,119.27,030610,,,D"));
    }
    return s;
  }

  static void feed(Parser& p, std::span<const std::uint8_t> bytes, Tally& t) {
    using namespace drivers::nmea;
    p.feed(bytes, [&](const auto& m) {
      using M = std::remove_cvref_t<decltype(m)>;
      if constexpr (std::is_same_v<M, ParseError>) {
        t.error(static_cast<int>(m.reason), m.offset);
      } else if constexpr (std::is_same_v<M, Gga> || std::is_same_v<M, Rmc>) {
        t.message(std::is_same_v<M, Gga> ? 1 : 2, m.has_time ? m.time_of_day_ns : -1);
      } else {
        t.message(3, 0);
      }
    });
  }
  static void finish(Parser&, Tally&) {}

  // nmea_parser.hpp: every '$' starts a sentence, and each sentence ends exactly once, as a
  // frame, a checksum error, a malformed, oversized or unknown one; at most one is still open.
  // Discarded bytes are never a '$'.
  static testing::AssertionResult accounting(const Parser& p, std::span<const std::uint8_t> fed,
                                             const Tally& t) {
    const auto& c = p.counters();
    if (auto r = common_accounting(c, fed.size(), t, kEmitsUnknown); !r) return r;
    const std::uint64_t starts = count_of(fed, '$');
    const std::uint64_t ended =
        c.frames + c.checksum_errors + c.malformed + c.oversized + c.unknown;
    if (ended > starts || starts - ended > 1) {
      return testing::AssertionFailure()
             << starts << " '$' fed, " << ended << " sentences ended: " << drivers::to_string(c);
    }
    if (c.discarded_bytes > c.bytes - starts) {
      return testing::AssertionFailure()
             << "more bytes discarded than were not '$': " << drivers::to_string(c);
    }
    return testing::AssertionSuccess();
  }
};

struct LowLevelAdapter {
  using Parser = drivers::lowlevel::Parser;
  static constexpr const char* kName = "lowlevel";
  static constexpr bool kMessagesCarryOffsets = false;  // the stream offset of each message
  static constexpr bool kEmitsUnknown = true;           // an UnknownLine per unknown printable line
  // A damaged '\n' joins a line to the next one, so the message after it may be lost too.
  static constexpr std::size_t kLostAfterCorruption = 1;

  static std::unique_ptr<Parser> make() { return std::make_unique<Parser>(); }

  // An ACK, an ER report and a status block (two lines and the blank line) in turn; the
  // index is the ACK's value, the ER's code (mod 7) and the block's steer target.
  static ValidStream valid_stream(std::size_t n) {
    ValidStream s;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string v = std::to_string(i);
      switch (i % 3) {
        case 0:
          s.add("ACKS" + v + "\n");
          break;
        case 1:
          s.add("ER" + std::to_string(i % 7) + "\r\n");
          break;
        default:
          s.add("Steer target: " + v +
                ".  Steer value: 509.  Steering PWM: 0.\nEmergency brake: 0\n\n");
          break;
      }
    }
    return s;
  }

  static void feed(Parser& p, std::span<const std::uint8_t> bytes, Tally& t) {
    p.feed(bytes, Sink{&t});
  }
  static void finish(Parser& p, Tally& t) { p.finish(Sink{&t}); }

  // lowlevel_parser.hpp: every '\n' ends one line, and a line yields at most one counted item
  // besides the status block it may end; a status block spans at least one line.
  static testing::AssertionResult accounting(const Parser& p, std::span<const std::uint8_t> fed,
                                             const Tally& t) {
    const auto& c = p.counters();
    if (auto r = common_accounting(c, fed.size(), t, kEmitsUnknown); !r) return r;
    const std::uint64_t lines = count_of(fed, '\n');
    const std::uint64_t items = c.frames + c.malformed + c.oversized + c.unknown;
    // +1: finish() may emit a block whose blank line never came.
    if (items > lines + 1) {
      return testing::AssertionFailure()
             << lines << " lines fed, " << items << " items counted: " << drivers::to_string(c);
    }
    return testing::AssertionSuccess();
  }

 private:
  struct Sink {
    Tally* t;
    void operator()(const drivers::lowlevel::Ack& m) const { t->message(1, m.value); }
    void operator()(const drivers::lowlevel::ErrorReport& m) const {
      t->message(2, static_cast<int>(m.code));
    }
    void operator()(const drivers::lowlevel::Booted&) const { t->message(3, 0); }
    void operator()(const drivers::lowlevel::Status& m) const {
      t->message(4, m.steer_target_counts);
    }
    void operator()(const drivers::lowlevel::UnknownLine&) const { ++t->unknown; }
    void operator()(const drivers::ParseError& e) const {
      t->error(reason_kind(e.reason), e.offset);
    }
  };
};

}  // namespace fsae::props
