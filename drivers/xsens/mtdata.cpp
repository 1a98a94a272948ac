#include "drivers/xsens/mtdata.hpp"

#include <bit>

#include "drivers/byte_order.hpp"

namespace fsae::drivers::xsens {
namespace {

template <std::size_t N>
void read_vector(const std::uint8_t* p, Precision precision, std::array<double, N>& out) noexcept {
  const std::size_t w = value_bytes(precision);
  for (std::size_t i = 0; i < N; ++i) out[i] = read_real(p + i * w, precision);
}

// Wire order is column-major (protocols.md §2.5: (a, b, c) is the first column of R_LS);
// memory order is row-major.
void read_matrix(const std::uint8_t* p, Precision precision, std::array<double, 9>& r) noexcept {
  const std::size_t w = value_bytes(precision);
  for (std::size_t k = 0; k < 9; ++k) {
    const std::size_t col = k / 3;
    const std::size_t row = k % 3;
    r[row * 3 + col] = read_real(p + k * w, precision);
  }
}

CoordinateFrame frame_of(std::uint16_t id) noexcept {
  switch (id & data_id::kFrameMask) {
    case data_id::kEnu:
      return CoordinateFrame::enu;
    case data_id::kNed:
      return CoordinateFrame::ned;
    case data_id::kNwu:
      return CoordinateFrame::nwu;
    default:
      return CoordinateFrame::unknown;
  }
}

}  // namespace

double read_real(const std::uint8_t* p, Precision precision) noexcept {
  switch (precision) {
    case Precision::float32:
      return static_cast<double>(std::bit_cast<float>(be32(p)));
    case Precision::fixed12_20:
      return static_cast<double>(static_cast<std::int32_t>(be32(p))) / 1048576.0;  // 2^20
    case Precision::fixed16_32: {
      const auto integer = static_cast<std::int16_t>(be16(p + 4));
      const std::int64_t combined = static_cast<std::int64_t>(integer) * 4294967296LL + be32(p);
      return static_cast<double>(combined) / 4294967296.0;  // 2^32
    }
    case Precision::float64:
      return std::bit_cast<double>(be64(p));
  }
  return 0;
}

LegacyLayout legacy_layout(const LegacyOutputConfig& config) noexcept {
  namespace m = legacy_mode;
  namespace s = legacy_settings;
  LegacyLayout l;
  const std::uint16_t mode = config.output_mode;
  const std::uint32_t set = config.output_settings;
  if (mode & m::kRaw) {
    l.unsupported = "raw output mode is not decoded";
    return l;
  }
  const std::uint32_t format = (set & s::kFormatMask) >> 8;
  if (format == 3) {
    l.unsupported = "legacy data format 0b11 is not defined";
    return l;
  }
  l.precision = static_cast<Precision>(format);
  l.frame = (set & s::kNed) ? CoordinateFrame::ned : CoordinateFrame::nwu;
  const int w = static_cast<int>(value_bytes(l.precision));
  int at = 0;
  if (mode & m::kTemperature) {
    l.temperature = at;
    at += w;
  }
  if (mode & m::kCalibrated) {
    if (!(set & s::kNoAcc)) l.accel = at, at += 3 * w;
    if (!(set & s::kNoGyr)) l.gyro = at, at += 3 * w;
    if (!(set & s::kNoMag)) l.mag = at, at += 3 * w;
  }
  if (mode & m::kOrientation) {
    switch (set & s::kOrientationMask) {
      case s::kQuaternion:
        l.quaternion = at, at += 4 * w;
        break;
      case s::kEuler:
        l.euler = at, at += 3 * w;
        break;
      case s::kMatrix:
        l.matrix = at, at += 9 * w;
        break;
      default:
        l.unsupported = "legacy orientation mode 0b11 is not defined";
        return l;
    }
  }
  if (mode & m::kAuxiliary) {  // raw u16 analogue inputs, skipped
    if (!(set & s::kNoAin1)) at += 2;
    if (!(set & s::kNoAin2)) at += 2;
  }
  if (mode & m::kPosition) at += 3 * w;  // latitude, longitude, altitude: skipped
  if (mode & m::kVelocity) at += 3 * w;  // skipped
  if (mode & m::kStatus) l.status = at, at += 1;
  if (set & s::kSampleCounter) l.sample_counter = at, at += 2;
  if (set & s::kUtc) at += 12;  // UTC block: skipped
  l.payload_bytes = static_cast<std::size_t>(at);
  return l;
}

const char* decode_legacy_mtdata(std::span<const std::uint8_t> payload, const LegacyLayout& l,
                                 XsensData& out) noexcept {
  if (l.unsupported) return l.unsupported;
  if (payload.size() != l.payload_bytes) return "MTData length does not match the output mode";
  const std::uint8_t* p = payload.data();
  out.source = DataSource::legacy_mtdata;
  out.frame = l.frame;
  auto at = [p](int offset) { return p + offset; };
  if (l.temperature >= 0) {
    out.temperature_degc = read_real(at(l.temperature), l.precision);
    out.present.temperature = true;
  }
  if (l.accel >= 0) read_vector(at(l.accel), l.precision, out.accel_mps2), out.present.accel = true;
  if (l.gyro >= 0) read_vector(at(l.gyro), l.precision, out.gyro_radps), out.present.gyro = true;
  if (l.mag >= 0) read_vector(at(l.mag), l.precision, out.mag_au), out.present.mag = true;
  if (l.quaternion >= 0) {
    read_vector(at(l.quaternion), l.precision, out.quaternion_LS);
    out.present.quaternion = true;
  }
  if (l.euler >= 0) read_vector(at(l.euler), l.precision, out.euler_deg), out.present.euler = true;
  if (l.matrix >= 0) read_matrix(at(l.matrix), l.precision, out.R_LS), out.present.rotation = true;
  if (l.status >= 0) out.status_byte = *at(l.status), out.present.status_byte = true;
  if (l.sample_counter >= 0) {
    out.sample_counter = be16(at(l.sample_counter));
    out.present.sample_counter = true;
  }
  return nullptr;
}

const char* decode_mtdata2(std::span<const std::uint8_t> payload, XsensData& out) noexcept {
  out.source = DataSource::mtdata2;
  const std::uint8_t* p = payload.data();
  const std::size_t n = payload.size();
  std::size_t i = 0;
  while (i < n) {
    if (n - i < 3) return "MTData2 packet header truncated";
    const std::uint16_t id = be16(p + i);
    const std::size_t size = p[i + 2];
    i += 3;
    if (size > n - i) return "MTData2 packet overruns the payload";
    const std::uint8_t* d = p + i;
    i += size;
    const auto precision = static_cast<Precision>(id & data_id::kPrecisionMask);
    const std::size_t w = value_bytes(precision);
    // Reals: the size must be exactly `count` values at the ID's precision.
    auto reals = [&](std::size_t count) { return size == count * w; };
    constexpr const char* kBadSize = "MTData2 packet size does not match its data ID";
    switch (id & data_id::kTypeMask) {
      case data_id::kTemperature:
        if (!reals(1)) return kBadSize;
        out.temperature_degc = read_real(d, precision), out.present.temperature = true;
        break;
      case data_id::kPacketCounter:
        if (size != 2) return kBadSize;
        out.packet_counter = be16(d), out.present.packet_counter = true;
        break;
      case data_id::kSampleTimeFine:
        if (size != 4) return kBadSize;
        out.sample_time_fine = be32(d), out.present.sample_time_fine = true;
        break;
      case data_id::kQuaternion:
        if (!reals(4)) return kBadSize;
        read_vector(d, precision, out.quaternion_LS), out.present.quaternion = true;
        out.frame = frame_of(id);
        break;
      case data_id::kRotationMatrix:
        if (!reals(9)) return kBadSize;
        read_matrix(d, precision, out.R_LS), out.present.rotation = true;
        out.frame = frame_of(id);
        break;
      case data_id::kEulerAngles:
        if (!reals(3)) return kBadSize;
        read_vector(d, precision, out.euler_deg), out.present.euler = true;
        out.frame = frame_of(id);
        break;
      case data_id::kAcceleration:
        if (!reals(3)) return kBadSize;
        read_vector(d, precision, out.accel_mps2), out.present.accel = true;
        break;
      case data_id::kFreeAcceleration:
        if (!reals(3)) return kBadSize;
        read_vector(d, precision, out.free_accel_mps2), out.present.free_accel = true;
        out.frame = frame_of(id);
        break;
      case data_id::kRateOfTurn:
        if (!reals(3)) return kBadSize;
        read_vector(d, precision, out.gyro_radps), out.present.gyro = true;
        break;
      case data_id::kMagneticField:
        if (!reals(3)) return kBadSize;
        read_vector(d, precision, out.mag_au), out.present.mag = true;
        break;
      case data_id::kStatusByte:
        if (size != 1) return kBadSize;
        out.status_byte = d[0], out.present.status_byte = true;
        break;
      case data_id::kStatusWord:
        if (size != 4) return kBadSize;
        out.status_word = be32(d), out.present.status_word = true;
        break;
      default:
        if (out.unknown_packets < UINT16_MAX) ++out.unknown_packets;
        break;
    }
  }
  return nullptr;
}

}  // namespace fsae::drivers::xsens
