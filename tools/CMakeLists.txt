# One folder per tool, each a thin main.cpp over libcommon.
file(GLOB tool_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(tool ${tool_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${tool} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/main.cpp)
    add_executable(${tool} ${tool}/main.cpp)
    target_link_libraries(${tool} PRIVATE brdfibl_common)
    add_dependencies(${tool} brdfibl_oiio)  # loaded at run time for non-EXR formats
    install(TARGETS ${tool} RUNTIME DESTINATION bin)
    list(APPEND BRDFIBL_TOOLS ${tool})
  endif()
endforeach()
set(BRDFIBL_TOOLS ${BRDFIBL_TOOLS} PARENT_SCOPE)
