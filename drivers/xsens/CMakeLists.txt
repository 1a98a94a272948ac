# Xsens MT (Xbus): framing, legacy MTData and MTData2 decoding, configuration sequences.
target_sources(fsae_drivers_parsers PRIVATE
  xbus.cpp
  mtdata.cpp
  xsens_commands.cpp
  xsens_configurator.cpp
  xsens_params.cpp
  xsens_decoder.cpp)
