# The Debian packages, built by CPack's DEB generator (`scripts/package`; docs/packaging.md says why CPack
# rather than dpkg-buildpackage):
#   binnacle_<version>_amd64.deb      the program, its WMM data, man pages, shell completion, the monitor's
#                                     systemd unit and its /etc/binnacle/monitor.conf, the workbench's
#                                     desktop entry and icon (component runtime)
#   binnacle-dev_<version>_amd64.deb  the static libraries, headers and CMake package (component dev)
# The version is project(VERSION) in CMakeLists.txt, its one place: CPack, `binnacle --version`, the man
# pages and the Debian changelog read it; CHANGELOG.md must have a section for it (checked here).

# --- The release notes: CHANGELOG.md's section for this version gives the date of the Debian changelog.
file(STRINGS ${PROJECT_SOURCE_DIR}/CHANGELOG.md binnacle_release_line
  REGEX "^## \\[${PROJECT_VERSION}\\] - [0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]$")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/CHANGELOG.md)
if(NOT binnacle_release_line)
  message(FATAL_ERROR "CHANGELOG.md has no section \"## [${PROJECT_VERSION}] - YYYY-MM-DD\" for the version in "
                      "CMakeLists.txt's project(VERSION): add the release notes of ${PROJECT_VERSION} first")
endif()
string(REGEX REPLACE "^.* - ([0-9]+)-([0-9]+)-([0-9]+)$" "\\1;\\2;\\3" binnacle_release_ymd "${binnacle_release_line}")
list(GET binnacle_release_ymd 0 y)
list(GET binnacle_release_ymd 1 m)
list(GET binnacle_release_ymd 2 d)
string(REGEX REPLACE "^0" "" m "${m}")
string(REGEX REPLACE "^0" "" d "${d}")
# Days since 1970-01-01 of the proleptic Gregorian date (H. Hinnant's days_from_civil), then its RFC 2822
# form through string(TIMESTAMP), which honours SOURCE_DATE_EPOCH: the package never carries today's date.
set(yy ${y})
if(m LESS_EQUAL 2)
  math(EXPR yy "${y} - 1")
endif()
math(EXPR era "${yy} / 400")
math(EXPR yoe "${yy} - ${era} * 400")
math(EXPR mp "(${m} + 9) % 12")
math(EXPR doy "(153 * ${mp} + 2) / 5 + ${d} - 1")
math(EXPR doe "${yoe} * 365 + ${yoe} / 4 - ${yoe} / 100 + ${doy}")
math(EXPR binnacle_release_epoch "(${era} * 146097 + ${doe} - 719468) * 86400")
set(saved_epoch "$ENV{SOURCE_DATE_EPOCH}")
set(ENV{SOURCE_DATE_EPOCH} ${binnacle_release_epoch})
string(TIMESTAMP binnacle_release_rfc2822 "%a, %d %b %Y %H:%M:%S +0000" UTC)
if(saved_epoch STREQUAL "")
  unset(ENV{SOURCE_DATE_EPOCH})
else()
  set(ENV{SOURCE_DATE_EPOCH} "${saved_epoch}")
endif()

set(BINNACLE_MAINTAINER "The Binnacle developers <binnacle@example.org>" CACHE STRING
  "the Maintainer of the Debian packages (whoever publishes them sets their own address)")

set(pkgdir ${PROJECT_BINARY_DIR}/packaging)
file(WRITE ${pkgdir}/changelog.in
  "binnacle (${PROJECT_VERSION}) unstable; urgency=medium\n\n"
  "  * Release ${PROJECT_VERSION}. Its notes, and those of every release, are in\n"
  "    /usr/share/doc/binnacle/CHANGELOG.md.gz (Keep a Changelog).\n\n"
  " -- ${BINNACLE_MAINTAINER}  ${binnacle_release_rfc2822}\n")
configure_file(${pkgdir}/changelog.in ${pkgdir}/changelog COPYONLY)
# Debian's documentation is compressed with gzip -9n (no name, no time stamp: reproducible).
add_custom_command(OUTPUT ${pkgdir}/changelog.gz ${pkgdir}/CHANGELOG.md.gz
  COMMAND gzip -9n -c ${pkgdir}/changelog > ${pkgdir}/changelog.gz
  COMMAND gzip -9n -c ${PROJECT_SOURCE_DIR}/CHANGELOG.md > ${pkgdir}/CHANGELOG.md.gz
  DEPENDS ${pkgdir}/changelog ${PROJECT_SOURCE_DIR}/CHANGELOG.md
  COMMENT "Compressing the changelogs for the package" VERBATIM)
add_custom_target(binnacle_package_docs ALL DEPENDS ${pkgdir}/changelog.gz ${pkgdir}/CHANGELOG.md.gz)

