#include "fluid/column.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "models/gsl_scope.hpp"

namespace sedrans::fluid {

namespace {


struct StepperRow {
  Stepper s;
  const char* name;
  bool implicit;
};
constexpr std::array<StepperRow, 7> kSteppers{{
    {Stepper::rkf45, "rkf45", false},
    {Stepper::rkck, "rkck", false},
    {Stepper::rk8pd, "rk8pd", false},
    {Stepper::rk2imp, "rk2imp", true},
    {Stepper::rk4imp, "rk4imp", true},
    {Stepper::bsimp, "bsimp", true},
    {Stepper::msbdf, "msbdf", true},
}};

const gsl_odeiv2_step_type* gsl_type(Stepper s) {
  switch (s) {
    case Stepper::rkf45: return gsl_odeiv2_step_rkf45;
    case Stepper::rkck: return gsl_odeiv2_step_rkck;
    case Stepper::rk8pd: return gsl_odeiv2_step_rk8pd;
    case Stepper::rk2imp: return gsl_odeiv2_step_rk2imp;
    case Stepper::rk4imp: return gsl_odeiv2_step_rk4imp;
    case Stepper::bsimp: return gsl_odeiv2_step_bsimp;
    case Stepper::msbdf: return gsl_odeiv2_step_msbdf;
  }
  return gsl_odeiv2_step_rk8pd;
}

// Resolved once per solve: which components the state holds.
struct Layout {
  bool differential = false;
  bool bed = false;
  std::size_t i_l = 0, i_tau = 0, dim = 1;
};

Layout layout_of(const ColumnProblem& p) {
  Layout L;
  L.differential = p.closure.kind == ClosureKind::differential;
  L.bed = std::holds_alternative<BedDrag>(p.stress);
  std::size_t n = 1;
  if (L.differential) L.i_l = n++;
  if (L.bed) L.i_tau = n++;
  L.dim = n;
  return L;
}

double mixing_length(const ColumnProblem& p, const Layout& L, double z, const double* y) {
  if (L.differential) return y[L.i_l];
  return models::van_driest_length(p.closure.van_driest, z, p.nu);
}

double stress(const ColumnProblem& p, const Layout& L, double z, const double* y) {
  if (L.bed) return y[L.i_tau];
  if (const auto* c = std::get_if<ConstantStress>(&p.stress)) return c->tau;
  return std::get<PrescribedStress>(p.stress).tau_f(z);
}

bool explicit_z_dependence(const ColumnProblem& p, const Layout& L) {
  return !L.differential || L.bed || std::holds_alternative<PrescribedStress>(p.stress);
}

void rhs_impl(const ColumnProblem& p, const Layout& L, double z, const double* y, double* f) {
  const double u = y[0];
  const double l = mixing_length(p, L, z, y);
  const double tau = stress(p, L, z, y);
  f[0] = models::shear_rate_from_stress(tau, l, p.nu);
  if (L.differential) {
    f[L.i_l] = models::differential_length_rate(p.closure.differential, u, std::max(l, 0.0), p.nu);
    if (L.bed && p.closure.differential.damp_by_volume_fraction) {
      const auto& b = std::get<BedDrag>(p.stress);
      f[L.i_l] *= models::volume_fraction_damping(volume_fraction(b.phi, z), bed_volume_fraction(b.phi));
    }
  }
  if (L.bed) {
    const auto& b = std::get<BedDrag>(p.stress);
    const double phi = volume_fraction(b.phi, z);
    // eq:dtauf2 with eq:drag per unit grain volume: (pi/8) d^2 C_d|u|u / (pi/6 d^3).
    f[L.i_tau] = phi / (1.0 - phi) * 0.75 * models::cd_w_abs_w(b.drag, u, p.nu);
  }
}

void jac_impl(const ColumnProblem& p, const Layout& L, double z, const double* y, double* J,
              double* dfdz) {
  const std::size_t n = L.dim;
  std::fill(J, J + n * n, 0.0);
  const double u = y[0];
  const double l = mixing_length(p, L, z, y);
  const double tau = stress(p, L, z, y);
  const double nu = p.nu;
  const double S = std::sqrt(nu * nu + 4.0 * l * l * std::fabs(tau));
  const double den = nu + S;
  const double g_tau = 2.0 / den - 4.0 * l * l * std::fabs(tau) / (S * den * den);
  const double g_l = -8.0 * tau * l * std::fabs(tau) / (S * den * den);
  if (L.differential) {
    J[0 * n + L.i_l] = g_l;
    const auto& d = p.closure.differential;
    const double x2 = u * l / (nu * d.r_c);
    if (x2 > 0.0) {
      const double x = std::sqrt(x2);
      const double e = std::exp(-x);
      double damp = 1.0;
      if (L.bed && d.damp_by_volume_fraction) {
        const auto& b = std::get<BedDrag>(p.stress);
        damp = models::volume_fraction_damping(volume_fraction(b.phi, z), bed_volume_fraction(b.phi));
      }
      J[L.i_l * n + 0] = damp * d.kappa * e * x / (2.0 * u);
      J[L.i_l * n + L.i_l] = damp * d.kappa * e * x / (2.0 * l);
    }
  }
  if (L.bed) {
    J[0 * n + L.i_tau] = g_tau;
    const auto& b = std::get<BedDrag>(p.stress);
    const double phi = volume_fraction(b.phi, z);
    const double a = std::sqrt(b.drag.cd_inf);
    const double bb = b.drag.r_c * nu;
    const double au = std::fabs(u);
    // d/du of (a|u| + sqrt(bb|u|))^2 sign(u): finite (= bb) at u = 0.
    J[L.i_tau * n + 0] =
        phi / (1.0 - phi) * 0.75 * (2.0 * a * a * au + 3.0 * a * std::sqrt(bb * au) + bb);
  }
  if (dfdz) {
    std::fill(dfdz, dfdz + n, 0.0);
    if (explicit_z_dependence(p, L)) {
      const double hz = 1e-6 * std::max(std::fabs(z), 1e-3);
      std::array<double, 3> fp{}, fm{};
      rhs_impl(p, L, z + hz, y, fp.data());
      rhs_impl(p, L, z - hz, y, fm.data());
      for (std::size_t i = 0; i < n; ++i) dfdz[i] = (fp[i] - fm[i]) / (2.0 * hz);
    }
  }
}

struct Ctx {
  const ColumnProblem* p = nullptr;
  Layout L;
  long n_rhs = 0, n_jac = 0;
  double bad_z = 0.0;
  std::string bad_what;
  std::exception_ptr user_error;
};

int gsl_rhs(double z, const double y[], double f[], void* params) {
  auto* c = static_cast<Ctx*>(params);
  ++c->n_rhs;
  try {
    rhs_impl(*c->p, c->L, z, y, f);
  } catch (...) {
    c->user_error = std::current_exception();
    c->bad_z = z;
    return GSL_EBADFUNC;
  }
  for (std::size_t i = 0; i < c->L.dim; ++i)
    if (!std::isfinite(f[i]) || !std::isfinite(y[i])) {
      c->bad_z = z;
      c->bad_what = "non-finite right-hand side (component " + std::to_string(i) + ")";
      return GSL_EBADFUNC;
    }
  return GSL_SUCCESS;
}

int gsl_jac(double z, const double y[], double* dfdy, double dfdt[], void* params) {
  auto* c = static_cast<Ctx*>(params);
  ++c->n_jac;
  try {
    jac_impl(*c->p, c->L, z, y, dfdy, dfdt);
  } catch (...) {
    c->user_error = std::current_exception();
    c->bad_z = z;
    return GSL_EBADFUNC;
  }
  for (std::size_t i = 0; i < c->L.dim * c->L.dim; ++i)
    if (!std::isfinite(dfdy[i])) {
      c->bad_z = z;
      c->bad_what = "non-finite Jacobian";
      return GSL_EBADFUNC;
    }
  return GSL_SUCCESS;
}

struct DriverDeleter {
  void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); }
};

}  // namespace

