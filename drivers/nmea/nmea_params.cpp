#include "drivers/nmea/nmea_params.hpp"

namespace fsae::drivers::nmea {

const config::Section<NmeaParams>& nmea_section() {
  using P = NmeaParams;
  static const config::Section<P> section{
      "drivers.nmea",
      {
          // The standard makes the checksum mandatory (protocols.md §3.1); some loggers drop it.
          config::flag("lenient_checksum", &P::lenient_checksum, false,
                       "Accept sentences with no '*HH' checksum (a wrong one is still rejected)"),
          // NMEA 0183 allows 82 including '$' and CR LF (protocols.md §3.1), but the car's
          // QStarz BT-Q818 sends 83-character GGA (every GGA in captures/qstarz-bt-q818.nmea:
          // DGPS age and station as "0000"), so the default leaves headroom; set 82 for strict.
          // 128 is the parser's fixed buffer.
          config::integer("max_sentence_chars", &P::max_sentence_chars, "chars", 16, 128, 96,
                          "Longest sentence accepted, counting '$' and CR LF (standard: 82)"),
      }};
  return section;
}

}  // namespace fsae::drivers::nmea
