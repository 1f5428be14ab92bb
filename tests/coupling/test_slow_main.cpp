// Long coupled runs (ctest label slow).
#define BOOST_TEST_MODULE coupling_slow
#include <boost/test/unit_test.hpp>