// ---- names -----------------------------------------------------------------
std::string_view stepper_name(Stepper s) {
  for (const auto& r : kSteppers)
    if (r.s == s) return r.name;
  return "?";
}

Stepper stepper_from_name(std::string_view name) {
  std::string allowed;
  for (const auto& r : kSteppers) {
    if (name == r.name) return r.s;
    allowed += (allowed.empty() ? "" : ", ") + std::string(r.name);
  }
  throw InputError("fluid.stepper = '" + std::string(name) + "' is not a known GSL stepper; allowed: " +
                   allowed);
}

bool stepper_is_implicit(Stepper s) {
  for (const auto& r : kSteppers)
    if (r.s == s) return r.implicit;
  return false;
}

const std::vector<Stepper>& all_steppers() {
  static const std::vector<Stepper> v = [] {
    std::vector<Stepper> out;
    for (const auto& r : kSteppers) out.push_back(r.s);
    return out;
  }();
  return v;
}

std::string_view closure_name(ClosureKind k) {
  return k == ClosureKind::differential ? "differential (eq:l)" : "van Driest (eq:l2)";
}

void validate(const SolverOptions& o) {
  if (!(o.rel_tol > 0.0 && o.rel_tol < 1.0))
    throw InputError("fluid.rel_tol = " + core::format_double(o.rel_tol) + " is outside (0, 1); use e.g. 1e-8");
  if (!(o.abs_tol >= 0.0 && o.abs_tol < 1.0))
    throw InputError("fluid.abs_tol = " + core::format_double(o.abs_tol) + " is outside [0, 1); use e.g. 1e-8");
  if (o.max_steps == 0) throw InputError("fluid.max_steps = 0; use e.g. 2000000");
  if (!(o.h_min_rel > 0.0)) throw InputError("fluid.h_min_rel must be > 0; use e.g. 1e-13");
}

