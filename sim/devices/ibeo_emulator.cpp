#include "sim/devices/ibeo_emulator.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/ibeo/ibeo_commands.hpp"
#include "drivers/ibeo/ibeo_messages.hpp"
#include "drivers/ibeo/ibeo_wire.hpp"

namespace fsae::sim {
namespace {

namespace ib = drivers::ibeo;
constexpr double kDeg = M_PI / 180.0;
constexpr int kTicksPerRotation = 11520;  // 32 ticks per degree (protocols.md §1.4)
constexpr std::uint32_t kMagic = ib::kMagicWord;

void le16(std::string& s, std::uint16_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>(v >> 8);
}
void le32(std::string& s, std::uint32_t v) {
  le16(s, static_cast<std::uint16_t>(v & 0xFFFF));
  le16(s, static_cast<std::uint16_t>(v >> 16));
}
void le64(std::string& s, std::uint64_t v) {
  le32(s, static_cast<std::uint32_t>(v & 0xFFFFFFFF));
  le32(s, static_cast<std::uint32_t>(v >> 32));
}
void be32(std::string& s, std::uint32_t v) {
  for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>((v >> sh) & 0xFF);
}
std::uint16_t i16(double v) {
  return static_cast<std::uint16_t>(
      static_cast<std::int16_t>(std::clamp(std::lround(v), -32767L, 32767L)));
}
std::uint16_t u16(double v) {
  return static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 65535L));
}
std::uint16_t ticks(double rad) {
  return i16(rad / (2 * M_PI) * kTicksPerRotation);
}
std::uint16_t rd16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}
std::uint32_t rd32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(rd16(p)) | static_cast<std::uint32_t>(rd16(p + 2)) << 16;
}

// Echo pulse width by surface, cm: dark asphalt returns less energy than grass or a box.
std::uint16_t pulse_width_cm(HitKind k) {
  switch (k) {
    case HitKind::road:
      return 60;
    case HitKind::grass:
      return 110;
    case HitKind::curb:
      return 90;
    case HitKind::ground:
      return 70;
    case HitKind::obstacle:
      return 150;
  }
  return 80;
}

}  // namespace

IbeoEmulator::IbeoEmulator(const LidarParams& params, const Track& track,
                           std::vector<Obstacle> obstacles, std::uint64_t seed,
                           std::int64_t utc_at_zero_ns)
    : p_(params),
      caster_(params, track, std::move(obstacles)),
      rng_(seed),
      utc_at_zero_ns_(utc_at_zero_ns),
      frequency_(static_cast<std::uint32_t>(std::lround(params.scan_hz * 256.0))),
      object_age_(caster_.obstacles().size(), 0) {}

void IbeoEmulator::frame(std::string& out, std::uint16_t type, const std::string& payload,
                         std::int64_t now_ns) {
  be32(out, kMagic);
  be32(out, 0);  // live sensors send 0 as the previous message's size
  be32(out, static_cast<std::uint32_t>(payload.size()));
  out += '\0';
  out += static_cast<char>(p_.device_id);
  out += static_cast<char>(type >> 8);
  out += static_cast<char>(type & 0xFF);
  const std::uint64_t ntp = ib::unix_ns_to_ntp64(utc_at_zero_ns_ + now_ns);
  be32(out, static_cast<std::uint32_t>(ntp >> 32));
  be32(out, static_cast<std::uint32_t>(ntp & 0xFFFFFFFF));
  out += payload;
}

void IbeoEmulator::reply(std::uint16_t command, const std::string& extra) {
  std::string p;
  le16(p, command);
  p += extra;
  frame(replies_, ib::data_type::kCommandReply, p, reply_time_ns_);
}

void IbeoEmulator::refuse(std::uint16_t command) {
  ++counters_.refused;
  std::string p;
  le16(p, static_cast<std::uint16_t>(command | ib::command_id::kErrorBit));
  frame(replies_, ib::data_type::kCommandReply, p, reply_time_ns_);
}

