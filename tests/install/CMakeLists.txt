# The installed tree as a user gets it: `cmake --install`, then a consumer built with find_package(binnacle).
add_test(NAME install_and_consume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_consume PROPERTIES LABELS "cli;install" TIMEOUT 300)
# The Debian packages: built by CPack, lintian, installed into a throw-away root with dpkg and used there.
add_test(NAME debian_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR}
  ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(debian_package PROPERTIES LABELS "cli;install;package" TIMEOUT 600)
