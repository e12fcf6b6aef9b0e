# The shared library: every tool's real work, one folder per concern.
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER common_sources EXCLUDE REGEX "/oiio_plugin/")
add_library(brdfibl_common STATIC ${common_sources})
target_include_directories(brdfibl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(brdfibl_common PUBLIC
  BRDFIBL_VERSION="${PROJECT_VERSION}" GLM_FORCE_XYZW_ONLY)
target_link_libraries(brdfibl_common PUBLIC
  PkgConfig::OpenEXR PkgConfig::libdeflate PkgConfig::libxxhash Threads::Threads OpenGL::EGL OpenGL::OpenGL GLEW::GLEW glfw glm::glm CLI11::CLI11 tinyobjloader::tinyobjloader ${CMAKE_DL_LIBS})

# OpenImageIO, loaded with dlopen only for formats other than EXR (see
# image/oiio_plugin_api.hpp): linking it costs every process ~0.6 s at start-up.
add_library(brdfibl_oiio MODULE oiio_plugin/oiio_plugin.cpp image/image.cpp)
target_include_directories(brdfibl_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdfibl_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(brdfibl_oiio PROPERTIES PREFIX "" OUTPUT_NAME brdfibl_oiio
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/brdf-ibl)
install(TARGETS brdfibl_oiio LIBRARY DESTINATION lib/brdf-ibl)