void IbeoEmulator::receive(std::span<const std::uint8_t> bytes, std::int64_t now_ns) {
  input_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  reply_time_ns_ = now_ns;
  for (;;) {
    // Resynchronise on the magic word, as the sensor's own framer does.
    const std::string magic{'\xAF', '\xFE', '\xC0', '\xC2'};
    const auto at = input_.find(magic);
    // One run of garbage counts once, however it arrives.
    if (at == std::string::npos) {
      if (input_.size() > 3) {
        if (!discarding_) ++counters_.bad_frames;
        discarding_ = true;
        input_.erase(0, input_.size() - 3);
      }
      return;
    }
    if (at > 0) {
      if (!discarding_) ++counters_.bad_frames;
      input_.erase(0, at);
    }
    discarding_ = false;
    if (input_.size() < ib::kHeaderBytes) return;
    const auto* h = reinterpret_cast<const std::uint8_t*>(input_.data());
    const std::uint32_t size = drivers::be32(h + 8);
    const std::uint16_t type = drivers::be16(h + 14);
    if (size > 64) {  // no command is longer than 14 bytes
      ++counters_.bad_frames;
      input_.erase(0, 1);
      continue;
    }
    if (input_.size() < ib::kHeaderBytes + size) return;
    if (type == ib::data_type::kCommand) {
      ++counters_.commands;
      handle(h + ib::kHeaderBytes, size, now_ns);
    } else {
      ++counters_.bad_frames;
    }
    input_.erase(0, ib::kHeaderBytes + size);
  }
}

void IbeoEmulator::handle(const std::uint8_t* d, std::size_t size, std::int64_t now_ns) {
  namespace c = ib::command_id;
  namespace prm = ib::parameter;
  if (size < 4) return ++counters_.bad_frames, void();
  const std::uint16_t cmd = rd16(d);
  switch (cmd) {
    case c::kReset:
      return;  // no reply (protocols.md §1.7)
    case c::kGetStatus: {
      std::string s;
      le16(s, 0x0263);  // firmware version
      le16(s, 0x0121);  // FPGA version
      le16(s, ib::scanner_status::kMotorOn | ib::scanner_status::kLaserOn |
                  ib::scanner_status::kFrequencyReached);
      le32(s, 0);
      le16(s, u16(579.2364 - 3.63 * 35.0));  // 35 degC, inverting the Lux's temperature formula
      s.append(30 - s.size(), '\0');         // serial numbers, reserved, timestamps
      return reply(cmd, s);
    }
    case c::kSaveConfig:
    case c::kResetDefaultParameters:
      if (cmd == c::kResetDefaultParameters) {
        frequency_ = static_cast<std::uint32_t>(std::lround(p_.scan_hz * 256.0));
        output_flags_ = 0;
      }
      return reply(cmd);
    case c::kStartMeasure:
      if (!measuring_) next_scan_ns_ = now_ns;
      measuring_ = true;
      return reply(cmd);
    case c::kStopMeasure:
      measuring_ = false;
      return reply(cmd);
    case c::kSetParameter: {
      if (size < 10) return refuse(cmd);
      const std::uint16_t index = rd16(d + 4);
      const std::uint32_t value = rd32(d + 6);
      if (index == prm::kScanFrequency) {
        if (value != 3200 && value != 6400 && value != 12800) return refuse(cmd);
        frequency_ = value;
        return reply(cmd);
      }
      if (index == prm::kDataOutputFlags) {
        output_flags_ = value;
        return reply(cmd);
      }
      return refuse(cmd);  // angles, mounting: fixed by the scenario in this emulator
    }
    case c::kGetParameter: {
      if (size < 6) return refuse(cmd);
      const std::uint16_t index = rd16(d + 4);
      std::uint32_t value = 0;
      if (index == prm::kScanFrequency) {
        value = frequency_;
      } else if (index == prm::kDataOutputFlags) {
        value = output_flags_;
      } else if (index == prm::kAngleTicksPerRotation) {
        value = kTicksPerRotation;
      } else if (index == prm::kStartAngle) {
        value = static_cast<std::uint32_t>(std::lround(p_.start_angle_deg * 32)) & 0xFFFF;
      } else if (index == prm::kEndAngle) {
        value = static_cast<std::uint32_t>(
                    static_cast<std::int32_t>(std::lround(p_.end_angle_deg * 32))) &
                0xFFFF;
      } else {
        return refuse(cmd);
      }
      std::string s;
      le16(s, index);
      le32(s, value);
      return reply(cmd, s);
    }
    default:
      return refuse(cmd);
  }
}

