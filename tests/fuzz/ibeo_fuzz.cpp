// libFuzzer target for the IBEO Lux parser. The input is fed in pieces whose sizes come from the
// input's first byte, so split frames are explored too; a small payload limit makes oversized
// frames reachable. Checks the invariants a sanitizer cannot see.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/stream_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fsae::drivers::ibeo;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64U;
  const std::span<const std::uint8_t> input(data + 1, size - 1);

  IbeoParser parser(4096);  // a fresh parser per input keeps every crash reproducible
  std::uint64_t messages = 0;
  auto sink = [&](const auto& message) {
    ++messages;
    if constexpr (requires { message.point_count; }) {
      if (message.point_count > kScanPointCapacity) std::abort();
    }
    if constexpr (requires { message.object_count; }) {
      if (message.object_count > kObjectCapacity) std::abort();
      for (std::uint32_t i = 0; i < message.object_count; ++i) {
        if (message.objects[i].contour_count > kMaxContourPoints) std::abort();
      }
    }
  };
  for (std::size_t off = 0; off < input.size(); off += chunk) {
    parser.feed(input.subspan(off, std::min(chunk, input.size() - off)), sink);
    if (parser.pending_bytes() > 24 + parser.max_payload_bytes()) std::abort();
  }
  if (parser.counters().bytes != input.size()) std::abort();

  // The JSON decoder on the whole input at once.
  auto decoder = fsae::drivers::make_ibeo_decoder();
  decoder->feed(input, [](const nlohmann::ordered_json& j) {
    if (!j.contains("type")) std::abort();
  });
  return 0;
}
