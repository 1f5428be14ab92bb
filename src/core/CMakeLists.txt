add_library(sedrans_core STATIC output.cpp compare.cpp table.cpp checkpoint.cpp build_info.cpp run_folder.cpp memory.cpp)
target_include_directories(sedrans_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
# the program version is written into checkpoints (a resume checks it)
set_source_files_properties(checkpoint.cpp PROPERTIES COMPILE_DEFINITIONS SEDRANS_VERSION="${PROJECT_VERSION}")
# build_info.cpp: the git commit of the tree it was built
# from (regenerated header, git_commit.cmake), for summary.json
set(SEDRANS_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(sedrans_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${SEDRANS_GENERATED_DIR}/sedrans_git_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${SEDRANS_GENERATED_DIR}/sedrans_git_commit.hpp
  VERBATIM)
add_dependencies(sedrans_core sedrans_git_commit)
set_source_files_properties(build_info.cpp PROPERTIES INCLUDE_DIRECTORIES ${SEDRANS_GENERATED_DIR})
