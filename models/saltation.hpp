#pragma once
// Simple saltation transport model, paper section "Interpretation",
// subsection "A simple transport model for saltation" (after Owen 1964,
// Ungar & Haff 1987).
//
//   n       = (rho_p - rho_f) g d (Theta - Theta_d) / f_d            (nsaltation)
//   u-bar^p propto u_d                                                  (upsaltation)
//   q_sat   propto (1 - rho_f/rho_p) u_d d (Theta - Theta_d)           (qsatsaltation)
//
// with u_d from eq. ud (bedload.hpp) and an effective drag force f_d that is
// a constant, f_d propto (pi/6) d^3 rho_p g (u_down - u_up)/w_up * u-bar/u_up (all surface
// velocities scale on u_d). The paper leaves both proportionality factors
// unknown; here they are explicit fit parameters:
//
//   c_f : f_d in units of the grain weight m g = (pi/6) rho_p g d^3
//         (tab:units force unit), so  n d^2 = (1 - 1/s)(Theta - Theta_d) / ((pi/6) c_f);
//         c_f s/(s-1) is the "mu_d" the paper reads off Fig. figNU (~ 1).
//   a_u : u-bar^p = a_u u_d (the paper finds u-bar^p at threshold slightly
//         below sqrt((s-1) g d), Fig. figUU).
//
// so that q_sat = (pi/6) n u-bar / phi_b = (a_u / (phi_b c_f)) (1 - 1/s) u_d d (Theta - Theta_d).
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306.
// Validity: saltation regime (s >~ 10, flow in the transport layer
// independent of u_* because of grain feedback); Theta >= Theta_d (n = q = 0
// below); s > 1; 0 < phi_b < 1; mu_s, C_d^inf, c_f, a_u > 0.
// Units (tab:units): velocity sqrt(g d); n in 1/d^2; q_sat in d sqrt(g d).
#include <cmath>
#include <limits>
#include <numbers>

#include "models/bedload.hpp"
#include "models/domain.hpp"

namespace sedrans::models {

struct SaltationParams {
  double mu_s = std::numeric_limits<double>::quiet_NaN();     // static friction, enters u_d (ud)
  double cd_inf = 0.5;                                        // C_d^inf (CdofR)
  double s = std::numeric_limits<double>::quiet_NaN();        // rho_p / rho_f
  double theta_d = std::numeric_limits<double>::quiet_NaN();  // dynamic threshold
  double phi_b = std::numeric_limits<double>::quiet_NaN();    // bed volume fraction
  double c_f = std::numeric_limits<double>::quiet_NaN();      // fit: f_d / (m g)
  double a_u = std::numeric_limits<double>::quiet_NaN();      // fit: u-bar^p / u_d
};

namespace detail {
inline void check(const char* where, const SaltationParams& p) {
  require_positive(where, "mu_s", p.mu_s);
  require_positive(where, "cd_inf", p.cd_inf);
  require_density_ratio(where, p.s);
  require_positive(where, "theta_d", p.theta_d);
  require_open_interval(where, "phi_b", p.phi_b, 0.0, 1.0, "(0, 1)");
  require_positive(where, "c_f", p.c_f);
  require_positive(where, "a_u", p.a_u);
}
}  // namespace detail

// (nsaltation) Transported grains per unit area, 1/d^2. Zero for
// 0 <= theta <= theta_d; throws for theta < 0.
inline double nsaltation(const SaltationParams& p, double theta) {
  detail::check("nsaltation", p);
  detail::require_non_negative("nsaltation", "theta", theta);
  if (theta <= p.theta_d) return 0.0;
  return (1.0 - 1.0 / p.s) * (theta - p.theta_d) / (std::numbers::pi / 6.0 * p.c_f);
}

// (upsaltation) Mean grain velocity a_u u_d in sqrt(g d), independent of
// theta. theta is taken to state the domain: throws for theta < theta_d.
inline double upsaltation(const SaltationParams& p, double theta) {
  detail::check("upsaltation", p);
  detail::require_at_least("upsaltation", "theta", theta, "theta_d", p.theta_d);
  return p.a_u * ud(p.mu_s, p.cd_inf, p.s);
}

// Prefactor of qsatsaltation: q_sat = K (1 - 1/s) u_d d (Theta - Theta_d)
// with K = a_u / (phi_b c_f).
inline double qsatsaltation_prefactor(const SaltationParams& p) {
  detail::check("qsatsaltation_prefactor", p);
  return p.a_u / (p.phi_b * p.c_f);
}

// (qsatsaltation) Saturated flux, d sqrt(g d). Zero for 0 <= theta <=
// theta_d; throws for theta < 0.
inline double qsatsaltation(const SaltationParams& p, double theta) {
  detail::check("qsatsaltation", p);
  detail::require_non_negative("qsatsaltation", "theta", theta);
  if (theta <= p.theta_d) return 0.0;
  return qsatsaltation_prefactor(p) * (1.0 - 1.0 / p.s) * ud(p.mu_s, p.cd_inf, p.s) *
         (theta - p.theta_d);
}

}  // namespace sedrans::models
