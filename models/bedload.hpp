#pragma once
// Simple bed-load transport model, paper section "Interpretation",
// subsection "A simple transport model for bedload" (after Bagnold 1956).
//
//   u_d     = sqrt( 4 mu_s / (3 C_d^inf) (s - 1) g d )                  (ud)
//   u-bar^p = u_d ( sqrt(Theta/Theta_d) - sqrt(mu_d/mu_s) )           (upbedload)
//   n       = (Theta - Theta_d) / ( (pi/6) mu_d d^2 )                  (nbedload)
//   q_sat   = (pi/6) d^3 n u-bar^p / phi_b                              (qsatnup)
//   q_sat   = u_d d / (phi_b mu_d) (Theta - Theta_d)
//                 ( sqrt(Theta/Theta_d) - sqrt(mu_d/mu_s) )            (qsatbedload)
//   q_sat  ~ Theta^{3/2} sqrt((s-1) g d^3)   for Theta >> Theta_d      (scaling)
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306.
// Assumptions: grains confined to a layer ~ d thick, undisturbed flow
// u/u_d = sqrt(Theta/Theta_d), constant drag coefficient C_d^inf, Archimedes
// neglected; saturation when tau^p = rho_f u_*^2 - tau_d.
// Validity: Theta >= Theta_d (below the dynamic threshold there is no steady
// transport: n = q_sat = 0); s > 1; 0 < phi_b < 1; mu_s, mu_d, C_d^inf > 0.
// Units (tab:units): velocity sqrt(g d); n in 1/d^2; q_sat in d sqrt(g d)
// (i.e. d^2 per unit time sqrt(d/g)); Theta dimensionless.
// The paper's fitted values for water (s = 2): mu_d ~ 1, mu_s ~ 6 mu_d,
// Theta_d ~ 0.12, phi_b ~ 0.6 (sections "Saturated flux", "Number of
// transported grains and average grain velocity", "Static bed").
#include <cmath>
#include <limits>
#include <numbers>

#include "models/domain.hpp"

namespace sedrans::models {

struct BedloadParams {
  // Unset members are NaN so that forgetting one is an error, not a silent
  // default (the checks below reject NaN).
  double mu_s = std::numeric_limits<double>::quiet_NaN();     // static friction coefficient
  double mu_d = std::numeric_limits<double>::quiet_NaN();     // dynamic (effective) friction
  double theta_d = std::numeric_limits<double>::quiet_NaN();  // dynamic threshold Shields number
  double phi_b = std::numeric_limits<double>::quiet_NaN();    // bed volume fraction
  double cd_inf = 0.5;  // turbulent drag coefficient C_d^inf, as in DragLaw (CdofR)
  double s = std::numeric_limits<double>::quiet_NaN();        // density ratio rho_p/rho_f
};

// The paper's water values (s = 2), see header comment.
inline BedloadParams paper_water_bedload() {
  BedloadParams p;
  p.mu_s = 6.0;
  p.mu_d = 1.0;
  p.theta_d = 0.12;
  p.phi_b = 0.6;
  p.cd_inf = 0.5;
  p.s = 2.0;
  return p;
}

namespace detail {
inline void check(const char* where, const BedloadParams& p) {
  require_positive(where, "mu_s", p.mu_s);
  require_positive(where, "mu_d", p.mu_d);
  require_positive(where, "theta_d", p.theta_d);
  require_open_interval(where, "phi_b", p.phi_b, 0.0, 1.0, "(0, 1)");
  require_positive(where, "cd_inf", p.cd_inf);
  require_density_ratio(where, p.s);
}
}  // namespace detail

// (ud) Fluid velocity at the transport threshold, in sqrt(g d).
inline double ud(double mu_s, double cd_inf, double s) {
  detail::require_positive("ud", "mu_s", mu_s);
  detail::require_positive("ud", "cd_inf", cd_inf);
  detail::require_density_ratio("ud", s);
  return std::sqrt(4.0 * mu_s / (3.0 * cd_inf) * (s - 1.0));
}
inline double ud(const BedloadParams& p) {
  detail::check("ud", p);
  return ud(p.mu_s, p.cd_inf, p.s);
}

// (upbedload) Mean horizontal grain velocity, in sqrt(g d). Finite at the
// threshold, u_d (1 - sqrt(mu_d/mu_s)), when mu_d < mu_s.
// Throws std::invalid_argument for theta < theta_d (no transported grains).
inline double upbedload(const BedloadParams& p, double theta) {
  detail::check("upbedload", p);
  detail::require_at_least("upbedload", "theta", theta, "theta_d", p.theta_d);
  return ud(p) * (std::sqrt(theta / p.theta_d) - std::sqrt(p.mu_d / p.mu_s));
}

// (nbedload) Number of transported grains per unit bed area, in 1/d^2.
// Zero for 0 <= theta <= theta_d; throws for theta < 0.
inline double nbedload(const BedloadParams& p, double theta) {
  detail::check("nbedload", p);
  detail::require_non_negative("nbedload", "theta", theta);
  if (theta <= p.theta_d) return 0.0;
  return (theta - p.theta_d) / (std::numbers::pi / 6.0 * p.mu_d);
}

// (qsatnup) q_sat = (pi/6) n u-bar / phi_b, in d sqrt(g d) for n in 1/d^2
// and u_bar in sqrt(g d). Holds for any transport regime.
inline double qsatnup(double n, double u_bar, double phi_b) {
  detail::require_non_negative("qsatnup", "n", n);
  detail::require_finite("qsatnup", "u_bar", u_bar);
  detail::require_open_interval("qsatnup", "phi_b", phi_b, 0.0, 1.0, "(0, 1)");
  return std::numbers::pi / 6.0 * n * u_bar / phi_b;
}

// (qsatbedload) Saturated volumetric flux, in d sqrt(g d). Zero for
// 0 <= theta <= theta_d; throws for theta < 0. Written out (not via
// qsatnup) so that the identity with qsatnup is a real check.
inline double qsatbedload(const BedloadParams& p, double theta) {
  detail::check("qsatbedload", p);
  detail::require_non_negative("qsatbedload", "theta", theta);
  if (theta <= p.theta_d) return 0.0;
  return ud(p) / (p.phi_b * p.mu_d) * (theta - p.theta_d) *
         (std::sqrt(theta / p.theta_d) - std::sqrt(p.mu_d / p.mu_s));
}

// Prefactor A of the large-Theta scaling q_sat -> A Theta^{3/2}, in
// d sqrt(g d): A = u_d / (phi_b mu_d sqrt(Theta_d)). Divide by sqrt(s-1) for
// the paper's unit sqrt((s-1) g d^3).
inline double qsatbedload_scaling_prefactor(const BedloadParams& p) {
  detail::check("qsatbedload_scaling_prefactor", p);
  return ud(p) / (p.phi_b * p.mu_d * std::sqrt(p.theta_d));
}

// Large-Theta asymptote A Theta^{3/2} of qsatbedload, in d sqrt(g d).
inline double qsatbedload_large_theta(const BedloadParams& p, double theta) {
  detail::require_non_negative("qsatbedload_large_theta", "theta", theta);
  return qsatbedload_scaling_prefactor(p) * theta * std::sqrt(theta);
}

}  // namespace sedrans::models
