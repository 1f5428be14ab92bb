// The derivations of models/paper_consistency.hpp: what the paper's stated
// numbers imply through its own equations (report section "What the paper
// leaves open").
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "helpers.hpp"
#include "models/bedload.hpp"
#include "models/drag.hpp"
#include "models/paper_consistency.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::names;

BOOST_AUTO_TEST_SUITE(paper_consistency)

BOOST_AUTO_TEST_CASE(prefactor_is_upbedload_at_threshold_in_the_papers_unit) {
  // (P) must be upbedload(Theta_d) / sqrt(s - 1) for any s: the closed form
  // is checked against the model functions it is derived from.
  for (double s : {1.5, 2.0, 2.65, 2000.0}) {
    BedloadParams p = paper_water_bedload();
    p.s = s;
    const double direct = upbedload(p, p.theta_d) / std::sqrt(s - 1.0);
    BOOST_TEST(threshold_grain_velocity_prefactor(p.mu_s, p.mu_d, p.cd_inf) == direct, tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(papers_numbers_give_a_threshold_velocity_above_unity) {
  // mu_d = 1, mu_s = 6, C_d^inf = 0.5: 4 (1 - 1/sqrt 6) = 2.3670068, while
  // the paper says "slightly smaller than unity".
  const double p = threshold_grain_velocity_prefactor(6.0, 1.0, 0.5);
  BOOST_TEST(p == 4.0 * (1.0 - 1.0 / std::sqrt(6.0)), tt::tolerance(1e-14));
  BOOST_TEST(p > 2.3);
}

BOOST_AUTO_TEST_CASE(inverse_forms_reproduce_the_prefactor) {
  // (mu_s) and (C_d) are the inverses of (P): round trips.
  for (double pre : {0.5, 0.9, 1.0, 2.0}) {
    const double mu_s = mu_s_for_threshold_prefactor(pre, 1.0, 0.5);
    BOOST_TEST(threshold_grain_velocity_prefactor(mu_s, 1.0, 0.5) == pre, tt::tolerance(1e-13));
    const double cd = cd_for_threshold_prefactor(pre, 6.0, 1.0);
    BOOST_TEST(threshold_grain_velocity_prefactor(6.0, 1.0, cd) == pre, tt::tolerance(1e-13));
  }
  // Hand values: P = 1 needs mu_s/mu_d = (1 + sqrt(3/8))^2 = 2.5997 at
  // C_d = 0.5, or C_d = 4 (sqrt 6 - 1)^2 / 3 = 2.8014 at mu_s/mu_d = 6.
  BOOST_TEST(mu_s_for_threshold_prefactor(1.0, 1.0, 0.5) == std::pow(1.0 + std::sqrt(0.375), 2), tt::tolerance(1e-14));
  BOOST_TEST(cd_for_threshold_prefactor(1.0, 6.0, 1.0) == 2.8013606859115243, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(friction_balance_drag_is_a_fixed_point_of_cdofr) {
  const DragLaw law;
  for (double mu : {0.3, 1.0, 6.0}) {
    for (double re : {1.0, 10.0, 100.0, 1e5}) {
      const double cd = drag_coefficient_at_friction_balance(mu, re, law);
      const double r_u = std::sqrt(4.0 * mu / (3.0 * cd)) * re;
      BOOST_TEST(drag_coefficient(law, r_u) == cd, tt::tolerance(1e-12));
      BOOST_TEST(cd > law.cd_inf);
    }
  }
  // Stokes limit: C_d ~ 24/R_u, so C_d = (24 / (sqrt(4 mu/3) Re))^2 at small Re.
  const double cd_small = drag_coefficient_at_friction_balance(1.0, 1e-3, law);
  BOOST_TEST(cd_small == std::pow(24.0 / (std::sqrt(4.0 / 3.0) * 1e-3), 2), tt::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(reynolds_dependent_prefactor_tends_to_the_turbulent_limit) {
  const double p_inf = threshold_grain_velocity_prefactor(6.0, 1.0, 0.5);
  const double p_big = threshold_grain_velocity_prefactor_at_re(6.0, 1.0, 1e9);
  BOOST_TEST(p_big == p_inf, tt::tolerance(1e-3));
  // At the paper's Re = 10 the grains' own slip drag gives a prefactor near
  // unity (1.0586), the paper's "slightly smaller than unity" within 6 %.
  const double p10 = threshold_grain_velocity_prefactor_at_re(6.0, 1.0, 10.0);
  BOOST_TEST(p10 == 1.0586048350345, tt::tolerance(1e-9));
  // Monotone in Re between the two.
  BOOST_TEST(threshold_grain_velocity_prefactor_at_re(6.0, 1.0, 5.0) < p10);
  BOOST_TEST(threshold_grain_velocity_prefactor_at_re(6.0, 1.0, 20.0) > p10);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_refused_by_name) {
  BOOST_CHECK_EXCEPTION(threshold_grain_velocity_prefactor(0.5, 1.0, 0.5), std::invalid_argument, names("mu_s"));
  BOOST_CHECK_EXCEPTION(threshold_grain_velocity_prefactor(6.0, 1.0, 0.0), std::invalid_argument, names("cd"));
  BOOST_CHECK_EXCEPTION(mu_s_for_threshold_prefactor(-1.0, 1.0, 0.5), std::invalid_argument, names("prefactor"));
  BOOST_CHECK_EXCEPTION(drag_coefficient_at_friction_balance(1.0, 0.0), std::invalid_argument, names("re"));
}

BOOST_AUTO_TEST_SUITE_END()
