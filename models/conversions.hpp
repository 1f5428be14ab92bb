#pragma once
// Unit conversions between the control parameters, paper subsection
// "Dimensionless numbers for transport" and tab:units.
//
//   Theta = rho_f u_*^2 / ((rho_p - rho_f) g d)     Shields number
//   Re    = (d/nu) sqrt((s - 1) g d)               grain Reynolds number
//   Re_*  = d u_* / nu = Re sqrt(Theta)            shear Reynolds number
//   l_drag = s d                                    drag length (section
//                                                   "Dimensionless numbers")
//   tau_d = Theta_d (rho_p - rho_f) g d             dynamic threshold stress
//                                                   (section "Grain feedback")
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306.
// Units. "Dimensionless" functions use the paper's units (tab:units): length
// d, velocity sqrt(g d), time sqrt(d/g), stress (rho_p - rho_f) g d, so that
//   u_* = sqrt(Theta (s - 1)),   nu = sqrt(s - 1) / Re  (in d sqrt(g d)),
//   rho_f u_*^2 = Theta,         tau_d = Theta_d.
// "_si" functions take and return SI values (m, s, kg/m^3, m/s^2), or any
// consistent dimensional set.
// Validity: s = rho_p/rho_f > 1; d, g, nu, Re > 0; Theta >= 0.
// The last section converts a scene written in SI ([physical]) into s,
// Theta, Re and gives the units that carry its results back to SI.
#include <cmath>

#include "models/domain.hpp"

