// Penetration length of the flow into a static bed (models/bed.hpp).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "helpers.hpp"
#include "models/bed.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::names;

BOOST_AUTO_TEST_SUITE(bed)

BOOST_AUTO_TEST_CASE(penetration_length_is_about_0p2_d_for_phi_b_0p6) {
  // Paper: "phi_b ~ 0.6 and thus lambda ~ 0.2 d"; exactly sqrt(0.4/10.8).
  BOOST_TEST(penetration_length(0.6) == std::sqrt(1.0 / 27.0), tt::tolerance(1e-14));
  BOOST_TEST(penetration_length(0.6) == 0.2, tt::tolerance(0.05));
}

BOOST_AUTO_TEST_CASE(exponential_with_penetration_length_solves_viscous_bed_equation) {
  // u'' = (phi_b/(1-phi_b)) 18 u is solved by exp(z/lambda_b) iff
  // lambda_b^2 * 18 phi_b/(1-phi_b) = 1.
  for (double phi : {0.05, 0.3, 0.6, 0.64, 0.95}) {
    const double l = penetration_length(phi);
    BOOST_TEST(l * l * 18.0 * phi / (1.0 - phi) == 1.0, tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(penetration_length_decreases_with_packing) {
  BOOST_TEST(penetration_length(0.5) > penetration_length(0.6));
  BOOST_TEST(penetration_length(0.6) > penetration_length(0.7));
}

BOOST_AUTO_TEST_CASE(rejects_volume_fraction_outside_open_unit_interval) {
  BOOST_CHECK_EXCEPTION(penetration_length(0.0), std::invalid_argument, names("phi_b"));
  BOOST_CHECK_EXCEPTION(penetration_length(1.0), std::invalid_argument, names("(0, 1)"));
  BOOST_CHECK_EXCEPTION(penetration_length(-0.2), std::invalid_argument, names("phi_b"));
}

BOOST_AUTO_TEST_SUITE_END()
