// Longer fluid studies (ctest label slow): the fig_z0 sweep, the full
// work-precision tables on the stiff cases, the R_c fit.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>

#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/work_precision.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::fluid;

BOOST_AUTO_TEST_SUITE(z0_sweep)

BOOST_AUTO_TEST_CASE(roughness_goes_from_smooth_to_rough_with_grain_reynolds_number) {
  const auto pts = sweep_z0(StaticBedCase{}, log_spaced(0.1, 1e4, 21));
  for (const auto& p : pts) {
    BOOST_TEST_MESSAGE("Re* " << p.re_star << " z0/d " << p.z0_over_d << " z0+ " << p.z0_plus
                              << " converged " << p.converged << " z_s " << p.z_s << " t " << p.wall_s);
    BOOST_TEST(p.converged);
  }
  // smooth regime: z0 ~ nu/u_* (z0+ constant within 5% for Re* <= 0.3)
  BOOST_TEST(pts[0].z0_plus == pts[2].z0_plus, tt::tolerance(0.05));
  // rough regime: z0/d grows with Re* beyond the minimum near Re* ~ 10
  BOOST_TEST(pts.back().z0_over_d > pts[10].z0_over_d);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(stepper_study)

BOOST_AUTO_TEST_CASE(stiff_cases_converge_or_fail_loudly) {
  StaticBedCase c;
  c.re_star = 1e4;
  c.phi = AnalyticVolumeFraction{PhiShape::erfc, 0.64, 0.5};
  c.z_s = -10.0;
  c.auto_deepen = false;
  const auto study = work_precision("bed Re*=1e4 phi_b=0.64",
                                    [&](const SolverOptions& o) { return solve_static_bed(c, o).profile; },
                                    all_steppers(), default_tolerances(), 1e-13, 300'000);
  for (const auto& p : study.points) {
    std::printf("%-7s tol %.0e ok %d err %.2e t %.4f s nrhs %ld njac %ld %s\n",
                std::string(stepper_name(p.stepper)).c_str(), p.tol, p.ok, p.error, p.wall_s, p.n_rhs,
                p.n_jac, p.ok ? "" : p.failure.c_str());
    if (p.ok && p.tol <= 1e-8) BOOST_TEST(p.error < 1e-3);
  }
}

BOOST_AUTO_TEST_CASE(stiff_cases_on_coarse_mesh_converge_or_fail_loudly) {
  // Coarse output mesh: the steppers choose their own steps (on the paper's
  // fine mesh the nodes cap the step and every stepper looks alike).
  for (double re : {1e4, 1e6}) {
    StaticBedCase c;
    c.re_star = re;
    c.phi = AnalyticVolumeFraction{PhiShape::erfc, 0.64, 0.5};
    c.z_s = -12.0;
    c.z_s = solve_static_bed(c).z_s;  // deep enough for this Re*, then fixed
    c.auto_deepen = false;
    c.dz_fraction = 1.0;
    c.dz_min = 0.05;
    c.z_lin_end = 1.0;
    c.growth = 1.2;
    const auto study = work_precision("coarse bed", [&](const SolverOptions& o) { return solve_static_bed(c, o).profile; },
                                      all_steppers(), {1e-3, 1e-6, 1e-9, 1e-12}, 1e-13, 200'000);
    std::printf("== coarse mesh, Re* = %g, phi_b = 0.64, z_s = %g\n", re, c.z_s);
    for (const auto& p : study.points) {
      std::printf("%-7s tol %.0e ok %d err %.2e t %.4f s nrhs %ld njac %ld steps %ld %s\n",
                  std::string(stepper_name(p.stepper)).c_str(), p.tol, p.ok, p.error, p.wall_s, p.n_rhs,
                  p.n_jac, p.n_steps, p.ok ? "" : p.failure.c_str());
      if (p.ok && p.tol <= 1e-9) BOOST_TEST(p.error < 1e-3);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(rc_fit)

BOOST_AUTO_TEST_CASE(best_rc_for_van_driest_is_near_paper_value) {
  const auto f = fit_rc_to_van_driest();
  BOOST_TEST_MESSAGE("R_c fit: " << f.r_c << " rms " << f.rms << " rms at 7: " << f.rms_at_paper);
  BOOST_TEST(f.rms <= f.rms_at_paper);
  BOOST_TEST(f.r_c > 4.0);
  BOOST_TEST(f.r_c < 12.0);
}

BOOST_AUTO_TEST_SUITE_END()
