cmake_minimum_required(VERSION 3.25)
project(brdf-ibl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BRDFIBL_WERROR "Treat warnings as errors" ON)
add_compile_options(-Wall -Wextra)
# g++ 12 reports false -Wrestrict errors inside libstdc++ for "x" + std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(BRDFIBL_WERROR)
  add_compile_options(-Werror)
endif()

# Every executable lands in one folder; the data (shaders, envmaps, brdfs, calibration) is
# found from there at run time through share/brdf-ibl (see libcommon/core/data_paths).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(BRDFIBL_SHARE_DIR ${CMAKE_BINARY_DIR}/share/brdf-ibl)
file(MAKE_DIRECTORY ${BRDFIBL_SHARE_DIR})
foreach(dir shaders envmaps brdfs calibration)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${dir} ${BRDFIBL_SHARE_DIR}/${dir} SYMBOLIC)
endforeach()

# AddressSanitizer + UndefinedBehaviorSanitizer for the whole build (scripts/test-sanitizers.sh).
option(BRDFIBL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BRDFIBL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer harnesses (tests/fuzz, bench/fuzz.sh): clang only, everything built with
# coverage instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer.
option(BRDFIBL_FUZZ "Build the libFuzzer harnesses (clang) with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BRDFIBL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BRDFIBL_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DBRDFIBL_FUZZ=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # libFuzzer's convention: readers skip whole-file checksums, so mutated inputs reach the checks behind them.
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake package points at a missing OpenCV folder: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OpenEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(libdeflate REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(libxxhash REQUIRED IMPORTED_TARGET libxxhash)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(GLEW REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)  # Debian's libtinyobjloader-dev: OBJ meshes for brdf-render
find_package(GTest REQUIRED)

add_subdirectory(libcommon)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)

install(DIRECTORY shaders envmaps brdfs calibration DESTINATION share/brdf-ibl)
