file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${unit_sources})
target_link_libraries(unit_tests PRIVATE brdfibl_common GTest::gtest GTest::gtest_main)
add_dependencies(unit_tests brdfibl_oiio)
target_compile_definitions(unit_tests PRIVATE BRDFIBL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR}")

# The Python validation tests run under Debian's own python3 (its OpenImageIO
# bindings do not load under other interpreters), from ctest like the rest.
add_test(NAME python_validation
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python_validation PROPERTIES
  ENVIRONMENT "BRDFIBL_BIN_DIR=${CMAKE_BINARY_DIR}/bin;BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR};BRDFIBL_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  TIMEOUT 900)
add_subdirectory(fuzz)
