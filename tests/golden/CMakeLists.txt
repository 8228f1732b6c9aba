# The golden outputs (tests/golden/README.md): every case of cases.txt run with the binnacle executable
# just built, its stdout, stderr and exit status compared byte for byte with expected/, recorded from the
# code before the restructure of issue 14. Needs bash, perl, coreutils, gzip and poppler-utils
# (pdftotext, pdfinfo), as the card tests do.
add_test(NAME golden_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run $<TARGET_FILE:binnacle_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_outputs PROPERTIES LABELS cli TIMEOUT 300)
