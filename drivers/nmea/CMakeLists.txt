# NMEA 0183 parser, GPS epoch assembly, MTK PMTK commands and the fsae-decode JSON decoder.
target_sources(fsae_drivers_parsers PRIVATE
  gps_epoch.cpp
  nmea_decoder.cpp
  nmea_params.cpp
  nmea_parser.cpp
  nmea_sentence.cpp
  pmtk.cpp)
