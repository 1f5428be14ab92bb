# Unit tests of the analytic submodels in models/ (one ctest entry per suite).
sedrans_add_boost_test(test_models
  SOURCES
    test_main.cpp
    test_drag.cpp
    test_settling.cpp
    test_bed.cpp
    test_bedload.cpp
    test_saltation.cpp
    test_roughness.cpp
    test_saturation.cpp
    test_fits.cpp
    test_mean_error.cpp
    test_conversions.cpp
    test_paper_consistency.cpp
    test_conversions_si.cpp
    test_channel.cpp
    test_rouse.cpp
    test_turbulent_fluctuations.cpp
  LIBS sedrans_models
  SUITES drag settling bed bedload saltation roughness saturation fits mean_error conversions paper_consistency conversions_si channel rouse turbulent_fluctuations
  LABELS unit)
