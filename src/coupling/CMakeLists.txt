# sedrans_coupling: drag + Archimedes on grains, binned feedback, the coupled
# fluid column and the DEM-RANS run loop (paper sections II.B-II.C).
add_library(sedrans_coupling STATIC feedback.cpp column.cpp solver.cpp solver_io.cpp settling.cpp inflow.cpp)
target_include_directories(sedrans_coupling PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sedrans_coupling PUBLIC sedrans_dem sedrans_fluid sedrans_models sedrans_core)
target_compile_options(sedrans_coupling PRIVATE $<$<CONFIG:Release>:-O3>)
