# The single-setting correction from a swing (docs/correctors.md §7): correction.hpp refereed by the Poisson
# simulator (the true bare ship fitted with the settings found, swung again), random ships, whole magnets and
# limits, refusals, the Flinders bar from latitude.hpp's advice; and the `binnacle correct` CLI.
binnacle_cli_test_suite(binnacle_correction_tests correction 120
  test_correction.cpp
  test_cli_correct.cpp)