# --- What the runtime package carries beside the program.
foreach(component runtime dev)
  set(doc ${CMAKE_INSTALL_DATADIR}/doc/binnacle)
  if(component STREQUAL "dev")
    set(doc ${CMAKE_INSTALL_DATADIR}/doc/binnacle-dev)
  endif()
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/debian/copyright ${pkgdir}/changelog.gz DESTINATION ${doc}
    COMPONENT ${component})
endforeach()
install(FILES ${pkgdir}/CHANGELOG.md.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/binnacle COMPONENT runtime)
# The monitor as a service (docs/monitor.md §As a service): the unit, installed and not enabled, and its
# configuration, a conffile. Debian's places for the prefix /usr; under the prefix for any other.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(BINNACLE_SYSTEMD_UNIT_DIR /lib/systemd/system)
else()
  set(BINNACLE_SYSTEMD_UNIT_DIR ${CMAKE_INSTALL_PREFIX}/lib/systemd/system)
endif()
file(READ ${PROJECT_SOURCE_DIR}/packaging/systemd/binnacle-monitor.service unit)
string(REPLACE "/usr/bin/binnacle " "${CMAKE_INSTALL_FULL_BINDIR}/binnacle " unit "${unit}")
string(REPLACE "/etc/binnacle/" "${CMAKE_INSTALL_FULL_SYSCONFDIR}/binnacle/" unit "${unit}")
string(REPLACE "/usr/share/doc/binnacle/" "${CMAKE_INSTALL_FULL_DATADIR}/doc/binnacle/" unit "${unit}")
file(CONFIGURE OUTPUT ${pkgdir}/binnacle-monitor.service CONTENT "${unit}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/packaging/systemd/binnacle-monitor.service)
install(FILES ${pkgdir}/binnacle-monitor.service DESTINATION ${BINNACLE_SYSTEMD_UNIT_DIR} COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/etc/monitor.conf DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/binnacle
  COMPONENT runtime)
file(WRITE ${pkgdir}/conffiles "${CMAKE_INSTALL_FULL_SYSCONFDIR}/binnacle/monitor.conf\n")
install(FILES ${PROJECT_SOURCE_DIR}/docs/monitor.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/binnacle COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/desktop/binnacle-workbench.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/desktop/binnacle.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)

# What the packages carry, built without the tests and benchmarks (scripts/package builds this target).
add_custom_target(binnacle_package_contents)
add_dependencies(binnacle_package_contents binnacle_cli binnacle_cli_full binnacle_package_docs binnacle_man_and_completion ${binnacle_subsystem_targets})

# --- CPack.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME binnacle)
# Each package's Description below starts with its own synopsis line; CPack prepends the summary to it
# unless the summary is CPack's default text.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_NAME} built using CMake")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The Binnacle developers")
set(CPACK_PACKAGE_CONTACT "${BINNACLE_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_SET_DESTDIR ON)  # files outside the prefix (/etc/binnacle, /lib/systemd/system) are staged too
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # binnacle_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${BINNACLE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME binnacle)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
# Depends: what dpkg-shlibdeps reads off the shared libraries the two executables actually link, and the
# font the deviation card embeds (found through fontconfig at run time, so no library names it).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${pkgdir}/conffiles)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "xdg-utils, bash-completion")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "chromium | firefox-esr | www-browser")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "ship magnetic compass deviation toolkit
Binnacle is for compass adjusters, ships' navigators and maritime instructors:
the exact deviation model (coefficients A to E and the shielding factor
lambda, from Poisson's equations), swing analysis and deviation tables, the
single-course method that restores coefficients B and C on one course (E. M.
Lushnikov), a compass record in SQLite, deviation at sea from the World
Magnetic Model, the sun, bearings, a gyro or GNSS, heel and correctors, and
live monitoring of an NMEA 0183 feed with corrected headings sent on.

This package carries the binnacle program, the WMM2025 data, man pages, bash
and zsh completion, a systemd unit for the monitor (installed, not enabled)
and a desktop entry for the workbench.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME binnacle-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE amd64)
# The exported CMake package finds these (cmake/binnacleConfig.cmake.in); the libraries are static.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libeigen3-dev, libfmt-dev, nlohmann-json3-dev, libsqlite3-dev, zlib1g-dev, libgeographiclib-dev, liberfa-dev, libcairo2-dev, libfontconfig-dev, pkg-config")
set(CPACK_DEBIAN_DEV_DESCRIPTION "ship magnetic compass deviation toolkit (development files)
The libraries of Binnacle as static archives with their headers and a CMake
package: find_package(binnacle) gives binnacle::core (the deviation model,
swing analysis, tables), binnacle::single_course, binnacle::ship,
binnacle::sea, binnacle::record, binnacle::nmea, binnacle::nmea_io,
binnacle::monitor, binnacle::simulation, binnacle::render and
binnacle::binnacle (all of them).")

include(CPack)
