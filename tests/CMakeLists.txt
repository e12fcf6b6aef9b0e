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
# The pipeline's smoke run is its own test so that ctest -j runs it beside the rest.
set(python_env "BRDFIBL_BIN_DIR=${CMAKE_BINARY_DIR}/bin;BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR};BRDFIBL_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
add_test(NAME python_validation
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
          --ignore=${CMAKE_CURRENT_SOURCE_DIR}/python/test_pipeline.py)
add_test(NAME pipeline_smoke
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pipeline.py)
set_tests_properties(python_validation pipeline_smoke PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 900)
add_subdirectory(fuzz)
