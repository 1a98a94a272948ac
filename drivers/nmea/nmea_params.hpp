#pragma once
// The [drivers.nmea] parameters of the NMEA parser.

#include "config/params.hpp"

namespace fsae::drivers::nmea {

struct NmeaParams {
  bool lenient_checksum;
  int max_sentence_chars;
};

// Declared once; the defaults come from here.
const config::Section<NmeaParams>& nmea_section();

}  // namespace fsae::drivers::nmea
