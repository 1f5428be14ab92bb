#include "fluid/smooth_wall.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "models/gsl_scope.hpp"

namespace sedrans::fluid {

namespace {
}  // namespace

std::vector<double> log_spaced(double a, double b, int n) {
  if (!(a > 0.0 && b > a && n >= 2)) throw InputError("log_spaced: need 0 < a < b and n >= 2");
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = a * std::pow(b / a, double(i) / (n - 1));
  v.back() = b;
  return v;
}

double log_law_intercept(const ColumnProfile& p, double z, double kappa) {
  return interpolate(p.z, p.u, z, Interpolation::log_z) - std::log(z) / kappa;
}

SmoothWallResult solve_smooth_wall(const SmoothWallCase& c, const SolverOptions& o) {
  const bool diff = c.closure.kind == ClosureKind::differential;
  const double z0 = diff ? c.z_start : 0.0;
  if (diff && !(c.z_start > 0.0 && c.z_start < 1.0))
    throw InputError("smooth wall: z_start = " + core::format_double(c.z_start) +
                     " z+ is outside (0, 1); the near-wall asymptote of eq:l needs z+ << 1");
  if (!(c.z_top >= 1e3))
    throw InputError("smooth wall: z_top = " + core::format_double(c.z_top) + " z+ < 1e3 does not reach the log region");
  ColumnProblem p;
  p.name = std::string("smooth wall, ") + std::string(closure_name(c.closure.kind));
  p.nu = 1.0;
  p.closure = c.closure;
  p.stress = ConstantStress{1.0};
  // The mesh is laid from the wall and the start height inserted, so that
  // solves from different z+_0 share their nodes above it.
  auto wall_grid = make_mesh(0.0, c.z_lin_end, c.dz_lin, c.z_top, c.growth);
  std::vector<double> grid{z0};
  for (double z : wall_grid)
    if (z > z0 * (1.0 + 1e-12) + 1e-300) grid.push_back(z);
  SmoothWallResult r;
  r.profile = integrate_column(p, smooth_wall_start(c.closure, 1.0, z0), grid, o);
  if (verification_enabled(o)) {
    const auto tight = integrate_column(p, smooth_wall_start(c.closure, 1.0, z0), grid, verification_options(o));
    r.error_estimate = verify_profile(p.name, r.profile, tight, o);
    r.profile.stats += tight.stats;
  }
  const double kappa = c.closure.kappa();
  for (double z = 10.0; z <= c.z_top * (1 + 1e-12); z *= 10.0)
    r.b_by_decade.push_back({z, log_law_intercept(r.profile, std::min(z, c.z_top), kappa)});
  r.b = log_law_intercept(r.profile, c.z_top, kappa);
  r.z0_plus = std::exp(-kappa * r.b);
  r.b_change_last_decade = std::fabs(r.b - log_law_intercept(r.profile, c.z_top / 10.0, kappa));
  r.converged = r.b_change_last_decade < 1e-3;
  return r;
}

double rms_differential_vs_van_driest(double r_c, const models::VanDriest& vd, double z_min,
                                      double z_max, int n_points, const SolverOptions& o) {
  SmoothWallCase cv;
  cv.closure.kind = ClosureKind::van_driest;
  cv.closure.van_driest = vd;
  cv.z_top = std::max(1e3, z_max);
  SmoothWallCase cd;
  cd.closure.kind = ClosureKind::differential;
  cd.closure.differential.kappa = vd.kappa;
  cd.closure.differential.r_c = r_c;
  cd.z_top = cv.z_top;
  const auto a = solve_smooth_wall(cv, o);
  const auto b = solve_smooth_wall(cd, o);
  double s = 0.0;
  const auto zs = log_spaced(z_min, z_max, n_points);
  for (double z : zs) {
    const double d = interpolate(a.profile.z, a.profile.u, z, Interpolation::log_z) -
                     interpolate(b.profile.z, b.profile.u, z, Interpolation::log_z);
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(zs.size()));
}

namespace {
struct FitParams {
  const models::VanDriest* vd;
  double z_min, z_max;
  int n;
  const SolverOptions* o;
};
double fit_objective(double r_c, void* params) {
  const auto* f = static_cast<const FitParams*>(params);
  return rms_differential_vs_van_driest(r_c, *f->vd, f->z_min, f->z_max, f->n, *f->o);
}
struct MinDeleter {
  void operator()(gsl_min_fminimizer* m) const { gsl_min_fminimizer_free(m); }
};
}  // namespace

RcFit fit_rc_to_van_driest(const models::VanDriest& vd, double z_min, double z_max, int n_points,
                           const SolverOptions& o, double r_c_lo, double r_c_hi) {
  if (!(z_min >= 1e-3 && z_max > z_min && z_max <= 1e5))
    throw InputError("fit_rc_to_van_driest: z+ range [" + core::format_double(z_min) + ", " + core::format_double(z_max) +
                     "] must lie in [1e-3, 1e5]");
  if (!(r_c_lo > 0.0 && r_c_hi > r_c_lo))
    throw InputError("fit_rc_to_van_driest: need 0 < r_c_lo < r_c_hi");
  const models::detail::GslErrorsOff gsl_handler_off;
  FitParams fp{&vd, z_min, z_max, n_points, &o};
  gsl_function F{fit_objective, &fp};
  // Brent needs f(guess) below both ends: scan a coarse grid for the guess.
  double guess = 0.5 * (r_c_lo + r_c_hi), fg = 1e300;
  for (int i = 1; i < 12; ++i) {
    const double r = r_c_lo * std::pow(r_c_hi / r_c_lo, i / 12.0);
    const double f = fit_objective(r, &fp);
    if (f < fg) {
      fg = f;
      guess = r;
    }
  }
  const double flo = fit_objective(r_c_lo, &fp), fhi = fit_objective(r_c_hi, &fp);
  if (!(fg < flo && fg < fhi))
    throw NumericalError("fit_rc_to_van_driest: no interior minimum of the RMS in R_c in [" + core::format_double(r_c_lo) +
                         ", " + core::format_double(r_c_hi) + "] (best " + core::format_double(guess) + ")");
  std::unique_ptr<gsl_min_fminimizer, MinDeleter> m(gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent));
  if (gsl_min_fminimizer_set_with_values(m.get(), &F, guess, fg, r_c_lo, flo, r_c_hi, fhi) != GSL_SUCCESS)
    throw NumericalError("fit_rc_to_van_driest: gsl_min_fminimizer_set failed");
  RcFit r;
  int status = GSL_CONTINUE;
  for (r.iterations = 0; r.iterations < 100 && status == GSL_CONTINUE; ++r.iterations) {
    if (gsl_min_fminimizer_iterate(m.get()) != GSL_SUCCESS)
      throw NumericalError("fit_rc_to_van_driest: Brent iteration failed at R_c = " +
                           core::format_double(gsl_min_fminimizer_x_minimum(m.get())));
    status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(m.get()),
                                   gsl_min_fminimizer_x_upper(m.get()), 1e-5, 1e-6);
  }
  if (status != GSL_SUCCESS)
    throw NumericalError("fit_rc_to_van_driest: Brent did not converge in 100 iterations");
  r.r_c = gsl_min_fminimizer_x_minimum(m.get());
  r.rms = gsl_min_fminimizer_f_minimum(m.get());
  r.rms_at_paper = fit_objective(7.0, &fp);
  r.z_min = z_min;
  r.z_max = z_max;
  r.n_points = n_points;
  return r;
}

}  // namespace sedrans::fluid
