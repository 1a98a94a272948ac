# The original car's Arduino low-level link: command encoder, line parser, link monitor.
target_sources(fsae_drivers_parsers PRIVATE
  lowlevel_encoder.cpp
  lowlevel_parser.cpp
  lowlevel_monitor.cpp
  lowlevel_params.cpp
  lowlevel_decoder.cpp)
