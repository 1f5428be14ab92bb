// A scene written in SI ([physical], models/conversions.hpp): the control
// parameters s, Theta, Re of two cases a researcher would write, against
// values worked out by hand from the definitions (paper, "Dimensionless
// numbers for transport"), and the units that carry results back to SI.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "models/conversions.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;

namespace {
// Quartz sand, d = 250 um, in air at 20 C and 1 atm (rho_f = 1.204 kg/m^3,
// nu = 1.516e-5 m^2/s), u* = 0.4 m/s.
PhysicalInputs sand_in_air() { return {250e-6, 2650.0, 1.204, 1.516e-5, 9.81}; }
// Gravel, d = 2 mm, under water at 10 C (rho_f = 999.7 kg/m^3,
// nu = 1.306e-6 m^2/s), u* = 5 cm/s.
PhysicalInputs gravel_in_water() { return {2e-3, 2650.0, 999.7, 1.306e-6, 9.81}; }
}  // namespace

BOOST_AUTO_TEST_SUITE(conversions_si)

// By hand: s = 2650/1.204 = 2200.997;
// Theta = 1.204 x 0.4^2 / ((2650 - 1.204) x 9.81 x 2.5e-4)
//       = 0.19264 / (2648.796 x 2.4525e-3) = 0.19264 / 6.49617 = 0.0296544;
// Re = (2.5e-4/1.516e-5) sqrt(2199.997 x 9.81 x 2.5e-4)
//    = 16.4908 x sqrt(5.39549) = 16.4908 x 2.32282 = 38.3051.
BOOST_AUTO_TEST_CASE(sand_in_air_gives_the_hand_computed_s_theta_re) {
  const auto c = control_parameters_si(sand_in_air(), 0.4);
  BOOST_TEST(c.s == 2200.997, tt::tolerance(1e-6));
  BOOST_TEST(c.theta == 0.0296544, tt::tolerance(1e-5));
  BOOST_TEST(c.re == 38.3051, tt::tolerance(1e-5));
  // Re_* = d u*/nu = 2.5e-4 x 0.4 / 1.516e-5 = 6.59631 = Re sqrt(Theta)
  BOOST_TEST(re_star(c.re, c.theta) == 6.59631, tt::tolerance(1e-5));
}

// By hand: s = 2650/999.7 = 2.650795;
// Theta = 999.7 x 0.05^2 / ((2650 - 999.7) x 9.81 x 2e-3)
//       = 2.49925 / (1650.3 x 1.962e-2) = 2.49925 / 32.37889 = 0.0771876;
// Re = (2e-3/1.306e-6) sqrt(1.650795 x 9.81 x 2e-3)
//    = 1531.394 x sqrt(0.0323886) = 1531.394 x 0.179968 = 275.602.
BOOST_AUTO_TEST_CASE(gravel_in_water_gives_the_hand_computed_s_theta_re) {
  const auto c = control_parameters_si(gravel_in_water(), 0.05);
  BOOST_TEST(c.s == 2.650795, tt::tolerance(1e-6));
  BOOST_TEST(c.theta == 0.0771876, tt::tolerance(1e-5));
  BOOST_TEST(c.re == 275.602, tt::tolerance(1e-5));
}

// tau = rho_f u*^2: 2.49925 Pa under water is u* = 5 cm/s, the same Theta.
BOOST_AUTO_TEST_CASE(bed_shear_stress_gives_the_same_flow_as_its_shear_velocity) {
  const auto p = gravel_in_water();
  const double u = u_star_si_from_shear_stress(2.49925, p.rho_f);
  BOOST_TEST(u == 0.05, tt::tolerance(1e-12));
  BOOST_TEST(control_parameters_si(p, u).theta == control_parameters_si(p, 0.05).theta, tt::tolerance(1e-12));
}

// The dimensionless u* of the converted flow, sqrt(Theta (s - 1)) in sqrt(g d),
// is the SI u* over the velocity unit sqrt(g d) = sqrt(9.81 x 2.5e-4) = 0.0495227 m/s.
BOOST_AUTO_TEST_CASE(converted_shear_velocity_returns_to_si_through_the_velocity_unit) {
  const auto p = sand_in_air();
  const auto c = control_parameters_si(p, 0.4);
  BOOST_TEST(velocity_unit_si(p.g, p.d) == 0.0495227, tt::tolerance(1e-6));
  BOOST_TEST(u_star_from_theta(c.theta, c.s) * velocity_unit_si(p.g, p.d) == 0.4, tt::tolerance(1e-12));
  // and the viscosity: nu = sqrt(s - 1)/Re in d sqrt(g d)
  BOOST_TEST(nu_from_reynolds(c.re, c.s) * flux_unit_si(p) == p.nu, tt::tolerance(1e-12));
}

// Units of results: time sqrt(d/g) = sqrt(2e-3/9.81) = 0.0142784 s; a flux of
// 1 d sqrt(g d) is 2e-3 x 0.140071 = 2.80143e-4 m^2/s, and at phi_b = 0.6 of
// quartz 2650 x 0.6 x 2.80143e-4 = 0.445427 kg/(m s).
BOOST_AUTO_TEST_CASE(units_of_results_match_hand_values_for_gravel) {
  const auto p = gravel_in_water();
  BOOST_TEST(time_unit_si(p.g, p.d) == 0.0142784, tt::tolerance(1e-5));
  BOOST_TEST(flux_unit_si(p) == 2.80143e-4, tt::tolerance(1e-5));
  BOOST_TEST(mass_flux_si(flux_unit_si(p), p.rho_p, 0.6) == 0.445427, tt::tolerance(1e-5));
  // settling without flow: s and Re only
  const auto c = control_parameters_si(p);
  BOOST_TEST(c.theta == 0.0);
  BOOST_TEST(c.re == 275.602, tt::tolerance(1e-5));
}

// A grain as light as the fluid has no buoyant weight: refused by name.
BOOST_AUTO_TEST_CASE(grain_not_denser_than_fluid_is_refused) {
  PhysicalInputs p = gravel_in_water();
  p.rho_p = p.rho_f;
  BOOST_CHECK_THROW(control_parameters_si(p, 0.05), std::invalid_argument);
  try {
    control_parameters_si(p, 0.05);
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("s") != std::string::npos);
  }
  BOOST_CHECK_THROW(u_star_si_from_shear_stress(-1.0, 1000.0), std::invalid_argument);
  BOOST_CHECK_THROW(mass_flux_si(1.0, 2650.0, 0.0), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
