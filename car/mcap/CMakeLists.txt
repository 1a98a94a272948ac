# car/mcap: fsae-mcap, a run directory as an MCAP file (written from the MCAP specification,
# no MCAP library) with Foxglove's JSON schemas; a strict reader for its checks and tests.
find_package(ZLIB REQUIRED)  # its crc32 (MCAP's CRC32) only: chunks are stored uncompressed
fsae_library(fsae_mcap_format
  SOURCES mcap_format.cpp mcap_writer.cpp mcap_reader.cpp
  PRIVATE_DEPS ZLIB::ZLIB)

fsae_library(fsae_mcap
  SOURCES foxglove_json.cpp run_text.cpp run_export.cpp
  DEPS fsae::fsae_mcap_format fsae::fsae_car_replay fsae::fsae_car_run fsae::fsae_control
       nlohmann_json::nlohmann_json)

fsae_executable(fsae-mcap
  SOURCES fsae_mcap_main.cpp
  DEPS fsae::fsae_mcap CLI11::CLI11)