namespace sedrans::models {

// ---- Shields number <-> shear velocity --------------------------------------

// u_* in sqrt(g d) -> Theta.
inline double theta_from_u_star(double u_star, double s) {
  detail::require_non_negative("theta_from_u_star", "u_star", u_star);
  detail::require_density_ratio("theta_from_u_star", s);
  return u_star * u_star / (s - 1.0);
}

// Theta -> u_* in sqrt(g d).
inline double u_star_from_theta(double theta, double s) {
  detail::require_non_negative("u_star_from_theta", "theta", theta);
  detail::require_density_ratio("u_star_from_theta", s);
  return std::sqrt(theta * (s - 1.0));
}

// Dimensional: u_* [m/s] -> Theta.
inline double theta_from_u_star_si(double u_star, double rho_p, double rho_f, double g, double d) {
  constexpr const char* w = "theta_from_u_star_si";
  detail::require_non_negative(w, "u_star", u_star);
  detail::require_positive(w, "rho_f", rho_f);
  detail::require_density_ratio(w, rho_p / rho_f);
  detail::require_positive(w, "g", g);
  detail::require_positive(w, "d", d);
  return rho_f * u_star * u_star / ((rho_p - rho_f) * g * d);
}

// Dimensional: Theta -> u_* [m/s].
inline double u_star_si_from_theta(double theta, double rho_p, double rho_f, double g, double d) {
  constexpr const char* w = "u_star_si_from_theta";
  detail::require_non_negative(w, "theta", theta);
  detail::require_positive(w, "rho_f", rho_f);
  detail::require_density_ratio(w, rho_p / rho_f);
  detail::require_positive(w, "g", g);
  detail::require_positive(w, "d", d);
  return std::sqrt(theta * (rho_p - rho_f) * g * d / rho_f);
}

// ---- grain Reynolds number <-> viscosity -------------------------------------

// Dimensionless kinematic viscosity nu / (d sqrt(g d)) = sqrt(s-1)/Re.
inline double nu_from_reynolds(double re, double s) {
  detail::require_positive("nu_from_reynolds", "re", re);
  detail::require_density_ratio("nu_from_reynolds", s);
  return std::sqrt(s - 1.0) / re;
}

// Inverse of nu_from_reynolds: nu in d sqrt(g d) -> Re.
inline double reynolds_from_nu(double nu, double s) {
  detail::require_positive("reynolds_from_nu", "nu", nu);
  detail::require_density_ratio("reynolds_from_nu", s);
  return std::sqrt(s - 1.0) / nu;
}

// Dimensional: nu [m^2/s] -> Re = (d/nu) sqrt((s-1) g d).
inline double reynolds_from_nu_si(double nu, double s, double g, double d) {
  constexpr const char* w = "reynolds_from_nu_si";
  detail::require_positive(w, "nu", nu);
  detail::require_density_ratio(w, s);
  detail::require_positive(w, "g", g);
  detail::require_positive(w, "d", d);
  return d / nu * std::sqrt((s - 1.0) * g * d);
}

// Dimensional: Re -> nu [m^2/s].
inline double nu_si_from_reynolds(double re, double s, double g, double d) {
  constexpr const char* w = "nu_si_from_reynolds";
  detail::require_positive(w, "re", re);
  detail::require_density_ratio(w, s);
  detail::require_positive(w, "g", g);
  detail::require_positive(w, "d", d);
  return d / re * std::sqrt((s - 1.0) * g * d);
}

// ---- shear Reynolds number ---------------------------------------------------

// Re_* = d u_* / nu = Re sqrt(Theta).
inline double re_star(double re, double theta) {
  detail::require_positive("re_star", "re", re);
  detail::require_non_negative("re_star", "theta", theta);
  return re * std::sqrt(theta);
}

// Inverse of re_star for given Re: Theta = (Re_*/Re)^2.
inline double theta_from_re_star(double re_star_value, double re) {
  detail::require_non_negative("theta_from_re_star", "re_star", re_star_value);
  detail::require_positive("theta_from_re_star", "re", re);
  const double r = re_star_value / re;
  return r * r;
}

// Viscous length nu/u_* in d: 1/Re_*. Throws for theta = 0 (u_* = 0).
inline double viscous_length(double re, double theta) {
  detail::require_positive("viscous_length", "re", re);
  detail::require_positive("viscous_length", "theta", theta);
  return 1.0 / (re * std::sqrt(theta));
}

// ---- lengths, stresses, velocities ------------------------------------------

// Drag length (rho_p/rho_f) d, in d.
inline double drag_length(double s) {
  detail::require_density_ratio("drag_length", s);
  return s;
}

// Threshold stress tau_d in the stress unit (rho_p - rho_f) g d: equals Theta_d.
inline double tau_d(double theta_d) {
  detail::require_non_negative("tau_d", "theta_d", theta_d);
  return theta_d;
}

// Dimensional tau_d = Theta_d (rho_p - rho_f) g d [Pa].
inline double tau_d_si(double theta_d, double rho_p, double rho_f, double g, double d) {
  constexpr const char* w = "tau_d_si";
  detail::require_non_negative(w, "theta_d", theta_d);
  detail::require_positive(w, "rho_f", rho_f);
  detail::require_density_ratio(w, rho_p / rho_f);
  detail::require_positive(w, "g", g);
  detail::require_positive(w, "d", d);
  return theta_d * (rho_p - rho_f) * g * d;
}

// Velocity in sqrt(g d) -> in the buoyant unit sqrt((s-1) g d), and back.
inline double velocity_to_buoyant(double v, double s) {
  detail::require_finite("velocity_to_buoyant", "v", v);
  detail::require_density_ratio("velocity_to_buoyant", s);
  return v / std::sqrt(s - 1.0);
}
inline double velocity_from_buoyant(double v_buoyant, double s) {
  detail::require_finite("velocity_from_buoyant", "v_buoyant", v_buoyant);
  detail::require_density_ratio("velocity_from_buoyant", s);
  return v_buoyant * std::sqrt(s - 1.0);
}

// Flux in d sqrt(g d) -> in sqrt((s-1) g d^3) (the unit of Fig. figQ), and back.
inline double flux_to_buoyant(double q, double s) {
  detail::require_finite("flux_to_buoyant", "q", q);
  detail::require_density_ratio("flux_to_buoyant", s);
  return q / std::sqrt(s - 1.0);
}
inline double flux_from_buoyant(double q_buoyant, double s) {
  detail::require_finite("flux_from_buoyant", "q_buoyant", q_buoyant);
  detail::require_density_ratio("flux_from_buoyant", s);
  return q_buoyant * std::sqrt(s - 1.0);
}

// Dimensional units of tab:units.
inline double length_unit_si(double d) {
  detail::require_positive("length_unit_si", "d", d);
  return d;
}
inline double time_unit_si(double g, double d) {
  detail::require_positive("time_unit_si", "g", g);
  detail::require_positive("time_unit_si", "d", d);
  return std::sqrt(d / g);
}
inline double velocity_unit_si(double g, double d) {
  detail::require_positive("velocity_unit_si", "g", g);
  detail::require_positive("velocity_unit_si", "d", d);
  return std::sqrt(g * d);
}
inline double stress_unit_si(double rho_p, double rho_f, double g, double d) {
  constexpr const char* w = "stress_unit_si";
  detail::require_positive(w, "rho_f", rho_f);
  detail::require_density_ratio(w, rho_p / rho_f);
  detail::require_positive(w, "g", g);
  detail::require_positive(w, "d", d);
  return (rho_p - rho_f) * g * d;
}


// ---- a scene written in SI (the [physical] scene section) --------------------
// The dimensional inputs a researcher has (grain diameter and density, fluid
// density and kinematic viscosity, gravity, and the flow as a shear velocity
// or a bed shear stress tau = rho_f u_*^2) converted once into the paper's
// control parameters, and the units of tab:units that carry the results back
// to SI. Any consistent dimensional set works; the scene keys are SI.

struct PhysicalInputs {
  double d = 0;      // grain diameter [m]
  double rho_p = 0;  // grain density [kg/m^3]
  double rho_f = 0;  // fluid density [kg/m^3]
  double nu = 0;     // fluid kinematic viscosity [m^2/s]
  double g = 9.81;   // gravity [m/s^2]
};

// The paper's control parameters of a flow: s, Theta, Re.
struct ControlParameters {
  double s = 0, theta = 0, re = 0;
};

// Shear velocity [m/s] from the bed shear stress tau [Pa]: tau = rho_f u_*^2.
inline double u_star_si_from_shear_stress(double tau, double rho_f) {
  detail::require_non_negative("u_star_si_from_shear_stress", "tau", tau);
  detail::require_positive("u_star_si_from_shear_stress", "rho_f", rho_f);
  return std::sqrt(tau / rho_f);
}

// s = rho_p/rho_f.
inline double density_ratio_si(const PhysicalInputs& p) {
  detail::require_positive("density_ratio_si", "rho_p", p.rho_p);
  detail::require_positive("density_ratio_si", "rho_f", p.rho_f);
  return p.rho_p / p.rho_f;
}

// s and Re of a grain in a fluid (settling: no flow, Theta = 0).
inline ControlParameters control_parameters_si(const PhysicalInputs& p) {
  ControlParameters c;
  c.s = density_ratio_si(p);
  c.re = reynolds_from_nu_si(p.nu, c.s, p.g, p.d);
  return c;
}

// s, Theta, Re of a flow of shear velocity u_star [m/s] over the grains.
inline ControlParameters control_parameters_si(const PhysicalInputs& p, double u_star) {
  ControlParameters c = control_parameters_si(p);
  c.theta = theta_from_u_star_si(u_star, p.rho_p, p.rho_f, p.g, p.d);
  return c;
}

// Results back to SI, from the paper's units (tab:units) of a run with inputs p.
// Volume flux per unit width: q [d sqrt(g d)] -> [m^2/s] (q_sat is the paper's
// volume at the bed density, defqsatnum).
inline double flux_unit_si(const PhysicalInputs& p) {
  return length_unit_si(p.d) * velocity_unit_si(p.g, p.d);
}
// Mass flux per unit width [kg/(m s)] of a volume flux q_si [m^2/s] counted
// at the bed volume fraction phi_b: rho_p phi_b q (defqsatnum counts grain
// volume divided by phi_b).
inline double mass_flux_si(double q_si, double rho_p, double phi_b) {
  detail::require_finite("mass_flux_si", "q_si", q_si);
  detail::require_positive("mass_flux_si", "rho_p", rho_p);
  detail::require_open_interval("mass_flux_si", "phi_b", phi_b, 0.0, 1.0, "(0, 1)");
  return rho_p * phi_b * q_si;
}

}  // namespace sedrans::models
