#define BOOST_TEST_MODULE sedrans_fluid
#include <boost/test/unit_test.hpp>
