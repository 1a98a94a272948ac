# tests/deploy: the sd_notify helper, the liveness rule, log names, and the package's files
# (units, udev rules, default configs) checked with the tools that will read them.
if(NOT FSAE_TSAN)
  fsae_test(deploy_unit_tests
    SOURCES notify_message_test.cpp log_names_test.cpp journal_log_test.cpp unit_files_test.cpp
      relaxed_timeouts_test.cpp
    DEPS fsae::fsae_notify fsae::fsae_safety fsae::fsae_rt nlohmann_json::nlohmann_json
    LABELS unit
    PREFIX deploy.)
  target_compile_definitions(deploy_unit_tests PRIVATE
    FSAE_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
endif()

fsae_test(deploy_notify_tests
  SOURCES notifier_test.cpp
  DEPS fsae::fsae_notify
  LABELS integration
  PREFIX deploy.)

fsae_test(deploy_unit_exec_tests
  SOURCES unit_exec_test.cpp
  DEPS fsae::fsae_watchdog_io fsae::fsae_notify_logic PkgConfig::SODIUM
  LABELS integration
  PREFIX deploy.
  TIMEOUT 120)
target_compile_definitions(deploy_unit_exec_tests PRIVATE
  FSAE_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  FSAE_WATCHDOG_BIN="$<TARGET_FILE:fsae-watchdog>"
  FSAE_BASESTATION_BIN="$<TARGET_FILE:fsae-basestation>"
  FSAE_STANDIN_BIN="$<TARGET_FILE:safety_control_standin>"
  FSAE_CONTROL_BIN="$<TARGET_FILE:fsae-control>")
add_dependencies(deploy_unit_exec_tests fsae-watchdog fsae-basestation safety_control_standin)

if(NOT FSAE_SANITIZED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(_rules ${PROJECT_SOURCE_DIR}/deploy/udev/70-fsae-auto.rules)
  add_test(NAME deploy.UdevRulesParse
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_udev_rules.py ${_rules})
  add_test(NAME deploy.UdevCheckerNamesAPlantedTypo
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_udev_rules.py --plant-typo
      ${_rules})
  set_tests_properties(deploy.UdevCheckerNamesAPlantedTypo PROPERTIES
    PASS_REGULAR_EXPRESSION "unknown key 'SYMLNK'.*[1-9][0-9]* errors")
  # systemd >= 254 has its own checker: run it too where present.
  find_program(FSAE_UDEVADM udevadm)
  if(FSAE_UDEVADM)
    add_test(NAME deploy.UdevadmVerify
      COMMAND sh -c "if ${FSAE_UDEVADM} verify --help >/dev/null 2>&1; then ${FSAE_UDEVADM} verify --no-summary $0; else echo 'udevadm verify: SKIPPED: needs systemd >= 254'; fi" ${_rules})
  endif()

  add_test(NAME deploy.UnitsPassSystemdAnalyzeVerify
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_units.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
  add_test(NAME deploy.UnitVerifyNamesAPlantedTypo
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_units.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin
      --plant-typo)
  set_tests_properties(deploy.UnitVerifyNamesAPlantedTypo PROPERTIES
    PASS_REGULAR_EXPRESSION "WatchdogSecs|SKIPPED")

  # Each /etc/fsae-auto default loads in its program: known keys, values in range.
  foreach(pair fsae-control:fsae-control fsae-watchdog:fsae-watchdog fsae-operator:fsae-operator
          fsae-basestation:fsae-basestation)
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 program)
    list(GET pair 1 file)
    add_test(NAME deploy.ConfigLoads.${file}
      COMMAND ${program} --config ${PROJECT_SOURCE_DIR}/deploy/etc/${file}.toml --print-config)
    set_tests_properties(deploy.ConfigLoads.${file} PROPERTIES PASS_REGULAR_EXPRESSION "/etc/fsae-auto|/dev/fsae-|/var/lib/fsae-auto")
  endforeach()
  set_tests_properties(deploy.UdevRulesParse deploy.UdevCheckerNamesAPlantedTypo
    deploy.UnitsPassSystemdAnalyzeVerify deploy.UnitVerifyNamesAPlantedTypo
    deploy.ConfigLoads.fsae-control deploy.ConfigLoads.fsae-watchdog
    deploy.ConfigLoads.fsae-operator deploy.ConfigLoads.fsae-basestation PROPERTIES LABELS unit)
endif()

fsae_test(deploy_control_unit_tests
  SOURCES control_unit_test.cpp
  DEPS fsae::fsae_watchdog_io fsae::fsae_notify_logic
  LABELS integration
  PREFIX deploy.
  TIMEOUT 180)
target_compile_definitions(deploy_control_unit_tests PRIVATE
  FSAE_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy"
  FSAE_CONTROL_BIN="$<TARGET_FILE:fsae-control>" FSAE_SIM_BIN="$<TARGET_FILE:fsae-sim>")
add_dependencies(deploy_control_unit_tests fsae-control fsae-sim)
