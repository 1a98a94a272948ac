// bench_xsens: MTData2 frames in the layout §2.7 suggests (packet counter, sample time fine,
// quaternion, acceleration, rate of turn, magnetic field, status word; 88-byte frames),
// decoded repeatedly from memory, then the original car's 67-byte legacy frames.
// Wire basis: the MTi's fastest baud, 921600 8N1 = 92160 B/s (protocols.md §2.2 baud codes).
#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "drivers/xsens/xsens_parser.hpp"
#include "rt/alloc_guard.hpp"
#include "tests/bench/parsers/parser_bench.hpp"

namespace fsae::bench {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;
namespace xs = fsae::drivers::xsens;

void put16(Bytes& b, std::uint32_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v));
}
void put32(Bytes& b, std::uint32_t v) {
  put16(b, v >> 16);
  put16(b, v & 0xFFFF);
}
void put_f32(Bytes& b, float v) {
  put32(b, std::bit_cast<std::uint32_t>(v));
}

void append_frame(Bytes& out, std::uint8_t mid, const Bytes& payload) {
  const std::size_t start = out.size();
  out.insert(out.end(), {0xFA, 0xFF, mid, static_cast<std::uint8_t>(payload.size())});
  out.insert(out.end(), payload.begin(), payload.end());
  unsigned sum = 0;
  for (std::size_t i = start + 1; i < out.size(); ++i) sum += out[i];
  out.push_back(static_cast<std::uint8_t>(0x100 - (sum & 0xFF)));
}

Bytes mtdata2_stream(std::size_t frames, std::mt19937& rng, std::size_t& frame_bytes) {
  std::uniform_real_distribution<float> u(-10.0F, 10.0F);
  Bytes out;
  for (std::size_t n = 0; n < frames; ++n) {
    Bytes p;
    auto packet = [&p](std::uint16_t id, std::uint8_t size) {
      put16(p, id);
      p.push_back(size);
    };
    packet(0x1020, 2), put16(p, static_cast<std::uint32_t>(n & 0xFFFF));
    packet(0x1060, 4), put32(p, static_cast<std::uint32_t>(n * 100));
    packet(0x2014, 16);
    for (int i = 0; i < 4; ++i) put_f32(p, u(rng) / 10.0F);
    for (const std::uint16_t id :
         {std::uint16_t{0x4020}, std::uint16_t{0x8020}, std::uint16_t{0xC020}}) {
      packet(id, 12);
      for (int i = 0; i < 3; ++i) put_f32(p, u(rng));
    }
    packet(0xE020, 4), put32(p, 0x3);
    const std::size_t before = out.size();
    append_frame(out, 0x36, p);
    frame_bytes = out.size() - before;
  }
  return out;
}

Bytes legacy_stream(std::size_t frames, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-10.0F, 10.0F);
  Bytes out;
  for (std::size_t n = 0; n < frames; ++n) {
    Bytes p;
    for (int i = 0; i < 15; ++i) put_f32(p, u(rng));
    put16(p, static_cast<std::uint32_t>(n & 0xFFFF));
    append_frame(out, 0x32, p);  // 67 bytes
  }
  return out;
}

struct Counted {
  std::uint64_t messages = 0;
  double checksum = 0;  // keeps the decode from being optimised away
};

// Feeds `stream` in 256-byte reads (a serial read's typical size) until `seconds` pass.
double run(xs::XsensParser& parser, const Bytes& stream, double seconds, Counted& counted,
           std::uint64_t& bytes_fed) {
  auto sink = [&counted](const auto& m) {
    using T = std::decay_t<decltype(m)>;
    if constexpr (std::is_same_v<T, xs::XsensData>) {
      ++counted.messages;
      counted.checksum += m.accel_mps2[0];
    }
  };
  const auto start = Clock::now();
  double elapsed = 0;
  do {
    const std::span<const std::uint8_t> s(stream);
    for (std::size_t i = 0; i < s.size(); i += 256) {
      parser.feed(s.subspan(i, std::min<std::size_t>(256, s.size() - i)), sink);
    }
    bytes_fed += s.size();
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return elapsed;
}

}  // namespace

ParserBenchFigures bench_xsens(double seconds) {
  std::mt19937 rng(20261214);  // fixed seed: the same stream every run
  std::size_t frame_bytes = 0;
  const Bytes m2 = mtdata2_stream(2000, rng, frame_bytes);
  const Bytes legacy = legacy_stream(2000, rng);

  xs::XsensParser parser;
  Counted warm;
  std::uint64_t warm_bytes = 0;
  run(parser, m2, 0.0, warm, warm_bytes);  // warm-up: one pass

  Counted counted;
  std::uint64_t bytes = 0;
  const rt::HeapCalls heap_before = rt::thread_heap_calls();
  const double elapsed = run(parser, m2, seconds * 0.75, counted, bytes);
  const rt::HeapCalls heap = rt::thread_heap_calls() - heap_before;

  xs::XsensParser legacy_parser;  // the original car's layout by default
  Counted legacy_counted;
  std::uint64_t legacy_bytes = 0;
  const double legacy_elapsed =
      run(legacy_parser, legacy, seconds * 0.25, legacy_counted, legacy_bytes);

  ParserBenchFigures f;
  f.protocol = "xsens";
  f.wire_rate_basis =
      "921600 baud 8N1 (MTi maximum), MTData2 " + std::to_string(frame_bytes) + " B frames";
  f.wire_bytes_per_s = 92160;
  f.decode_bytes_per_s = static_cast<double>(bytes) / elapsed;
  f.messages_per_s = static_cast<double>(counted.messages) / elapsed;
  f.heap_calls_per_message =
      counted.messages ? static_cast<double>(heap.total()) / static_cast<double>(counted.messages)
                       : 0;
  f.extra["mtdata2_frame_bytes"] = frame_bytes;
  f.extra["mtdata2_wire_frames_per_s"] = 92160.0 / static_cast<double>(frame_bytes);
  f.extra["legacy_67B_frames_per_s"] =
      static_cast<double>(legacy_counted.messages) / legacy_elapsed;
  f.extra["legacy_decode_bytes_per_s"] = static_cast<double>(legacy_bytes) / legacy_elapsed;
  f.extra["alloc_counting_active"] = rt::alloc_counting_active();
  f.extra["checksum"] = counted.checksum + legacy_counted.checksum;
  f.extra["errors"] = parser.counters().errors() + legacy_parser.counters().errors();
  return f;
}

}  // namespace fsae::bench
