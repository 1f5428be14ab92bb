// Simple saltation model (models/saltation.hpp).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "helpers.hpp"
#include "models/bedload.hpp"
#include "models/saltation.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::names;

namespace {
// Aeolian-like values (s = 2000, Theta_d ~ 0.004 as in the paper); c_f and
// a_u are arbitrary test values of the unknown prefactors.
SaltationParams air() {
  SaltationParams p;
  p.mu_s = 0.6;
  p.cd_inf = 0.5;
  p.s = 2000.0;
  p.theta_d = 0.004;
  p.phi_b = 0.6;
  p.c_f = 1.1;
  p.a_u = 0.07;
  return p;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(saltation)

BOOST_AUTO_TEST_CASE(flux_linear_in_excess_shields_number) {
  const SaltationParams p = air();
  BOOST_TEST(qsatsaltation(p, p.theta_d) == 0.0);
  const double k = qsatsaltation_prefactor(p) * (1.0 - 1.0 / p.s) * ud(p.mu_s, p.cd_inf, p.s);
  for (double r : {1.001, 1.5, 4.0, 20.0, 300.0}) {
    const double theta = r * p.theta_d;
    BOOST_TEST(qsatsaltation(p, theta) / (theta - p.theta_d) == k, tt::tolerance(1e-13));
  }
  // equal steps in Theta give equal steps in q
  const double q1 = qsatsaltation(p, 0.01), q2 = qsatsaltation(p, 0.02),
               q3 = qsatsaltation(p, 0.03);
  BOOST_TEST(q3 - q2 == q2 - q1, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(mean_grain_velocity_independent_of_shields_number) {
  // u-bar recovered from the flux and grain number, (6/pi) phi_b q / n, is
  // the same at every Theta and equals a_u u_d.
  const SaltationParams p = air();
  const double expected = p.a_u * ud(p.mu_s, p.cd_inf, p.s);
  for (double r : {1.01, 2.0, 10.0, 100.0}) {
    const double theta = r * p.theta_d;
    const double from_flux =
        qsatsaltation(p, theta) * p.phi_b / (std::numbers::pi / 6.0 * nsaltation(p, theta));
    BOOST_TEST(from_flux == expected, tt::tolerance(1e-13));
    BOOST_TEST(upsaltation(p, theta) == expected, tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(flux_identity_q_equals_n_u_over_phi_b) {
  const SaltationParams p = air();
  for (double theta : {0.005, 0.02, 0.1}) {
    BOOST_TEST(qsatsaltation(p, theta) ==
                   qsatnup(nsaltation(p, theta), upsaltation(p, theta), p.phi_b),
               tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(grain_number_matches_bedload_form_with_mu_d_equal_c_f_s_over_s_minus_1) {
  // Paper: mu_d read from the slope of n(Theta - Theta_d) takes the same
  // value in both regimes; the two laws coincide for mu_d = c_f s/(s-1).
  SaltationParams sp = air();
  sp.s = 3.0;  // make (1 - 1/s) matter
  BedloadParams bp;
  bp.mu_s = sp.mu_s;
  bp.mu_d = sp.c_f * sp.s / (sp.s - 1.0);
  bp.theta_d = sp.theta_d;
  bp.phi_b = sp.phi_b;
  bp.cd_inf = sp.cd_inf;
  bp.s = sp.s;
  for (double theta : {0.006, 0.05})
    BOOST_TEST(nsaltation(sp, theta) == nbedload(bp, theta), tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(rejects_unset_fit_parameters_and_bad_theta_naming_them) {
  SaltationParams p = air();
  p.c_f = std::nan("");
  BOOST_CHECK_EXCEPTION(qsatsaltation(p, 0.01), std::invalid_argument, names("c_f"));
  p = air();
  p.a_u = 0.0;
  BOOST_CHECK_EXCEPTION(upsaltation(p, 0.01), std::invalid_argument, names("a_u"));
  BOOST_CHECK_EXCEPTION(upsaltation(air(), 0.001), std::invalid_argument, names("theta ="));
  BOOST_CHECK_EXCEPTION(nsaltation(air(), -1.0), std::invalid_argument, names("theta ="));
}

BOOST_AUTO_TEST_SUITE_END()
