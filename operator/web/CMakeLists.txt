# operator/web/: the console's tests for CTest. The console itself is built by npm
# (scripts/web: npm ci + vite build into dist/, which fsae-operator serves), not by CMake.
#   OperatorWeb.Unit  (unit)         node --test over the pure logic in src/lib/
#   OperatorWeb.E2E   (integration)  headless Chromium against the real fsae-sim, fsae-watchdog,
#                                    fsae-control, fsae-basestation and fsae-operator of this build
# Both are skipped (exit 77, SKIP_RETURN_CODE), never passed, when node is missing; the e2e
# run also when Chromium or bin/fsae-operator is missing (it prints which).
set(FSAE_WEB_SKIP 77)
find_program(FSAE_NODE node)
if(FSAE_NODE)
  set(fsae_web_unit ${FSAE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/test/)
  set(fsae_web_e2e ${FSAE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run.mjs)
else()
  set(fsae_web_unit sh -c "echo 'OperatorWeb: node not found (scripts/setup installs nodejs)'; exit ${FSAE_WEB_SKIP}")
  set(fsae_web_e2e ${fsae_web_unit})
endif()

add_test(NAME OperatorWeb.Unit COMMAND ${fsae_web_unit} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(OperatorWeb.Unit PROPERTIES LABELS unit TIMEOUT 60 SKIP_RETURN_CODE ${FSAE_WEB_SKIP})

# The sanitizer builds leave the browser run out: it tests the console and the processes'
# behaviour (about 2 minutes a run), which the Release run already does, while the operator's
# own C++ tests carry its code through ASan and TSan.
if(NOT FSAE_SANITIZED)
  add_test(NAME OperatorWeb.E2E COMMAND ${fsae_web_e2e} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(OperatorWeb.E2E PROPERTIES
    LABELS integration TIMEOUT 600 SKIP_RETURN_CODE ${FSAE_WEB_SKIP}
    ENVIRONMENT "FSAE_BUILD_DIR=${CMAKE_BINARY_DIR}"
    # five processes, a browser and real-time waits (arming, a lap): alone, as the mission runs
    RUN_SERIAL TRUE)
endif()
