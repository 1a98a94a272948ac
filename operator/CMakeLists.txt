# operator/: fsae-operator, the non-RT process for maps, the operator link and the web console
# (issue 14). Logic in fsae_operator (sessions, map JSON, store, preview, runs, SSE hub, the
# HTTP routes); the main is thin. The web console's sources and built assets are operator/web/.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

fsae_library(fsae_operator
  SOURCES operator_params.cpp password.cpp sessions.cpp map_json.cpp map_store.cpp
    map_preview.cpp runs.cpp run_scans.cpp sse_hub.cpp car_link.cpp operator_server.cpp
    server_security.cpp server_maps.cpp server_car.cpp server_runs.cpp joystick_receiver.cpp
    joystick_routes.cpp
  DEPS fsae::fsae_config fsae::fsae_control fsae::fsae_control_client fsae::fsae_car_run
    fsae::fsae_car_replay fsae::fsae_basestation_core fsae::fsae_safety_link
    nlohmann_json::nlohmann_json PkgConfig::HTTPLIB PkgConfig::SODIUM Threads::Threads)
# The console's built assets in the source tree are the default operator.web_root.
target_compile_definitions(fsae_operator PRIVATE
  FSAE_OPERATOR_WEB_DIST="${CMAKE_CURRENT_SOURCE_DIR}/web/dist")

fsae_executable(fsae-operator
  SOURCES fsae_operator_main.cpp
  DEPS fsae::fsae_operator fsae::fsae_notify CLI11::CLI11)

# The web console: its unit tests and its browser tests against the real processes.
add_subdirectory(web)
