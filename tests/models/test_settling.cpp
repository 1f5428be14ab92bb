// Terminal settling velocity (models/settling.hpp).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "helpers.hpp"
#include "models/settling.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::logspace;
using sedrans::models::test::names;

BOOST_AUTO_TEST_SUITE(settling)

BOOST_AUTO_TEST_CASE(closed_form_matches_gsl_root_of_force_balance) {
  for (double s : {1.2, 2.0, 2.65, 2000.0}) {
    for (double re : logspace(-3.0, 6.0, 28)) {
      const auto a = settling_velocity(s, re);
      const auto b = settling_velocity_root(s, re);
      BOOST_TEST(a.w == b.w, tt::tolerance(1e-10));
      BOOST_TEST(a.w_buoyant == b.w_buoyant, tt::tolerance(1e-10));
      BOOST_TEST(a.r_u == b.r_u, tt::tolerance(1e-10));
    }
  }
}

BOOST_AUTO_TEST_CASE(terminal_velocity_balances_drag_and_buoyant_weight) {
  // (pi/8) rho_f d^2 C_d w^2 = (pi/6)(rho_p - rho_f) g d^3, i.e. C_d W^2 = 4/3
  // with C_d evaluated by CdofR at the returned particle Reynolds number.
  const DragLaw law{0.4, 30.0};
  for (double re : logspace(-2.0, 5.0, 15)) {
    const auto v = settling_velocity(2.65, re, law);
    BOOST_TEST(drag_coefficient(law, v.r_u) * v.w_buoyant * v.w_buoyant == 4.0 / 3.0,
               tt::tolerance(1e-12));
    BOOST_TEST(v.r_u == v.w_buoyant * re, tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(stokes_limit_at_small_reynolds_number) {
  // Quartz clay-size grain in water, SI: d = 1 um, nu = 1e-6 m^2/s, s = 2.65.
  // Relative correction to Stokes ~ 2 sqrt(cd_inf 4/3) Re / r_c ~ 0.07 Re.
  const double d = 1e-6, nu = 1e-6, g = 9.81, s = 2.65;
  const double re = d / nu * std::sqrt((s - 1.0) * g * d);
  BOOST_TEST_REQUIRE(re < 1e-2);
  const double w_stokes_si = (s - 1.0) * g * d * d / (18.0 * nu);
  const auto v = settling_velocity(s, re);
  BOOST_TEST(v.w * std::sqrt(g * d) == w_stokes_si, tt::tolerance(1e-3));
  BOOST_TEST(v.w_buoyant == re / 18.0, tt::tolerance(1e-3));
  BOOST_TEST(settling_velocity_viscous_limit(re) == re / 18.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(newton_limit_at_large_reynolds_number) {
  const DragLaw law;  // cd_inf = 0.5
  const auto v = settling_velocity(2.65, 1e10, law);
  BOOST_TEST(v.w_buoyant == std::sqrt(4.0 / (3.0 * 0.5)), tt::tolerance(1e-3));
  BOOST_TEST(settling_velocity_inertial_limit(law) == std::sqrt(4.0 / 1.5), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(settling_velocity_increases_with_reynolds_number) {
  double previous = 0.0;
  for (double re : logspace(-3.0, 7.0, 60)) {
    const auto v = settling_velocity(2.0, re);
    BOOST_TEST(v.w_buoyant > previous);
    BOOST_TEST(v.w_buoyant < settling_velocity_inertial_limit());
    BOOST_TEST(v.w_buoyant < settling_velocity_viscous_limit(re));
    previous = v.w_buoyant;
  }
}

BOOST_AUTO_TEST_CASE(velocity_units_differ_by_sqrt_s_minus_one) {
  const auto v = settling_velocity(5.0, 10.0);
  BOOST_TEST(v.w == 2.0 * v.w_buoyant, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rejects_out_of_domain_inputs_naming_them) {
  BOOST_CHECK_EXCEPTION(settling_velocity(1.0, 10.0), std::invalid_argument, names("s ="));
  BOOST_CHECK_EXCEPTION(settling_velocity(2.0, 0.0), std::invalid_argument, names("re ="));
  BOOST_CHECK_EXCEPTION(settling_velocity(2.0, 10.0, DragLaw{0.0, 24.0}), std::invalid_argument,
                        names("cd_inf"));
  BOOST_CHECK_EXCEPTION(settling_velocity_root(2.0, 10.0, DragLaw{0.5, -1.0}),
                        std::invalid_argument, names("r_c"));
}

BOOST_AUTO_TEST_SUITE_END()
