#include "fluid/static_bed.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "models/gsl_scope.hpp"

namespace sedrans::fluid {

namespace {


void validate_case(const StaticBedCase& c) {
  const std::string who = "static bed '" + c.name + "': ";
  if (!(c.re_star >= 1e-3 && c.re_star <= 1e6))
    throw InputError(who + "re_star = " + core::format_double(c.re_star) + " is outside [1e-3, 1e6]");
  validate(c.phi);
  const double zb = volume_fraction_bottom(c.phi, 1e-10);
  if (!(c.z_s <= zb))
    throw InputError(who + "z_s = " + core::format_double(c.z_s) + " d is above the homogeneous bed (phi deviates from phi_b by >1e-10 above z = " +
                     core::format_double(zb) + "); start deeper, e.g. z_s = -5");
  if (!(c.z_lin_end > 0.0 && c.z_lin_end <= 50.0))
    throw InputError(who + "z_lin_end = " + core::format_double(c.z_lin_end) + " is outside (0, 50] d");
  if (!(c.top_factor >= 1e3))
    throw InputError(who + "top_factor = " + core::format_double(c.top_factor) + " < 1e3 does not reach the log region");
  if (!(c.dz_fraction > 0.0 && c.dz_fraction <= 1.0))
    throw InputError(who + "dz_fraction = " + core::format_double(c.dz_fraction) + " is outside (0, 1]");
  if (!(c.dz_min > 0.0)) throw InputError(who + "dz_min must be > 0");
  if (!(c.shoot_tol > 0.0)) throw InputError(who + "shoot_tol must be > 0");
  if (c.max_shoot_iterations < 1) throw InputError(who + "max_shoot_iterations must be >= 1");
}

struct Shoot {
  ColumnProblem problem;
  std::vector<double> grid;  // z_s .. top of the grains
  const SolverOptions* o;
  double phi_b, nu;
  double z_s;
  ColumnStats stats;
  int evaluations = 0;
};

double shoot_residual(double ln_us, void* params) {
  auto* s = static_cast<Shoot*>(params);
  const auto start = bed_start(s->problem.closure.differential, s->phi_b, s->nu, s->z_s, std::exp(ln_us));
  ++s->evaluations;
  try {
    const auto prof = integrate_column(s->problem, start, s->grid, *s->o);
    s->stats += prof.stats;
    return std::log(prof.tau.back());
  } catch (const NumericalError&) {
    // A start velocity far too large makes the drag (~ u^2) and so u itself
    // overflow before the top of the grains, where no turbulence inside the
    // bed limits the shear (the phi-damped closure at large Re_*): that
    // trial overshoots, and the bracketing steps back from it. tau_top grows
    // monotonically with u_s, so an overflow is an overshoot.
    return 700.0;
  }
}

struct RootDeleter {
  void operator()(gsl_root_fsolver* r) const { gsl_root_fsolver_free(r); }
};

}  // namespace

std::vector<double> static_bed_mesh(const StaticBedCase& c) {
  const double nu = 1.0 / c.re_star;
  const double lambda_b = penetration_length(bed_volume_fraction(c.phi));
  const double dz = std::max(c.dz_fraction * std::min(lambda_b, nu), c.dz_min);
  const double z_top = c.top_factor * std::max(1.0, nu);
  return make_mesh(c.z_s, c.z_lin_end, dz, z_top, c.growth);
}

double log_law_z0(const ColumnProfile& p, double z, double kappa) {
  return std::exp(std::log(z) - kappa * interpolate(p.z, p.u, z, Interpolation::log_z));
}

double start_asymptote_error(const StaticBedCase& c, double u_s) {
  const double nu = 1.0 / c.re_star;
  const double phi_b = bed_volume_fraction(c.phi);
  const double lambda_b = penetration_length(phi_b);
  const auto s = bed_start(c.closure, phi_b, nu, c.z_s, u_s);
  const double stokes = std::sqrt(c.drag.r_c * nu * u_s);
  const double full = std::sqrt(c.drag.cd_inf) * u_s + stokes;
  const double e_drag = (full * full) / (stokes * stokes) - 1.0;
  const double x = std::sqrt(u_s * s.l / (nu * c.closure.r_c));
  const double e_closure = x / 2.0;
  const double e_turb = s.l * s.l * (u_s / lambda_b) / nu;
  return std::max({e_drag, e_closure, e_turb});
}

namespace {
StaticBedResult solve_static_bed_at(const StaticBedCase& c, const SolverOptions& o);
}

namespace {
StaticBedResult solve_static_bed_deepened(const StaticBedCase& c, const SolverOptions& o);
}

StaticBedResult solve_static_bed(const StaticBedCase& c, const SolverOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  StaticBedResult r = solve_static_bed_deepened(c, o);
  if (verification_enabled(o)) {
    // Same start depth and so the same mesh for the tighter solve.
    StaticBedCase ct = c;
    ct.z_s = r.z_s;
    ct.auto_deepen = false;
    ct.asymptote_tol = std::max(c.asymptote_tol, 10.0 * r.asymptote_error);
    const auto tight = solve_static_bed_deepened(ct, verification_options(o));
    std::ostringstream who;
    who << "static bed '" << c.name << "', Re* = " << c.re_star << ", z_s = " << r.z_s;
    r.error_estimate = verify_profile(who.str(), r.profile, tight.profile, o);
    r.profile.stats += tight.profile.stats;
    r.profile.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return r;
}

namespace {
StaticBedResult solve_static_bed_deepened(const StaticBedCase& c, const SolverOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  validate_case(c);
  validate(o);
  StaticBedCase cc = c;
  ColumnStats total;
  int solves = 0;
  for (int k = 0;; ++k) {
    StaticBedResult r = solve_static_bed_at(cc, o);
    total += r.profile.stats;
    solves += r.shoot_iterations;
    r.asymptote_error = start_asymptote_error(cc, r.u_s);
    r.z_s = cc.z_s;
    if (r.asymptote_error <= c.asymptote_tol) {
      r.profile.stats = total;
      r.shoot_iterations = solves;
      r.profile.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return r;
    }
    if (!c.auto_deepen || k >= c.max_deepen)
      throw NumericalError("static bed '" + c.name + "', Re* = " + core::format_double(c.re_star) + ": the start z_s = " +
                           core::format_double(cc.z_s) + " d is not in the in-bed asymptotic regime (relative deviation " +
                           core::format_double(r.asymptote_error) + " > asymptote_tol " + core::format_double(c.asymptote_tol) +
                           "); start deeper" + (c.auto_deepen ? " (auto_deepen gave up)" : " or set auto_deepen"));
    // The deviation scales at least like sqrt(u_s) ~ exp((z_s - z)/(2 lambda_b)).
    cc.z_s -= r.lambda_b * (2.0 * std::log(r.asymptote_error / c.asymptote_tol) + 1.0);
  }
}
}  // namespace

namespace {
StaticBedResult solve_static_bed_at(const StaticBedCase& c, const SolverOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  validate_case(c);
  validate(o);
  const models::detail::GslErrorsOff gsl_handler_off;
  StaticBedResult r;
  r.nu = 1.0 / c.re_star;
  r.phi_b = bed_volume_fraction(c.phi);
  r.lambda_b = penetration_length(r.phi_b);
  const auto grid = static_bed_mesh(c);
  r.z_top = grid.back();

  std::ostringstream nm;
  nm << c.name << ", Re* = " << c.re_star << ", phi_b = " << r.phi_b << ", z_s = " << c.z_s;
  Shoot s;
  s.problem.name = nm.str();
  s.problem.nu = r.nu;
  s.problem.closure.kind = ClosureKind::differential;
  s.problem.closure.differential = c.closure;
  s.problem.stress = BedDrag{c.phi, c.drag};
  s.o = &o;
  s.phi_b = r.phi_b;
  s.nu = r.nu;
  s.z_s = c.z_s;
  // Shooting only needs the column up to where the grains end (phi < 1e-15
  // phi_b): above, dtau/dz = 0 and tau is final.
  const double z_grains = volume_fraction_top(c.phi, 1e-15);
  for (double z : grid) {
    s.grid.push_back(z);
    if (z >= z_grains) break;
  }
  // The residual carries the ODE's global error (~ steps x rel_tol, larger
  // for the low-order and multistep steppers), hence the 100 rel_tol window.
  const double accept = std::max(c.shoot_tol, 100.0 * o.rel_tol);

  // Guess: surface velocity ~ min(lambda_b Re_*, 5) (viscous or turbulent),
  // decayed over |z_s| / lambda_b; then bracket by steps of 2 in ln u_s.
  double a = std::log(std::min(r.lambda_b / r.nu, 5.0)) + c.z_s / r.lambda_b;
  double fa = shoot_residual(a, &s);
  double b = a, fb = fa;
  const double step = fa > 0.0 ? -2.0 : 2.0;
  for (int i = 0; i < 60 && (fa > 0.0) == (fb > 0.0); ++i) {
    a = b;
    fa = fb;
    b = a + step;
    fb = shoot_residual(b, &s);
  }
  if ((fa > 0.0) == (fb > 0.0))
    throw NumericalError("static bed '" + s.problem.name + "': could not bracket u_s (ln tau_top = " +
                         core::format_double(fb) + " at ln u_s = " + core::format_double(b) + ", stepper " +
                         std::string(stepper_name(o.stepper)) + ")");
  double lo = std::min(a, b), hi = std::max(a, b);
  double root = std::fabs(fa) < std::fabs(fb) ? a : b;
  double froot = std::min(std::fabs(fa), std::fabs(fb));
  // Brent runs to shoot_tol (or a collapsed bracket, when the ODE error makes
  // ln tau_top noisy); the result is accepted within max(shoot_tol, 100 rel_tol).
  if (froot > c.shoot_tol) {
    gsl_function F{shoot_residual, &s};
    std::unique_ptr<gsl_root_fsolver, RootDeleter> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
    if (gsl_root_fsolver_set(solver.get(), &F, lo, hi) != GSL_SUCCESS)
      throw NumericalError("static bed '" + s.problem.name + "': gsl_root_fsolver_set failed");
    int status = GSL_CONTINUE;
    for (int it = 0; it < c.max_shoot_iterations && status == GSL_CONTINUE; ++it) {
      if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS)
        throw NumericalError("static bed '" + s.problem.name + "': Brent iteration failed near ln u_s = " +
                             core::format_double(gsl_root_fsolver_root(solver.get())));
      root = gsl_root_fsolver_root(solver.get());
      lo = gsl_root_fsolver_x_lower(solver.get());
      hi = gsl_root_fsolver_x_upper(solver.get());
      froot = std::fabs(shoot_residual(root, &s));
      if (froot <= c.shoot_tol || gsl_root_test_interval(lo, hi, 1e-13, 0.0) == GSL_SUCCESS)
        status = GSL_SUCCESS;
    }
    if (froot > accept)
      throw NumericalError("static bed '" + s.problem.name + "': shooting on u_s did not converge, |ln tau_top| = " +
                           core::format_double(froot) + " > " + core::format_double(accept) + " after " + std::to_string(s.evaluations) +
                           " solves (stepper " + std::string(stepper_name(o.stepper)) + ", rel_tol " +
                           core::format_double(o.rel_tol) + ")");
  }
  r.u_s = std::exp(root);
  r.shoot_iterations = s.evaluations;
  r.profile = integrate_column(s.problem, bed_start(c.closure, r.phi_b, r.nu, c.z_s, r.u_s), grid, o);
  r.tau_top = r.profile.tau.back();
  if (!(std::fabs(std::log(r.tau_top)) <= 10.0 * accept))
    throw NumericalError("static bed '" + s.problem.name + "': tau at the top = " + core::format_double(r.tau_top) +
                         " instead of 1 (stepper " + std::string(stepper_name(o.stepper)) + ")");
  const double kappa = c.closure.kappa;
  r.z0 = log_law_z0(r.profile, r.z_top, kappa);
  r.z0_low = log_law_z0(r.profile, r.z_top / 10.0, kappa);
  r.z0_plus = r.z0 * c.re_star;
  r.z0_converged = std::fabs(r.z0 / r.z0_low - 1.0) < c.z0_tol;
  s.stats += r.profile.stats;
  r.profile.stats = s.stats;
  r.profile.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}
}  // namespace

std::vector<Z0Point> sweep_z0(const StaticBedCase& base, const std::vector<double>& re_star,
                              const SolverOptions& o) {
  std::vector<Z0Point> out;
  for (double re : re_star) {
    StaticBedCase c = base;
    c.re_star = re;
    const auto r = solve_static_bed(c, o);
    Z0Point p;
    p.re_star = re;
    p.z0_over_d = r.z0;
    p.z0_plus = r.z0_plus;
    p.z0_low_over_d = r.z0_low;
    p.converged = r.z0_converged;
    p.smooth_line_over_d = 0.1 / re;
    p.wall_s = r.profile.stats.wall_s;
    p.shoot_iterations = r.shoot_iterations;
    p.z_s = r.z_s;
    out.push_back(p);
  }
  return out;
}

ColumnProfile solve_prescribed_stress(const PrescribedStressCase& c, const SolverOptions& o) {
  if (!c.tau_f) throw InputError("prescribed stress '" + c.name + "': tau_f is empty");
  ColumnProblem p;
  p.name = c.name;
  p.nu = c.nu;
  p.closure = c.closure;
  p.stress = PrescribedStress{c.tau_f};
  ColumnProfile prof = integrate_column(p, c.start, c.grid, o);
  if (verification_enabled(o)) {
    const auto tight = integrate_column(p, c.start, c.grid, verification_options(o));
    verify_profile("prescribed stress '" + c.name + "'", prof, tight, o);
    prof.stats += tight.stats;
  }
  return prof;
}

}  // namespace sedrans::fluid
