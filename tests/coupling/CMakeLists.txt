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
    test_diagnostics.cpp
    test_scene_keys.cpp
    test_run_guards.cpp
    test_reproducible.cpp
    test_transient.cpp
    test_segments.cpp
    test_rigid_bed.cpp
    test_channel.cpp
    test_fluctuations.cpp
    test_hindrance.cpp
    test_grain_walls.cpp
    test_inflow.cpp
    test_threads.cpp
  LIBS sedrans_scene sedrans_diagnostics sedrans_coupling
  SUITES fluid_force feedback column settling schedule diagnostics_defs scene_keys run_guards reproducibility transient segments rigid_bed channel fluctuations hindrance grain_walls inflow_profile threads
  LABELS unit)

# A short coupled bed-load run to a steady state (~1 min).
sedrans_add_boost_test(test_coupling_slow
  SOURCES
    test_slow_main.cpp
    test_slow.cpp
  LIBS sedrans_diagnostics sedrans_coupling
  SUITES transport_water
  LABELS slow)
