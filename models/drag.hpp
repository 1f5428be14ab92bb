#pragma once
// Drag on a single grain, paper section "Hydrodynamic forces".
//
//   C_d(R_u) = ( sqrt(C_d^inf) + sqrt(R_u^c / R_u) )^2          (CdofR)
//   f_drag   = (pi/8) rho_f d^2 C_d(R_u) |u - u^p| (u - u^p)     (eq:drag)
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306, after
// Ferguson & Church (2004). C_d^inf ~ 0.5 (turbulent limit), R_u^c ~ 24.
// Validity: spheres, any R_u >= 0. Units: any consistent set.
#include <cmath>

namespace sedrans::models {

struct DragLaw {
  double cd_inf = 0.5;  // turbulent-limit drag coefficient C_d^inf
  double r_c = 24.0;    // transitional particle Reynolds number R_u^c
};

// CdofR. Diverges like 24/R_u as R_u -> 0 (Stokes); -> cd_inf as R_u -> inf.
inline double drag_coefficient(const DragLaw& law, double r_u) {
  const double a = std::sqrt(law.cd_inf) + std::sqrt(law.r_c / r_u);
  return a * a;
}

// C_d(R_u) * |w| * w with R_u = |w| d / nu, written without the 1/R_u
// singularity: C_d |w| w = (sqrt(cd_inf)|w| + sqrt(r_c nu |w| / d))^2 sign(w).
// Finite (zero) at w = 0, which the grain-in-still-fluid case needs.
inline double cd_w_abs_w(const DragLaw& law, double w, double nu_over_d) {
  const double a = std::fabs(w);
  const double s = std::sqrt(law.cd_inf) * a + std::sqrt(law.r_c * nu_over_d * a);
  return std::copysign(s * s, w);
}

// eq:drag, one component, for a slip velocity component w = u - u^p whose
// magnitude is `w_abs` (the full |u - u^p|): (pi/8) rho_f d^2 C_d |u-u^p| w.
inline double drag_force_component(const DragLaw& law, double rho_f, double d, double nu,
                                   double w_abs, double w) {
  if (w_abs <= 0.0) return 0.0;
  const double cd = drag_coefficient(law, w_abs * d / nu);
  return M_PI / 8.0 * rho_f * d * d * cd * w_abs * w;
}

}  // namespace sedrans::models
