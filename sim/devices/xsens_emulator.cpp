#include "sim/devices/xsens_emulator.hpp"

#include <algorithm>
#include <cmath>

#include "sim/devices/xbus_writer.hpp"

namespace fsae::sim {
namespace {

namespace xs = drivers::xsens;
namespace mid = drivers::xsens::mid;
using Mat = std::array<double, 9>;  // row-major

constexpr double kGravity = 9.81;
constexpr double kDeg = M_PI / 180.0;
constexpr std::uint8_t kErrInvalidPeriod = 3;
constexpr std::uint8_t kErrInvalidMessage = 4;
constexpr std::uint8_t kErrInvalidParameter = 33;

std::int64_t ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}

Mat mul(const Mat& a, const Mat& b) {
  Mat r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    }
  }
  return r;
}

std::array<double, 3> rotate(const Mat& m, const std::array<double, 3>& v, bool transpose = false) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) r[i] += (transpose ? m[3 * k + i] : m[3 * i + k]) * v[k];
  }
  return r;
}

// ENU to the local frame a data ID or legacy setting asks for.
Mat local_from_enu(xs::CoordinateFrame frame) {
  switch (frame) {
    case xs::CoordinateFrame::ned:
      return {0, 1, 0, 1, 0, 0, 0, 0, -1};
    case xs::CoordinateFrame::nwu:
      return {0, 1, 0, -1, 0, 0, 0, 0, 1};
    default:
      return {1, 0, 0, 0, 1, 0, 0, 0, 1};
  }
}

// Body x forward, y left, z up: R = Rz(yaw) Ry(pitch) Rx(roll).
Mat enu_from_body(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  return {cy * cp,
          cy * sp * sr - sy * cr,
          cy * sp * cr + sy * sr,
          sy * cp,
          sy * sp * sr + cy * cr,
          sy * sp * cr - cy * sr,
          -sp,
          cp * sr,
          cp * cr};
}

std::array<double, 3> euler_deg(const Mat& r) {  // roll, pitch, yaw (Z-Y'-X'')
  return {std::atan2(r[7], r[8]) / kDeg, -std::asin(std::clamp(r[6], -1.0, 1.0)) / kDeg,
          std::atan2(r[3], r[0]) / kDeg};
}

std::array<double, 4> quaternion(const Mat& r) {  // q0 real first; Shepperd's branch choice
  const double tr = r[0] + r[4] + r[8];
  std::array<double, 4> q{};
  if (tr > 0) {
    const double s = 2 * std::sqrt(tr + 1);
    q = {0.25 * s, (r[7] - r[5]) / s, (r[2] - r[6]) / s, (r[3] - r[1]) / s};
  } else if (r[0] > r[4] && r[0] > r[8]) {
    const double s = 2 * std::sqrt(1 + r[0] - r[4] - r[8]);
    q = {(r[7] - r[5]) / s, 0.25 * s, (r[1] + r[3]) / s, (r[2] + r[6]) / s};
  } else if (r[4] > r[8]) {
    const double s = 2 * std::sqrt(1 + r[4] - r[0] - r[8]);
    q = {(r[2] - r[6]) / s, (r[1] + r[3]) / s, 0.25 * s, (r[5] + r[7]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + r[8] - r[0] - r[4]);
    q = {(r[3] - r[1]) / s, (r[2] + r[6]) / s, (r[5] + r[7]) / s, 0.25 * s};
  }
  return q;
}

xs::CoordinateFrame frame_of_id(std::uint16_t id) {
  switch (id & xs::data_id::kFrameMask) {
    case xs::data_id::kNed:
      return xs::CoordinateFrame::ned;
    case xs::data_id::kNwu:
      return xs::CoordinateFrame::nwu;
    default:
      return xs::CoordinateFrame::enu;
  }
}

bool known_output(std::uint16_t type) {
  namespace d = xs::data_id;
  switch (type) {
    case d::kTemperature:
    case d::kPacketCounter:
    case d::kSampleTimeFine:
    case d::kQuaternion:
    case d::kRotationMatrix:
    case d::kEulerAngles:
    case d::kAcceleration:
    case d::kFreeAcceleration:
    case d::kRateOfTurn:
    case d::kMagneticField:
    case d::kStatusByte:
    case d::kStatusWord:
      return true;
    default:
      return false;
  }
}

}  // namespace