void IbeoEmulator::poll(std::int64_t now_ns, const TruthHistory& truth, std::string& out) {
  out += replies_;
  replies_.clear();
  if ((output_flags_ & 0x10) == 0) {
    for (const auto& r : pending_errors_) {
      std::string p;
      le16(p, r.error_1);
      le16(p, r.error_2);
      le16(p, r.warning_1);
      le16(p, r.warning_2);
      p.append(8, '\0');
      frame(out, ib::data_type::kErrorWarning, p, now_ns);
    }
  }
  pending_errors_.clear();
  if (!measuring_ || truth.empty()) return;
  const auto period = static_cast<std::int64_t>(256e9 / frequency_);
  // A sensor does not queue rotations. When this thread falls behind (a loaded machine: ray
  // casting under a sanitizer can take longer than a period), the rotations it missed are lost
  // and their scan numbers skipped, as a host that stopped reading a real Lux would see; casting
  // every missed one would only fall further behind, and the scans reach the host later and
  // later.
  if (const std::int64_t behind = (now_ns - next_scan_ns_) / period; behind > kMaxScansBehind) {
    const std::int64_t skipped = behind - kMaxScansBehind;
    next_scan_ns_ += skipped * period;
    scan_number_ = static_cast<std::uint16_t>(scan_number_ + skipped);
    counters_.scans_skipped += static_cast<std::uint64_t>(skipped);
  }
  // A scan is sent when its rotation ends.
  while (next_scan_ns_ + period <= now_ns) {
    const std::int64_t start = next_scan_ns_, end = next_scan_ns_ + period;
    const Truth& t = truth.at_or_before(start + period / 2);
    emit_scan(start, end, t, out);
    emit_objects(start, t, out);
    next_scan_ns_ = end;
  }
}

void IbeoEmulator::emit_scan(std::int64_t start_ns, std::int64_t end_ns, const Truth& t,
                             std::string& out) {
  const double resolution = p_.resolution_deg * scan_hz() / 12.5;
  caster_.scan({t.east_m, t.north_m, t.yaw_rad, t.pitch_rad, t.roll_rad}, resolution, rng_, hits_);
  const std::size_t n = std::min<std::size_t>(hits_.size(), 65535);
  std::string s;
  le16(s, scan_number_++);
  le16(s, ib::scanner_status::kMotorOn | ib::scanner_status::kLaserOn |
              ib::scanner_status::kFrequencyReached);
  le16(s, 0);
  le64(s, ib::unix_ns_to_ntp64(utc_at_zero_ns_ + start_ns));
  le64(s, ib::unix_ns_to_ntp64(utc_at_zero_ns_ + end_ns));
  le16(s, kTicksPerRotation);
  le16(s, ticks(p_.start_angle_deg * kDeg));
  le16(s, ticks(p_.end_angle_deg * kDeg));
  le16(s, static_cast<std::uint16_t>(n));
  le16(s, ticks(p_.mount_yaw_deg * kDeg));
  le16(s, ticks(p_.mount_pitch_deg * kDeg));
  le16(s, 0);
  le16(s, i16(p_.mount_x_m * 100));
  le16(s, i16(p_.mount_y_m * 100));
  le16(s, i16(p_.mount_z_m * 100));
  le16(s, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& h = hits_[i];
    s += static_cast<char>(h.layer);  // echo 0
    s += '\0';
    le16(s, ticks(h.angle_rad));
    le16(s, u16(h.range_m * 100));
    le16(s, pulse_width_cm(h.kind));
    le16(s, 0);
  }
  if ((output_flags_ & 0x01) == 0) frame(out, ib::data_type::kScan, s, end_ns);
  ++counters_.scans;
  counters_.points += n;
}

