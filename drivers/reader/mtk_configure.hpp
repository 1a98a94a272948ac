#pragma once
// Start-up configuration of an MTK GPS: send $PMTK220 (fix interval) and $PMTK314 (which
// sentences, how often) and wait for each $PMTK001 acknowledgement, retrying, and fail with a
// message naming the device when it does not answer or refuses. Blocking: run once by the GPS
// reader thread before it streams. The original car wrote PMTK220 from a shell script and never
// checked the answer.

#include <string>

#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/nmea/pmtk.hpp"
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

// $PMTK314 with these divisors, acknowledged like PMTK220 ("gps: PMTK314 refused: ...").
MtkConfigureResult configure_mtk_sentences_blocking(StreamLink& link, nmea::Parser& parser,
                                                    const nmea::SentenceRates& rates,
                                                    int reply_timeout_ms, int attempts);

// What the GPS reader asks for: RMC and GGA every fix (one epoch, GpsEpochAssembler) and GST
// (error sigmas) where the receiver has it; nothing else, so no byte of the link is spent on
// sentences the car does not read.
[[nodiscard]] nmea::SentenceRates epoch_sentence_rates() noexcept;

}  // namespace fsae::drivers
