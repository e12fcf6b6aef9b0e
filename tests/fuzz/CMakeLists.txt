# Fuzz harnesses for every reader of outside input (README, "Hardening and fuzzing").
# Each <name>_fuzz.cpp is one harness; corpus/<name>/ and regressions/<name>/ are its inputs.
set(fuzz_harnesses brdf_file brdfc envcdf cube_layout exr_image obj_mesh merl mit)
list(TRANSFORM fuzz_harnesses APPEND _fuzz.cpp OUTPUT_VARIABLE fuzz_sources)

# The normal build: every committed input replayed through the same harness functions.
add_executable(fuzz_replay_tests replay_test.cpp fuzz_registry.cpp ${fuzz_sources})
target_link_libraries(fuzz_replay_tests PRIVATE brdfibl_common GTest::gtest GTest::gtest_main)
target_compile_definitions(fuzz_replay_tests PRIVATE BRDFIBL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(fuzz_replay_tests DISCOVERY_TIMEOUT ${discovery_timeout}
  PROPERTIES ENVIRONMENT "BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR}" TIMEOUT ${test_timeout})

# -DBRDFIBL_FUZZ=ON (clang): one libFuzzer binary per harness, bin/fuzz_<name> (bench/fuzz.sh runs them),
# linking the whole library, built with the fuzzing flags like everything else in that build.
if(BRDFIBL_FUZZ)
  foreach(name ${fuzz_harnesses})
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE BRDFIBL_LIBFUZZER)
    target_link_libraries(fuzz_${name} PRIVATE brdfibl_common)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