ColumnStats& ColumnStats::operator+=(const ColumnStats& o) {
  n_rhs += o.n_rhs;
  n_jac += o.n_jac;
  n_steps += o.n_steps;
  n_failed_steps += o.n_failed_steps;
  wall_s += o.wall_s;
  return *this;
}

std::size_t column_dimension(const ColumnProblem& p) { return layout_of(p).dim; }

void column_rhs(const ColumnProblem& p, double z, const double* y, double* dydz) {
  rhs_impl(p, layout_of(p), z, y, dydz);
}

void column_jacobian(const ColumnProblem& p, double z, const double* y, double* dfdy, double* dfdz) {
  jac_impl(p, layout_of(p), z, y, dfdy, dfdz);
}

double profile_error(const ColumnProfile& a, const ColumnProfile& ref) {
  if (a.size() == 0 || ref.size() == 0) throw InputError("profile_error: empty profile");
  const bool same_grid = a.size() == ref.size() && a.z == ref.z;
  double e = 0.0;
  if (same_grid) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (ref.u[i] != 0.0) e = std::max(e, std::fabs(a.u[i] - ref.u[i]) / std::fabs(ref.u[i]));
    return e;
  }
  // Different grids (e.g. the static bed deepened its start differently at
  // another tolerance): compare at a's nodes inside the common range, with the
  // reference interpolated in ln u (u is exponential in the bed, log above).
  const double lo = std::max(a.z.front(), ref.z.front()), hi = std::min(a.z.back(), ref.z.back());
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.z[i] < lo || a.z[i] > hi) continue;
    const auto it = std::lower_bound(ref.z.begin(), ref.z.end(), a.z[i]);
    std::size_t j = static_cast<std::size_t>(it - ref.z.begin());
    double ur;
    if (j < ref.size() && ref.z[j] == a.z[i]) {
      ur = ref.u[j];
    } else {
      j = std::max<std::size_t>(j, 1);
      const double t = (a.z[i] - ref.z[j - 1]) / (ref.z[j] - ref.z[j - 1]);
      ur = (ref.u[j - 1] > 0 && ref.u[j] > 0) ? std::exp((1 - t) * std::log(ref.u[j - 1]) + t * std::log(ref.u[j]))
                                              : (1 - t) * ref.u[j - 1] + t * ref.u[j];
    }
    if (ur != 0.0) e = std::max(e, std::fabs(a.u[i] - ur) / std::fabs(ur));
    ++n;
  }
  if (n == 0) throw InputError("profile_error: the profiles do not overlap in z");
  return e;
}

