#pragma once
// Hand-built IBEO Lux frames for the tests. The byte packing here is written out with shifts,
// independently of drivers/ibeo/ibeo_wire.hpp, so a byte-order slip in the parser cannot cancel
// itself out. Layouts: protocols.md §1.2 (header, big-endian), §1.4/§1.6/§1.7 (payloads, LE).

#include <cstdint>
#include <vector>

namespace fsae::drivers::ibeo::test {

using Bytes = std::vector<std::uint8_t>;

inline void u8(Bytes& b, unsigned v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
inline void be16(Bytes& b, unsigned v) {
  u8(b, v >> 8);
  u8(b, v);
}
inline void be32(Bytes& b, std::uint32_t v) {
  u8(b, v >> 24);
  u8(b, v >> 16);
  u8(b, v >> 8);
  u8(b, v);
}
inline void le16(Bytes& b, unsigned v) {
  u8(b, v);
  u8(b, v >> 8);
}
inline void le16s(Bytes& b, int v) {
  le16(b, static_cast<unsigned>(v) & 0xFFFFU);
}
inline void le32(Bytes& b, std::uint32_t v) {
  u8(b, v);
  u8(b, v >> 8);
  u8(b, v >> 16);
  u8(b, v >> 24);
}
// A payload NTP64: one little-endian u64, so the fraction's four bytes come first.
inline void ntp_le(Bytes& b, std::uint32_t seconds, std::uint32_t fraction) {
  le32(b, fraction);
  le32(b, seconds);
}
inline void append(Bytes& b, const Bytes& more) {
  b.insert(b.end(), more.begin(), more.end());
}

// 2024-01-01T00:00:00Z is Unix 1704067200 s, NTP 1704067200 + 2208988800 = 3913056000 s.
inline constexpr std::uint32_t kNtp2024 = 3913056000U;
inline constexpr std::int64_t kUnix2024Ns = 1704067200LL * 1000000000LL;

inline Bytes frame(unsigned data_type, const Bytes& payload, std::uint32_t ntp_seconds = kNtp2024,
                   std::uint32_t ntp_fraction = 0x80000000U, unsigned device_id = 7) {
  Bytes b;
  u8(b, 0xAF);
  u8(b, 0xFE);
  u8(b, 0xC0);
  u8(b, 0xC2);
  be32(b, 0);  // previous size
  be32(b, static_cast<std::uint32_t>(payload.size()));
  u8(b, 0);  // reserved
  u8(b, device_id);
  be16(b, data_type);
  be32(b, ntp_seconds);
  be32(b, ntp_fraction);
  append(b, payload);
  return b;
}

struct TestPoint {
  unsigned layer = 0;
  unsigned echo = 0;
  unsigned flags = 0;
  int angle_ticks = 0;
  unsigned distance_cm = 0;
  unsigned pulse_width_cm = 0;
  unsigned reserved = 0;
};

struct TestScan {
  unsigned scan_number = 42;
  unsigned status = 0x0003;  // motor on, laser on
  unsigned sync_phase = 10;
  std::uint32_t start_seconds = kNtp2024;
  std::uint32_t start_fraction = 0x40000000U;  // 0.25 s
  std::uint32_t end_seconds = kNtp2024;
  std::uint32_t end_fraction = 0x80000000U;  // 0.5 s
  unsigned ticks_per_rotation = 11520;
  int start_angle = 1600;  // +50°
  int end_angle = -1920;   // −60°
  int mount_yaw = 0, mount_pitch = 0, mount_roll = 0;
  int mount_x_cm = 150, mount_y_cm = -20, mount_z_cm = 50;
  unsigned flags = 0;
  std::vector<TestPoint> points;
  int declared_points = -1;  // -1: points.size()
};

inline Bytes scan_payload(const TestScan& s) {
  Bytes b;
  le16(b, s.scan_number);
  le16(b, s.status);
  le16(b, s.sync_phase);
  ntp_le(b, s.start_seconds, s.start_fraction);
  ntp_le(b, s.end_seconds, s.end_fraction);
  le16(b, s.ticks_per_rotation);
  le16s(b, s.start_angle);
  le16s(b, s.end_angle);
  le16(b, s.declared_points < 0 ? static_cast<unsigned>(s.points.size())
                                : static_cast<unsigned>(s.declared_points));
  le16s(b, s.mount_yaw);
  le16s(b, s.mount_pitch);
  le16s(b, s.mount_roll);
  le16s(b, s.mount_x_cm);
  le16s(b, s.mount_y_cm);
  le16s(b, s.mount_z_cm);
  le16(b, s.flags);
  for (const auto& p : s.points) {
    u8(b, (p.echo << 4) | p.layer);
    u8(b, p.flags);
    le16s(b, p.angle_ticks);
    le16(b, p.distance_cm);
    le16(b, p.pulse_width_cm);
    le16(b, p.reserved);
  }
  return b;
}

// One object; contour_field is what goes on the wire (0xFFFF means one point follows).
inline Bytes object_bytes(unsigned id, unsigned contour_field, unsigned contour_points_written) {
  Bytes b;
  le16(b, id);
  le16(b, 12);     // age
  le16(b, 0);      // prediction age
  le16(b, 5);      // relative timestamp ms
  le16s(b, 1234);  // reference x cm
  le16s(b, -250);  // reference y cm
  le16(b, 10);
  le16(b, 20);  // sigma x, y
  le16s(b, 1200);
  le16s(b, -200);  // closest
  le16s(b, 1300);
  le16s(b, -300);  // bbox centre
  le16(b, 180);
  le16(b, 450);  // bbox width, length
  le16s(b, 1310);
  le16s(b, -310);  // object box centre
  le16(b, 440);
  le16(b, 170);      // object box size x, y
  le16s(b, 9000);    // orientation 90.00°
  le16s(b, -32768);  // abs velocity x invalid
  le16s(b, 0);
  le16(b, 0);
  le16(b, 0);
  le16s(b, -150);
  le16s(b, 25);  // relative velocity
  le16(b, 5);    // car
  le16(b, 7);
  le16(b, 80);
  le16(b, contour_field);
  for (unsigned i = 0; i < contour_points_written; ++i) {
    le16s(b, 1000 + static_cast<int>(i));
    le16s(b, -static_cast<int>(i));
  }
  return b;
}

inline Bytes object_list_payload(const std::vector<Bytes>& objects) {
  Bytes b;
  ntp_le(b, kNtp2024, 0x40000000U);
  le16(b, static_cast<unsigned>(objects.size()));
  for (const auto& o : objects) append(b, o);
  return b;
}

inline Bytes error_payload(unsigned e1, unsigned e2, unsigned w1, unsigned w2) {
  Bytes b;
  le16(b, e1);
  le16(b, e2);
  le16(b, w1);
  le16(b, w2);
  for (int i = 0; i < 8; ++i) u8(b, 0);
  return b;
}

inline TestScan small_scan(unsigned number = 42) {
  TestScan s;
  s.scan_number = number;
  s.points = {{0, 0, 0, 320, 1000, 50, 0},      // layer 0, +10°, 10 m
              {1, 2, 0x04, -640, 2550, 30, 9},  // layer 1 echo 2, −20°, 25.5 m, ground
              {3, 1, 0, 0, 1, 0, 0}};           // layer 3 echo 1, 0°, 1 cm
  return s;
}

}  // namespace fsae::drivers::ibeo::test
