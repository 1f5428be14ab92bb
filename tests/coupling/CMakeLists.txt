# Unit tests of the DEM-RANS coupling (src/coupling) and diagnostics
# (src/diagnostics); one ctest entry per suite.
sedrans_add_boost_test(test_coupling
  SOURCES
    test_main.cpp
    test_forces.cpp
    test_feedback.cpp
    test_column.cpp
    test_settling.cpp
    test_schedule.cpp
  LIBS sedrans_diagnostics sedrans_coupling
  SUITES fluid_force feedback column settling schedule
  LABELS unit)
