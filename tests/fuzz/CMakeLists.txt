# Fuzz harnesses for every reader of outside input (README, "Hardening and fuzzing").
# Each <name>_fuzz.cpp is one harness; corpus/<name>/ and regressions/<name>/ are its inputs.
set(fuzz_harnesses brdf_file brdfc envcdf cube_layout exr_image)
list(TRANSFORM fuzz_harnesses APPEND _fuzz.cpp OUTPUT_VARIABLE fuzz_sources)

# The normal build: every committed input replayed through the same harness functions.
add_executable(fuzz_replay_tests replay_test.cpp fuzz_registry.cpp ${fuzz_sources})
target_link_libraries(fuzz_replay_tests PRIVATE brdfibl_common GTest::gtest GTest::gtest_main)
target_compile_definitions(fuzz_replay_tests PRIVATE BRDFIBL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(fuzz_replay_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "BRDFIBL_DATA_DIR=${BRDFIBL_SHARE_DIR}")

# -DBRDFIBL_FUZZ=ON (clang): one libFuzzer binary per harness, bin/fuzz_<name> (bench/fuzz.sh runs them).
# They link only the libcommon sources the readers need, so a fuzz build compiles a
# third of the library (an undefined symbol at link time means a reader gained a dependency: add it here).
if(BRDFIBL_FUZZ)
  set(reader_sources
    brdf/assembly.cpp brdf/brdf_file.cpp brdf/brdfc_format.cpp brdf/compiled_brdf.cpp brdf/glsl_scan.cpp
    core/atomic_output.cpp core/data_paths.cpp core/hash.cpp core/json.cpp core/parallel.cpp core/populated_array.cpp
    envmap/alias_cells.cpp envmap/alias_table.cpp envmap/cube.cpp envmap/cube_layout.cpp envmap/env_distribution.cpp
    envmap/env_distribution_file.cpp envmap/env_distribution_report.cpp envmap/env_pdf_image.cpp
    envmap/env_weighting.cpp envmap/environment_input.cpp envmap/latlong.cpp
    gl/errors.cpp gl/info_log.cpp gl/program.cpp gl/shader_source.cpp
    image/exr_header_check.cpp image/exr_io.cpp image/image.cpp image/image_io.cpp image/oiio_plugin_loader.cpp image/pixel_check.cpp)
  list(TRANSFORM reader_sources PREPEND ${CMAKE_SOURCE_DIR}/libcommon/)
  add_library(brdfibl_fuzz_readers STATIC ${reader_sources})
  target_include_directories(brdfibl_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR}/libcommon)
  target_compile_definitions(brdfibl_fuzz_readers PUBLIC $<TARGET_PROPERTY:brdfibl_common,INTERFACE_COMPILE_DEFINITIONS>)
  target_link_libraries(brdfibl_fuzz_readers PUBLIC $<TARGET_PROPERTY:brdfibl_common,INTERFACE_LINK_LIBRARIES>)
  foreach(name ${fuzz_harnesses})
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE BRDFIBL_LIBFUZZER)
    target_link_libraries(fuzz_${name} PRIVATE brdfibl_fuzz_readers)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
