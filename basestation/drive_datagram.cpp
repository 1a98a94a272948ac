#include "basestation/drive_datagram.hpp"

#include <sodium.h>

#include <bit>
#include <cmath>
#include <limits>

namespace fsae::basestation {
namespace {

static_assert(crypto_auth_BYTES == safety::kMacBytes);
static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559);

// Little-endian, whatever the host's order.
void store_le(std::uint8_t* p, std::uint64_t v, std::size_t bytes) noexcept {
  for (std::size_t i = 0; i < bytes; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint64_t load_le(const std::uint8_t* p, std::size_t bytes) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}
float load_float(const std::uint8_t* p) noexcept {
  return std::bit_cast<float>(static_cast<std::uint32_t>(load_le(p, 4)));
}
bool within(float v, float lo, float hi) noexcept {
  return !std::isnan(v) && v >= lo && v <= hi;  // NaN fails every comparison; said anyway
}

}  // namespace

const char* to_string(DriveResult r) noexcept {
  static constexpr const char* kNames[kDriveResultCount] = {
      "fresh",        "truncated",    "oversized",     "bad_mac",        "malformed",
      "out_of_range", "old_sequence", "wrong_session", "retired_session"};
  const auto i = static_cast<std::size_t>(r);
  return i < kDriveResultCount ? kNames[i] : "unknown";
}

void encode_drive(const DriveDatagram& d, const safety::LinkKey& key,
                  std::span<std::uint8_t, kDriveDatagramBytes> out) noexcept {
  std::uint8_t* p = out.data();
  store_le(p + 0, kDriveMagic, 4);
  store_le(p + 4, kDriveWireVersion, 1);
  store_le(p + 5, d.deadman_held ? kDeadmanHeldFlag : 0U, 1);
  store_le(p + 6, 0, 2);
  store_le(p + 8, d.session_id, 8);
  store_le(p + 16, d.sequence, 8);
  store_le(p + 24, static_cast<std::uint64_t>(d.send_time_ns), 8);
  store_le(p + 32, std::bit_cast<std::uint32_t>(d.steering), 4);
  store_le(p + 36, std::bit_cast<std::uint32_t>(d.throttle), 4);
  store_le(p + 40, std::bit_cast<std::uint32_t>(d.brake), 4);
  store_le(p + 44, 0, 4);
  crypto_auth(p + kDriveBodyBytes, p, kDriveBodyBytes, key.bytes.data());
}

DriveResult decode_drive(std::span<const std::uint8_t> bytes, const safety::LinkKey& key,
                         DriveDatagram& out) noexcept {
  if (bytes.size() < kDriveDatagramBytes) return DriveResult::truncated;
  if (bytes.size() > kDriveDatagramBytes) return DriveResult::oversized;
  const std::uint8_t* p = bytes.data();
  if (crypto_auth_verify(p + kDriveBodyBytes, p, kDriveBodyBytes, key.bytes.data()) != 0) {
    return DriveResult::bad_mac;
  }
  const auto flag_bits = load_le(p + 5, 1);
  DriveDatagram d;
  d.session_id = load_le(p + 8, 8);
  if (load_le(p, 4) != kDriveMagic || load_le(p + 4, 1) != kDriveWireVersion ||
      (flag_bits & ~std::uint64_t{kDeadmanHeldFlag}) != 0 || load_le(p + 6, 2) != 0 ||
      load_le(p + 44, 4) != 0 || d.session_id == 0) {
    return DriveResult::malformed;
  }
  d.sequence = load_le(p + 16, 8);
  d.send_time_ns = static_cast<std::int64_t>(load_le(p + 24, 8));
  d.steering = load_float(p + 32);
  d.throttle = load_float(p + 36);
  d.brake = load_float(p + 40);
  d.deadman_held = flag_bits != 0;
  if (!within(d.steering, -1, 1) || !within(d.throttle, 0, 1) || !within(d.brake, 0, 1)) {
    return DriveResult::out_of_range;
  }
  out = d;
  return DriveResult::fresh;
}

bool DriveReceiver::retired(std::uint64_t session) const noexcept {
  for (const std::uint64_t s : retired_) {
    if (s == session) return true;  // unused slots hold 0, never a decoded session
  }
  return false;
}

DriveResult DriveReceiver::accept(std::span<const std::uint8_t> bytes, std::int64_t now_ns,
                                  DriveDatagram& out) noexcept {
  const DriveResult r = judge(bytes, now_ns, out);
  ++counts_[static_cast<std::size_t>(r)];
  return r;
}

DriveResult DriveReceiver::judge(std::span<const std::uint8_t> bytes, std::int64_t now_ns,
                                 DriveDatagram& out) noexcept {
  DriveDatagram d;
  if (const DriveResult r = decode_drive(bytes, key_, d); r != DriveResult::fresh) return r;
  if (d.session_id == session_) {
    if (d.sequence <= last_seq_) return DriveResult::old_sequence;
  } else {
    if (retired(d.session_id)) return DriveResult::retired_session;
    if (session_ != 0 && now_ns - last_fresh_ns_ < session_switch_ns_) {
      return DriveResult::wrong_session;
    }
    if (session_ != 0) {
      retired_[retired_next_] = session_;
      retired_next_ = (retired_next_ + 1) % kRetiredSessions;
    }
    session_ = d.session_id;
  }
  last_seq_ = d.sequence;
  last_fresh_ns_ = now_ns;
  out = d;
  return DriveResult::fresh;
}

ManualDrive manual_drive_of(const DriveDatagram& d) noexcept {
  if (!d.deadman_held) return {d.steering, 0.0F, 1.0F};
  return {d.steering, d.throttle, d.brake};
}

void DriveSender::make(std::int64_t now_ns, float steering, float throttle, float brake,
                       bool deadman_held,
                       std::span<std::uint8_t, kDriveDatagramBytes> out) noexcept {
  DriveDatagram d;
  d.session_id = session_;
  d.sequence = ++sequence_;
  d.send_time_ns = now_ns;
  d.steering = steering;
  d.throttle = throttle;
  d.brake = brake;
  d.deadman_held = deadman_held;
  encode_drive(d, key_, out);
}

}  // namespace fsae::basestation
