# Sanitized builds run everything several times slower (the Python tests start
# instrumented tools): their ctest timeouts, and the subprocess timeouts inside
# the Python tests (BRDFIBL_TIMEOUT_SCALE), are this many times the normal ones.
if(BRDFIBL_SANITIZE OR BRDFIBL_FUZZ)
  set(default_timeout_scale 4)
else()
  set(default_timeout_scale 1)
endif()
set(BRDFIBL_TEST_TIMEOUT_SCALE ${default_timeout_scale} CACHE STRING "Factor on every test timeout (4 in sanitized builds)")
math(EXPR test_timeout "900 * ${BRDFIBL_TEST_TIMEOUT_SCALE}")
math(EXPR discovery_timeout "60 * ${BRDFIBL_TEST_TIMEOUT_SCALE}")

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${unit_sources})
target_link_libraries(unit_tests PRIVATE brdfibl_common GTest::gtest GTest::gtest_main)
add_dependencies(unit_tests brdfibl_oiio)
target_compile_definitions(unit_tests PRIVATE BRDFIBL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT ${discovery_timeout}
  PROPERTIES ENVIRONMENT "BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR}" TIMEOUT ${test_timeout})

# The Python validation tests run under Debian's own python3 (its OpenImageIO
# bindings do not load under other interpreters), from ctest like the rest:
# one ctest test per file (python_<name>), so that ctest -j runs them side by side.
set(python_env "BRDFIBL_BIN_DIR=${CMAKE_BINARY_DIR}/bin;BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR};BRDFIBL_SOURCE_DIR=${CMAKE_SOURCE_DIR};BRDFIBL_TIMEOUT_SCALE=${BRDFIBL_TEST_TIMEOUT_SCALE}")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" name ${name})
  add_test(NAME ${name} COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT ${test_timeout})
endforeach()
# Three smoke runs of the pipeline (local, through Slurm, through sem) and a cancelled render.
math(EXPR cluster_timeout "2 * ${test_timeout}")
set_tests_properties(python_pipeline_cluster PROPERTIES TIMEOUT ${cluster_timeout})
add_subdirectory(fuzz)
