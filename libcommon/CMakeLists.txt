# The shared library: every tool's real work, one folder per concern.
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(brdfibl_common STATIC ${common_sources})
target_include_directories(brdfibl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(brdfibl_common PUBLIC
  BRDFIBL_VERSION="${PROJECT_VERSION}" GLM_FORCE_XYZW_ONLY)
target_link_libraries(brdfibl_common PUBLIC
  PkgConfig::OIIO Threads::Threads OpenGL::EGL OpenGL::OpenGL GLEW::GLEW glfw glm::glm CLI11::CLI11)
