# Fuzz targets: one <name>_fuzz.cpp per parser, defining LLVMFuzzerTestOneInput, with its seed
# corpus in corpus/<name>/.
# - FSAE_FUZZ=ON (clang, scripts/fuzz): each becomes a libFuzzer binary fuzz-<name>.
# - otherwise: each becomes a GoogleTest that replays its corpus plus truncated and bit-flipped
#   variants of every seed, so every build checks that no known input crashes a parser.
file(GLOB _fsae_fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${_fsae_fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${name})
  if(FSAE_FUZZ)
    add_executable(fuzz-${name} ${src})
    target_link_libraries(fuzz-${name} PRIVATE fsae::fsae_drivers_parsers)
    target_compile_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    fsae_test(fuzz_replay_${name}
      SOURCES ${src} corpus_replay_test.cpp
      DEPS fsae::fsae_drivers_parsers
      LABELS unit
      PREFIX "${name}.")
    target_compile_definitions(fuzz_replay_${name} PRIVATE
      FSAE_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  endif()
endforeach()
