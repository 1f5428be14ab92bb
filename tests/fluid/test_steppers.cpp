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
  // a second study of the case on the first one's reference: not solved
  // again, the same errors (the solves are deterministic); a reference of
  // another tolerance is refused
  int solves = 0;
  auto counted = [&](const SolverOptions& o) { ++solves; return solve_smooth_wall(c, o).profile; };
  const auto again = work_precision("smooth wall", counted, {Stepper::rkf45}, {1e-4}, study.reference_tol, 2'000'000,
                                    0.0, &study);
  BOOST_TEST(solves == 1);
  BOOST_TEST(again.points.size() == 1u);
  BOOST_TEST(again.points[0].error == study.points[0].error);
  BOOST_TEST(again.reference_wall_s == study.reference_wall_s);
  BOOST_CHECK_THROW(work_precision("smooth wall", counted, {Stepper::rkf45}, {1e-4}, 1e-12, 2'000'000, 0.0, &study),
                    InputError);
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

namespace {
WorkPrecisionPoint pt(Stepper s, double tol, bool ok, double err, long rhs, long jac = 0) {
  WorkPrecisionPoint p;
  p.stepper = s;
  p.tol = tol;
  p.ok = ok;
  p.error = err;
  p.n_rhs = rhs;
  p.n_jac = jac;
  return p;
}
WorkPrecisionStudy study_of(const std::string& name, std::vector<WorkPrecisionPoint> pts) {
  WorkPrecisionStudy s;
  s.case_name = name;
  s.points = std::move(pts);
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(choose_stepper_takes_least_work_over_every_case) {
  // rkf45 is cheapest in case a but misses the target in case b; msbdf's
  // Jacobians count as work; rk8pd does twice the work of rkck.
  const std::vector<WorkPrecisionStudy> st{
      study_of("a", {pt(Stepper::rkf45, 1e-8, true, 1e-9, 50), pt(Stepper::rkck, 1e-8, true, 1e-9, 100),
                     pt(Stepper::rk8pd, 1e-8, true, 1e-12, 200), pt(Stepper::msbdf, 1e-8, true, 1e-7, 60, 60),
                     pt(Stepper::rkck, 1e-4, true, 1e-5, 10)}),
      study_of("b", {pt(Stepper::rkf45, 1e-8, true, 2e-6, 50), pt(Stepper::rkck, 1e-8, true, 3e-9, 100),
                     pt(Stepper::rk8pd, 1e-8, true, 1e-12, 200), pt(Stepper::msbdf, 1e-8, false, 0.0, 0, 0),
                     pt(Stepper::rkck, 1e-4, true, 1e-5, 10)})};
  const auto c = choose_stepper(st, 1e-8, 1e-6);
  BOOST_TEST(c.found);
  BOOST_TEST(fluid::stepper_name(c.stepper) == "rkck");
  BOOST_TEST(c.table.size() == 4u);  // the points at tol 1e-8 only
  BOOST_TEST(c.find(Stepper::rkck)->work == 200);
  BOOST_TEST(c.find(Stepper::rk8pd)->work == 400);
  BOOST_TEST(!c.find(Stepper::rkf45)->feasible);  // 2e-6 > target in case b
  BOOST_TEST(!c.find(Stepper::msbdf)->feasible);  // failed in case b
  BOOST_TEST(c.find(Stepper::rkck)->max_error == 3e-9);
  BOOST_TEST(c.find(Stepper::bsimp) == nullptr);
}

BOOST_AUTO_TEST_CASE(choose_stepper_breaks_a_tie_by_the_smaller_error) {
  // rkf45 and rkck within 1 % of each other: the smaller largest error wins;
  // with no tie margin the least work wins.
  const std::vector<WorkPrecisionStudy> st{
      study_of("a", {pt(Stepper::rkf45, 1e-8, true, 2e-10, 1000), pt(Stepper::rkck, 1e-8, true, 4e-11, 1005)})};
  BOOST_TEST(fluid::stepper_name(choose_stepper(st, 1e-8, 1e-6).stepper) == "rkck");
  BOOST_TEST(fluid::stepper_name(choose_stepper(st, 1e-8, 1e-6, 0.0).stepper) == "rkf45");
  // nothing meets a target below every error: no choice
  BOOST_TEST(!choose_stepper(st, 1e-8, 1e-12).found);
  // a tolerance the studies do not hold is an input error, not a silent pick
  BOOST_CHECK_THROW(choose_stepper(st, 1e-9, 1e-6), InputError);
  BOOST_CHECK_THROW(choose_stepper({}, 1e-8, 1e-6), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
