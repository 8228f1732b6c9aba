# The layering check (scripts/check-layering): on synthetic trees and a copy of this one (deliberate
# violations must fail), and on this tree itself (it must follow the layering declared in src/CMakeLists.txt).
add_test(NAME layering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit)

add_test(NAME layering_real_tree
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-layering ${PROJECT_SOURCE_DIR})
set_tests_properties(layering_real_tree PROPERTIES LABELS unit)