const config::Section<XsensImuParams>& xsens_imu_section() {
  using P = XsensImuParams;
  using config::integer;
  using config::real;
  using config::text;
  // Noise: a legacy MTi's datasheet order of magnitude (gyro ~0.05 deg/s/rtHz, accelerometer
  // ~0.002 m/s^2/rtHz). Heading: the paper measured a 2.6 deg mean deviation of the IMU
  // heading over a trip; for a Gaussian the mean absolute deviation is sigma * sqrt(2 / pi),
  // so sigma = 2.6 / 0.798 = 3.26 deg. tests/sim/xsens_emulator_test.cpp checks 2.6 deg.
  static const config::Section<P> section{
      "imu",
      {
          text("model", &P::model, "legacy", {"legacy", "mk4"},
               "legacy: Mark III (MTData, refuses SetOutputConfiguration); mk4: MTData2 too"),
          integer("device_id", &P::device_id, "", 0, 0xFFFFFFFF, 0x00500123,
                  "DeviceID answered to ReqDID"),
          real("boot_s", &P::boot_s, "s", 0, 5, 0.1, "Power-up to WakeUp"),
          real("wakeup_window_s", &P::wakeup_window_s, "s", 0.05, 5, 0.5,
               "A WakeUpAck within this keeps the device in config state"),
          real("gyro_noise_dps_rthz", &P::gyro_noise_dps_rthz, "deg/s/rtHz", 0, 10, 0.05,
               "Gyro white noise density"),
          real("gyro_bias_sigma_dps", &P::gyro_bias_sigma_dps, "deg/s", 0, 10, 0.1,
               "Gyro turn-on bias, per axis"),
          real("gyro_bias_walk_dps_rts", &P::gyro_bias_walk_dps_rts, "deg/s/rts", 0, 1, 0.002,
               "Gyro bias random walk density"),
          real("accel_noise_mps2_rthz", &P::accel_noise_mps2_rthz, "m/s^2/rtHz", 0, 10, 0.002,
               "Accelerometer white noise density"),
          real("accel_bias_sigma_mps2", &P::accel_bias_sigma_mps2, "m/s^2", 0, 10, 0.05,
               "Accelerometer turn-on bias, per axis"),
          real("accel_bias_walk_mps2_rts", &P::accel_bias_walk_mps2_rts, "m/s^2/rts", 0, 1, 0.002,
               "Accelerometer bias random walk density"),
          real("heading_wander_sigma_deg", &P::heading_wander_sigma_deg, "deg", 0, 90, 3.26,
               "Heading error from magnetic disturbance, stationary sigma (paper: 2.6 deg mean)"),
          real("heading_wander_tau_s", &P::heading_wander_tau_s, "s", 0, 10000, 30,
               "Correlation time of the heading wander"),
          real("magnetic_inclination_deg", &P::magnetic_inclination_deg, "deg", -90, 90, -66,
               "Field inclination (Perth about -66: the field points up)"),
          real("temperature_degc", &P::temperature_degc, "degC", -40, 85, 30,
               "Reported temperature"),
      }};
  return section;
}

XsensEmulator::XsensEmulator(const XsensImuParams& params, std::uint64_t seed)
    : p_(params),
      rng_(seed),
      wander_(params.heading_wander_sigma_deg * kDeg, params.heading_wander_tau_s) {
  for (auto& b : gyro_bias_) b = gaussian(rng_, p_.gyro_bias_sigma_dps * kDeg);
  for (auto& b : accel_bias_) b = gaussian(rng_, p_.accel_bias_sigma_mps2);
  wander_.reset(rng_);
}

double XsensEmulator::sample_rate_hz() const {
  if (!mtdata2_) return xs::kLegacyPeriodTickHz / period_ticks_;
  double rate = 0;
  for (const auto& o : outputs_) {
    if (o.rate_hz != xs::kEveryPacket && o.rate_hz != 0) rate = std::max(rate, double(o.rate_hz));
  }
  return rate > 0 ? rate : 100.0;
}

void XsensEmulator::power_on(std::int64_t now_ns) {
  state_ = State::booting;
  state_since_ns_ = now_ns;
  framer_ = xs::XbusFramer{};
}

