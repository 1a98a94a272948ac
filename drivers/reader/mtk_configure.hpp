#pragma once
// Start-up configuration of an MTK GPS: send $PMTK220 (fix interval) and wait for its
// $PMTK001 acknowledgement, retrying, and fail with a message naming the device when it does
// not answer or refuses. Blocking: run once by the GPS reader thread before it streams. The
// original car wrote PMTK220 from a shell script and never checked the answer.

#include <string>

#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/transport/stream_link.hpp"

namespace fsae::drivers {

struct MtkConfigureResult {
  bool ok = false;
  int attempts = 0;
  std::string error;  // e.g. "gps: no $PMTK001 for PMTK220 within 0.5 s (3 attempts)"
};

// Sentences that arrive while waiting are parsed (and dropped): the receiver keeps streaming.
MtkConfigureResult configure_mtk_rate_blocking(StreamLink& link, nmea::Parser& parser,
                                               int interval_ms, int reply_timeout_ms, int attempts);

}  // namespace fsae::drivers
