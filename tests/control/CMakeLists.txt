# control/ tests. Suite names start with "Control" so `ctest -R Control` selects them.
fsae_test(control_map_tests
  SOURCES
    wyp_format_test.cpp
    map_file_test.cpp
    geojson_test.cpp
    recorder_test.cpp
    map_edit_test.cpp
    example_maps_test.cpp
    map_mutation_test.cpp
    map_edges_test.cpp
  DEPS fsae::fsae_control nlohmann_json::nlohmann_json
  LABELS unit)

# The alloc guard objects are linked in so the control step's heap calls are really counted.
fsae_test(control_tests
  SOURCES
    spline_test.cpp
    progress_test.cpp
    speed_profile_test.cpp
    pid_test.cpp
    stanley_test.cpp
    route_curve_test.cpp
    landmark_offset_test.cpp
    control_params_test.cpp
    control_step_test.cpp
    closed_loop_test.cpp
    lqr_lateral_test.cpp
    racing_line_drive_test.cpp
    $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_control fsae::fsae_rt
  LABELS unit)

# [control.lqr]'s choices, and [vehicle.dynamics] reaching each consumer on both sides of the
# layering (control/ itself may not include sim/; a test may link both).
fsae_test(control_lqr_params_tests
  SOURCES lqr_params_test.cpp vehicle_dynamics_test.cpp
  DEPS fsae::fsae_control fsae::fsae_sim fsae::fsae_sim_racing
  LABELS unit)

# g++ 12 -O3 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105329); the
# tests build strings that way freely.
target_compile_options(control_map_tests PRIVATE -Wno-restrict)
target_compile_options(control_tests PRIVATE -Wno-restrict)
target_compile_options(control_lqr_params_tests PRIVATE -Wno-restrict)
add_subdirectory(bench)

# fsae-map run as a process.
fsae_test(control_cli_tests
  SOURCES fsae_map_cli_test.cpp
  DEPS fsae::fsae_control
  LABELS integration)
target_compile_options(control_cli_tests PRIVATE -Wno-restrict)
target_compile_definitions(control_cli_tests PRIVATE FSAE_MAP_BIN="$<TARGET_FILE:fsae-map>")
add_dependencies(control_cli_tests fsae-map)

# The grip rule's speed profile (issue 17 item 3).
fsae_test(control_grip_tests
  SOURCES grip_speed_test.cpp longitudinal_ff_test.cpp $<TARGET_OBJECTS:fsae_alloc_guard>
  DEPS fsae::fsae_control fsae::fsae_rt fsae::fsae_sim_racing
  LABELS unit)
