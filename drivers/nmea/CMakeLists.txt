# NMEA 0183 parser, MTK PMTK commands and the fsae-decode JSON decoder (issue 3).
target_sources(fsae_drivers PRIVATE
  gps_epoch.cpp
  nmea_decoder.cpp
  nmea_params.cpp
  nmea_parser.cpp
  nmea_sentence.cpp
  pmtk.cpp)
