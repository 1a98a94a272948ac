# control/ tests. Suite names start with "Control" so `ctest -R Control` selects them.
fsae_test(control_map_tests
  SOURCES
    wyp_format_test.cpp
    map_file_test.cpp
    geojson_test.cpp
    recorder_test.cpp
    map_edit_test.cpp
  DEPS fsae::fsae_control nlohmann_json::nlohmann_json
  LABELS unit)
# g++ 12 -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329); the
# tests build strings that way freely.
target_compile_options(control_map_tests PRIVATE -Wno-restrict)
