# The deviation model and the swing (binnacle/core/): angles and notation, the exact model against the
# Poisson simulator, the seed's errata shown, the least squares (with a Monte Carlo check of its standard
# errors), the table, the conversions, the coefficients, the swing CSV reader, the calendar, the row of eq. (1).
binnacle_test_suite(binnacle_core_tests LABELS unit core
  SOURCES test_angle.cpp test_simulator.cpp test_model.cpp test_errata.cpp test_analysis.cpp
          test_analysis_montecarlo.cpp test_table.cpp test_conversion.cpp test_coefficients.cpp test_swing_csv.cpp
          test_calendar.cpp test_equation1_row.cpp test_json_input.cpp test_analysis_file.cpp test_text.cpp
          test_gnss_swing.cpp test_gnss_legs_csv.cpp)
