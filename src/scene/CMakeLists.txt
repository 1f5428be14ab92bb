add_library(sedrans_scene STATIC schema.cpp sections.cpp transport_case.cpp transport_checkpoint.cpp runner.cpp inflow_run.cpp summary_units.cpp physical.cpp job_files.cpp)
target_include_directories(sedrans_scene PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sedrans_scene PUBLIC sedrans_diagnostics sedrans_coupling sedrans_dem sedrans_core sedrans_fluid sedrans_models toml11::toml11)
