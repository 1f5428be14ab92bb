add_library(sedrans_core STATIC output.cpp compare.cpp checkpoint.cpp run_folder.cpp memory.cpp)
target_include_directories(sedrans_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
# the program version is written into checkpoints (a resume checks it)
set_source_files_properties(checkpoint.cpp PROPERTIES COMPILE_DEFINITIONS SEDRANS_VERSION="${PROJECT_VERSION}")
