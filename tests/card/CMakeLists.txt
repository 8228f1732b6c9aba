# The deviation card: binnacle card through the real executable, read back with poppler (pdftotext,
# pdfinfo, pdffonts, pdftoppm) and xmllint; the table refereed by the Poisson simulator.
binnacle_cli_test_suite(binnacle_card_tests card 300 test_card.cpp)
target_link_libraries(binnacle_card_tests PRIVATE PkgConfig::CAIRO)
