# IBEO Lux (SICK LD-MRS) Ethernet protocol: framing, payload decoders, command builders,
# parameters and the fsae-decode face. protocols.md §1 has the byte layouts.
target_sources(fsae_drivers_parsers PRIVATE
  ibeo_commands.cpp
  ibeo_decoder.cpp
  ibeo_params.cpp
  ibeo_parser.cpp
  ibeo_payload.cpp)
