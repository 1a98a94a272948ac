#include "drivers/xsens/xsens_params.hpp"

#include <cmath>
#include <stdexcept>

namespace fsae::drivers::xsens {

const config::Section<XsensParams>& xsens_params() {
  using namespace fsae::config;
  using P = XsensParams;
  static const Section<P> section{
      "drivers.xsens",
      {text("mode", &P::mode, "legacy", {"legacy", "mtdata2"},
            "Output protocol: legacy MTData (Mark III, the original car) or MTData2 (mk4+)"),
       real("reply_timeout_s", &P::reply_timeout_s, "s", 0.01, 10.0, 0.5,
            "Time to wait for each configuration reply before resending"),
       integer("attempts", &P::attempts, "", 1, 10, 2,
               "Sends per configuration step before the driver gives up"),
       integer("max_wakeups", &P::max_wakeups, "", 0, 10, 3,
               "WakeUp messages tolerated during one configuration run"),
       // Legacy: period = 115200 / rate, minimum 225 ticks = 512 Hz; mk4: rates dividing 400.
       integer("rate_hz", &P::rate_hz, "Hz", 1, 512, 100, "Output rate of the sensor data"),
       integer("legacy_output_mode", &P::legacy_output_mode, "", 0, 0xFFFF, 0x0006,
               "Legacy SetOutputMode bits (0x0006 = calibrated data + orientation)"),
       integer("legacy_output_settings", &P::legacy_output_settings, "", 0, 0xFFFFFFFF, 0x80000049,
               "Legacy SetOutputSettings bits (0x80000049 = sample counter, matrix, acc/gyr, NED)"),
       text("mtdata2_orientation", &P::mtdata2_orientation, "quaternion",
            {"quaternion", "matrix", "euler", "none"}, "MTData2 orientation output"),
       text("mtdata2_frame", &P::mtdata2_frame, "ned", {"enu", "ned", "nwu"},
            "MTData2 local frame of orientation and free acceleration"),
       text("mtdata2_precision", &P::mtdata2_precision, "float32",
            {"float32", "fixed12_20", "fixed16_32", "float64"}, "MTData2 real-number precision"),
       flag("mtdata2_free_accel", &P::mtdata2_free_accel, false,
            "Also request free acceleration (gravity removed, local frame)"),
       flag("mtdata2_mag", &P::mtdata2_mag, false, "Also request the magnetic field"),
       integer("max_payload_bytes", &P::max_payload_bytes, "B", 16, 2048, 2048,
               "Frames declaring a longer payload are rejected as oversized")}};
  return section;
}

XsensDeviceSetup make_device_setup(const XsensParams& params) {
  XsensDeviceSetup s;
  if (params.mode == "legacy") {
    s.mode = XsensMode::legacy;
    s.legacy.output_mode = static_cast<std::uint16_t>(params.legacy_output_mode);
    s.legacy.output_settings = static_cast<std::uint32_t>(params.legacy_output_settings);
    const auto ticks = legacy_period_ticks(params.rate_hz);
    if (!ticks) {
      throw std::invalid_argument("drivers.xsens.rate_hz: " + std::to_string(params.rate_hz) +
                                  " Hz gives no legacy period (1 to 512 Hz)");
    }
    s.legacy_period_ticks = *ticks;
    return s;
  }
  s.mode = XsensMode::mtdata2;
  if (400 % params.rate_hz != 0) {  // mk4 sensor outputs run at divisors of 400 Hz (§2.6)
    throw std::invalid_argument("drivers.xsens.rate_hz: " + std::to_string(params.rate_hz) +
                                " Hz does not divide 400 Hz, as MTData2 rates must");
  }
  std::uint16_t precision = 0;
  if (params.mtdata2_precision == "fixed12_20") precision = 1;
  if (params.mtdata2_precision == "fixed16_32") precision = 2;
  if (params.mtdata2_precision == "float64") precision = 3;
  std::uint16_t frame = data_id::kEnu;
  if (params.mtdata2_frame == "ned") frame = data_id::kNed;
  if (params.mtdata2_frame == "nwu") frame = data_id::kNwu;
  const auto rate = static_cast<std::uint16_t>(params.rate_hz);
  auto add = [&s](std::uint16_t id, std::uint16_t r) { s.outputs[s.output_count++] = {id, r}; };
  // protocols.md §2.7: counters and status with every packet, sensor data at the rate.
  add(data_id::kPacketCounter, kEveryPacket);
  add(data_id::kSampleTimeFine, kEveryPacket);
  if (params.mtdata2_orientation == "quaternion")
    add(data_id::kQuaternion | frame | precision, rate);
  if (params.mtdata2_orientation == "matrix")
    add(data_id::kRotationMatrix | frame | precision, rate);
  if (params.mtdata2_orientation == "euler") add(data_id::kEulerAngles | frame | precision, rate);
  add(data_id::kAcceleration | precision, rate);
  add(data_id::kRateOfTurn | precision, rate);
  if (params.mtdata2_free_accel) add(data_id::kFreeAcceleration | frame | precision, rate);
  if (params.mtdata2_mag) add(data_id::kMagneticField | precision, rate);
  add(data_id::kStatusWord, kEveryPacket);
  return s;
}

ConfiguratorTiming make_timing(const XsensParams& params) {
  ConfiguratorTiming t;
  t.reply_timeout_ns = static_cast<std::int64_t>(std::llround(params.reply_timeout_s * 1e9));
  t.attempts = params.attempts;
  t.max_wakeups = params.max_wakeups;
  return t;
}

XsensParserConfig make_parser_config(const XsensParams& params) {
  XsensParserConfig c;
  c.legacy.output_mode = static_cast<std::uint16_t>(params.legacy_output_mode);
  c.legacy.output_settings = static_cast<std::uint32_t>(params.legacy_output_settings);
  c.max_payload_bytes = static_cast<std::size_t>(params.max_payload_bytes);
  return c;
}

}  // namespace fsae::drivers::xsens
