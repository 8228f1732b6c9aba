# The pictures and the card (binnacle/render/): well-formed SVG (xmllint), real text, every plotted datum
# refereed independently (the Poisson simulator for the curves, the 60° construction for the Napier
# diagram, the seed's eq. (16) in closed form for the accuracy, dates computed here for the history); the
# card as PDF through poppler; `binnacle plot` and `binnacle card` end to end.
add_library(binnacle_svg_test_util STATIC svg_test_util.cpp)
target_link_libraries(binnacle_svg_test_util PUBLIC binnacle_test_support)
target_precompile_headers(binnacle_svg_test_util REUSE_FROM binnacle_test_support)
binnacle_test_suite(binnacle_render_tests LABELS unit render TIMEOUT 300
  SOURCES test_svg_plot.cpp test_pictures_curve.cpp test_pictures_napier.cpp test_pictures_accuracy.cpp
          test_pictures_history.cpp test_pictures_gnss.cpp
  LINK binnacle_svg_test_util)
binnacle_test_suite(binnacle_render_cli_tests LABELS cli render TIMEOUT 300
  SOURCES test_pictures_cli.cpp test_card.cpp
  LINK binnacle_svg_test_util PkgConfig::CAIRO)
