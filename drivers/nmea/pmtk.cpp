#include "drivers/nmea/pmtk.hpp"

#include <charconv>

#include "drivers/nmea/nmea_parser.hpp"

namespace fsae::drivers::nmea {
namespace {

// Appends into a PmtkCommand; bodies here are short and fixed, so overflow is a programming
// error that truncates rather than writes out of bounds.
struct Writer {
  PmtkCommand& cmd;
  void put(std::string_view s) noexcept {
    for (const char c : s) {
      if (cmd.size < cmd.text.size()) cmd.text[cmd.size++] = c;
    }
  }
  void put_int(int v) noexcept {
    std::array<char, 12> digits{};
    const auto [end, ec] = std::to_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec == std::errc{})
      put(std::string_view(digits.data(), static_cast<std::size_t>(end - digits.data())));
  }
};

PmtkCommand finish_body(const PmtkCommand& body) noexcept {
  return pmtk_sentence(body.view());
}

}  // namespace

PmtkCommand pmtk_sentence(std::string_view body) noexcept {
  static constexpr std::string_view kHex = "0123456789ABCDEF";  // upper case on output (§3.1)
  PmtkCommand cmd;
  Writer w{cmd};
  const std::uint8_t sum = xor_checksum(body);
  w.put("$");
  w.put(body);
  const std::array<char, 3> tail{'*', kHex[sum >> 4], kHex[sum & 0x0F]};
  w.put(std::string_view(tail.data(), tail.size()));
  w.put("\r\n");
  return cmd;
}

std::optional<PmtkCommand> pmtk220_update_interval(int interval_ms) noexcept {
  if (interval_ms < kMinUpdateIntervalMs || interval_ms > kMaxUpdateIntervalMs) return std::nullopt;
  PmtkCommand body;
  Writer w{body};
  w.put("PMTK220,");
  w.put_int(interval_ms);
  return finish_body(body);
}

std::optional<PmtkCommand> pmtk251_baud(int baud) noexcept {
  switch (baud) {
    case 0:
    case 4800:
    case 9600:
    case 14400:
    case 19200:
    case 38400:
    case 57600:
    case 115200:
      break;
    default:
      return std::nullopt;
  }
  PmtkCommand body;
  Writer w{body};
  w.put("PMTK251,");
  w.put_int(baud);
  return finish_body(body);
}

std::optional<PmtkCommand> pmtk314_sentence_output(const SentenceRates& r) noexcept {
  const std::array<std::uint8_t, 19> slots{r.gll, r.rmc, r.vtg, r.gga, r.gsa, r.gsv, r.grs,
                                           r.gst, 0,     0,     0,     0,     0,     0,
                                           0,     0,     0,     r.zda, r.mchn};
  PmtkCommand body;
  Writer w{body};
  w.put("PMTK314");
  for (const std::uint8_t s : slots) {
    if (s > 5) return std::nullopt;
    w.put(",");
    w.put_int(s);
  }
  return finish_body(body);
}

PmtkCommand pmtk314_restore_defaults() noexcept {
  return pmtk_sentence("PMTK314,-1");
}

}  // namespace fsae::drivers::nmea
