# The simulated voyage (binnacle/voyage.hpp, docs/voyage.md): every line parses with the project's NMEA
# parser; the compass, the gyro and the GNSS against the truth, refereed by the Poisson simulator and
# WMM2025 evaluated here; turns, geodesics, the drift, determinism; and `binnacle simulate --nmea`
# end to end, hostile voyage files included.
add_executable(binnacle_voyage_tests
  test_voyage_sim.cpp
  test_voyage_cli.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_voyage_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_voyage_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_voyage_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm")
# The CLI tests run the executable: build it first.
add_dependencies(binnacle_voyage_tests binnacle_cli)
gtest_discover_tests(binnacle_voyage_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS voyage TIMEOUT 300)
