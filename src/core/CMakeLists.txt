add_library(sedrans_core STATIC output.cpp compare.cpp)
target_include_directories(sedrans_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
