add_executable(sedrans main.cpp)
target_link_libraries(sedrans PRIVATE sedrans_scene)
# --version: the version, the git commit of the sources (build/generated/
# commit.hpp, written at every build by commit.cmake) and the compiler
add_custom_target(sedrans_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/commit.hpp
  COMMENT "sedrans --version: git commit")
add_dependencies(sedrans sedrans_commit)
target_include_directories(sedrans PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(sedrans PRIVATE SEDRANS_VERSION="${PROJECT_VERSION}"
  SEDRANS_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
set_target_properties(sedrans PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
