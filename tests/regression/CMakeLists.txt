sedrans_add_boost_test(test_regression SOURCES test_regression.cpp LIBS sedrans_validation
                       SUITES blessed_curves LABELS regression)
# A reduced transport run (a few seconds) against its blessed profiles, with
# statistical tolerances (validation/drivers/transport_reference.hpp).
sedrans_add_boost_test(test_regression_transport SOURCES test_regression_transport.cpp LIBS sedrans_validation_transport
                       SUITES blessed_transport LABELS regression)
