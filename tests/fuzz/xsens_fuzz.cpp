// Fuzz target for the Xsens parser, the configurator fed by it, and the JSON decoder.
// The first input byte picks the chunk size, so split frames are explored too.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_decoder.hpp"
#include "drivers/xsens/xsens_parser.hpp"

namespace {

using namespace fsae::drivers::xsens;

struct Sink {
  XsensConfigurator* configurator;
  std::int64_t* now_ns;
  std::uint64_t* events;
  void operator()(const XsensData&) const { ++*events; }
  void operator()(const XsensReply& r) const {
    ++*events;
    configurator->on_reply(r, *now_ns);
    while (configurator->poll(*now_ns)) {
    }
  }
  void operator()(const ParseError&) const { ++*events; }
};

XsensDeviceSetup mtdata2_setup() {
  XsensDeviceSetup s;
  s.mode = XsensMode::mtdata2;
  s.outputs[0] = {data_id::kPacketCounter, kEveryPacket};
  s.outputs[1] = {0x2014, 100};
  s.output_count = 2;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);

  XsensParserConfig quaternion_legacy;
  quaternion_legacy.legacy = {0x0807, 0x00000001};
  quaternion_legacy.max_payload_bytes = 300;
  XsensParser parsers[] = {XsensParser{}, XsensParser{quaternion_legacy}};
  XsensConfigurator configurators[] = {XsensConfigurator({}, {}),
                                       XsensConfigurator(mtdata2_setup(), {})};
  std::int64_t now_ns = 0;
  std::uint64_t events = 0;
  for (int k = 0; k < 2; ++k) {
    configurators[k].start(0);
    while (configurators[k].poll(0)) {
    }
    for (std::size_t i = 0; i < bytes.size(); i += chunk) {
      now_ns += 100'000'000;  // 0.1 s per chunk: timeouts and retries happen too
      parsers[k].feed(bytes.subspan(i, std::min(chunk, bytes.size() - i)),
                      Sink{&configurators[k], &now_ns, &events});
      while (configurators[k].poll(now_ns)) {
      }
    }
    const auto c = parsers[k].counters();
    if (c.bytes != bytes.size() || c.discarded_bytes > c.bytes) std::abort();
  }

  auto decoder = fsae::drivers::make_xsens_decoder();
  std::uint64_t lines = 0;
  decoder->feed(bytes, [&lines](const nlohmann::ordered_json& j) { lines += j.size() > 0; });
  // The decoder runs the default parser over the same stream: it must agree with parsers[0].
  if (decoder->counters().frames != parsers[0].counters().frames) std::abort();
  (void)events;
  return 0;
}
