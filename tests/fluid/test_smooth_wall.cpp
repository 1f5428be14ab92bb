// Law of the wall over a smooth surface (paper section "Smooth surface").
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "core/errors.hpp"
#include "fluid/smooth_wall.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::fluid;

namespace {
SmoothWallCase van_driest_case() {
  SmoothWallCase c;
  c.closure.kind = ClosureKind::van_driest;
  return c;
}
SmoothWallCase differential_case(double z_start = 1e-2) {
  SmoothWallCase c;
  c.closure.kind = ClosureKind::differential;
  c.z_start = z_start;
  return c;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(smooth_wall)

BOOST_AUTO_TEST_CASE(viscous_sublayer_has_u_equal_z) {
  for (const auto& c : {van_driest_case(), differential_case()}) {
    const auto r = solve_smooth_wall(c);
    for (double z : {0.02, 0.1, 0.5}) {
      // u+ = z+ - O(kappa^2 z+^4/R_vD^2) (van Driest) or O(l+^2) (eq:l)
      BOOST_TEST(interpolate(r.profile.z, r.profile.u, z) == z, tt::tolerance(2e-4));
    }
  }
}

BOOST_AUTO_TEST_CASE(log_law_slope_is_one_over_kappa) {
  for (const auto& c : {van_driest_case(), differential_case()}) {
    const auto r = solve_smooth_wall(c);
    const double kappa = c.closure.kappa();
    // du+/d ln z+ -> 1/kappa; the local slope approaches it like 1 + delta/z+
    // (eq:l lags kappa z by a displacement delta of a few wall units).
    const auto& p = r.profile;
    const double slope = (interpolate(p.z, p.u, 1e6, Interpolation::log_z) -
                          interpolate(p.z, p.u, 1e5, Interpolation::log_z)) / std::log(10.0);
    BOOST_TEST(slope * kappa == 1.0, tt::tolerance(1e-4));
    BOOST_TEST(p.z.back() * p.dudz.back() * kappa == 1.0, tt::tolerance(1e-4));
  }
}

BOOST_AUTO_TEST_CASE(stress_splits_into_viscous_and_turbulent_parts_summing_to_one) {
  const auto r = solve_smooth_wall(differential_case());
  const auto& p = r.profile;
  for (std::size_t i = 0; i < p.size(); i += 17) BOOST_TEST(p.tau_visc[i] + p.tau_turb[i] == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(p.tau_visc.front() == 1.0, tt::tolerance(1e-6));
  BOOST_TEST(p.tau_turb.back() == 1.0, tt::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(van_driest_intercept_is_classical_and_z0_is_a_tenth_of_viscous_length) {
  const auto r = solve_smooth_wall(van_driest_case());
  BOOST_TEST(r.converged);
  BOOST_TEST(r.b > 5.0);
  BOOST_TEST(r.b < 5.6);
  // Paper: z0 ~ 0.1 nu/u_* for R_vD = 26 (measured here 0.124, B = 5.215).
  BOOST_TEST(r.z0_plus > 0.08);
  BOOST_TEST(r.z0_plus < 0.14);
  BOOST_TEST(r.z0_plus == std::exp(-0.4 * r.b), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(intercept_converges_like_one_over_z) {
  const auto r = solve_smooth_wall(van_driest_case());
  const auto& b = r.b_by_decade;
  BOOST_TEST_REQUIRE(b.size() >= 5u);
  // B(z) - B_inf ~ 1/(2 kappa^2 z): successive decades shrink by ~10.
  const double d1 = b[b.size() - 3].b - b[b.size() - 2].b;
  const double d2 = b[b.size() - 2].b - b[b.size() - 1].b;
  BOOST_TEST(d1 / d2 == 10.0, tt::tolerance(0.1));
  BOOST_TEST(r.b_change_last_decade < 1e-4);
}

BOOST_AUTO_TEST_CASE(differential_closure_is_independent_of_start_height) {
  const auto a = solve_smooth_wall(differential_case(1e-3));
  const auto b = solve_smooth_wall(differential_case(1e-2));
  const auto c = solve_smooth_wall(differential_case(1e-1));
  BOOST_TEST(a.b == b.b, tt::tolerance(1e-8));
  // At z+_0 = 0.1 the asymptote's O(z+^2 kappa/R_c) error shows, still < 1e-6.
  BOOST_TEST(c.b == b.b, tt::tolerance(1e-6));
  // the meshes share their nodes above z+_0: compare node by node
  const std::size_t off = a.profile.size() - b.profile.size();
  for (std::size_t i = 1; i < b.profile.size(); i += 5) {
    BOOST_TEST_REQUIRE(a.profile.z[i + off] == b.profile.z[i]);
    BOOST_TEST(a.profile.u[i + off] == b.profile.u[i], tt::tolerance(1e-7));
  }
}

BOOST_AUTO_TEST_CASE(differential_closure_with_paper_rc_follows_van_driest) {
  const auto vd = solve_smooth_wall(van_driest_case());
  const auto df = solve_smooth_wall(differential_case());
  // Paper fig. figUwall: quantitative agreement. Measured |dB| = 0.065 and an
  // RMS u+ difference of 0.19 over z+ in [1, 1000] (max u+ ~ 22).
  BOOST_TEST(std::fabs(vd.b - df.b) < 0.15);
  BOOST_TEST(rms_differential_vs_van_driest(7.0, {}, 1.0, 1000.0, 100, {}) < 0.25);
}

BOOST_AUTO_TEST_CASE(start_height_outside_range_is_refused) {
  BOOST_CHECK_THROW(solve_smooth_wall(differential_case(2.0)), sedrans::InputError);
  BOOST_CHECK_THROW(solve_smooth_wall(differential_case(0.0)), sedrans::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
