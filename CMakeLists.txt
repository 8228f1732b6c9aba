cmake_minimum_required(VERSION 3.25)
project(binnacle VERSION 0.1.0 DESCRIPTION "Ship magnetic compass deviation toolkit" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(BINNACLE_WERROR "Treat compiler warnings as errors" OFF)
option(BINNACLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BINNACLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BINNACLE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(BINNACLE_FUZZ "Build the libFuzzer targets (fuzz/; the fuzz preset, clang++ only)" OFF)
option(BINNACLE_CLI_TESTS "Build the test suites that run the program (label cli); the asan preset has only those labelled sanitize" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(binnacle_warnings INTERFACE)
target_compile_options(binnacle_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(BINNACLE_WERROR)
  target_compile_options(binnacle_warnings INTERFACE -Werror)
endif()
if(BINNACLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/binnacle/version.hpp @ONLY)

add_subdirectory(src)

# The commit `binnacle --version` names, written at every build (only rewritten when it changes).
set(BINNACLE_COMMIT "" CACHE STRING "the commit to name in binnacle --version when the source has no .git (a tarball)")
add_custom_target(binnacle_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DCOMMIT=${BINNACLE_COMMIT}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.cpp
  COMMENT "" VERBATIM)

# The program: two executables from one set of command files (apps/binnacle/command_table.hpp).
# binnacle (target binnacle_cli) carries every command but card and serve and links neither cairo nor
# cpp-httplib, so it starts in a few milliseconds; binnacle-full (binnacle_cli_full) carries every command,
# and binnacle execs it for card, serve and the top-level help.
add_library(binnacle_cli_common OBJECT
  apps/binnacle/main.cpp
  apps/binnacle/cli_common.cpp
  apps/binnacle/report.cpp
  apps/binnacle/variation_input.cpp
  apps/binnacle/gnss_swing_report.cpp
  apps/binnacle/cmd_swing_gnss.cpp
  apps/binnacle/single_course_inputs.cpp
  apps/binnacle/cmd_actualize.cpp
  apps/binnacle/cmd_accuracy.cpp
  apps/binnacle/cmd_study.cpp
  apps/binnacle/cmd_record.cpp
  apps/binnacle/cmd_field.cpp
  apps/binnacle/cmd_sun.cpp
  apps/binnacle/cmd_observe.cpp
  apps/binnacle/cmd_latitude.cpp
  apps/binnacle/cmd_correct.cpp apps/binnacle/corrector_input.cpp
  apps/binnacle/cmd_simulate.cpp
  apps/binnacle/cmd_adjust.cpp
  apps/binnacle/cmd_nmea.cpp
  apps/binnacle/ship_input.cpp
  apps/binnacle/cmd_analyze.cpp
  apps/binnacle/cmd_table.cpp
  apps/binnacle/cmd_convert.cpp
  apps/binnacle/cmd_plot.cpp
)
add_library(binnacle_cli_heavy OBJECT
  apps/binnacle/cmd_card.cpp
  apps/binnacle/cmd_serve.cpp
  apps/binnacle/cmd_options.cpp
  apps/binnacle/option_table.cpp
  apps/binnacle/man_pages.cpp
  apps/binnacle/completion.cpp
  apps/binnacle/workbench_api.cpp
  apps/binnacle/workbench_commands.cpp
  apps/binnacle/subprocess.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp
)
target_link_libraries(binnacle_cli_heavy PRIVATE PkgConfig::HTTPLIB)
add_executable(binnacle_cli apps/binnacle/command_table.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.cpp)
add_executable(binnacle_cli_full apps/binnacle/command_table.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.cpp)
add_dependencies(binnacle_cli binnacle_build_commit)
add_dependencies(binnacle_cli_full binnacle_build_commit)
target_compile_definitions(binnacle_cli_full PRIVATE BINNACLE_FULL_PROGRAM)
set_target_properties(binnacle_cli PROPERTIES OUTPUT_NAME binnacle)
set_target_properties(binnacle_cli_full PROPERTIES OUTPUT_NAME binnacle-full)
target_link_libraries(binnacle_cli PRIVATE binnacle_cli_common)
target_link_libraries(binnacle_cli_full PRIVATE binnacle_cli_common binnacle_cli_heavy PkgConfig::HTTPLIB)
# binnacle runs binnacle-full for two commands: building one builds both.
add_dependencies(binnacle_cli binnacle_cli_full)
foreach(t binnacle_cli_common binnacle_cli_heavy binnacle_cli binnacle_cli_full)
  # The program's own code is option parsing, checks and printing around the library's calls: -O1 in
  # the optimised builds (the library keeps -O3). CLI11 is header-only and every command file
  # instantiates it, which at -O3 costs a third more of the program's compile time for no measurable gain
  # at run time (docs/performance.md). Every command file includes CLI11 and nlohmann-json: parse them once.
  target_compile_options(${t} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_link_libraries(${t} PRIVATE binnacle nlohmann_json::nlohmann_json CLI11::CLI11 binnacle_warnings Threads::Threads)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps/binnacle)
endforeach()
# Where binnacle looks for binnacle-full when it is not beside it (command_table.cpp).
foreach(t binnacle_cli binnacle_cli_full)
  target_compile_definitions(${t} PRIVATE BINNACLE_LIBEXEC_DIR="${CMAKE_INSTALL_FULL_LIBEXECDIR}/binnacle")
endforeach()
target_precompile_headers(binnacle_cli_common PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h>
  <functional> <optional> <string> <string_view> <vector>)
foreach(t binnacle_cli_heavy binnacle_cli binnacle_cli_full)
  target_precompile_headers(${t} REUSE_FROM binnacle_cli_common)
endforeach()
# The command files are compiled several at a time as one translation unit (a unity build): CLI11 is
# header-only, and its templates and inline code were generated again in every command file, the larger
# part of the program's build time (docs/performance.md). The files' private helpers therefore have
# names of their own (a shared one lives in report.hpp).
set_target_properties(binnacle_cli_common binnacle_cli_heavy PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
# Only the libraries a program uses are recorded as its dependencies (binnacle needs no cairo).
target_link_options(binnacle_cli PRIVATE -Wl,--as-needed)
target_link_options(binnacle_cli_full PRIVATE -Wl,--as-needed)
# Hardened like a Debian package (lintian's hardening checks): relocations read-only and bound at start-up.
target_link_options(binnacle_cli PRIVATE -Wl,-z,relro -Wl,-z,now)
target_link_options(binnacle_cli_full PRIVATE -Wl,-z,relro -Wl,-z,now)

# The workbench's pages (apps/binnacle/web/) are compiled into the binary, so `binnacle serve` needs no
# install tree and fetches nothing: cmake/embed_web.cmake writes them as byte arrays.
file(GLOB BINNACLE_WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/binnacle/web/*)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/apps/binnacle/web
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
  DEPENDS ${BINNACLE_WEB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
  COMMENT "Embedding the workbench's pages")

add_subdirectory(apps/wmm_convert)

if(BINNACLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BINNACLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BINNACLE_FUZZ)
  add_subdirectory(fuzz)
endif()

# Install: the program, the WMM data it reads, and the library as a CMake package (find_package(binnacle)
# gives binnacle::core … binnacle::render and binnacle::binnacle; tests/install builds a consumer with it).
# Two components, the two Debian packages of cmake/debian_package.cmake: runtime (binnacle: the program, its
# data, man pages, completion, the monitor's service, the workbench's desktop entry) and dev (binnacle-dev:
# the static libraries, headers and the CMake package). The presets configure CMAKE_INSTALL_PREFIX=/usr,
# where the package puts it; files outside the prefix (/etc, /lib/systemd) go where Debian wants them for
# /usr and under the prefix for any other (DESTDIR=… cmake --install … stages them all).
include(CMakePackageConfigHelpers)
install(TARGETS binnacle_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS binnacle_cli_full RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/binnacle COMPONENT runtime)
install(DIRECTORY data/wmm/ DESTINATION ${CMAKE_INSTALL_DATADIR}/binnacle/wmm COMPONENT runtime
  FILES_MATCHING PATTERN "*.wmm" PATTERN "*.wmm.cof" PATTERN "README.md")
get_property(binnacle_subsystem_targets GLOBAL PROPERTY BINNACLE_SUBSYSTEMS)
install(TARGETS ${binnacle_subsystem_targets} binnacle EXPORT binnacleTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/binnacle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/binnacle/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/binnacle
  COMPONENT dev)
install(EXPORT binnacleTargets NAMESPACE binnacle:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/binnacle COMPONENT dev)
configure_package_config_file(cmake/binnacleConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/binnacleConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/binnacle)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/binnacleConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/binnacleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/binnacleConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/binnacle COMPONENT dev)

# The man pages and the shell completion, from the option table (binnacle options --man, --completion).
include(cmake/man_and_completion.cmake)

# The Debian packages (scripts/package; docs/packaging.md).
include(cmake/debian_package.cmake)
