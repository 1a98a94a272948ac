// Low-level link benchmark: decodes the Arduino's side of ten seconds of traffic (per 50 ms
// cycle the three ACKs of S, B, A; every 500 ms a status block; an occasional ER3) over and
// over, and times the host's command encoder. Wire basis: 115200 baud 8N1 = 11520 B/s
// (Serial.begin(115200, SERIAL_8N1) in Low_Level_Code.ino).
#include <chrono>
#include <cstdint>
#include <random>
#include <span>
#include <string>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "parser_bench.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::bench {
namespace {

using Clock = std::chrono::steady_clock;

std::string make_stream() {
  std::mt19937 rng(20131018);  // fixed seed: the firmware's version date
  std::uniform_int_distribution<int> steer(-128, 127);
  std::uniform_int_distribution<int> pedal(-255, 255);
  std::string s = "Finished booting\n";
  for (int cycle = 0; cycle < 200; ++cycle) {  // 200 x 50 ms = 10 s
    const int p = pedal(rng);
    s += "ACKS" + std::to_string(steer(rng)) + "\n";
    s += "ACKB" + std::to_string(p < 0 ? -p : 0) + "\n";
    s += "ACKA" + std::to_string(p > 0 ? p : 0) + "\n";
    if (cycle % 10 == 9) {
      s += "Servo value: 2010.  Accelerate value: " + std::to_string(50 + (p > 0 ? p / 2 : 0)) +
           ".  Servo on: 0\nSteer target: " + std::to_string(509 + steer(rng)) +
           ".  Steer value: 507.  Steering PWM: -10.\nEmergency brake: 0\n\n";
    }
    if (cycle % 100 == 99) s += "ER3\n";
  }
  return s;
}

}  // namespace

ParserBenchFigures bench_lowlevel(double seconds) {
  const std::string stream = make_stream();
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(stream.data()),
                                            stream.size());
  std::uint64_t messages = 0;
  auto sink = [&](const auto&) { ++messages; };
  drivers::lowlevel::Parser parser;
  parser.feed(bytes, sink);  // warm-up
  messages = 0;

  const auto heap_before = rt::thread_heap_calls();
  std::uint64_t decoded_bytes = 0;
  const auto start = Clock::now();
  const auto budget = std::chrono::duration<double>(seconds);
  Clock::time_point now = start;
  do {
    for (int i = 0; i < 16; ++i) parser.feed(bytes, sink);
    decoded_bytes += 16 * bytes.size();
    now = Clock::now();
  } while (now - start < budget);
  const double decode_s = std::chrono::duration<double>(now - start).count();
  const auto heap_calls = (rt::thread_heap_calls() - heap_before).total();

  // Encoder: whole command frames ("S..\nB..\nA..\n", 3 lines each) into a fixed buffer.
  char out[drivers::lowlevel::kMaxFrameBytes];
  std::uint64_t frames = 0;
  std::uint64_t encoded_bytes = 0;
  const auto encode_start = Clock::now();
  Clock::time_point encode_now = encode_start;
  do {
    for (int i = 0; i < 4096; ++i, ++frames) {
      const int v = static_cast<int>(frames & 0xff);
      encoded_bytes += drivers::lowlevel::encode_frame({v - 128, v, 0}, out).size;
    }
    encode_now = Clock::now();
  } while (encode_now - encode_start < budget / 4);
  const double encode_s = std::chrono::duration<double>(encode_now - encode_start).count();

  ParserBenchFigures f;
  f.protocol = "lowlevel";
  f.wire_rate_basis = "115200 baud 8N1 (Arduino Uno serial)";
  f.wire_bytes_per_s = 11520.0;
  f.decode_bytes_per_s = static_cast<double>(decoded_bytes) / decode_s;
  f.messages_per_s = static_cast<double>(messages) / decode_s;
  f.heap_calls_per_message =
      messages > 0 ? static_cast<double>(heap_calls) / static_cast<double>(messages) : 0.0;
  f.extra = {{"encoder_lines_per_s", 3.0 * static_cast<double>(frames) / encode_s},
             {"encoder_bytes_per_s", static_cast<double>(encoded_bytes) / encode_s},
             {"stream_bytes", stream.size()},
             {"heap_counting_active", rt::alloc_counting_active()}};
  return f;
}

}  // namespace fsae::bench
