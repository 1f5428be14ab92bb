// The shared column integrator: mesh, Jacobian, input checks and the
// failures that must throw instead of returning a wrong profile.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "fluid/column.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;
using namespace sedrans::fluid;

namespace {
bool message_has(const std::exception& e, const std::string& a, const std::string& b = "") {
  const std::string m = e.what();
  return m.find(a) != std::string::npos && (b.empty() || m.find(b) != std::string::npos);
}

ColumnProblem smooth_problem(ClosureKind k) {
  ColumnProblem p;
  p.name = "test smooth";
  p.nu = 1.0;
  p.closure.kind = k;
  p.stress = ConstantStress{1.0};
  return p;
}

void check_jacobian(const ColumnProblem& p, double z, std::vector<double> y) {
  const std::size_t n = column_dimension(p);
  std::vector<double> J(n * n), dfdz(n), fp(n), fm(n);
  column_jacobian(p, z, y.data(), J.data(), dfdz.data());
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * std::fabs(y[j]);
    auto yp = y, ym = y;
    yp[j] += h;
    ym[j] -= h;
    column_rhs(p, z, yp.data(), fp.data());
    column_rhs(p, z, ym.data(), fm.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double fd = (fp[i] - fm[i]) / (2 * h);
      BOOST_TEST_CONTEXT("d f" << i << " / d y" << j << " at z = " << z) {
        BOOST_TEST(J[i * n + j] == fd, tt::tolerance(1e-5));
      }
    }
  }
}
}  // namespace

BOOST_AUTO_TEST_SUITE(column)

BOOST_AUTO_TEST_CASE(mesh_is_uniform_then_geometric_and_ends_on_top) {
  const auto z = make_mesh(-5.0, 3.0, 0.01, 1e4, 1.05);
  BOOST_TEST(z.front() == -5.0);
  BOOST_TEST(z.back() == 1e4);
  BOOST_TEST(z[1] - z[0] == 0.01, tt::tolerance(1e-9));
  BOOST_TEST(z[800] == 3.0, tt::tolerance(1e-12));
  BOOST_TEST((z[802] - z[801]) / (z[801] - z[800]) == 1.05, tt::tolerance(1e-9));
  for (std::size_t i = 1; i < z.size(); ++i) BOOST_TEST_REQUIRE(z[i] > z[i - 1]);
}

BOOST_AUTO_TEST_CASE(bad_mesh_parameters_name_the_parameter) {
  try {
    make_mesh(0.0, 1.0, 0.1, 10.0, 3.0);
    BOOST_FAIL("expected InputError");
  } catch (const InputError& e) {
    BOOST_TEST(message_has(e, "growth", "3"));
  }
  BOOST_CHECK_THROW(make_mesh(0.0, 1.0, -0.1, 10.0, 1.1), InputError);
}

BOOST_AUTO_TEST_CASE(stepper_names_round_trip_and_unknown_name_lists_allowed) {
  for (Stepper s : all_steppers()) BOOST_TEST((stepper_from_name(stepper_name(s)) == s));
  try {
    stepper_from_name("rk45");
    BOOST_FAIL("expected InputError");
  } catch (const InputError& e) {
    BOOST_TEST(message_has(e, "fluid.stepper", "rk8pd"));
  }
  BOOST_TEST(stepper_is_implicit(Stepper::msbdf));
  BOOST_TEST(!stepper_is_implicit(Stepper::rkf45));
}

BOOST_AUTO_TEST_CASE(analytic_jacobian_matches_finite_differences) {
  check_jacobian(smooth_problem(ClosureKind::differential), 3.0, {2.5, 0.4});
  check_jacobian(smooth_problem(ClosureKind::van_driest), 30.0, {12.0});
  ColumnProblem b;
  b.name = "test bed";
  b.nu = 0.01;
  b.stress = BedDrag{};
  check_jacobian(b, -0.3, {0.7, 0.05, 0.6});
  check_jacobian(b, -4.0, {1e-9, 1e-8, 1e-10});
  ColumnProblem q = smooth_problem(ClosureKind::differential);
  q.stress = PrescribedStress{[](double z) { return 1.0 - std::exp(-z); }};
  check_jacobian(q, 0.5, {0.2, 0.01});
}

BOOST_AUTO_TEST_CASE(explicit_z_derivative_matches_finite_differences) {
  ColumnProblem b;
  b.nu = 0.1;
  b.stress = BedDrag{};
  std::vector<double> y{0.3, 0.02, 0.5}, J(9), dfdz(3), fp(3), fm(3);
  const double z = 0.2, h = 1e-5;
  column_jacobian(b, z, y.data(), J.data(), dfdz.data());
  column_rhs(b, z + h, y.data(), fp.data());
  column_rhs(b, z - h, y.data(), fm.data());
  BOOST_TEST(dfdz[2] == (fp[2] - fm[2]) / (2 * h), tt::tolerance(1e-6));
  BOOST_TEST(dfdz[0] == 0.0);
}

