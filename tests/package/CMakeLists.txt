# The installed CMake package (issue 14): install the build into a prefix inside the build
# tree and build a separate project against it with find_package(poinsot).
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-test
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
# the installed prefix is the fixture of python/'s installed-module test
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 FIXTURES_SETUP poinsot_installed_prefix)
set(POINSOT_INSTALLED_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/consumer-test/prefix CACHE INTERNAL "the package_consumer test's prefix")