void XsensEmulator::reply(std::uint8_t m, const std::string& payload) {
  xbus::append_frame(replies_, m, payload);
}

void XsensEmulator::error(std::uint8_t code) {
  ++counters_.errors_sent;
  reply(mid::kError, std::string(1, static_cast<char>(code)));
}

void XsensEmulator::start_measurement(std::int64_t now_ns) {
  state_ = State::measurement;
  const auto period = static_cast<std::int64_t>(1e9 / sample_rate_hz());
  next_sample_ns_ = now_ns + period;
  last_sample_ns_ = now_ns;
}

void XsensEmulator::receive(std::span<const std::uint8_t> bytes, std::int64_t now_ns) {
  if (state_ == State::off || state_ == State::booting) return;
  framer_.feed(
      bytes, [&](const xs::XbusFrame& f) { handle(f.mid, f.payload, now_ns); },
      [&](const xs::ParseError&) { ++counters_.bad_frames; });
}

void XsensEmulator::handle(std::uint8_t m, std::span<const std::uint8_t> d, std::int64_t now_ns) {
  ++counters_.commands;
  const auto be16 = [&](std::size_t i) { return static_cast<std::uint16_t>(d[i] << 8 | d[i + 1]); };
  if (m == mid::kWakeUpAck) {
    if (state_ == State::wakeup) state_ = State::config;
    return;
  }
  if (state_ == State::wakeup) state_ = State::config;  // any command inside the window
  if (m == mid::kGoToConfig) {
    state_ = State::config;
    return reply(mid::ack(m));
  }
  if (m == mid::kReset) {
    reply(mid::ack(m));
    return power_on(now_ns);
  }
  if (state_ == State::measurement) {
    if (m == mid::kResetOrientation) return reply(mid::ack(m));
    return error(kErrInvalidMessage);  // configuration needs config state
  }
  std::string p;
  switch (m) {
    case mid::kReqDid:
      xbus::put_u32(p, static_cast<std::uint32_t>(p_.device_id));
      return reply(mid::kDeviceId, p);
    case mid::kReqProductCode:
      return reply(mid::ack(m), p_.model == "mk4" ? "MTi-300-2A8G4" : "MTi-28A53G35");
    case mid::kReqFwRev:
      return reply(mid::ack(m), std::string("\x02\x03\x01", 3));
    case mid::kSetOutputMode: {
      if (d.size() != 2) return error(kErrInvalidParameter);
      const auto mode = be16(0);
      if (mode & xs::legacy_mode::kRaw) return error(kErrInvalidParameter);
      legacy_.output_mode = mode;
      mtdata2_ = false;
      return reply(mid::ack(m));
    }
    case mid::kSetOutputSettings: {
      if (d.size() != 4) return error(kErrInvalidParameter);
      const std::uint32_t s = static_cast<std::uint32_t>(be16(0)) << 16 | be16(2);
      if ((s & xs::legacy_settings::kOrientationMask) == 0xC ||
          (s & xs::legacy_settings::kFormatMask) == 0x300) {
        return error(kErrInvalidParameter);
      }
      legacy_.output_settings = s;
      mtdata2_ = false;
      return reply(mid::ack(m));
    }
    case mid::kSetPeriod:
      if (d.size() != 2) return error(kErrInvalidParameter);
      if (be16(0) < xs::kLegacyMinPeriodTicks) return error(kErrInvalidPeriod);
      period_ticks_ = be16(0);
      return reply(mid::ack(m));
    case mid::kSetOutputSkipFactor:
    case mid::kSetBaudrate:
    case mid::kSetFilterProfile:
      return reply(mid::ack(m));
    case mid::kSetOutputConfiguration: {
      if (p_.model != "mk4") return error(kErrInvalidMessage);  // Mark III behaviour
      if (d.size() % 4 != 0 || d.size() / 4 > xs::kMaxOutputs) return error(kErrInvalidParameter);
      std::vector<xs::OutputRequest> outs;
      for (std::size_t i = 0; i < d.size(); i += 4) {
        const xs::OutputRequest o{be16(i), be16(i + 2)};
        const bool every = o.rate_hz == 0 || o.rate_hz == xs::kEveryPacket;
        if (!known_output(o.data_id & xs::data_id::kTypeMask)) return error(kErrInvalidParameter);
        if (!every && (o.rate_hz > 400 || 400 % o.rate_hz != 0)) return error(kErrInvalidParameter);
        outs.push_back(o);
        xbus::put_u16(p, o.data_id);
        xbus::put_u16(p, o.rate_hz);
      }
      outputs_ = std::move(outs);
      mtdata2_ = true;
      return reply(mid::ack(m), p);
    }
    case mid::kGoToMeasurement:
      reply(mid::ack(m));
      return start_measurement(now_ns);
    default:
      return error(kErrInvalidMessage);
  }
}

