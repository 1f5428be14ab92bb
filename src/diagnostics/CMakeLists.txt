# sedrans_diagnostics: flux, profiles, transport layer, z0 fit, steady state,
# exchange time (paper sections III-V), from a running coupled solver.
add_library(sedrans_diagnostics STATIC transport.cpp transport_io.cpp health.cpp vtk.cpp inflow.cpp)
target_include_directories(sedrans_diagnostics PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sedrans_diagnostics PUBLIC sedrans_coupling sedrans_dem sedrans_fluid sedrans_models sedrans_core)