BOOST_AUTO_TEST_CASE(grid_must_start_at_the_start_state) {
  const auto p = smooth_problem(ClosureKind::van_driest);
  ColumnState s;
  s.z = 0.1;
  BOOST_CHECK_THROW(integrate_column(p, s, {0.0, 1.0}, {}), InputError);
}

BOOST_AUTO_TEST_CASE(van_driest_inside_a_bed_is_refused) {
  ColumnProblem p;
  p.closure.kind = ClosureKind::van_driest;
  p.stress = BedDrag{};
  try {
    integrate_column(p, ColumnState{}, {0.0, 1.0}, {});
    BOOST_FAIL("expected InputError");
  } catch (const InputError& e) {
    BOOST_TEST(message_has(e, "van Driest", "differential"));
  }
}

BOOST_AUTO_TEST_CASE(differential_closure_without_seed_is_refused) {
  auto p = smooth_problem(ClosureKind::differential);
  ColumnState s;  // l = 0: fixed point of eq:l, the flow would never become turbulent
  BOOST_CHECK_THROW(integrate_column(p, s, {0.0, 1.0}, {}), InputError);
}

BOOST_AUTO_TEST_CASE(bad_tolerance_names_the_key) {
  SolverOptions o;
  o.rel_tol = -1.0;
  try {
    validate(o);
    BOOST_FAIL("expected InputError");
  } catch (const InputError& e) {
    BOOST_TEST(message_has(e, "fluid.rel_tol", "-1"));
  }
}

BOOST_AUTO_TEST_CASE(non_finite_stress_throws_naming_height_and_stepper) {
  auto p = smooth_problem(ClosureKind::differential);
  p.name = "nan case";
  p.stress = PrescribedStress{[](double z) {
    return z > 2.0 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  }};
  const auto s = smooth_wall_start(p.closure, 1.0, 0.01);
  SolverOptions o;
  o.stepper = Stepper::rkck;
  try {
    integrate_column(p, s, make_mesh(0.01, 5.0, 0.05, 100.0, 1.1), o);
    BOOST_FAIL("expected NumericalError");
  } catch (const NumericalError& e) {
    BOOST_TEST(message_has(e, "nan case", "rkck"));
    BOOST_TEST(message_has(e, "z = 2"));
  }
}

BOOST_AUTO_TEST_CASE(too_many_steps_throws) {
  const auto p = smooth_problem(ClosureKind::differential);
  SolverOptions o;
  o.max_steps = 10;
  BOOST_CHECK_THROW(integrate_column(p, smooth_wall_start(p.closure, 1.0, 0.01),
                                     make_mesh(0.01, 5.0, 0.05, 100.0, 1.1), o),
                    NumericalError);
}

BOOST_AUTO_TEST_CASE(step_size_underflow_throws) {
  const auto p = smooth_problem(ClosureKind::differential);
  SolverOptions o;
  o.h_min_rel = 10.0;  // any step is "too small": the guard must fire
  o.stepper = Stepper::rkf45;
  try {
    integrate_column(p, smooth_wall_start(p.closure, 1.0, 0.01), make_mesh(0.01, 5.0, 0.5, 100.0, 1.1), o);
    BOOST_FAIL("expected NumericalError");
  } catch (const NumericalError& e) {
    BOOST_TEST(message_has(e, "underflow", "rkf45"));
  }
}

BOOST_AUTO_TEST_CASE(user_stress_exception_propagates_unchanged) {
  auto p = smooth_problem(ClosureKind::differential);
  p.stress = PrescribedStress{[](double z) -> double {
    if (z > 1.0) throw InputError("tau_f table ends at z = 1");
    return 1.0;
  }};
  BOOST_CHECK_THROW(integrate_column(p, smooth_wall_start(p.closure, 1.0, 0.01),
                                     make_mesh(0.01, 5.0, 0.05, 100.0, 1.1), {}),
                    InputError);
}

BOOST_AUTO_TEST_CASE(interpolation_is_exact_for_linear_and_logarithmic_data) {
  std::vector<double> z{1.0, 10.0, 100.0}, lin{1.0, 10.0, 100.0}, lg{0.0, 1.0, 2.0};
  BOOST_TEST(interpolate(z, lin, 5.5) == 5.5, tt::tolerance(1e-14));
  BOOST_TEST(interpolate(z, lg, std::sqrt(10.0), Interpolation::log_z) == 0.5, tt::tolerance(1e-14));
  BOOST_CHECK_THROW(interpolate(z, lin, 1000.0), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
