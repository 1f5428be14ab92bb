#pragma once
// Prandtl-like turbulent closure of the 1D RANS column, paper section
// "Hydrodynamics" and "Solutions for special cases and validation".
//
//   tau_f = rho_f (nu + l^2 |du/dz|) du/dz                          (eq:tauf_u)
//   dl/dz = kappa [1 - exp(-sqrt(u l / (nu R_c)))]                   (eq:l)
//   l     = kappa z [1 - exp(-(z u_*/nu) / R_vD)]                    (eq:l2)
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306; eq:l2 is
// van Driest (1956). kappa ~ 0.4 (von Karman), R_c = 7 (paper, fitted to van
// Driest), R_vD ~ 26 (gives z0 ~ 0.1 nu/u_* on a smooth wall).
// Units: any consistent set in which rho_f = 1 and the velocity unit is u_*
// (wall units: lengths nu/u_*; grain units: lengths d, nu = 1/Re_*).
// Validity: inner (constant-stress) region of a turbulent boundary layer,
// u >= 0, l >= 0. Pure functions, header-only, no GSL.
#include <cmath>

namespace sedrans::models {

// eq:l parameters.
struct DifferentialMixingLength {
  double kappa = 0.4;  // von Karman constant
  double r_c = 7.0;    // critical mixing-length Reynolds number (paper: 7)
  // Not the paper's closure (off by default): the growth rate of eq:l damped
  // by the local volume fraction, see differential_length_rate_damped. Only
  // a column that knows phi(z) (the static bed) applies it.
  bool damp_by_volume_fraction = false;
};

// eq:l2 parameters.
struct VanDriest {
  double kappa = 0.4;   // von Karman constant
  double r_vd = 26.0;   // damping length in wall units (classical value 26)
};

// eq:tauf_u solved for du/dz at given stress tau (per rho_f) and mixing length
// l: l^2 s|s| + nu s - tau = 0. Written as 2 tau / (nu + sqrt(nu^2 + 4 l^2|tau|)),
// the root without the cancellation of (-nu + sqrt(...)) / (2 l^2) at small l.
// Odd in tau; -> tau/nu (viscous) as l -> 0; -> sign(tau) sqrt|tau| / l (turbulent).
inline double shear_rate_from_stress(double tau, double l, double nu) {
  const double s = std::sqrt(nu * nu + 4.0 * l * l * std::fabs(tau));
  return 2.0 * tau / (nu + s);
}

// eq:tauf_u split: viscous part nu du/dz and Reynolds (turbulent) part l^2|du/dz| du/dz.
inline double viscous_stress(double dudz, double nu) { return nu * dudz; }
inline double turbulent_stress(double dudz, double l) { return l * l * std::fabs(dudz) * dudz; }

// eq:l2, z measured from the wall, u_* the velocity unit (so z u_*/nu = z/nu).
inline double van_driest_length(const VanDriest& p, double z, double nu) {
  return -p.kappa * z * std::expm1(-z / (nu * p.r_vd));
}

// d l / d z of eq:l2 (used for the Jacobian's explicit z dependence).
inline double van_driest_length_dz(const VanDriest& p, double z, double nu) {
  const double e = std::exp(-z / (nu * p.r_vd));
  return p.kappa * (1.0 - e) + p.kappa * z * e / (nu * p.r_vd);
}

// eq:l right-hand side. u l < 0 (round-off below the wall) is treated as 0.
inline double differential_length_rate(const DifferentialMixingLength& p, double u, double l,
                                        double nu) {
  const double x = u * l / (nu * p.r_c);
  if (!(x > 0.0)) return 0.0;
  return -p.kappa * std::expm1(-std::sqrt(x));
}

// Optional closure (not the paper's): eq:l's growth rate times the free
// fraction of the pore space left by the bed,
//     dl/dz = kappa (1 - phi/phi_b) [1 - exp(-sqrt(u l / (nu R_c)))],
// clamped to 0 where phi >= phi_b. eq:l has no dependence on phi, so at large
// Re_* the mixing length grows inside the bed and z0 keeps growing past
// ~d/10-d/30 (the rough-wall plateau of experiments); the damping stops that
// growth where the grains are packed and leaves eq:l unchanged above them.
inline double volume_fraction_damping(double phi, double phi_b) {
  const double f = 1.0 - phi / phi_b;
  return f > 0.0 ? f : 0.0;
}
inline double differential_length_rate_damped(const DifferentialMixingLength& p, double u, double l, double nu,
                                              double phi, double phi_b) {
  return volume_fraction_damping(phi, phi_b) * differential_length_rate(p, u, l, nu);
}

// Near-wall asymptote of eq:l over a smooth wall: with the viscous profile
// u = tau_w z / nu and dl/dz ~ kappa sqrt(u l/(nu R_c)), l = C z^3 with
// 3 C = (kappa/nu) sqrt(tau_w C / R_c), i.e. l = kappa^2 tau_w z^3 / (9 R_c nu^2)
// (wall units, tau_w = 1: l+ = kappa^2 z+^3 / (9 R_c)). Relative error O(z+^2 kappa/R_c).
inline double differential_length_near_wall(const DifferentialMixingLength& p, double z,
                                            double nu, double tau_w = 1.0) {
  return p.kappa * p.kappa * tau_w * z * z * z / (9.0 * p.r_c * nu * nu);
}

// Asymptote of eq:l deep in a static bed where u = u_s exp((z - z_s)/lambda_b):
// dl/dz ~ kappa sqrt(u l/(nu R_c)) integrates to l = kappa^2 lambda_b^2 u / (nu R_c)
// (paper, "Asymptotic mixing length profile"). Valid while u l/(nu R_c) << 1.
inline double differential_length_in_bed(const DifferentialMixingLength& p, double lambda_b,
                                         double u, double nu) {
  return p.kappa * p.kappa * lambda_b * lambda_b * u / (nu * p.r_c);
}

}  // namespace sedrans::models
