// NMEA decode rate on a realistic 5 Hz MTK stream, the car's set-up (protocols.md §3.7):
// RMC, GGA, VTG and GSA every fix, a 3-sentence GSV group every 5th fix (MTK's default, §3.5).
// Wire basis: 115200 baud 8N1 = 11520 B/s, the fastest PMTK251 rate (§3.6).
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include "drivers/nmea/nmea_parser.hpp"
#include "rt/alloc_guard.hpp"
#include "tests/bench/parsers/parser_bench.hpp"

namespace fsae::bench {
namespace {

namespace nmea = fsae::drivers::nmea;

void add(std::string& out, const char* body) {
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", nmea::xor_checksum(body));
  out += '$';
  out += body;
  out += tail;
}

// 60 s of fixes at 5 Hz from 14:52:43 UTC, driving north-east at ~10 m/s with noisy SNRs.
std::string build_stream(int& sentences) {
  std::mt19937 rng(20100603);
  std::uniform_int_distribution<int> snr(20, 45);
  std::string out;
  char body[96];
  sentences = 0;
  for (int epoch = 0; epoch < 300; ++epoch) {
    const int ms = 53563000 + epoch * 200;
    const int hh = ms / 3600000, mm = ms / 60000 % 60, ss = ms / 1000 % 60, frac = ms % 1000;
    const double lat_min = 1.9764 + epoch * 0.00054;  // 0.00054' = 1.0 m north per fix
    const double lon_min = 44.8274 - epoch * 0.00065;
    std::snprintf(body, sizeof body,
                  "GPRMC,%02d%02d%02d.%03d,A,34%07.4f,N,117%07.4f,W,19.44,45.27,030610,,,A", hh, mm,
                  ss, frac, lat_min, lon_min);
    add(out, body);
    std::snprintf(body, sizeof body,
                  "GPGGA,%02d%02d%02d.%03d,34%07.4f,N,117%07.4f,W,1,10,0.87,234.7,M,-33.2,M,,", hh,
                  mm, ss, frac, lat_min, lon_min);
    add(out, body);
    add(out, "GPVTG,45.27,T,,M,19.44,N,36.00,K,A");
    add(out, "GPGSA,A,3,14,09,22,18,19,24,06,21,03,31,,,1.58,0.87,1.31");
    sentences += 4;
    if (epoch % 5 == 0) {
      std::snprintf(body, sizeof body,
                    "GPGSV,3,1,11,14,86,335,%02d,22,54,049,%02d,24,54,134,%02d,51,48,161,%02d",
                    snr(rng), snr(rng), snr(rng), snr(rng));
      add(out, body);
      std::snprintf(body, sizeof body,
                    "GPGSV,3,2,11,19,36,273,%02d,06,28,224,%02d,03,27,237,,18,25,076,%02d",
                    snr(rng), snr(rng), snr(rng));
      add(out, body);
      std::snprintf(body, sizeof body, "GPGSV,3,3,11,31,19,169,%02d,21,16,136,%02d,09,11,039,%02d",
                    snr(rng), snr(rng), snr(rng));
      add(out, body);
      sentences += 3;
    }
  }
  return out;
}

}  // namespace

ParserBenchFigures bench_nmea(double seconds) {
  int sentences = 0;
  const std::string stream = build_stream(sentences);
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(stream.data()),
                                            stream.size());
  std::uint64_t messages = 0;
  std::uint64_t errors = 0;
  auto sink = [&](const auto& m) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(m)>, nmea::ParseError>) ++errors;
    ++messages;
  };
  nmea::Parser parser;
  parser.feed(bytes, sink);  // warm-up
  messages = 0;
  const auto heap_before = fsae::rt::thread_heap_calls();
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t passes = 0;
  double elapsed_s = 0;
  do {
    parser.feed(bytes, sink);
    ++passes;
    elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed_s < seconds);
  const auto heap = fsae::rt::thread_heap_calls() - heap_before;

  ParserBenchFigures f;
  f.protocol = "nmea";
  f.wire_rate_basis = "115200 baud 8N1 (11520 B/s)";
  f.wire_bytes_per_s = 115200.0 / 10.0;  // 8N1: 10 bit times per byte
  f.decode_bytes_per_s = static_cast<double>(passes * stream.size()) / elapsed_s;
  f.messages_per_s = static_cast<double>(messages) / elapsed_s;
  f.heap_calls_per_message =
      messages > 0 ? static_cast<double>(heap.total()) / static_cast<double>(messages) : 0.0;
  const double stream_s = 60.0;  // build_stream's span
  f.extra = {
      {"stream", "5 Hz RMC+GGA+VTG+GSA, GSV group every 5th fix"},
      {"stream_bytes_per_s", static_cast<double>(stream.size()) / stream_s},
      {"ns_per_message", messages > 0 ? elapsed_s * 1e9 / static_cast<double>(messages) : 0.0},
      {"errors", errors},
      {"heap_counting_active", fsae::rt::alloc_counting_active()}};
  (void)sentences;
  return f;
}

}  // namespace fsae::bench
