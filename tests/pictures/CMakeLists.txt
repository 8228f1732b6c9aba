# The pictures (binnacle/render/pictures.hpp, `binnacle plot`): well-formed SVG (xmllint), real text, and every
# plotted datum refereed independently: the Poisson simulator for the curves, the 60° construction for the
# Napier diagram, the seed's eq. (16) in closed form for the accuracy, dates computed here for the history.
binnacle_cli_test_suite(binnacle_pictures_tests pictures 300
  svg_test_util.cpp
  test_pictures_curve.cpp
  test_pictures_napier.cpp
  test_pictures_accuracy.cpp
  test_pictures_history.cpp
  test_pictures_cli.cpp
)
