#define BOOST_TEST_MODULE sedrans_fluid_slow
#include <boost/test/unit_test.hpp>