void XsensEmulator::poll(std::int64_t now_ns, const TruthHistory& truth, std::string& out) {
  if (state_ == State::booting && now_ns - state_since_ns_ >= ns(p_.boot_s)) {
    state_ = State::wakeup;
    state_since_ns_ = now_ns;
    xbus::append_frame(out, mid::kWakeUp, {});
  }
  if (state_ == State::wakeup && now_ns - state_since_ns_ >= ns(p_.wakeup_window_s)) {
    start_measurement(now_ns);  // nobody answered: measure with the stored configuration
  }
  out += replies_;
  replies_.clear();
  if (state_ != State::measurement || truth.empty()) return;
  const auto period = static_cast<std::int64_t>(1e9 / sample_rate_hz());
  while (next_sample_ns_ <= now_ns) {
    const double dt = static_cast<double>(next_sample_ns_ - last_sample_ns_) * 1e-9;
    last_sample_ns_ = next_sample_ns_;
    sample(truth.at_or_before(next_sample_ns_), dt, out);
    next_sample_ns_ += period;
  }
}

void XsensEmulator::sample(const Truth& t, double dt_s, std::string& out) {
  const double rate = sample_rate_hz();
  for (auto& b : gyro_bias_)
    b += gaussian(rng_, p_.gyro_bias_walk_dps_rts * kDeg * std::sqrt(dt_s));
  for (auto& b : accel_bias_) b += gaussian(rng_, p_.accel_bias_walk_mps2_rts * std::sqrt(dt_s));
  wander_.step(rng_, dt_s);
  r_enu_s_ = enu_from_body(t.yaw_rad + wander_.value(), t.pitch_rad, t.roll_rad);
  const Mat true_r = enu_from_body(t.yaw_rad, t.pitch_rad, t.roll_rad);
  const double gyro_sigma = p_.gyro_noise_dps_rthz * kDeg * std::sqrt(rate);
  const double accel_sigma = p_.accel_noise_mps2_rthz * std::sqrt(rate);
  const std::array<double, 3> rates{0, 0, t.yaw_rate_radps};
  const auto g_s = rotate(true_r, {0, 0, kGravity}, true);
  for (int i = 0; i < 3; ++i) {
    gyro_[i] = rates[i] + gyro_bias_[i] + gaussian(rng_, gyro_sigma);
    const double motion = i == 0 ? t.ax_body_mps2 : i == 1 ? t.ay_body_mps2 : 0.0;
    accel_[i] = motion + g_s[i] + accel_bias_[i] + gaussian(rng_, accel_sigma);
  }
  free_accel_enu_ = rotate(true_r, {t.ax_body_mps2, t.ay_body_mps2, 0});
  const double inc = p_.magnetic_inclination_deg * kDeg;
  // The magnetometer sees the field in the disturbed orientation, so it agrees with it.
  mag_ = rotate(r_enu_s_, {0, std::cos(inc), -std::sin(inc)}, true);
  std::string payload;
  if (mtdata2_) {
    mtdata2_payload(payload);
    xbus::append_frame(out, mid::kMtData2, payload);
  } else {
    legacy_payload(payload);
    xbus::append_frame(out, mid::kMtData, payload);
  }
  ++sample_index_;
  ++counters_.samples;
}

