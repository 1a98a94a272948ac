#pragma once
// Start-up of an IBEO Lux over its TCP link: set the scan frequency (SetParameter 0x1102), then
// StartMeasure, each checked against its 0x2020 reply (the echoed command ID, error bit clear),
// retried on silence, and failed with a message naming the device. Blocking: the lidar reader
// thread runs it once after connecting, before it streams scans.

#include <optional>
#include <string>

#include "drivers/ibeo/ibeo_commands.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/transport/stream_link.hpp"

namespace fsae::drivers {

struct IbeoStartResult {
  bool ok = false;
  std::string error;  // e.g. "lidar: no reply to StartMeasure within 500 ms (3 attempts)"
};

// The Lux takes 12.5, 25 or 50 Hz only; nullopt for anything else.
[[nodiscard]] std::optional<ibeo::ScanFrequency> scan_frequency_from_hz(double hz) noexcept;

IbeoStartResult start_ibeo_blocking(StreamLink& link, ibeo::IbeoParser& parser,
                                    ibeo::ScanFrequency frequency, int reply_timeout_ms,
                                    int attempts);

}  // namespace fsae::drivers