bool verification_enabled(const SolverOptions& o) {
  // Below 1e-14 the tighter solve would sit at round-off: nothing to learn.
  return o.verify_factor > 1.0 && o.rel_tol / o.verify_factor >= 1e-14;
}

SolverOptions verification_options(const SolverOptions& o) {
  SolverOptions t = o;
  t.rel_tol = o.rel_tol / o.verify_factor;
  t.abs_tol = o.abs_tol / o.verify_factor;
  t.verify_factor = 0.0;
  return t;
}

double verify_profile(const std::string& who, const ColumnProfile& a, const ColumnProfile& tight,
                      const SolverOptions& o) {
  const double e = profile_error(a, tight);
  const double limit = std::min(o.verify_error_factor * o.rel_tol, o.verify_max_error);
  if (!(e <= limit))
    throw NumericalError(who + ": estimated global error " + core::format_double(e) + " > " + core::format_double(limit) +
                         " (max relative change of u when the tolerances are divided by " +
                         core::format_double(o.verify_factor) + "; stepper " + std::string(stepper_name(o.stepper)) +
                         ", rel_tol " + core::format_double(o.rel_tol) + "); tighten the tolerance or use rk8pd");
  return e;
}

// ---- start states ----------------------------------------------------------
ColumnState smooth_wall_start(const Closure& c, double nu, double z0, double tau_w) {
  ColumnState s;
  s.z = z0;
  s.u = tau_w * z0 / nu;
  s.tau = tau_w;
  if (c.kind == ClosureKind::differential) {
    if (!(z0 > 0.0))
      throw InputError("smooth wall start: z0 = " + core::format_double(z0) +
                       " must be > 0 for the differential closure (l = 0 is a fixed point of eq:l)");
    s.l = models::differential_length_near_wall(c.differential, z0, nu, tau_w);
  } else {
    s.l = models::van_driest_length(c.van_driest, z0, nu);
  }
  return s;
}

ColumnState bed_start(const models::DifferentialMixingLength& c, double phi_b, double nu, double z_s,
                      double u_s) {
  const double lambda_b = penetration_length(phi_b);
  ColumnState s;
  s.z = z_s;
  s.u = u_s;
  s.tau = nu * u_s / lambda_b;
  s.l = models::differential_length_in_bed(c, lambda_b, u_s, nu);
  return s;
}

