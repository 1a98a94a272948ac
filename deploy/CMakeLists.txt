# deploy/: how the car's PC runs fsae-auto. The sd_notify helper the mains link (notify/), and
# the Debian package scripts/package builds with CPack: executables in /usr/bin, configs in
# /etc/fsae-auto (conffiles), systemd units, udev rules, the web console, maintainer scripts.
add_subdirectory(notify)

# Executables by target name; one that this tree did not build (another helper's, a trimmed
# build) is left out rather than failing the package.
set(FSAE_PACKAGE_PROGRAMS fsae-control fsae-watchdog fsae-operator fsae-basestation fsae-sim
    fsae-replay fsae-mcap fsae-rtcheck)
foreach(program IN LISTS FSAE_PACKAGE_PROGRAMS)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION bin COMPONENT fsae)
  endif()
endforeach()

# Absolute destinations: Debian's places, whatever the prefix (/usr for the package).
set(FSAE_ETC_FILES fsae-control.toml fsae-watchdog.toml fsae-operator.toml fsae-basestation.toml)
list(TRANSFORM FSAE_ETC_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/etc/ OUTPUT_VARIABLE _etc)
install(FILES ${_etc} DESTINATION /etc/fsae-auto PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ
        WORLD_READ COMPONENT fsae)
# Debian's place for a package's rules (lintian: udev-rule-in-etc); the car's copy with its
# serial numbers goes in /etc/udev/rules.d/ under the same name, which overrides this one.
install(FILES udev/70-fsae-auto.rules DESTINATION /lib/udev/rules.d COMPONENT fsae)
file(GLOB FSAE_UNITS ${CMAKE_CURRENT_SOURCE_DIR}/systemd/*.service)
install(FILES ${FSAE_UNITS} DESTINATION /lib/systemd/system COMPONENT fsae)
if(EXISTS ${PROJECT_SOURCE_DIR}/operator/web/dist/index.html)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/operator/web/dist/ DESTINATION share/fsae-auto/web
          COMPONENT fsae)
endif()

# Debian's documentation files: copyright, a compressed changelog, the deploy guide.
# A native package (no Debian revision): its changelog is changelog.gz.
set(FSAE_PACKAGE_MAINTAINER "fsae-auto team <fsae-auto@example.org>" CACHE STRING
    "Maintainer of the Debian package (name <address>)")
configure_file(debian/changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
  COMMAND gzip -9nf -k ${CMAKE_CURRENT_BINARY_DIR}/changelog
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog)
add_custom_target(fsae_package_docs ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
install(FILES debian/copyright ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz
        ${PROJECT_SOURCE_DIR}/docs/deploy.md DESTINATION share/doc/fsae-auto COMPONENT fsae)
install(FILES debian/lintian-overrides DESTINATION share/lintian/overrides RENAME fsae-auto
        COMPONENT fsae)

# conffiles: every file under /etc, so dpkg keeps local edits on upgrade and remove.
set(_conffiles "")
foreach(f IN LISTS FSAE_ETC_FILES)
  string(APPEND _conffiles "/etc/fsae-auto/${f}\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/conffiles "${_conffiles}")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fsae-auto)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_CONTACT "${FSAE_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time control of an autonomous FSAE car")
set(CPACK_PACKAGE_DESCRIPTION
    "The high-level control system of a drive-by-wire electric Formula SAE car:\nthe safety watchdog, the real-time control process, the operator's web\nconsole, the base station, the simulator and the run tools, with systemd\nunits and udev rules.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd, udev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/postinst ${CMAKE_CURRENT_SOURCE_DIR}/debian/prerm
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/postrm ${CMAKE_CURRENT_BINARY_DIR}/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Only our component: third-party install() rules (GoogleTest's) stay out of the package.
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_COMPONENTS_ALL fsae)
set(CPACK_INSTALL_CMAKE_PROJECTS "${CMAKE_BINARY_DIR};${PROJECT_NAME};fsae;/")
set(CPACK_STRIP_FILES ON)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR})
include(CPack)
