# 1D RANS column solvers (paper section "Hydrodynamics"): GSL ODE steppers,
# mixing-length closures from models/mixing_length.hpp, static-bed shooting,
# prescribed-stress mode for the coupling, work-precision study.
add_library(sedrans_fluid STATIC
  fluid.hpp
  volume_fraction.cpp
  column.cpp
  smooth_wall.cpp
  static_bed.cpp
  work_precision.cpp)
target_include_directories(sedrans_fluid PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sedrans_fluid PUBLIC sedrans_models sedrans_core GSL::gsl)