// ---- the integrator --------------------------------------------------------
ColumnProfile integrate_column(const ColumnProblem& problem, const ColumnState& start,
                               const std::vector<double>& z_out, const SolverOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(options);
  const std::string who = "fluid column '" + problem.name + "'";
  if (!(problem.nu > 0.0) || !std::isfinite(problem.nu))
    throw InputError(who + ": nu = " + core::format_double(problem.nu) + " must be > 0");
  if (z_out.size() < 2) throw InputError(who + ": the output grid needs at least 2 nodes");
  if (z_out.front() != start.z)
    throw InputError(who + ": the grid starts at z = " + core::format_double(z_out.front()) +
                     " but the start state is at z = " + core::format_double(start.z));
  for (std::size_t i = 1; i < z_out.size(); ++i)
    if (!(z_out[i] > z_out[i - 1]))
      throw InputError(who + ": grid node " + std::to_string(i) + " (z = " + core::format_double(z_out[i]) +
                       ") does not increase");
  const Layout L = layout_of(problem);
  if (!L.differential && L.bed)
    throw InputError(who + ": the van Driest closure (eq:l2) needs a wall position and cannot be "
                     "used inside a granular bed; use closure = differential (eq:l)");
  if (!L.differential && start.z < 0.0)
    throw InputError(who + ": van Driest (eq:l2) measures z from the wall; start z = " + core::format_double(start.z) +
                     " < 0");
  if (L.bed) validate(std::get<BedDrag>(problem.stress).phi);
  if (const auto* ps = std::get_if<PrescribedStress>(&problem.stress); ps && !ps->tau_f)
    throw InputError(who + ": prescribed stress mode without a tau_f(z) function");
  if (L.differential && !(start.l > 0.0))
    throw InputError(who + ": the differential closure needs l > 0 at the start (l = 0 is a fixed "
                     "point of eq:l); got l = " + core::format_double(start.l));
  const models::detail::GslErrorsOff gsl_handler_off;

  Ctx ctx;
  ctx.p = &problem;
  ctx.L = L;
  const std::size_t n = L.dim;
  std::array<double, 3> y{}, scale{};
  y[0] = start.u;
  scale[0] = start.u != 0.0 ? std::fabs(start.u) : 1.0;
  if (L.differential) {
    y[L.i_l] = start.l;
    scale[L.i_l] = start.l;
  }
  if (L.bed) {
    y[L.i_tau] = start.tau;
    scale[L.i_tau] = start.tau != 0.0 ? std::fabs(start.tau) : 1.0;
  }
  gsl_odeiv2_system sys{gsl_rhs, gsl_jac, n, &ctx};
  const double h0 = 0.1 * (z_out[1] - z_out[0]);
  std::unique_ptr<gsl_odeiv2_driver, DriverDeleter> drv(gsl_odeiv2_driver_alloc_scaled_new(
      &sys, gsl_type(options.stepper), h0, options.abs_tol, options.rel_tol, 1.0, 0.0, scale.data()));
  if (!drv) throw NumericalError(who + ": GSL could not allocate the ODE driver");

  auto fail = [&](const std::string& what, double z) -> NumericalError {
    return NumericalError(who + ": " + what + " at z = " + core::format_double(z) + " (stepper " +
                          std::string(stepper_name(options.stepper)) + ", rel_tol " +
                          core::format_double(options.rel_tol) + ", abs_tol " + core::format_double(options.abs_tol) + ", closure " +
                          std::string(closure_name(problem.closure.kind)) + ")");
  };

  ColumnProfile out;
  const std::size_t m = z_out.size();
  for (auto* v : {&out.z, &out.u, &out.l, &out.tau, &out.dudz, &out.tau_visc, &out.tau_turb, &out.phi})
    v->reserve(m);
  auto record = [&](double z) {
    std::array<double, 3> f{};
    rhs_impl(problem, L, z, y.data(), f.data());
    const double l = mixing_length(problem, L, z, y.data());
    const double tau = stress(problem, L, z, y.data());
    out.z.push_back(z);
    out.u.push_back(y[0]);
    out.l.push_back(l);
    out.tau.push_back(tau);
    out.dudz.push_back(f[0]);
    out.tau_visc.push_back(models::viscous_stress(f[0], problem.nu));
    out.tau_turb.push_back(models::turbulent_stress(f[0], l));
    out.phi.push_back(L.bed ? volume_fraction(std::get<BedDrag>(problem.stress).phi, z) : 0.0);
  };
  record(z_out[0]);

  double z = z_out[0];
  double h = h0;
  for (std::size_t k = 1; k < m; ++k) {
    const double z1 = z_out[k];
    const double spacing = z1 - z_out[k - 1];
    while (z < z1) {
      const int st = gsl_odeiv2_evolve_apply(drv->e, drv->c, drv->s, &sys, &z, z1, &h, y.data());
      if (ctx.user_error) std::rethrow_exception(ctx.user_error);
      if (st != GSL_SUCCESS) {
        const std::string why = ctx.bad_what.empty() ? std::string(gsl_strerror(st)) : ctx.bad_what;
        throw fail("GSL step failed (" + why + ", code " + std::to_string(st) + ")",
                   ctx.bad_what.empty() ? z : ctx.bad_z);
      }
      if (drv->e->count + drv->e->failed_steps > options.max_steps)
        throw fail("more than " + std::to_string(options.max_steps) +
                       " steps (the problem is too stiff for this stepper or tolerance)",
                   z);
      if (z < z1 && std::fabs(h) < options.h_min_rel * std::max(std::fabs(z), spacing))
        throw fail("step size underflow (h = " + core::format_double(h) + ")", z);
      for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(y[i])) throw fail("non-finite state (component " + std::to_string(i) + ")", z);
    }
    z = z1;  // evolve_apply lands exactly on z1
    if (L.differential && y[L.i_l] < 0.0) throw fail("negative mixing length l = " + core::format_double(y[L.i_l]), z);
    record(z1);
    const double tau_prev = out.tau[k - 1], tau_now = out.tau[k];
    const double slack = options.rel_tol * std::fabs(out.u[k - 1]) + options.abs_tol * scale[0];
    if (tau_prev > 0.0 && tau_now > 0.0 && out.u[k] < out.u[k - 1] - slack)
      throw fail("u decreases (" + core::format_double(out.u[k - 1]) + " -> " + core::format_double(out.u[k]) +
                     ") although the stress is positive",
                 z1);
  }
  out.stats.n_rhs = ctx.n_rhs;
  out.stats.n_jac = ctx.n_jac;
  out.stats.n_steps = static_cast<long>(drv->e->count + drv->e->failed_steps);
  out.stats.n_failed_steps = static_cast<long>(drv->e->failed_steps);
  out.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// ---- mesh and interpolation ------------------------------------------------
