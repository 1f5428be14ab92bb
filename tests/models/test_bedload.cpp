// Simple bed-load model (models/bedload.hpp): ud, upbedload, nbedload,
// qsatbedload, qsatnup and the Theta^{3/2} scaling.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "helpers.hpp"
#include "models/bedload.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::logspace;
using sedrans::models::test::names;

namespace {
BedloadParams other_params() {
  BedloadParams p;
  p.mu_s = 0.8;
  p.mu_d = 0.35;
  p.theta_d = 0.05;
  p.phi_b = 0.55;
  p.cd_inf = 0.4;
  p.s = 2.65;
  return p;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(bedload)

BOOST_AUTO_TEST_CASE(threshold_velocity_ud_for_paper_water_values) {
  // 4 mu_s (s-1) / (3 C_d^inf) = 4*6*1/1.5 = 16
  BOOST_TEST(ud(paper_water_bedload()) == 4.0, tt::tolerance(1e-14));
  BOOST_TEST(ud(0.8, 0.4, 2.65) == std::sqrt(4.0 * 0.8 * 1.65 / 1.2), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(flux_identity_q_equals_n_u_over_phi_b) {
  for (const BedloadParams& p : {paper_water_bedload(), other_params()}) {
    for (double r : {1.0001, 1.1, 2.0, 5.0, 40.0}) {
      const double theta = r * p.theta_d;
      BOOST_TEST(qsatbedload(p, theta) ==
                     qsatnup(nbedload(p, theta), upbedload(p, theta), p.phi_b),
                 tt::tolerance(1e-13));
    }
  }
}

BOOST_AUTO_TEST_CASE(flux_vanishes_at_dynamic_threshold_with_finite_slope) {
  // Grains leave at finite velocity u_d (1 - sqrt(mu_d/mu_s)), so q rises
  // linearly from Theta_d with slope u_d (1 - sqrt(mu_d/mu_s)) / (phi_b mu_d).
  for (const BedloadParams& p : {paper_water_bedload(), other_params()}) {
    BOOST_TEST(qsatbedload(p, p.theta_d) == 0.0);
    BOOST_TEST(qsatbedload(p, 0.5 * p.theta_d) == 0.0);
    BOOST_TEST(nbedload(p, p.theta_d) == 0.0);
    const double slope = ud(p) * (1.0 - std::sqrt(p.mu_d / p.mu_s)) / (p.phi_b * p.mu_d);
    const double eps = 1e-7 * p.theta_d;
    BOOST_TEST(qsatbedload(p, p.theta_d + eps) / eps == slope, tt::tolerance(1e-5));
    BOOST_TEST(upbedload(p, p.theta_d) == ud(p) * (1.0 - std::sqrt(p.mu_d / p.mu_s)),
               tt::tolerance(1e-14));
  }
}

BOOST_AUTO_TEST_CASE(flux_scales_as_theta_three_halves_at_large_theta) {
  const BedloadParams p = paper_water_bedload();
  const double a = qsatbedload_scaling_prefactor(p);
  BOOST_TEST(a == 4.0 / (0.6 * 1.0 * std::sqrt(0.12)), tt::tolerance(1e-14));
  // q / Theta^{3/2} approaches A monotonically; corrections ~ sqrt(Theta_d/Theta)
  double previous_gap = 1.0;
  for (double r : logspace(1.0, 8.0, 8)) {
    const double theta = r * p.theta_d;
    const double gap = std::fabs(qsatbedload(p, theta) / qsatbedload_large_theta(p, theta) - 1.0);
    BOOST_TEST(gap < previous_gap);
    previous_gap = gap;
  }
  BOOST_TEST(previous_gap < 1e-3);
  // local exponent d ln q / d ln Theta -> 3/2
  const double t1 = 1e6 * p.theta_d, t2 = 1.01 * t1;
  const double exponent = std::log(qsatbedload(p, t2) / qsatbedload(p, t1)) / std::log(t2 / t1);
  BOOST_TEST(exponent == 1.5, tt::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(grain_number_linear_in_excess_shields_number) {
  const BedloadParams p = other_params();
  const double slope = 6.0 / (std::numbers::pi * p.mu_d);
  for (double r : {1.01, 1.5, 3.0, 10.0, 100.0}) {
    const double theta = r * p.theta_d;
    BOOST_TEST(nbedload(p, theta) / (theta - p.theta_d) == slope, tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(grain_velocity_linear_in_sqrt_shields_ratio) {
  // upbedload = u_d sqrt(Theta/Theta_d) - const: equal steps in sqrt(Theta)
  // give equal steps in u-bar.
  const BedloadParams p = paper_water_bedload();
  auto u = [&](double x) { return upbedload(p, x * x * p.theta_d); };
  BOOST_TEST(u(3.0) - u(2.0) == u(2.0) - u(1.0), tt::tolerance(1e-13));
  BOOST_TEST(u(2.0) - u(1.0) == ud(p), tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(rejects_out_of_domain_inputs_naming_them) {
  BedloadParams p = paper_water_bedload();
  BOOST_CHECK_EXCEPTION(upbedload(p, 0.5 * p.theta_d), std::invalid_argument,
                        names("[theta_d = 0.12, inf)"));
  BOOST_CHECK_EXCEPTION(nbedload(p, -0.1), std::invalid_argument, names("theta ="));
  BOOST_CHECK_EXCEPTION(qsatnup(1.0, 1.0, 1.2), std::invalid_argument, names("phi_b"));
  BedloadParams unset;  // NaN members: forgetting one is an error
  BOOST_CHECK_EXCEPTION(qsatbedload(unset, 0.3), std::invalid_argument, names("mu_s"));
  p.s = 0.9;
  BOOST_CHECK_EXCEPTION(qsatbedload(p, 0.3), std::invalid_argument, names("s ="));
  p = paper_water_bedload();
  p.mu_d = -1.0;
  BOOST_CHECK_EXCEPTION(ud(p), std::invalid_argument, names("mu_d"));
}

BOOST_AUTO_TEST_SUITE_END()
