# The libFuzzer targets (docs/fuzzing.md), built by the `fuzz` preset (clang++, the whole tree compiled with
# -fsanitize=fuzzer-no-link,address,undefined; each target linked with -fsanitize=fuzzer, which brings
# libFuzzer's main). Each target links only the subsystems its reader needs, so building one builds only
# those: `cmake --build --preset fuzz --target fuzz_swing_csv`. scripts/fuzz builds and runs them all.
#
# binnacle_fuzz_target(NAME LINK target… [SOURCES file…]) makes fuzz_NAME from fuzz/fuzz_NAME.cpp (which
# defines binnacle::fuzz::fuzz_NAME, fuzz_target.hpp) and the libFuzzer entry fuzz/libfuzzer_main.cpp.
# The same fuzz_NAME.cpp files are compiled into the replay test of the normal builds (tests/fuzz/).
function(binnacle_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 f "" "" "LINK;SOURCES")
  add_executable(fuzz_${name} fuzz_${name}.cpp libfuzzer_main.cpp ${f_SOURCES})
  target_compile_definitions(fuzz_${name} PRIVATE BINNACLE_FUZZ_ENTRY=fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE ${f_LINK} binnacle_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY BINNACLE_FUZZ_TARGETS fuzz_${name})
endfunction()

binnacle_fuzz_target(nmea LINK binnacle::nmea)
binnacle_fuzz_target(timestamps LINK binnacle::nmea_io)
binnacle_fuzz_target(swing_csv LINK binnacle::core)
binnacle_fuzz_target(ship_file LINK binnacle::ship)
binnacle_fuzz_target(voyage_file LINK binnacle::simulation)
binnacle_fuzz_target(corrector_file LINK binnacle::ship)
binnacle_fuzz_target(adjust_session LINK binnacle::ship)
binnacle_fuzz_target(observation_file LINK binnacle::single_course)
binnacle_fuzz_target(analysis_file LINK binnacle::core)
binnacle_fuzz_target(record_import LINK binnacle::record)
binnacle_fuzz_target(gnss_legs LINK binnacle::core)
binnacle_fuzz_target(current_fit LINK binnacle::sea)
# The mapping is apps/binnacle/workbench_api.cpp alone (the command table, workbench_commands.cpp, needs the
# whole program): fmt, nlohmann-json, the process runner's result type and core's quote_input (the error
# replies escape the request's text).
binnacle_fuzz_target(workbench SOURCES ${PROJECT_SOURCE_DIR}/apps/binnacle/workbench_api.cpp
  LINK binnacle::core binnacle::system fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(fuzz_workbench PRIVATE ${PROJECT_SOURCE_DIR}/apps/binnacle)

get_property(binnacle_fuzz_targets GLOBAL PROPERTY BINNACLE_FUZZ_TARGETS)
add_custom_target(fuzz_targets DEPENDS ${binnacle_fuzz_targets})
