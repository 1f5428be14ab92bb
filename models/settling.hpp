#pragma once
// Terminal settling velocity of a single grain in still fluid.
//
// Force balance of drag (eq:drag with the drag coefficient CdofR) against
// buoyancy-corrected gravity (Archimedes, section "Hydrodynamic forces"):
//
//   (pi/8) rho_f d^2 C_d(R_u) w^2 = (pi/6) (rho_p - rho_f) g d^3,
//   C_d(R_u) = ( sqrt(C_d^inf) + sqrt(R_u^c / R_u) )^2,   R_u = w d / nu.
//
// In the buoyant velocity unit sqrt((s-1) g d), with W = w / sqrt((s-1) g d)
// and 1/Re = nu / (d sqrt((s-1) g d)), this is a quadratic in sqrt(W):
//
//   sqrt(C_d^inf) W + sqrt(R_u^c W / Re) = sqrt(4/3).
//
// Limits: viscous  W -> 4 Re / (3 R_u^c)  (= Re/18, Stokes, for R_u^c = 24),
//         inertial W -> sqrt(4 / (3 C_d^inf))   (Newton).
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306,
// eqs. eq:drag, CdofR (drag law after Ferguson & Church 2004).
// Validity: spheres, s = rho_p/rho_f > 1, Re in (0, inf); lift, added mass
// and wall effects neglected as in the paper.
// Units: inputs dimensionless (s, Re = (d/nu) sqrt((s-1) g d)); outputs in
// both sqrt(g d) (the paper's velocity unit, tab:units) and sqrt((s-1) g d).
#include "models/drag.hpp"

namespace sedrans::models {

struct SettlingVelocity {
  double w;           // terminal velocity in units of sqrt(g d)
  double w_buoyant;   // terminal velocity in units of sqrt((s-1) g d)
  double r_u;         // particle Reynolds number w d / nu at terminal velocity
};

// Closed form: positive root of the quadratic in sqrt(W), written in the
// cancellation-free form sqrt(W) = 2c / (b + sqrt(b^2 + 4ac)).
// Throws std::invalid_argument for s <= 1, re <= 0, cd_inf <= 0, r_c < 0.
SettlingVelocity settling_velocity(double s, double re, const DragLaw& law = {});

// Same balance solved numerically in units of sqrt(g d) with a bracketing
// GSL root finder (Brent) on  C_d |w| w - (4/3)(s-1) = 0, using
// drag.hpp's cd_w_abs_w. Independent check of the closed form.
// Throws std::runtime_error if the root finder fails to converge.
SettlingVelocity settling_velocity_root(double s, double re, const DragLaw& law = {});

// Viscous (low-Re) limit of the law, in sqrt((s-1) g d): 4 Re / (3 R_u^c).
double settling_velocity_viscous_limit(double re, const DragLaw& law = {});

// Inertial (high-Re) limit of the law, in sqrt((s-1) g d): sqrt(4/(3 C_d^inf)).
double settling_velocity_inertial_limit(const DragLaw& law = {});

}  // namespace sedrans::models
