sedrans_add_boost_test(test_regression SOURCES test_regression.cpp LIBS sedrans_validation
                       SUITES blessed_curves LABELS regression)
