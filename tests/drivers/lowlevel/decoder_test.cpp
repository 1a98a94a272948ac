// fsae-decode's JSON for the low-level link.
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "drivers/stream_decoder.hpp"

namespace fsae::drivers {
namespace {

std::vector<nlohmann::ordered_json> decode(std::string_view s) {
  auto decoder = make_lowlevel_decoder();
  std::vector<nlohmann::ordered_json> out;
  decoder->feed({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()},
                [&](const nlohmann::ordered_json& j) { out.push_back(j); });
  return out;
}

TEST(LowLevelDecoder, JsonLines) {
  const auto out = decode(
      "ACKS-45\nER5\nFinished booting\nENA:0\nER9\n"
      "Servo value: 2010.  Accelerate value: 50.  Servo on: 0\nEmergency brake: 0\n\n");
  ASSERT_EQ(out.size(), 6U);
  EXPECT_EQ(out[0].dump(), R"({"type":"ACK","command":"S","value":-45})");
  EXPECT_EQ(out[1].dump(),
            R"({"type":"ER","code":5,"meaning":"no new command within the timeout"})");
  EXPECT_EQ(out[2].dump(), R"({"type":"boot"})");
  EXPECT_EQ(out[3].dump(), R"({"type":"unknown","text":"ENA:0"})");
  EXPECT_EQ(out[4].dump(),
            R"j({"type":"error","reason":"bad ER line (expected ER0..ER6)","offset":35})j");
  EXPECT_EQ(out[5].dump(), R"({"type":"status","brake_servo_us":2010,"throttle_pwm_raw":50,)"
                           R"("brake_servo_on":false,"emergency_brake":false,"lines":2})");
}

TEST(LowLevelDecoder, CountersAreExposed) {
  auto decoder = make_lowlevel_decoder();
  const std::string_view s = "ACKA1\nxyz\n";
  decoder->feed({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()},
                [](const nlohmann::ordered_json&) {});
  EXPECT_EQ(decoder->counters().frames, 1U);
  EXPECT_EQ(decoder->counters().unknown, 1U);
  EXPECT_EQ(decoder->counters().bytes, s.size());
}

}  // namespace
}  // namespace fsae::drivers