std::vector<double> make_mesh(double z_start, double z_lin_end, double dz_lin, double z_top,
                              double growth) {
  if (!(dz_lin > 0.0)) throw InputError("mesh: dz_lin = " + core::format_double(dz_lin) + " must be > 0");
  if (!(z_lin_end > z_start))
    throw InputError("mesh: z_lin_end = " + core::format_double(z_lin_end) + " must exceed z_start = " + core::format_double(z_start));
  if (!(z_top >= z_lin_end))
    throw InputError("mesh: z_top = " + core::format_double(z_top) + " must be >= z_lin_end = " + core::format_double(z_lin_end));
  if (!(growth >= 1.0 && growth < 2.0))
    throw InputError("mesh: growth = " + core::format_double(growth) + " is outside [1, 2); use e.g. 1.03");
  const double nlin = std::ceil((z_lin_end - z_start) / dz_lin - 1e-9);
  if (nlin > 5e7) throw InputError("mesh: " + core::format_double(nlin) + " linear nodes; increase dz_lin");
  const auto nl = static_cast<std::size_t>(nlin);
  const double dz = (z_lin_end - z_start) / static_cast<double>(nl);
  std::vector<double> z;
  z.reserve(nl + 1);
  for (std::size_t i = 0; i < nl; ++i) z.push_back(z_start + dz * static_cast<double>(i));
  z.push_back(z_lin_end);
  double step = dz;
  while (z.back() < z_top) {
    step *= growth;
    const double next = z.back() + step;
    if (next >= z_top || z_top - next < 0.5 * step * growth) {
      z.push_back(z_top);
      break;
    }
    z.push_back(next);
  }
  return z;
}

double interpolate(const std::vector<double>& z, const std::vector<double>& v, double zq,
                   Interpolation how) {
  if (z.empty() || z.size() != v.size()) throw InputError("interpolate: empty or mismatched table");
  if (zq < z.front() || zq > z.back())
    throw InputError("interpolate: z = " + core::format_double(zq) + " outside the profile [" + core::format_double(z.front()) + ", " +
                     core::format_double(z.back()) + "]");
  auto it = std::upper_bound(z.begin(), z.end(), zq);
  if (it == z.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - z.begin());
  if (i == 0) return v.front();
  const double za = z[i - 1], zb = z[i];
  double s = (zq - za) / (zb - za);
  if (how == Interpolation::log_z && za > 0.0) s = std::log(zq / za) / std::log(zb / za);
  return v[i - 1] + s * (v[i] - v[i - 1]);
}

void write_profile(const std::string& path, const ColumnProfile& p, const std::string& title,
                   const std::vector<std::string>& comments, const std::string& length_unit) {
  core::Table t;
  t.title = title;
  t.comments = comments;
  t.columns = {"z[" + length_unit + "]",  "u[u_*]",  "l[" + length_unit + "]", "tau[rho_f*u_*^2]",
               "tau_visc[rho_f*u_*^2]", "tau_turb[rho_f*u_*^2]", "phi[-]"};
  for (std::size_t i = 0; i < p.size(); ++i)
    t.rows.push_back({p.z[i], p.u[i], p.l[i], p.tau[i], p.tau_visc[i], p.tau_turb[i], p.phi[i]});
  core::write_file_atomic(path, t.to_string());
}

}  // namespace sedrans::fluid
