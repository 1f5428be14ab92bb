add_executable(sedrans_bench bench.cpp)
target_link_libraries(sedrans_bench PRIVATE sedrans_dem)
target_compile_options(sedrans_bench PRIVATE $<$<CONFIG:Release>:-O3>)
set_target_properties(sedrans_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
