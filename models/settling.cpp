#include "models/settling.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "models/domain.hpp"
#include "models/gsl_scope.hpp"

namespace sedrans::models {
namespace {

void check_law(const char* where, const DragLaw& law) {
  detail::require_positive(where, "cd_inf", law.cd_inf);
  detail::require_non_negative(where, "r_c", law.r_c);
}

void check_inputs(const char* where, double s, double re, const DragLaw& law) {
  detail::require_density_ratio(where, s);
  detail::require_positive(where, "re", re);
  check_law(where, law);
}

struct BalanceData {
  DragLaw law;
  double nu_over_d;  // nu/d in units of sqrt(g d)
  double weight;     // (4/3)(s-1): buoyant weight over (pi/8) rho_f d^2, in g d
};

double balance(double w, void* params) {
  const auto* b = static_cast<const BalanceData*>(params);
  return cd_w_abs_w(b->law, w, b->nu_over_d) - b->weight;
}

}  // namespace

double settling_velocity_viscous_limit(double re, const DragLaw& law) {
  detail::require_positive("settling_velocity_viscous_limit", "re", re);
  detail::require_positive("settling_velocity_viscous_limit", "r_c", law.r_c);
  return 4.0 * re / (3.0 * law.r_c);
}

double settling_velocity_inertial_limit(const DragLaw& law) {
  detail::require_positive("settling_velocity_inertial_limit", "cd_inf", law.cd_inf);
  return std::sqrt(4.0 / (3.0 * law.cd_inf));
}

SettlingVelocity settling_velocity(double s, double re, const DragLaw& law) {
  check_inputs("settling_velocity", s, re, law);
  const double a = std::sqrt(law.cd_inf);
  const double b = std::sqrt(law.r_c / re);
  const double c = std::sqrt(4.0 / 3.0);
  const double x = 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));  // sqrt(W)
  const double w_b = x * x;
  return {w_b * std::sqrt(s - 1.0), w_b, w_b * re};
}

SettlingVelocity settling_velocity_root(double s, double re, const DragLaw& law) {
  check_inputs("settling_velocity_root", s, re, law);
  const double sq = std::sqrt(s - 1.0);
  BalanceData data{law, sq / re, 4.0 / 3.0 * (s - 1.0)};
  // The drag is at least each of its two terms, so the root lies below
  // both the viscous and the inertial limit: [0, min] brackets it.
  double upper = std::sqrt(4.0 / (3.0 * law.cd_inf));
  if (law.r_c > 0.0) upper = std::min(upper, 4.0 * re / (3.0 * law.r_c));
  upper *= sq * (1.0 + 1e-9);

  detail::GslErrorsOff guard;
  gsl_function f{&balance, &data};
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  if (!solver) throw std::runtime_error("settling_velocity_root: cannot allocate GSL solver");
  if (gsl_root_fsolver_set(solver.get(), &f, 0.0, upper) != GSL_SUCCESS)
    throw std::runtime_error("settling_velocity_root: force balance not bracketed in [0, " +
                             std::to_string(upper) + "]");
  int status = GSL_CONTINUE;
  double w = 0.0;
  for (int iter = 0; iter < 200 && status == GSL_CONTINUE; ++iter) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS) break;
    w = gsl_root_fsolver_root(solver.get());
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()),
                                    gsl_root_fsolver_x_upper(solver.get()), 0.0, 1e-14);
  }
  if (status != GSL_SUCCESS)
    throw std::runtime_error("settling_velocity_root: Brent iteration did not converge (s = " +
                             std::to_string(s) + ", re = " + std::to_string(re) + ")");
  return {w, w / sq, w / data.nu_over_d};
}

}  // namespace sedrans::models
