// Prescribed fluid stress tau_f(z) = u_*^2 - tau_p(z) (eq:taufp), the mode the
// coupling uses: it must reproduce the solves it generalises.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::fluid;

BOOST_AUTO_TEST_SUITE(prescribed_stress)

BOOST_AUTO_TEST_CASE(unit_stress_reproduces_smooth_wall) {
  const SmoothWallCase sw;  // differential closure, z+_0 = 0.01
  const auto ref = solve_smooth_wall(sw);
  PrescribedStressCase c;
  c.nu = 1.0;
  c.closure = sw.closure;
  c.tau_f = [](double) { return 1.0; };
  c.start = smooth_wall_start(c.closure, 1.0, sw.z_start);
  c.grid = ref.profile.z;
  const auto p = solve_prescribed_stress(c);
  for (std::size_t i = 0; i < p.size(); i += 7) BOOST_TEST(p.u[i] == ref.profile.u[i], tt::tolerance(1e-12));
  BOOST_TEST(log_law_intercept(p, 1e6, 0.4) == ref.b, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(unit_stress_reproduces_smooth_wall_in_grain_units) {
  // Same flow, lengths in d with nu = 1/Re* = 0.5: u(z) = u+(z/nu).
  const SmoothWallCase sw;
  const auto ref = solve_smooth_wall(sw);
  const double nu = 0.5;
  PrescribedStressCase c;
  c.nu = nu;
  c.tau_f = [](double) { return 1.0; };
  c.start = smooth_wall_start(c.closure, nu, sw.z_start * nu);
  c.grid = make_mesh(c.start.z, 10.0, 0.01, 1e4, 1.02);
  const auto p = solve_prescribed_stress(c);
  for (double z : {0.1, 1.0, 100.0})
    BOOST_TEST(interpolate(p.z, p.u, z) == interpolate(ref.profile.z, ref.profile.u, z / nu), tt::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(stress_from_a_static_bed_solve_reproduces_its_velocity) {
  // tau_f(z) taken from the static-bed solution (linear interpolation on its
  // mesh) must give back the bed's u(z): the two modes share one integrator.
  StaticBedCase b;
  b.re_star = 10.0;
  const auto bed = solve_static_bed(b);
  const auto zt = bed.profile.z;
  const auto tt_ = bed.profile.tau;
  PrescribedStressCase c;
  c.nu = bed.nu;
  c.tau_f = [zt, tt_](double z) { return interpolate(zt, tt_, std::min(std::max(z, zt.front()), zt.back())); };
  c.start = bed_start(c.closure.differential, bed.phi_b, bed.nu, b.z_s, bed.u_s);
  c.grid = bed.profile.z;
  const auto p = solve_prescribed_stress(c);
  for (double z : {-2.0, 0.0, 1.0, 10.0, 1e4})
    BOOST_TEST(interpolate(p.z, p.u, z) == interpolate(bed.profile.z, bed.profile.u, z), tt::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(reduced_stress_slows_the_flow) {
  // A grain-borne stress tau_p reduces tau_f near the bed (eq:taufp): the
  // velocity is lower everywhere than for tau_f = 1 (same start).
  PrescribedStressCase c;
  c.nu = 1.0;
  c.start = smooth_wall_start(c.closure, 1.0, 0.01, 0.5);
  c.tau_f = [](double z) { return 1.0 - 0.5 * std::exp(-z / 20.0); };
  c.grid = make_mesh(0.01, 5.0, 0.02, 1e5, 1.02);
  const auto p = solve_prescribed_stress(c);
  PrescribedStressCase u = c;
  u.tau_f = [](double) { return 1.0; };
  u.start = smooth_wall_start(c.closure, 1.0, 0.01, 1.0);
  const auto q = solve_prescribed_stress(u);
  for (std::size_t i = 1; i < p.size(); i += 11) BOOST_TEST(p.u[i] < q.u[i]);
  BOOST_TEST(p.tau.front() == 0.5, tt::tolerance(1e-3));
}

BOOST_AUTO_TEST_SUITE_END()
