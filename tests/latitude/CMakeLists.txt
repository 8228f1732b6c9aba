# B and C with the magnetic latitude (docs/latitude.md): the permanent/induced split, predictions, the
# Flinders bar, the one-place bracket and the voyage forecast, refereed by the Poisson simulator in the
# WMM2025 field at real places; and the `binnacle latitude` CLI.
binnacle_cli_test_suite(binnacle_latitude_tests latitude 120
  test_latitude.cpp
  test_latitude_montecarlo.cpp
  test_voyage.cpp
  test_cli_latitude.cpp)
