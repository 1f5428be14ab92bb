#pragma once
// What the paper's own numbers imply when they are put into its own
// equations: the derivations behind the report section "What the paper
// leaves open" (driver validate_paper_open). A disagreement between sedrans
// and a number the paper's equations cannot produce is not counted as our
// failure; these functions make each such statement checkable.
//
// Bed load at the transport threshold. From (ud) and (upbedload) at
// Theta = Theta_d the mean grain velocity is
//     u_th = u_d (1 - sqrt(mu_d/mu_s))
//          = sqrt(4 / (3 C_d)) (sqrt(mu_s) - sqrt(mu_d)) sqrt((s-1) g d),
// so its prefactor in the paper's velocity unit sqrt((s-1) g d),
//     P = sqrt(4 / (3 C_d)) (sqrt(mu_s) - sqrt(mu_d)),                  (P)
// does not depend on s. The paper states three numbers that enter (P):
// mu_d ~ 1 (section "Number of transported grains and average grain
// velocity"), mu_s ~ 6 mu_d (same section) and C_d^inf ~ 0.5 (section
// "Hydrodynamic forces"), and one that comes out of it: "the grain velocity
// at the transport threshold scale[s] on sqrt(g d (rho_p/rho_f - 1)), with a
// prefactor slightly smaller than unity, whatever the transport regime".
// With the first three, (P) gives 4 (1 - 1/sqrt 6) = 2.37, not < 1. Solving
// (P) for each input in turn says what would reconcile the four statements:
//     mu_s = (sqrt(mu_d) + P sqrt(3 C_d / 4))^2                         (mu_s)
//     C_d  = 4 (sqrt(mu_s) - sqrt(mu_d))^2 / (3 P^2)                    (C_d)
// e.g. P = 1 needs mu_s / mu_d = 2.60 at C_d = 0.5, or C_d = 2.80 at
// mu_s / mu_d = 6 (a drag coefficient of the order of the Reynolds-dependent
// C_d(R_u) of CdofR at the grains' slip, not its turbulent limit).
//
// The same argument with the drag coefficient of CdofR at each grain's own
// slip Reynolds number (the paper neglects that dependence "for the sake of
// the argument"): a grain whose drag (pi/8) C_d rho_f w^2 d^2 balances a
// friction mu (pi/6) (rho_p - rho_f) g d^3 slips at
//     w = sqrt(4 mu / (3 C_d)) sqrt((s-1) g d),  R_u = w d / nu = sqrt(4 mu / (3 C_d)) Re,
// with C_d = C_d(R_u) a fixed point (unique: the right side grows like
// C_d^{1/2}). The static grain at threshold (mu_s) and the moving one (mu_d)
// then have different C_d, and
//     P(Re) = sqrt(4 mu_s / (3 C_d,s)) - sqrt(4 mu_d / (3 C_d,d)).     (P_Re)
// P(Re) -> (P) with C_d^inf as Re -> infinity.
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306,
// sections "A simple transport model for bedload" (ud, upbedload) and
// "Number of transported grains and average grain velocity".
// Validity: the bed-load model's assumptions (see models/bedload.hpp);
// mu_s >= mu_d > 0, C_d > 0, P >= 0. Units: P in sqrt((s-1) g d).
#include <cmath>

#include "models/domain.hpp"
#include "models/drag.hpp"

namespace sedrans::models {

// (P) Prefactor of the bed-load grain velocity at threshold, in sqrt((s-1) g d).
inline double threshold_grain_velocity_prefactor(double mu_s, double mu_d, double cd) {
  detail::require_positive("threshold_grain_velocity_prefactor", "mu_d", mu_d);
  detail::require_at_least("threshold_grain_velocity_prefactor", "mu_s", mu_s, "mu_d", mu_d);
  detail::require_positive("threshold_grain_velocity_prefactor", "cd", cd);
  return std::sqrt(4.0 / (3.0 * cd)) * (std::sqrt(mu_s) - std::sqrt(mu_d));
}

// (mu_s) The static friction coefficient for which (P) gives `prefactor`.
inline double mu_s_for_threshold_prefactor(double prefactor, double mu_d, double cd) {
  detail::require_non_negative("mu_s_for_threshold_prefactor", "prefactor", prefactor);
  detail::require_positive("mu_s_for_threshold_prefactor", "mu_d", mu_d);
  detail::require_positive("mu_s_for_threshold_prefactor", "cd", cd);
  const double r = std::sqrt(mu_d) + prefactor * std::sqrt(0.75 * cd);
  return r * r;
}

// (C_d) The drag coefficient for which (P) gives `prefactor`.
inline double cd_for_threshold_prefactor(double prefactor, double mu_s, double mu_d) {
  detail::require_positive("cd_for_threshold_prefactor", "prefactor", prefactor);
  detail::require_positive("cd_for_threshold_prefactor", "mu_d", mu_d);
  detail::require_at_least("cd_for_threshold_prefactor", "mu_s", mu_s, "mu_d", mu_d);
  const double a = std::sqrt(mu_s) - std::sqrt(mu_d);
  return 4.0 * a * a / (3.0 * prefactor * prefactor);
}

// Fixed point C_d = C_d(sqrt(4 mu / (3 C_d)) Re) of CdofR: the drag
// coefficient of a grain whose drag balances the friction mu, at grain
// Reynolds number Re (the paper's R_e, built on sqrt((s-1) g d)).
// Bisection in log C_d; C_d(R_u) - C_d is decreasing in C_d, positive at
// C_d^inf and negative at large C_d.
inline double drag_coefficient_at_friction_balance(double mu, double re, const DragLaw& law = DragLaw{}) {
  detail::require_positive("drag_coefficient_at_friction_balance", "mu", mu);
  detail::require_positive("drag_coefficient_at_friction_balance", "re", re);
  detail::require_positive("drag_coefficient_at_friction_balance", "cd_inf", law.cd_inf);
  auto excess = [&](double cd) { return drag_coefficient(law, std::sqrt(4.0 * mu / (3.0 * cd)) * re) - cd; };
  double lo = law.cd_inf, hi = law.cd_inf;
  while (excess(hi) > 0.0) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    (excess(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// (P_Re) Prefactor of the bed-load grain velocity at threshold with the
// drag coefficient of each grain at its own slip, in sqrt((s-1) g d).
inline double threshold_grain_velocity_prefactor_at_re(double mu_s, double mu_d, double re,
                                                       const DragLaw& law = DragLaw{}) {
  detail::require_at_least("threshold_grain_velocity_prefactor_at_re", "mu_s", mu_s, "mu_d", mu_d);
  const double cd_s = drag_coefficient_at_friction_balance(mu_s, re, law);
  const double cd_d = drag_coefficient_at_friction_balance(mu_d, re, law);
  return std::sqrt(4.0 * mu_s / (3.0 * cd_s)) - std::sqrt(4.0 * mu_d / (3.0 * cd_d));
}

}  // namespace sedrans::models
