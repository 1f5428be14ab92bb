// Saturation transient (models/saturation.hpp): T_sat, L_sat, accgrainbedload.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>

#include "helpers.hpp"
#include "models/bedload.hpp"
#include "models/saturation.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::names;

namespace {

// e-folding time of |up(t) - up*| found by log-linear interpolation of the
// first sample pair that brackets |delta_0|/e.
double e_folding_time(const GrainVelocityHistory& h, double up_star) {
  const double d0 = std::fabs(h.up[0] - up_star);
  const double target = std::log(d0) - 1.0;
  for (std::size_t i = 1; i < h.t.size(); ++i) {
    const double a = std::log(std::fabs(h.up[i - 1] - up_star));
    const double b = std::log(std::fabs(h.up[i] - up_star));
    if (b <= target) return h.t[i - 1] + (h.t[i] - h.t[i - 1]) * (a - target) / (a - b);
  }
  return std::nan("");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(saturation)

BOOST_AUTO_TEST_CASE(two_steady_states_give_back_the_bedload_parameters_of_nbedload_and_upbedload) {
  // n and u_bar of the model at two Shields numbers, inverted
  BedloadParams p = paper_water_bedload();
  for (double mu_s : {6.0, 1.5}) {
    p.mu_s = mu_s;
    const double t1 = 0.2, t2 = 0.4;
    const auto q = bedload_params_from_two_shields(t1, t2, nbedload(p, t1), nbedload(p, t2), upbedload(p, t1),
                                                   upbedload(p, t2), p.phi_b, p.cd_inf, p.s);
    BOOST_REQUIRE(q.has_value());
    BOOST_TEST(q->mu_d == p.mu_d, tt::tolerance(1e-12));
    BOOST_TEST(q->theta_d == p.theta_d, tt::tolerance(1e-12));
    BOOST_TEST(q->mu_s == p.mu_s, tt::tolerance(1e-12));
    BOOST_TEST(tsat_bedload(*q) == tsat_bedload(p), tt::tolerance(1e-12));
  }
  // a number of moving grains that falls with Theta has no threshold
  BOOST_TEST(!bedload_params_from_two_shields(0.2, 0.4, 2.0, 1.0, 1.0, 2.0, 0.6, 0.5, 2.0).has_value());
  // nor one whose zero lies above theta_1
  BOOST_TEST(!bedload_params_from_two_shields(0.2, 0.4, -0.1, 1.0, 1.0, 2.0, 0.6, 0.5, 2.0).has_value());
}

BOOST_AUTO_TEST_CASE(e_folding_time_of_accgrainbedload_equals_tsat) {
  BedloadParams p = paper_water_bedload();
  for (double s : {2.0, 2.65, 10.0}) {
    p.s = s;
    const double u = ud(p) * std::sqrt(2.0);  // Theta = 2 Theta_d
    const double up_star = up_steady_bedload(p, u);
    const double tsat = tsat_bedload(p);
    for (double sign : {+1.0, -1.0}) {
      const double up0 = up_star + sign * 1e-4 * (u - up_star);
      const auto h = integrate_accgrainbedload(p, u, up0, 4.0 * tsat, 400);
      BOOST_TEST(e_folding_time(h, up_star) == tsat, tt::tolerance(0.01));
      // and the grain velocity relaxes to the fixed point
      BOOST_TEST(std::fabs(h.up.back() - up_star) < 1e-4 * (u - up_star));
    }
  }
}

BOOST_AUTO_TEST_CASE(steady_grain_velocity_is_zero_of_accgrainbedload_and_equals_upbedload) {
  const BedloadParams p = paper_water_bedload();
  for (double r : {1.0, 2.0, 5.0}) {
    const double theta = r * p.theta_d;
    const double u = ud(p) * std::sqrt(theta / p.theta_d);
    const double up = up_steady_bedload(p, u);
    BOOST_TEST(up == upbedload(p, theta), tt::tolerance(1e-14));
    BOOST_TEST(std::fabs(accgrainbedload(p, u, up)) < 1e-14);
    BOOST_TEST(accgrainbedload(p, u, up - 0.1) > 0.0);  // slower grain is accelerated
    BOOST_TEST(accgrainbedload(p, u, up + 0.1) < 0.0);
  }
}

BOOST_AUTO_TEST_CASE(lsat_equals_tsat_times_steady_grain_velocity) {
  BedloadParams p = paper_water_bedload();
  p.s = 2.65;
  for (double r : {1.0, 1.5, 4.0}) {
    const double theta = r * p.theta_d;
    BOOST_TEST(lsat_bedload(p, theta) == tsat_bedload(p) * upbedload(p, theta),
               tt::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(bedload_saturation_scales_are_a_few_grain_units_for_water) {
  // Paper: "T_sat on the order of few sqrt(d/g)" and, for u close to u_d,
  // "L_sat on the order of few grain diameters".
  const BedloadParams p = paper_water_bedload();
  BOOST_TEST(tsat_bedload(p) == std::sqrt(6.0) * 4.0 / 6.0, tt::tolerance(1e-14));
  BOOST_TEST(tsat_bedload(p) > 0.5);
  BOOST_TEST(tsat_bedload(p) < 10.0);
  BOOST_TEST(lsat_bedload_u(p, ud(p)) > 1.0);
  BOOST_TEST(lsat_bedload_u(p, ud(p)) < 10.0);
}

BOOST_AUTO_TEST_CASE(saltation_lsat_proportional_to_drag_length_over_cd) {
  BOOST_TEST(lsat_saltation(2000.0, 0.5, 1.0) == 4000.0, tt::tolerance(1e-14));
  BOOST_TEST(lsat_saltation(4000.0, 0.5, 0.3) == 2.0 * lsat_saltation(2000.0, 0.5, 0.3),
             tt::tolerance(1e-14));
  BOOST_TEST(lsat_saltation(2000.0, 0.25, 0.3) == 2.0 * lsat_saltation(2000.0, 0.5, 0.3),
             tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(saltation_grain_acceleration_vanishes_at_fluid_velocity) {
  BOOST_TEST(accgrainsaltation(2000.0, 0.5, 3.0, 3.0) == 0.0);
  BOOST_TEST(accgrainsaltation(2000.0, 0.5, 3.0, 1.0) == 0.75 * 0.5 / 2000.0 * 4.0,
             tt::tolerance(1e-14));
  BOOST_TEST(accgrainsaltation(2000.0, 0.5, 1.0, 3.0) < 0.0);
}

BOOST_AUTO_TEST_CASE(rejects_out_of_domain_inputs_naming_them) {
  const BedloadParams p = paper_water_bedload();
  BOOST_CHECK_EXCEPTION(integrate_accgrainbedload(p, 4.0, 1.0, 0.0, 10), std::invalid_argument,
                        names("t_end"));
  BOOST_CHECK_EXCEPTION(lsat_bedload(p, 0.01), std::invalid_argument, names("theta ="));
  BOOST_CHECK_EXCEPTION(lsat_saltation(2000.0, 0.5, 0.0), std::invalid_argument,
                        names("c_lsat"));
  BOOST_CHECK_EXCEPTION(up_steady_bedload(p, -1.0), std::invalid_argument, names("u ="));
}

BOOST_AUTO_TEST_CASE(tsat_with_reynolds_dependent_drag) {
  using namespace sedrans::models;
  const BedloadParams p = paper_water_bedload();
  const DragLaw law;  // C_d^inf = 0.5, R_u^c = 24
  // Turbulent limit: the paper's formula.
  BOOST_TEST(tsat_bedload_at_re(p, 1e12, law) == tsat_bedload(p), boost::test_tools::tolerance(1e-5));
  // Against a direct linearisation of du/dt = (3/(4s)) [C_d(R_u) w^2 - (4/3) mu_d (s-1)]:
  // the steady slip by bisection, the rate's slope by a central difference.
  for (double re : {1.0, 10.0, 100.0}) {
    const double nu_scale = std::sqrt(p.s - 1.0) / re;  // R_u = w / nu_scale
    auto rate = [&](double w) {
      return 3.0 / (4.0 * p.s) * (drag_coefficient(law, w / nu_scale) * w * w - 4.0 / 3.0 * p.mu_d * (p.s - 1.0));
    };
    double lo = 1e-9, hi = 100.0;
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (lo + hi);
      (rate(m) < 0 ? lo : hi) = m;
    }
    const double w = 0.5 * (lo + hi), h = 1e-6 * w;
    const double t_direct = 1.0 / ((rate(w + h) - rate(w - h)) / (2.0 * h));
    BOOST_TEST(tsat_bedload_at_re(p, re, law) == t_direct, boost::test_tools::tolerance(1e-6));
  }
  // Hand value at the paper's R_e = 10 (s = 2, mu_d = 1): sqrt(w*) = 0.58774,
  // a + b/(2 sqrt w*) = 2.0249, T = 4 / (3 sqrt(4/3) 2.0249) = 0.5703.
  BOOST_TEST(tsat_bedload_at_re(p, 10.0, law) == 0.5703, boost::test_tools::tolerance(1e-3));
  BOOST_CHECK_THROW(tsat_bedload_at_re(p, 0.0, law), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
