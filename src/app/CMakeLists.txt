add_executable(sedrans main.cpp plot.cpp sweep.cpp)
target_link_libraries(sedrans PRIVATE sedrans_scene)
target_compile_definitions(sedrans PRIVATE SEDRANS_VERSION="${PROJECT_VERSION}")
set_target_properties(sedrans PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
