# Airy's method, guided (docs/adjustment.md): the session's instructions and estimate, refereed by a
# simulated adjuster who moves physical correctors (correctors.hpp) on a simulated Poisson ship; and the
# `binnacle adjust` CLI (session files, standard input, --json, hostile input, the teaching mode).
binnacle_cli_test_suite(binnacle_adjustment_tests adjustment 300
  test_adjustment.cpp
  test_adjustment_end_to_end.cpp
  test_cli_adjust.cpp)
