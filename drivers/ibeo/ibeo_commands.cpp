#include "drivers/ibeo/ibeo_commands.hpp"

#include "drivers/ibeo/ibeo_messages.hpp"

namespace fsae::drivers::ibeo {
namespace {

// Header (big-endian, protocols.md §1.2) plus `u16 command, u16 reserved`; the caller appends
// the command's fields after byte 28.
IbeoCommandFrame start_frame(std::uint16_t command, std::uint32_t payload_bytes,
                             std::int64_t now_unix_ns, std::uint8_t device_id) {
  IbeoCommandFrame f;
  std::uint8_t* h = f.bytes.data();
  put_be32(h, kMagicWord);
  put_be32(h + 4, 0);  // previous message size: 0 on a live link
  put_be32(h + 8, payload_bytes);
  h[12] = 0;
  h[13] = device_id;
  put_be16(h + 14, data_type::kCommand);
  const std::uint64_t ntp = unix_ns_to_ntp64(now_unix_ns);
  put_be32(h + 16, static_cast<std::uint32_t>(ntp >> 32));
  put_be32(h + 20, static_cast<std::uint32_t>(ntp));
  put_le16(h + 24, command);
  put_le16(h + 26, 0);
  f.size = kHeaderBytes + payload_bytes;
  return f;
}

}  // namespace

IbeoCommandFrame make_start_measure(std::int64_t now_unix_ns, std::uint8_t device_id) {
  return start_frame(command_id::kStartMeasure, 4, now_unix_ns, device_id);
}

IbeoCommandFrame make_stop_measure(std::int64_t now_unix_ns, std::uint8_t device_id) {
  return start_frame(command_id::kStopMeasure, 4, now_unix_ns, device_id);
}

IbeoCommandFrame make_get_status(std::int64_t now_unix_ns, std::uint8_t device_id) {
  return start_frame(command_id::kGetStatus, 4, now_unix_ns, device_id);
}

IbeoCommandFrame make_get_parameter(std::uint16_t index, std::int64_t now_unix_ns,
                                    std::uint8_t device_id) {
  IbeoCommandFrame f = start_frame(command_id::kGetParameter, 6, now_unix_ns, device_id);
  put_le16(f.bytes.data() + 28, index);
  return f;
}

IbeoCommandFrame make_set_parameter(std::uint16_t index, std::uint32_t value,
                                    std::int64_t now_unix_ns, std::uint8_t device_id) {
  IbeoCommandFrame f = start_frame(command_id::kSetParameter, 10, now_unix_ns, device_id);
  put_le16(f.bytes.data() + 28, index);
  put_le32(f.bytes.data() + 30, value);
  return f;
}

IbeoCommandFrame make_set_scan_frequency(ScanFrequency frequency, std::int64_t now_unix_ns,
                                         std::uint8_t device_id) {
  return make_set_parameter(parameter::kScanFrequency, static_cast<std::uint32_t>(frequency),
                            now_unix_ns, device_id);
}

}  // namespace fsae::drivers::ibeo
