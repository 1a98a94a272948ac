# Xsens MT (Xbus): framing, legacy MTData and MTData2 decoding, configuration sequences.
target_sources(fsae_drivers PRIVATE
  xbus.cpp
  mtdata.cpp
  xsens_commands.cpp
  xsens_configurator.cpp
  xsens_params.cpp
  xsens_decoder.cpp)
# stream_decoder.hpp (the decoder interface) is built on nlohmann::json.
target_link_libraries(fsae_drivers PUBLIC nlohmann_json::nlohmann_json)
