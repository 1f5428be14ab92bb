#define BOOST_TEST_MODULE sedrans_dem
#include <boost/test/unit_test.hpp>
