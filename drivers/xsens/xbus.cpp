#include "drivers/xsens/xbus.hpp"

#include <algorithm>
#include <cassert>

#include "drivers/xsens/xsens_messages.hpp"

namespace fsae::drivers::xsens {

const char* mid_name(std::uint8_t message_id) noexcept {
  // protocols.md §2.2; both directions, so captures of host traffic decode too.
  switch (message_id) {
    case 0x00:
      return "ReqDID";
    case 0x01:
      return "DeviceID";
    case 0x04:
      return "SetPeriod";
    case 0x05:
      return "SetPeriodAck";
    case 0x0C:
      return "ReqConfiguration";
    case 0x0D:
      return "Configuration";
    case 0x10:
      return "GoToMeasurement";
    case 0x11:
      return "GoToMeasurementAck";
    case 0x12:
      return "ReqFWRev";
    case 0x13:
      return "FirmwareRev";
    case 0x18:
      return "SetBaudrate";
    case 0x19:
      return "SetBaudrateAck";
    case 0x1C:
      return "ReqProductCode";
    case 0x1D:
      return "ProductCode";
    case 0x30:
      return "GoToConfig";
    case 0x31:
      return "GoToConfigAck";
    case 0x32:
      return "MTData";
    case 0x34:
      return "ReqData";
    case 0x36:
      return "MTData2";
    case 0x3E:
      return "WakeUp";
    case 0x3F:
      return "WakeUpAck";
    case 0x40:
      return "Reset";
    case 0x41:
      return "ResetAck";
    case 0x42:
      return "Error";
    case 0x64:
      return "SetFilterProfile";
    case 0x65:
      return "SetFilterProfileAck";
    case 0xA4:
      return "ResetOrientation";
    case 0xA5:
      return "ResetOrientationAck";
    case 0xC0:
      return "SetOutputConfiguration";
    case 0xC1:
      return "OutputConfiguration";
    case 0xD0:
      return "SetOutputMode";
    case 0xD1:
      return "SetOutputModeAck";
    case 0xD2:
      return "SetOutputSettings";
    case 0xD3:
      return "SetOutputSettingsAck";
    case 0xD4:
      return "SetOutputSkipFactor";
    case 0xD5:
      return "SetOutputSkipFactorAck";
    default:
      return nullptr;
  }
}

const char* error_code_text(std::uint8_t code) noexcept {
  // protocols.md §2.2 (from ethz-asl mtdef.py); codes not listed there are reported as unknown.
  switch (code) {
    case 3:
      return "invalid period";
    case 4:
      return "invalid or unimplemented message";
    case 30:
      return "timer overflow";
    case 32:
      return "bad baud rate";
    case 33:
      return "invalid parameter";
    default:
      return "unknown error code";
  }
}

const char* to_string(CoordinateFrame frame) noexcept {
  switch (frame) {
    case CoordinateFrame::enu:
      return "enu";
    case CoordinateFrame::ned:
      return "ned";
    case CoordinateFrame::nwu:
      return "nwu";
    case CoordinateFrame::unknown:
      break;
  }
  return "unknown";
}

const char* to_string(Precision precision) noexcept {
  switch (precision) {
    case Precision::float32:
      return "float32";
    case Precision::fixed12_20:
      return "fixed12_20";
    case Precision::fixed16_32:
      return "fixed16_32";
    case Precision::float64:
      return "float64";
  }
  return "unknown";
}

TxFrame build_frame(std::uint8_t message_id, std::span<const std::uint8_t> payload) {
  assert(payload.size() <= kMaxCommandPayload && "xsens: command payload too long");
  TxFrame f;
  f.mid = message_id;
  f.bytes[0] = kPreamble;
  f.bytes[1] = kMasterBusId;
  f.bytes[2] = message_id;
  // Clamped as well as asserted: a release build must never write past the buffer.
  const std::size_t len = std::min(payload.size(), kMaxCommandPayload);
  f.bytes[3] = static_cast<std::uint8_t>(len);
  std::size_t n = kStdHeaderBytes;
  for (std::size_t i = 0; i < len; ++i) f.bytes[n++] = payload[i];
  unsigned sum = 0;
  for (std::size_t i = 1; i < n; ++i) sum += f.bytes[i];
  f.bytes[n++] = static_cast<std::uint8_t>((0x100U - (sum & 0xFFU)) & 0xFFU);
  f.size = n;
  return f;
}

}  // namespace fsae::drivers::xsens
