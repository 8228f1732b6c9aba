# The simulated voyage (binnacle/simulation/voyage.hpp, docs/voyage.md): every line parses with the project's NMEA
# parser; the compass, the gyro and the GNSS against the truth, refereed by the Poisson simulator and
# WMM2025 evaluated here; turns, geodesics, the drift, determinism; and `binnacle simulate --nmea`
# end to end, hostile voyage files included.
binnacle_cli_test_suite(binnacle_voyage_tests voyage 300
  test_voyage_sim.cpp
  test_voyage_cli.cpp)
