# One folder per library under test; each adds its own Boost.Test executable.
foreach(area models fluid dem coupling scene regression fuzz python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
