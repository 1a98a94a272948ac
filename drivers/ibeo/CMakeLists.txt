# IBEO Lux (SICK LD-MRS) Ethernet protocol: framing, payload decoders, command builders,
# parameters and the fsae-decode face. protocols.md §1 has the byte layouts.
target_sources(fsae_drivers PRIVATE
  ibeo_commands.cpp
  ibeo_decoder.cpp
  ibeo_params.cpp
  ibeo_parser.cpp
  ibeo_payload.cpp)
target_link_libraries(fsae_drivers PUBLIC nlohmann_json::nlohmann_json)
