# Development probes: small programs that explore a design question and
# print what they measure (not run by make validate or make test).
add_executable(probe_lsat probe_lsat.cpp)
target_link_libraries(probe_lsat PRIVATE sedrans_validation sedrans_scene sedrans_coupling)
target_include_directories(probe_lsat PRIVATE ${CMAKE_SOURCE_DIR}/validation/drivers)
target_compile_definitions(probe_lsat PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(probe_lsat PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/validation/probes)
