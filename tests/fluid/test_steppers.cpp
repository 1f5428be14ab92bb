// Every GSL stepper on the same column: agreement on a mild case, and on a
// stiff case either agreement or a NumericalError (never a wrong profile).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "core/errors.hpp"
#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/work_precision.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;
using namespace sedrans::fluid;

namespace {
SolverOptions opts(Stepper s, double tol, std::size_t max_steps = 2'000'000) {
  SolverOptions o;
  o.stepper = s;
  o.rel_tol = o.abs_tol = tol;
  o.max_steps = max_steps;
  return o;
}
// Stiff case of the brief: Re* = 1e4 (viscous length 1e-4 d), dense bed
// phi_b = 0.64, on a coarse output mesh so the steppers choose their steps.
StaticBedCase stiff_case() {
  StaticBedCase c;
  c.name = "stiff";
  c.re_star = 1e4;
  c.phi = AnalyticVolumeFraction{PhiShape::erfc, 0.64, 0.5};
  c.z_s = -10.0;
  c.auto_deepen = false;  // same mesh for every stepper
  c.dz_fraction = 1.0;
  c.dz_min = 0.05;
  c.z_lin_end = 1.0;
  c.growth = 1.2;
  return c;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(steppers)

BOOST_AUTO_TEST_CASE(every_stepper_agrees_with_rk8pd_on_smooth_wall) {
  SmoothWallCase c;
  const auto ref = solve_smooth_wall(c, opts(Stepper::rk8pd, 1e-12));
  for (Stepper s : all_steppers()) {
    BOOST_TEST_CONTEXT(stepper_name(s)) {
      const auto r = solve_smooth_wall(c, opts(s, 1e-10));
      BOOST_TEST(r.b == ref.b, tt::tolerance(1e-6));
      BOOST_TEST(profile_error(r.profile, ref.profile) < 1e-6);
    }
  }
}

BOOST_AUTO_TEST_CASE(every_stepper_agrees_with_rk8pd_on_mild_bed) {
  StaticBedCase c;
  c.re_star = 10.0;
  c.dz_min = 0.02;  // coarser output: keeps the low-order steppers quick
  c.dz_fraction = 1.0;
  c.growth = 1.1;
  const auto ref = solve_static_bed(c, opts(Stepper::rk8pd, 1e-12));
  for (Stepper s : all_steppers()) {
    BOOST_TEST_CONTEXT(stepper_name(s)) {
      const double tol = s == Stepper::rk2imp ? 1e-9 : 1e-10;  // 2nd order: 1e-10 costs ~1 s
      const auto r = solve_static_bed(c, opts(s, tol));
      BOOST_TEST(r.z0 == ref.z0, tt::tolerance(1e-5));
      for (double z : {-1.0, 0.0, 1.0, 100.0})
        BOOST_TEST(interpolate(r.profile.z, r.profile.u, z) == interpolate(ref.profile.z, ref.profile.u, z),
                   tt::tolerance(1e-5));
    }
  }
}

BOOST_AUTO_TEST_CASE(stiff_case_converges_or_throws_for_every_stepper) {
  const auto c = stiff_case();
  const auto ref = solve_static_bed(c, opts(Stepper::rk8pd, 1e-12));
  for (Stepper s : all_steppers())
    for (double tol : {1e-6, 1e-9}) {
      BOOST_TEST_CONTEXT(stepper_name(s) << " tol " << tol) {
        try {
          const auto r = solve_static_bed(c, opts(s, tol, 100'000));
          // a returned answer must be right to the accuracy the tolerance allows
          // (global error of the in-bed growth: up to ~1e3 tol for 2nd order)
          BOOST_TEST(std::fabs(r.z0 / ref.z0 - 1.0) < std::max(1e3 * tol, 1e-5));
          BOOST_TEST(r.tau_top == 1.0, tt::tolerance(1e-4));
        } catch (const NumericalError& e) {
          BOOST_TEST_MESSAGE("stiff case: " << stepper_name(s) << " threw: " << e.what());
          BOOST_TEST(std::string(e.what()).find(std::string(stepper_name(s))) != std::string::npos);
        }
      }
    }
}

BOOST_AUTO_TEST_CASE(work_precision_reports_every_stepper_and_tolerance) {
  SmoothWallCase c;
  const auto study = work_precision(
      "smooth wall", [&](const SolverOptions& o) { return solve_smooth_wall(c, o).profile; },
      {Stepper::rkf45, Stepper::rk8pd, Stepper::msbdf}, {1e-4, 1e-8});
  BOOST_TEST(study.points.size() == 6u);
  for (const auto& p : study.points) {
    BOOST_TEST(p.ok);
    BOOST_TEST(p.n_rhs > 0);
    BOOST_TEST(p.wall_s >= 0.0);
    BOOST_TEST(p.error < 1e-3);
  }
  BOOST_TEST(study.points[2].n_jac == 0);  // rk8pd is explicit
  BOOST_TEST(study.points[4].n_jac > 0);   // msbdf uses the Jacobian
}

BOOST_AUTO_TEST_CASE(verification_flags_a_stepper_far_above_its_tolerance) {
  // On the dense bed the in-bed growth over ~56 e-folds amplifies msbdf's
  // local error (global error 0.35 at rel_tol 1e-3): the default verification
  // (solve again at rel_tol/100) must refuse that answer, and pass rk8pd.
  const auto c = stiff_case();
  const auto good = solve_static_bed(c, opts(Stepper::rk8pd, 1e-8));
  BOOST_TEST(good.error_estimate > 0.0);
  BOOST_TEST(good.error_estimate < 1e-6);
  try {
    solve_static_bed(c, opts(Stepper::msbdf, 1e-3));
    BOOST_FAIL("expected NumericalError");
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    BOOST_TEST(m.find("msbdf") != std::string::npos);
    BOOST_TEST(m.find("global error") != std::string::npos);
  }
  SolverOptions off = opts(Stepper::msbdf, 1e-3);
  off.verify_factor = 0.0;  // switched off, the wrong answer comes back: the check is what guards it
  BOOST_TEST(solve_static_bed(c, off).error_estimate == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
