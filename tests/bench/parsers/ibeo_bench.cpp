// IBEO Lux parser benchmark: a 2000-point scan decoded repeatedly (issue 3 target: <= 20 µs per
// scan), and a mixed stream (scans, object lists, errors/warnings) fed in TCP-segment-sized
// pieces, against the Lux's 100 Mbit/s Ethernet link.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <random>
#include <span>
#include <vector>

#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/ibeo/ibeo_wire.hpp"
#include "parser_bench.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::bench {
namespace {

namespace ib = drivers::ibeo;
using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;

void push_le16(Bytes& b, int v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
}
void push_le64(Bytes& b, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

Bytes frame(std::uint16_t type, const Bytes& payload) {
  // Sized once for header and payload: growing a 24-byte vector by insert() trips a false
  // -Warray-bounds in g++ 12 at -O3.
  Bytes b(ib::kHeaderBytes + payload.size());
  drivers::put_be32(b.data(), ib::kMagicWord);
  drivers::put_be32(b.data() + 8, static_cast<std::uint32_t>(payload.size()));
  drivers::put_be16(b.data() + 14, type);
  drivers::put_be32(b.data() + 16, 3913056000U);  // 2024-01-01 in NTP seconds
  std::copy(payload.begin(), payload.end(), b.begin() + ib::kHeaderBytes);
  return b;
}

// 2000 points swept from +50° to −60° over 4 layers, ranges 1–80 m (fixed seed).
Bytes scan_frame(std::mt19937& rng, std::uint16_t number, int n_points) {
  std::uniform_int_distribution<int> range_cm(100, 8000);
  Bytes p;
  push_le16(p, number);
  push_le16(p, 0x000B);
  push_le16(p, 0);
  const std::uint64_t t0 = ib::unix_ns_to_ntp64(1704067200LL * 1000000000LL + number * 80000000LL);
  push_le64(p, t0);
  push_le64(p, t0 + (std::uint64_t{1} << 32) / 25);  // + 40 ms
  push_le16(p, 11520);
  push_le16(p, 1600);
  push_le16(p, -1920);
  push_le16(p, n_points);
  for (int i = 0; i < 6; ++i) push_le16(p, 0);  // mounting pose
  push_le16(p, 0);
  for (int i = 0; i < n_points; ++i) {
    p.push_back(static_cast<std::uint8_t>(i % 4 | ((i / 1700) << 4)));
    p.push_back(0);
    push_le16(p, 1600 - (3520 * i) / n_points);
    push_le16(p, range_cm(rng));
    push_le16(p, 40);
    push_le16(p, 0);
  }
  return frame(ib::data_type::kScan, p);
}

Bytes objects_frame(int n_objects, int n_contour) {
  Bytes p;
  push_le64(p, ib::unix_ns_to_ntp64(1704067200LL * 1000000000LL));
  push_le16(p, n_objects);
  for (int o = 0; o < n_objects; ++o) {
    for (int f = 0; f < 28; ++f) push_le16(p, f == 0 ? o : 100 + f);
    push_le16(p, n_contour);
    for (int c = 0; c < 2 * n_contour; ++c) push_le16(p, 500 + c);
  }
  return frame(ib::data_type::kObjects, p);
}

// Thread CPU time: on a shared 2-core VM the wall clock also counts the time other processes
// held the core, which says nothing about the parser.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double percentile_us(std::vector<double>& v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

ParserBenchFigures bench_ibeo(double seconds) {
  std::mt19937 rng(20261214);
  ib::IbeoParser parser;
  std::uint64_t messages = 0;
  auto sink = [&](const auto&) { ++messages; };

  // 1. One 2000-point scan, whole, per feed: latency per scan.
  const Bytes scan = scan_frame(rng, 1, 2000);
  for (int i = 0; i < 200; ++i) parser.feed(scan, sink);  // warm-up
  std::vector<double> scan_us;
  scan_us.reserve(1 << 20);
  const auto scan_until = Clock::now() + std::chrono::duration<double>(seconds / 2);
  while (Clock::now() < scan_until && scan_us.size() < scan_us.capacity()) {
    const auto t0 = Clock::now();
    parser.feed(scan, sink);
    const auto t1 = Clock::now();
    scan_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }

  // 2. Mixed stream: per 12.5 Hz cycle a scan, a 20-object list and an error/warning message,
  // fed in 1460-byte pieces (one TCP segment on Ethernet).
  Bytes stream;
  for (std::uint16_t n = 0; n < 25; ++n) {
    const Bytes s = scan_frame(rng, n, 1000 + 80 * n);
    stream.insert(stream.end(), s.begin(), s.end());
    const Bytes o = objects_frame(20, 8);
    stream.insert(stream.end(), o.begin(), o.end());
    const Bytes e = frame(ib::data_type::kErrorWarning, Bytes(16, 0));
    stream.insert(stream.end(), e.begin(), e.end());
  }
  constexpr std::size_t kChunk = 1460;
  auto feed_stream = [&] {
    for (std::size_t off = 0; off < stream.size(); off += kChunk) {
      parser.feed(std::span(stream).subspan(off, std::min(kChunk, stream.size() - off)), sink);
    }
  };
  feed_stream();  // warm-up
  messages = 0;
  std::uint64_t bytes = 0;
  const rt::HeapCalls heap_before = rt::thread_heap_calls();
  const double cpu_start = thread_cpu_s();
  const auto t_start = Clock::now();
  const auto mixed_until = t_start + std::chrono::duration<double>(seconds / 2);
  do {
    feed_stream();
    bytes += stream.size();
  } while (Clock::now() < mixed_until);
  const double wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  const double elapsed_s = thread_cpu_s() - cpu_start;
  const rt::HeapCalls heap = rt::thread_heap_calls() - heap_before;

  ParserBenchFigures f;
  f.protocol = "ibeo";
  f.wire_rate_basis = "IBEO Lux 100 Mbit/s Ethernet link: 12.5e6 B/s (the link, not the sensor)";
  f.wire_bytes_per_s = 12.5e6;
  f.decode_bytes_per_s = static_cast<double>(bytes) / elapsed_s;
  f.messages_per_s = static_cast<double>(messages) / elapsed_s;
  f.heap_calls_per_message =
      messages > 0 ? static_cast<double>(heap.total()) / static_cast<double>(messages) : 0;
  f.extra["scan_2000_points_bytes"] = scan.size();
  f.extra["scan_2000_points_us_p50"] = percentile_us(scan_us, 0.50);
  f.extra["scan_2000_points_us_p99"] = percentile_us(scan_us, 0.99);
  f.extra["scan_2000_points_target_us"] = 20;
  f.extra["scans_timed"] = scan_us.size();
  f.extra["mixed_chunk_bytes"] = kChunk;
  f.extra["rates_per"] = "thread CPU second";
  f.extra["mixed_wall_bytes_per_s"] = static_cast<double>(bytes) / wall_s;
  f.extra["alloc_counting_active"] = rt::alloc_counting_active();
  f.extra["parser_errors"] = parser.counters().errors();
  return f;
}

}  // namespace fsae::bench
