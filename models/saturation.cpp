#include "models/saturation.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "models/domain.hpp"
#include "models/gsl_scope.hpp"

namespace sedrans::models {

double tsat_bedload(const BedloadParams& p) {
  detail::check("tsat_bedload", p);
  return std::sqrt(p.mu_s / p.mu_d) * 2.0 * p.s / (3.0 * p.cd_inf * ud(p));
}

double tsat_bedload_at_re(const BedloadParams& p, double re, const DragLaw& law) {
  detail::check("tsat_bedload_at_re", p);
  detail::require_positive("tsat_bedload_at_re", "re", re);
  detail::require_positive("tsat_bedload_at_re", "cd_inf", law.cd_inf);
  detail::require_non_negative("tsat_bedload_at_re", "r_c", law.r_c);
  const double a = std::sqrt(law.cd_inf), b = std::sqrt(law.r_c * std::sqrt(p.s - 1.0) / re);
  const double S = std::sqrt(4.0 * p.mu_d * (p.s - 1.0) / 3.0);
  // a x^2 + b x - S = 0 for x = sqrt(w*), the positive root without cancellation.
  const double x = 2.0 * S / (b + std::sqrt(b * b + 4.0 * a * S));
  return 2.0 * p.s / (3.0 * S * (a + b / (2.0 * x)));
}

double up_steady_bedload(const BedloadParams& p, double u) {
  detail::check("up_steady_bedload", p);
  detail::require_non_negative("up_steady_bedload", "u", u);
  return u - std::sqrt(p.mu_d / p.mu_s) * ud(p);
}

double lsat_bedload_u(const BedloadParams& p, double u) {
  detail::check("lsat_bedload_u", p);
  detail::require_non_negative("lsat_bedload_u", "u", u);
  return 2.0 / 3.0 * p.s / p.cd_inf * (std::sqrt(p.mu_s / p.mu_d) * u / ud(p) - 1.0);
}

double lsat_bedload(const BedloadParams& p, double theta) {
  detail::check("lsat_bedload", p);
  detail::require_at_least("lsat_bedload", "theta", theta, "theta_d", p.theta_d);
  return lsat_bedload_u(p, ud(p) * std::sqrt(theta / p.theta_d));
}

double lsat_saltation(double s, double cd_inf, double c_lsat) {
  detail::require_density_ratio("lsat_saltation", s);
  detail::require_positive("lsat_saltation", "cd_inf", cd_inf);
  detail::require_positive("lsat_saltation", "c_lsat", c_lsat);
  return c_lsat * s / cd_inf;
}

namespace {
// Unchecked kernel; also called from the GSL right-hand side, which must not
// throw through C frames.
double accgrainbedload_kernel(const BedloadParams& p, double ud_, double u, double up) {
  const double slip = u - up;
  return 3.0 * p.cd_inf / (4.0 * p.s) * (slip * std::fabs(slip) - p.mu_d / p.mu_s * ud_ * ud_);
}
}  // namespace

double accgrainbedload(const BedloadParams& p, double u, double up) {
  detail::check("accgrainbedload", p);
  detail::require_finite("accgrainbedload", "u", u);
  detail::require_finite("accgrainbedload", "up", up);
  return accgrainbedload_kernel(p, ud(p), u, up);
}

double accgrainsaltation(double s, double cd_inf, double u, double up) {
  detail::require_density_ratio("accgrainsaltation", s);
  detail::require_positive("accgrainsaltation", "cd_inf", cd_inf);
  detail::require_finite("accgrainsaltation", "u", u);
  detail::require_finite("accgrainsaltation", "up", up);
  const double slip = u - up;
  return 0.75 * cd_inf / s * slip * std::fabs(slip);
}

namespace {

struct OdeData {
  const BedloadParams* p;
  double ud;
  double u;
};

int rhs(double /*t*/, const double y[], double dydt[], void* params) {
  const auto* d = static_cast<const OdeData*>(params);
  dydt[0] = accgrainbedload_kernel(*d->p, d->ud, d->u, y[0]);
  return std::isfinite(dydt[0]) ? GSL_SUCCESS : GSL_EBADFUNC;
}

}  // namespace

GrainVelocityHistory integrate_accgrainbedload(const BedloadParams& p, double u, double up0,
                                               double t_end, std::size_t n_out, double tol) {
  constexpr const char* where = "integrate_accgrainbedload";
  detail::check(where, p);
  detail::require_finite(where, "u", u);
  detail::require_finite(where, "up0", up0);
  detail::require_positive(where, "t_end", t_end);
  detail::require_positive(where, "tol", tol);
  if (n_out < 1) detail::out_of_range(where, "n_out", 0.0, "[1, inf)");

  detail::GslErrorsOff guard;
  OdeData data{&p, ud(p), u};
  gsl_odeiv2_system sys{&rhs, nullptr, 1, &data};
  std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> drv(
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3 * t_end / n_out, tol, tol),
      &gsl_odeiv2_driver_free);
  if (!drv) throw std::runtime_error(std::string(where) + ": cannot allocate GSL driver");

  GrainVelocityHistory h;
  h.t.reserve(n_out + 1);
  h.up.reserve(n_out + 1);
  double t = 0.0, y[1] = {up0};
  h.t.push_back(t);
  h.up.push_back(y[0]);
  for (std::size_t i = 1; i <= n_out; ++i) {
    const double ti = t_end * static_cast<double>(i) / static_cast<double>(n_out);
    const int status = gsl_odeiv2_driver_apply(drv.get(), &t, ti, y);
    if (status != GSL_SUCCESS)
      throw std::runtime_error(std::string(where) + ": gsl_odeiv2 failed at t = " +
                               std::to_string(t) + ": " + gsl_strerror(status));
    h.t.push_back(ti);
    h.up.push_back(y[0]);
  }
  return h;
}

std::optional<BedloadParams> bedload_params_from_two_shields(double theta_1, double theta_2, double n_1, double n_2,
                                                            double u_1, double u_2, double phi_b, double cd_inf,
                                                            double s) {
  const double slope = (n_2 - n_1) / (theta_2 - theta_1);
  if (!(slope > 0)) return std::nullopt;
  BedloadParams p;
  p.mu_d = 1.0 / (M_PI / 6.0 * slope);
  p.theta_d = theta_1 - n_1 / slope;
  if (!(p.theta_d > 0 && p.theta_d < theta_1)) return std::nullopt;
  const double u_d = (u_2 - u_1) * std::sqrt(p.theta_d) / (std::sqrt(theta_2) - std::sqrt(theta_1));
  if (!(u_d > 0)) return std::nullopt;
  p.mu_s = 3.0 * cd_inf * u_d * u_d / (4.0 * (s - 1.0));
  p.phi_b = phi_b;
  p.cd_inf = cd_inf;
  p.s = s;
  return p;
}

}  // namespace sedrans::models
