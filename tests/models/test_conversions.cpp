// Unit conversions (models/conversions.hpp): round trips and consistency
// between the dimensional and dimensionless forms.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "helpers.hpp"
#include "models/conversions.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::names;

namespace {
// Quartz sand (d = 0.5 mm) in water, SI.
constexpr double kD = 5e-4, kG = 9.81, kRhoP = 2650.0, kRhoF = 1000.0, kNu = 1e-6;
constexpr double kS = kRhoP / kRhoF;
}  // namespace

BOOST_AUTO_TEST_SUITE(conversions)

BOOST_AUTO_TEST_CASE(shields_number_round_trips_through_shear_velocity) {
  for (double theta : {0.0, 0.004, 0.12, 1.0, 30.0}) {
    BOOST_TEST(theta_from_u_star(u_star_from_theta(theta, 2.0), 2.0) == theta,
               tt::tolerance(1e-14));
    BOOST_TEST(theta_from_u_star_si(u_star_si_from_theta(theta, kRhoP, kRhoF, kG, kD), kRhoP,
                                    kRhoF, kG, kD) == theta,
               tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(shields_number_matches_definition_for_sand_in_water) {
  const double u_star = 0.03;  // m/s
  const double expected = kRhoF * u_star * u_star / ((kRhoP - kRhoF) * kG * kD);
  BOOST_TEST(theta_from_u_star_si(u_star, kRhoP, kRhoF, kG, kD) == expected, tt::tolerance(1e-14));
  BOOST_TEST(expected == 0.1112, tt::tolerance(1e-3));
  // dimensionless u_* (unit sqrt(g d)) gives the same Theta
  BOOST_TEST(theta_from_u_star(u_star / velocity_unit_si(kG, kD), kS) == expected,
             tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(reynolds_number_round_trips_through_viscosity) {
  const double re = reynolds_from_nu_si(kNu, kS, kG, kD);
  BOOST_TEST(re == kD / kNu * std::sqrt((kS - 1.0) * kG * kD), tt::tolerance(1e-14));
  BOOST_TEST(nu_si_from_reynolds(re, kS, kG, kD) == kNu, tt::tolerance(1e-14));
  BOOST_TEST(reynolds_from_nu(nu_from_reynolds(10.0, 2.0), 2.0) == 10.0, tt::tolerance(1e-14));
  // dimensionless nu is nu / (d sqrt(g d))
  BOOST_TEST(nu_from_reynolds(re, kS) == kNu / (kD * velocity_unit_si(kG, kD)),
             tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(shear_reynolds_number_equals_re_sqrt_theta) {
  const double u_star = 0.025;
  const double theta = theta_from_u_star_si(u_star, kRhoP, kRhoF, kG, kD);
  const double re = reynolds_from_nu_si(kNu, kS, kG, kD);
  BOOST_TEST(re_star(re, theta) == kD * u_star / kNu, tt::tolerance(1e-13));
  BOOST_TEST(theta_from_re_star(re_star(re, theta), re) == theta, tt::tolerance(1e-14));
  BOOST_TEST(viscous_length(re, theta) == kNu / (u_star * kD), tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(drag_length_threshold_stress_and_units_are_consistent) {
  BOOST_TEST(drag_length(2000.0) == 2000.0);
  BOOST_TEST(tau_d(0.12) == 0.12);
  BOOST_TEST(tau_d_si(0.12, kRhoP, kRhoF, kG, kD) == 0.12 * stress_unit_si(kRhoP, kRhoF, kG, kD),
             tt::tolerance(1e-14));
  // rho_f u_*^2 in the stress unit is Theta
  const double u_star = 0.02;
  BOOST_TEST(kRhoF * u_star * u_star / stress_unit_si(kRhoP, kRhoF, kG, kD) ==
                 theta_from_u_star_si(u_star, kRhoP, kRhoF, kG, kD),
             tt::tolerance(1e-14));
  BOOST_TEST(time_unit_si(kG, kD) * velocity_unit_si(kG, kD) == length_unit_si(kD),
             tt::tolerance(1e-14));
  BOOST_TEST(velocity_from_buoyant(velocity_to_buoyant(1.3, 5.0), 5.0) == 1.3,
             tt::tolerance(1e-14));
  BOOST_TEST(velocity_to_buoyant(2.0, 5.0) == 1.0, tt::tolerance(1e-14));
  BOOST_TEST(flux_from_buoyant(flux_to_buoyant(0.7, 2.65), 2.65) == 0.7, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rejects_out_of_domain_inputs_naming_them) {
  BOOST_CHECK_EXCEPTION(u_star_from_theta(0.1, 1.0), std::invalid_argument, names("s ="));
  BOOST_CHECK_EXCEPTION(u_star_from_theta(-0.1, 2.0), std::invalid_argument, names("theta"));
  BOOST_CHECK_EXCEPTION(nu_from_reynolds(0.0, 2.0), std::invalid_argument, names("re ="));
  BOOST_CHECK_EXCEPTION(theta_from_u_star_si(0.1, 900.0, 1000.0, kG, kD), std::invalid_argument,
                        names("(1, inf)"));
  BOOST_CHECK_EXCEPTION(viscous_length(10.0, 0.0), std::invalid_argument, names("theta"));
  BOOST_CHECK_EXCEPTION(time_unit_si(0.0, kD), std::invalid_argument, names("g ="));
}

BOOST_AUTO_TEST_SUITE_END()