void XsensEmulator::legacy_payload(std::string& p) const {
  namespace m = xs::legacy_mode;
  namespace s = xs::legacy_settings;
  const auto mode = legacy_.output_mode;
  const auto set = legacy_.output_settings;
  const auto prec = static_cast<xs::Precision>((set & s::kFormatMask) >> 8);
  const auto frame = (set & s::kNed) ? xs::CoordinateFrame::ned : xs::CoordinateFrame::nwu;
  const auto put3 = [&](const std::array<double, 3>& v) {
    for (double x : v) xbus::put_real(p, x, prec);
  };
  const Mat r = mul(local_from_enu(frame), r_enu_s_);
  if (mode & m::kTemperature) xbus::put_real(p, p_.temperature_degc, prec);
  if (mode & m::kCalibrated) {
    if (!(set & s::kNoAcc)) put3(accel_);
    if (!(set & s::kNoGyr)) put3(gyro_);
    if (!(set & s::kNoMag)) put3(mag_);
  }
  if (mode & m::kOrientation) {
    switch (set & s::kOrientationMask) {
      case s::kQuaternion:
        for (double x : quaternion(r)) xbus::put_real(p, x, prec);
        break;
      case s::kEuler:
        put3(euler_deg(r));
        break;
      default:  // matrix, column-major on the wire
        for (int c = 0; c < 3; ++c) {
          for (int row = 0; row < 3; ++row) xbus::put_real(p, r[3 * row + c], prec);
        }
    }
  }
  if (mode & m::kAuxiliary) {  // no analogue inputs fitted: zeros
    if (!(set & s::kNoAin1)) xbus::put_u16(p, 0);
    if (!(set & s::kNoAin2)) xbus::put_u16(p, 0);
  }
  if (mode & m::kPosition) put3({0, 0, 0});  // no GPS in this unit
  if (mode & m::kVelocity) put3({0, 0, 0});
  if (mode & m::kStatus) xbus::put_u8(p, 0x07);  // self-test, XKF valid, GPS fix bits
  if (set & s::kSampleCounter) xbus::put_u16(p, static_cast<std::uint16_t>(sample_index_));
  if (set & s::kUtc) p.append(12, '\0');
}

void XsensEmulator::mtdata2_payload(std::string& p) const {
  namespace d = xs::data_id;
  const double rate = sample_rate_hz();
  for (const auto& o : outputs_) {
    const bool every = o.rate_hz == 0 || o.rate_hz == xs::kEveryPacket;
    if (!every) {
      const auto divisor = static_cast<std::uint64_t>(std::max(1.0, std::round(rate / o.rate_hz)));
      if (sample_index_ % divisor != 0) continue;
    }
    const auto prec = static_cast<xs::Precision>(o.data_id & d::kPrecisionMask);
    const Mat r = mul(local_from_enu(frame_of_id(o.data_id)), r_enu_s_);
    std::string v;
    const auto put3 = [&](const std::array<double, 3>& x) {
      for (double e : x) xbus::put_real(v, e, prec);
    };
    switch (o.data_id & d::kTypeMask) {
      case d::kTemperature:
        xbus::put_real(v, p_.temperature_degc, prec);
        break;
      case d::kPacketCounter:
        xbus::put_u16(v, static_cast<std::uint16_t>(sample_index_));
        break;
      case d::kSampleTimeFine:
        xbus::put_u32(v, static_cast<std::uint32_t>(last_sample_ns_ / 100'000));  // 10 kHz
        break;
      case d::kQuaternion:
        for (double x : quaternion(r)) xbus::put_real(v, x, prec);
        break;
      case d::kRotationMatrix:
        for (int c = 0; c < 3; ++c) {
          for (int row = 0; row < 3; ++row) xbus::put_real(v, r[3 * row + c], prec);
        }
        break;
      case d::kEulerAngles:
        put3(euler_deg(r));
        break;
      case d::kAcceleration:
        put3(accel_);
        break;
      case d::kFreeAcceleration:
        put3(rotate(local_from_enu(frame_of_id(o.data_id)), free_accel_enu_));
        break;
      case d::kRateOfTurn:
        put3(gyro_);
        break;
      case d::kMagneticField:
        put3(mag_);
        break;
      case d::kStatusByte:
        xbus::put_u8(v, 0x03);
        break;
      case d::kStatusWord:
        xbus::put_u32(v, 0x00000003);  // self-test and filter valid
        break;
      default:
        continue;
    }
    xbus::put_u16(p, o.data_id);
    xbus::put_u8(p, static_cast<std::uint8_t>(v.size()));
    p += v;
  }
}

}  // namespace fsae::sim
