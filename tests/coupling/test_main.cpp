// Unit tests of the DEM-RANS coupling (src/coupling) and its diagnostics.
#define BOOST_TEST_MODULE coupling
#include <boost/test/unit_test.hpp>
