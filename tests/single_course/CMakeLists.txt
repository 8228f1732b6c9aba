# The single-course method (actualize, accuracy, directive force, SVG plot), refereed by the Poisson
# simulator and by hand-computed values.
add_executable(binnacle_single_course_tests
  test_actualize.cpp
  test_small_angle.cpp
  test_guidance_warnings.cpp
  test_directive_force.cpp
  test_accuracy.cpp
  test_svg_plot.cpp
)
target_link_libraries(binnacle_single_course_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_single_course_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS single_course)

# End to end: `binnacle actualize`, `accuracy`, `study single-course` run as processes (fork/exec).
add_executable(binnacle_single_course_cli_tests
  test_cli_single_course.cpp
)
target_link_libraries(binnacle_single_course_cli_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_single_course_cli_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(binnacle_single_course_cli_tests binnacle_cli)
gtest_discover_tests(binnacle_single_course_cli_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "single_course;cli" TIMEOUT 120)
