// Fuzz target for the low-level link parser and decoder: any bytes, split at a point chosen by
// the input, must never crash, and the parser's counters must account for every byte.
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/stream_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  fsae::drivers::lowlevel::Parser parser;
  std::uint64_t events = 0;
  auto sink = [&](const auto&) { ++events; };
  const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  parser.feed(input.first(cut), sink);
  parser.feed(input.subspan(cut), sink);
  parser.finish(sink);
  if (parser.counters().bytes != size) __builtin_trap();
  // At most two events per line (a finished status block, then the line), plus finish().
  if (events > 2 * size + 1) __builtin_trap();

  auto decoder = fsae::drivers::make_lowlevel_decoder();
  decoder->feed(input, [](const nlohmann::ordered_json& j) { (void)j.dump(); });
  return 0;
}
