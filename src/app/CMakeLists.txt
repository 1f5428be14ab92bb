add_executable(sedrans main.cpp plot.cpp sweep.cpp)
target_link_libraries(sedrans PRIVATE sedrans_scene)
# --version: the version, the git commit of the sources and the compiler (core/build_info.hpp)
target_compile_definitions(sedrans PRIVATE SEDRANS_VERSION="${PROJECT_VERSION}"
  SEDRANS_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(sedrans PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