// One object per obstacle that this scan hit, in the lidar frame (x forward, y left).
void IbeoEmulator::emit_objects(std::int64_t start_ns, const Truth& t, std::string& out) {
  std::vector<bool> seen(caster_.obstacles().size(), false);
  for (const auto& h : hits_) {
    if (h.obstacle >= 0) seen[static_cast<std::size_t>(h.obstacle)] = true;
  }
  double le = 0, ln = 0, lu = 0;
  caster_.origin({t.east_m, t.north_m, t.yaw_rad, t.pitch_rad, t.roll_rad}, le, ln, lu);
  const double yaw = t.yaw_rad + p_.mount_yaw_deg * kDeg;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const auto to_lidar = [&](double e, double n, double& x, double& y) {
    x = c * (e - le) + s * (n - ln);
    y = -s * (e - le) + c * (n - ln);
  };
  std::string p;
  le64(p, ib::unix_ns_to_ntp64(utc_at_zero_ns_ + start_ns));
  const std::size_t count_at = p.size();
  le16(p, 0);
  std::uint16_t count = 0;
  // The car's velocity in the lidar frame, for the relative velocity of a static object.
  const double vx = c * t.ve_mps + s * t.vn_mps, vy = -s * t.ve_mps + c * t.vn_mps;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) {
      object_age_[i] = 0;
      continue;
    }
    ++object_age_[i];
    const Obstacle& o = caster_.obstacles()[i];
    double cx = 0, cy = 0;
    to_lidar(o.east_m, o.north_m, cx, cy);
    double corners[4][2];
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9, best_d = 1e18;
    double close_x = 0, close_y = 0;
    const double oc = std::cos(o.yaw_rad), os = std::sin(o.yaw_rad);
    for (int k = 0; k < 4; ++k) {
      const double ax = (k == 0 || k == 3 ? 0.5 : -0.5) * o.length_m;
      const double ay = (k < 2 ? 0.5 : -0.5) * o.width_m;
      to_lidar(o.east_m + oc * ax - os * ay, o.north_m + os * ax + oc * ay, corners[k][0],
               corners[k][1]);
      min_x = std::min(min_x, corners[k][0]);
      max_x = std::max(max_x, corners[k][0]);
      min_y = std::min(min_y, corners[k][1]);
      max_y = std::max(max_y, corners[k][1]);
      const double d = corners[k][0] * corners[k][0] + corners[k][1] * corners[k][1];
      if (d < best_d) best_d = d, close_x = corners[k][0], close_y = corners[k][1];
    }
    le16(p, static_cast<std::uint16_t>(i + 1));
    le16(p, object_age_[i]);
    le16(p, 0);
    le16(p, static_cast<std::uint16_t>(1000.0 / scan_hz() / 2));
    le16(p, i16(cx * 100)), le16(p, i16(cy * 100));
    le16(p, 10), le16(p, 10);  // reference sigma, cm
    le16(p, i16(close_x * 100)), le16(p, i16(close_y * 100));
    le16(p, i16((min_x + max_x) * 50)), le16(p, i16((min_y + max_y) * 50));
    le16(p, u16((max_y - min_y) * 100));  // bounding box width (y)
    le16(p, u16((max_x - min_x) * 100));  // bounding box length (x)
    le16(p, i16(cx * 100)), le16(p, i16(cy * 100));
    le16(p, u16(o.length_m * 100)), le16(p, u16(o.width_m * 100));
    le16(p, i16(std::remainder(o.yaw_rad - yaw, 2 * M_PI) / kDeg * 100));  // 1/100 deg
    le16(p, 0), le16(p, 0);  // absolute velocity: a static obstacle
    le16(p, 10), le16(p, 10);
    le16(p, i16(-vx * 100)), le16(p, i16(-vy * 100));
    le16(p, static_cast<std::uint16_t>(o.classification));
    le16(p, object_age_[i]);
    le16(p, 80);  // certainty %
    le16(p, 4);
    for (const auto& k : corners) le16(p, i16(k[0] * 100)), le16(p, i16(k[1] * 100));
    ++count;
  }
  p[count_at] = static_cast<char>(count & 0xFF);
  p[count_at + 1] = static_cast<char>(count >> 8);
  if ((output_flags_ & 0x04) == 0) frame(out, ib::data_type::kObjects, p, start_ns);
  ++counters_.object_lists;
}

}  // namespace fsae::sim
