// libFuzzer target for the NMEA parser (and, in ordinary builds, the corpus replay test).
// Feeds the input whole, byte by byte and in uneven chunks, strict and lenient, and through the
// JSON decoder; traps when a decoded message breaks an invariant the parser promises.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/stream_decoder.hpp"

namespace {

using namespace fsae::drivers::nmea;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

struct Checker {
  std::uint64_t fed = 0;
  void operator()(const Gga& m) const {
    check(!m.has_position || (std::abs(m.lat_deg) <= 90 && std::abs(m.lon_deg) <= 180));
    check(m.fix_quality <= 8);
    check(!m.has_time || (m.time_of_day_ns >= 0 && m.time_of_day_ns < 86'401'000'000'000));
  }
  void operator()(const Rmc& m) const {
    check(!m.has_position || (std::abs(m.lat_deg) <= 90 && std::abs(m.lon_deg) <= 180));
    check(!m.has_track || (m.track_deg >= 0 && m.track_deg <= 360));
    check(!m.has_date || (m.date.month >= 1 && m.date.month <= 12 && m.date.day >= 1));
  }
  void operator()(const Vtg& m) const { check(!m.has_speed || m.speed_mps >= 0); }
  void operator()(const Gsa& m) const { check(m.num_prns <= Gsa::kMaxPrns && m.fix_type <= 3); }
  void operator()(const Gsv& m) const {
    check(m.num_satellites <= Gsv::kMaxSatellites);
    check(m.sentence_number >= 1 && m.sentence_number <= m.total_sentences);
  }
  void operator()(const Gst&) const {}
  void operator()(const PmtkAck& m) const { check(static_cast<int>(m.flag) <= 3); }
  void operator()(const ParseError& e) const { check(e.offset < fed); }
};

void run(std::span<const std::uint8_t> data, const NmeaParams& params, std::size_t chunk) {
  Parser parser(params);
  Checker checker;
  for (std::size_t pos = 0; pos < data.size(); pos += chunk) {
    const auto piece = data.subspan(pos, std::min(chunk, data.size() - pos));
    checker.fed += piece.size();
    parser.feed(piece, checker);
  }
  const auto& c = parser.counters();
  check(c.bytes == data.size());
  check(c.discarded_bytes <= c.bytes);
  check(c.frames + c.errors() + c.unknown <= c.bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  NmeaParams params = nmea_section().defaults();
  run(bytes, params, size == 0 ? 1 : size);
  run(bytes, params, 1);
  params.lenient_checksum = true;
  params.max_sentence_chars = 82;
  run(bytes, params, 7);
  // The content decoder on its own, as if the framing had already stripped '$' and '*HH'.
  (void)decode_sentence(std::string_view(reinterpret_cast<const char*>(data), size));
  auto decoder = fsae::drivers::make_nmea_decoder();
  decoder->feed(bytes, [](const nlohmann::ordered_json& j) { (void)j.dump(); });
  return 0;
}
