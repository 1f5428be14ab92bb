# Unit tests of the 1D RANS column solvers (src/fluid) and the closure
# formulas (models/mixing_length.hpp); one ctest entry per suite.
sedrans_add_boost_test(test_fluid
  SOURCES
    test_main.cpp
    test_mixing_length.cpp
    test_column.cpp
    test_smooth_wall.cpp
    test_static_bed.cpp
    test_prescribed_stress.cpp
    test_steppers.cpp
  LIBS sedrans_fluid
  SUITES mixing_length column smooth_wall static_bed prescribed_stress steppers
  LABELS unit)

# Longer studies (label slow; named so that `ctest -R test_fluid` skips them):
# the fig_z0 sweep, the full work-precision table, the R_c fit.
sedrans_add_boost_test(fluid_studies_slow
  SOURCES
    test_slow_main.cpp
    test_slow.cpp
  LIBS sedrans_fluid
  SUITES z0_sweep stepper_study rc_fit
  LABELS slow)
