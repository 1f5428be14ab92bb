# Validation drivers: one executable per claim or figure (STYLE.md, "A
# validation driver"). `make validate` runs every validate_* found here.
add_library(sedrans_validation STATIC driver.cpp reference_curves.cpp)
target_include_directories(sedrans_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sedrans_validation PUBLIC sedrans_core sedrans_fluid)

function(sedrans_add_driver name)
  add_executable(validate_${name} validate_${name}.cpp)
  target_link_libraries(validate_${name} PRIVATE sedrans_validation ${ARGN})
  target_compile_definitions(validate_${name} PRIVATE SEDRANS_DATA_DIR="${SEDRANS_DATA_DIR}")
  set_target_properties(validate_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/validation)
endfunction()

sedrans_add_driver(figUwall sedrans_fluid)
sedrans_add_driver(fig_z0 sedrans_fluid)
sedrans_add_driver(work_precision sedrans_fluid)

add_executable(bless_reference_curves bless_reference_curves.cpp)
target_link_libraries(bless_reference_curves PRIVATE sedrans_validation sedrans_fluid)
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short HEAD OUTPUT_VARIABLE SEDRANS_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SEDRANS_COMMIT)
  set(SEDRANS_COMMIT "unknown")
endif()
target_compile_definitions(bless_reference_curves PRIVATE SEDRANS_COMMIT="${SEDRANS_COMMIT}")
set_target_properties(bless_reference_curves PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/validation)
sedrans_add_driver(bedload_flume sedrans_models)
sedrans_add_driver(collisions sedrans_dem sedrans_scene)
target_compile_definitions(validate_collisions PRIVATE SEDRANS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
