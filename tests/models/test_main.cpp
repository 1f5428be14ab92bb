// Boost.Test entry point of the models/ unit tests (the suites live in the
// other test_*.cpp files).
#define BOOST_TEST_MODULE sedrans_models
#include <boost/test/unit_test.hpp>
