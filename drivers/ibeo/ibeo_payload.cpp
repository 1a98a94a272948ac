#include "drivers/ibeo/ibeo_payload.hpp"

#include <numbers>

#include "drivers/ibeo/ibeo_wire.hpp"

namespace fsae::drivers::ibeo {
namespace {

constexpr float cm_to_m(std::int32_t cm) noexcept {
  return static_cast<float>(cm) * 0.01F;
}

// Reduces ticks to (−tpr/2, tpr/2] exactly in integers, so the float angle lies in (−π, π].
// Points inside ±180° (all of them on a Lux) skip the division.
std::int32_t normalise_ticks(std::int32_t ticks, std::int32_t tpr) noexcept {
  if (2 * ticks > tpr || 2 * ticks <= -tpr) {
    ticks %= tpr;
    if (2 * ticks > tpr) ticks -= tpr;
    if (2 * ticks <= -tpr) ticks += tpr;
  }
  return ticks;
}

}  // namespace

float ticks_to_rad(std::int32_t ticks, std::uint16_t ticks_per_rotation) noexcept {
  const std::int32_t tpr = ticks_per_rotation;
  const double scale = 2.0 * std::numbers::pi / tpr;
  return static_cast<float>(normalise_ticks(ticks, tpr) * scale);
}

const char* decode_scan(const IbeoHeader& header, std::span<const std::uint8_t> payload,
                        IbeoScan& out) {
  if (payload.size() < kScanHeaderBytes) return "scan shorter than its 44-byte header";
  const std::uint8_t* p = payload.data();
  const std::uint16_t n_points = le16(p + 28);
  if (payload.size() != kScanHeaderBytes + kScanPointBytes * n_points) {
    return "scan size is not 44 + 10 x point count";
  }
  const std::uint16_t tpr = le16(p + 22);
  if (tpr == 0) return "scan ticks per rotation is 0";
  const std::int64_t start_ns = ntp64_to_unix_ns(le64(p + 6));
  const std::int64_t end_ns = ntp64_to_unix_ns(le64(p + 14));
  // The SDK rejects a scan that ends before it starts; equal times are let through because an
  // unsynchronised sensor may send zero times.
  if (end_ns < start_ns) return "scan ends before it starts";

  out.header = header;
  out.scan_number = le16(p + 0);
  out.scanner_status = le16(p + 2);
  out.sync_phase_offset_ns = le16(p + 4) * 409.6;
  out.start_time_unix_ns = start_ns;
  out.end_time_unix_ns = end_ns;
  out.ticks_per_rotation = tpr;
  out.start_angle_rad = ticks_to_rad(le16s(p + 24), tpr);
  out.end_angle_rad = ticks_to_rad(le16s(p + 26), tpr);
  out.mount_yaw_rad = ticks_to_rad(le16s(p + 30), tpr);
  out.mount_pitch_rad = ticks_to_rad(le16s(p + 32), tpr);
  out.mount_roll_rad = ticks_to_rad(le16s(p + 34), tpr);
  out.mount_x_m = cm_to_m(le16s(p + 36));
  out.mount_y_m = cm_to_m(le16s(p + 38));
  out.mount_z_m = cm_to_m(le16s(p + 40));
  out.scan_flags = le16(p + 42);

  const std::uint32_t kept =
      n_points < kScanPointCapacity ? n_points : static_cast<std::uint32_t>(kScanPointCapacity);
  out.point_count = kept;
  out.points_dropped = n_points - kept;
  const std::int32_t itpr = tpr;
  const float scale = static_cast<float>(2.0 * std::numbers::pi / tpr);
  const std::uint8_t* q = p + kScanHeaderBytes;
  for (std::uint32_t i = 0; i < kept; ++i, q += kScanPointBytes) {
    IbeoScanPoint& pt = out.points[i];
    pt.layer = static_cast<std::uint8_t>(q[0] & 0x0F);
    pt.echo = static_cast<std::uint8_t>(q[0] >> 4);
    pt.flags = q[1];
    pt.angle_rad = static_cast<float>(normalise_ticks(le16s(q + 2), itpr)) * scale;
    pt.range_m = cm_to_m(le16(q + 4));
    pt.echo_pulse_width_m = cm_to_m(le16(q + 6));
    pt.segment_id = le16(q + 8);
  }
  return nullptr;
}

namespace {

// One object at p with `avail` bytes left in the payload; returns its size or 0 with *reason.
std::size_t decode_object(const std::uint8_t* p, std::size_t avail, IbeoObject* out,
                          const char** reason) {
  if (avail < kObjectBaseBytes) {
    *reason = "object runs past the end of the payload";
    return 0;
  }
  const std::uint16_t raw_contour = le16(p + 56);
  const std::size_t n_contour = raw_contour == 0xFFFF ? 1 : raw_contour;  // §1.6: 0xFFFF = 1
  if (n_contour > kMaxContourPoints) {
    *reason = "object has more than 34 contour points";
    return 0;
  }
  const std::size_t size = kObjectBaseBytes + kContourPointBytes * n_contour;
  if (avail < size) {
    *reason = "object contour runs past the end of the payload";
    return 0;
  }
  if (out == nullptr) return size;  // beyond capacity: validated, not stored

  IbeoObject& o = *out;
  o.id = le16(p + 0);
  o.age_scans = le16(p + 2);
  o.prediction_age_scans = le16(p + 4);
  o.relative_time_ms = le16(p + 6);
  o.reference_x_m = cm_to_m(le16s(p + 8));
  o.reference_y_m = cm_to_m(le16s(p + 10));
  o.reference_sigma_x_m = cm_to_m(le16(p + 12));
  o.reference_sigma_y_m = cm_to_m(le16(p + 14));
  o.closest_x_m = cm_to_m(le16s(p + 16));
  o.closest_y_m = cm_to_m(le16s(p + 18));
  o.bbox_center_x_m = cm_to_m(le16s(p + 20));
  o.bbox_center_y_m = cm_to_m(le16s(p + 22));
  o.bbox_width_m = cm_to_m(le16(p + 24));
  o.bbox_length_m = cm_to_m(le16(p + 26));
  o.box_center_x_m = cm_to_m(le16s(p + 28));
  o.box_center_y_m = cm_to_m(le16s(p + 30));
  o.box_length_m = cm_to_m(le16(p + 32));
  o.box_width_m = cm_to_m(le16(p + 34));
  o.box_orientation_rad =
      static_cast<float>(le16s(p + 36) * (std::numbers::pi / 180.0 / 100.0));  // 1/100°
  const std::int16_t vx = le16s(p + 38);
  const std::int16_t vy = le16s(p + 40);
  o.absolute_velocity_invalid = vx == INT16_MIN || vy == INT16_MIN;
  o.absolute_velocity_x_mps = o.absolute_velocity_invalid ? 0.0F : cm_to_m(vx);
  o.absolute_velocity_y_mps = o.absolute_velocity_invalid ? 0.0F : cm_to_m(vy);
  o.absolute_velocity_sigma_x_mps = cm_to_m(le16(p + 42));
  o.absolute_velocity_sigma_y_mps = cm_to_m(le16(p + 44));
  o.relative_velocity_x_mps = cm_to_m(le16s(p + 46));
  o.relative_velocity_y_mps = cm_to_m(le16s(p + 48));
  o.classification = le16(p + 50);
  o.classification_age_scans = le16(p + 52);
  o.classification_certainty_pct = le16(p + 54);
  o.contour_count = static_cast<std::uint16_t>(n_contour);
  for (std::size_t i = 0; i < n_contour; ++i) {
    const std::uint8_t* c = p + kObjectBaseBytes + kContourPointBytes * i;
    o.contour[i] = {cm_to_m(le16s(c)), cm_to_m(le16s(c + 2))};
  }
  return size;
}

}  // namespace

const char* decode_objects(const IbeoHeader& header, std::span<const std::uint8_t> payload,
                           IbeoObjectList& out) {
  if (payload.size() < kObjectListHeaderBytes) return "object list shorter than its header";
  const std::uint8_t* p = payload.data();
  const std::uint16_t n_objects = le16(p + 8);
  std::size_t pos = kObjectListHeaderBytes;
  std::uint32_t kept = 0;
  for (std::uint32_t i = 0; i < n_objects; ++i) {
    const char* reason = nullptr;
    IbeoObject* slot = kept < kObjectCapacity ? &out.objects[kept] : nullptr;
    const std::size_t size = decode_object(p + pos, payload.size() - pos, slot, &reason);
    if (size == 0) return reason;
    pos += size;
    if (slot != nullptr) ++kept;
  }
  // The SDK also insists the objects fill the payload exactly.
  if (pos != payload.size()) return "object list has bytes after its last object";
  out.header = header;
  out.scan_start_time_unix_ns = ntp64_to_unix_ns(le64(p));
  out.object_count = kept;
  out.objects_dropped = n_objects - kept;
  return nullptr;
}

const char* decode_error_warning(const IbeoHeader& header, std::span<const std::uint8_t> payload,
                                 IbeoErrorWarning& out) {
  if (payload.size() != kErrorWarningBytes) return "error/warning payload is not 16 bytes";
  const std::uint8_t* p = payload.data();
  out = IbeoErrorWarning{};
  out.header = header;
  const std::uint16_t e1 = out.error_register_1 = le16(p + 0);
  const std::uint16_t e2 = out.error_register_2 = le16(p + 2);
  const std::uint16_t w1 = out.warning_register_1 = le16(p + 4);
  const std::uint16_t w2 = out.warning_register_2 = le16(p + 6);
  out.scan_buffer_incomplete = (e1 & 0x0004) != 0;
  out.scan_buffer_overflow = (e1 & 0x0008) != 0;
  out.apd_under_temperature = (e1 & 0x0100) != 0;
  out.apd_over_temperature = (e1 & 0x0200) != 0;
  out.sensor_defect = (e1 & 0x0300) == 0x0300;
  out.motor_fault = (e1 & 0x3C02) != 0;  // 0x0002 and 0x0400, 0x0800, 0x1000, 0x2000
  out.no_scan_data = (e2 & 0x0001) != 0;
  out.config_data_bad = (e2 & 0x0010) != 0;
  out.parameters_bad = (e2 & 0x0020) != 0;
  out.processing_timeout = (e2 & 0x0040) != 0;
  out.flexres_parameter_error = (e2 & 0x0200) != 0;
  out.internal_comms_warning = (w1 & 0x0001) != 0;
  out.low_temperature = (w1 & 0x0008) != 0;
  out.high_temperature = (w1 & 0x0010) != 0;
  out.sync_problem = (w1 & 0x0080) != 0;
  out.can_blocked = (w2 & 0x0001) != 0;
  out.ethernet_blocked = (w2 & 0x0002) != 0;
  out.bad_can_message = (w2 & 0x0004) != 0;
  out.check_ethernet_data = (w2 & 0x0010) != 0;
  out.bad_command = (w2 & 0x0020) != 0;
  out.memory_access_failure = (w2 & 0x0040) != 0;
  return nullptr;
}

const char* decode_command_reply(const IbeoHeader& header, std::span<const std::uint8_t> payload,
                                 IbeoCommandReply& out) {
  if (payload.size() < 2) return "command reply shorter than 2 bytes";
  const std::uint8_t* p = payload.data();
  const std::uint16_t echoed = le16(p);
  out = IbeoCommandReply{};
  out.header = header;
  out.command_id = static_cast<std::uint16_t>(echoed & ~command_id::kErrorBit);
  out.failed = (echoed & command_id::kErrorBit) != 0;
  if (out.failed) return nullptr;  // an error reply carries nothing else we rely on
  if (out.command_id == command_id::kGetParameter) {
    if (payload.size() < 8) return "GetParameter reply shorter than 8 bytes";
    out.has_parameter = true;
    out.parameter_index = le16(p + 2);
    out.parameter_value = le32(p + 4);
  } else if (out.command_id == command_id::kGetStatus) {
    if (payload.size() < 32) return "GetStatus reply shorter than 32 bytes";
    // cmd, firmware, FPGA, scanner status, u32 reserved, temperature, ... (protocols.md §1.7)
    out.has_status = true;
    out.firmware_version = le16(p + 2);
    out.fpga_version = le16(p + 4);
    out.scanner_status = le16(p + 6);
    out.temperature_degc = static_cast<float>(-(le16(p + 12) - 579.2364) / 3.63);
  }
  return nullptr;
}

}  // namespace fsae::drivers::ibeo
