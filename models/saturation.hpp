#pragma once
// Saturation transient, paper section "Saturation transient", subsection
// "Saturation length and time".
//
// Bed load (grain number adapts at once; grain velocity relaxes):
//   du^p/dt = (3 C_d^inf rho_f / (4 rho_p d)) [ (u - u^p)^2 - (mu_d/mu_s) u_d^2 ]
//                                                              (accgrainbedload)
//   fixed point u^p* = u - sqrt(mu_d/mu_s) u_d  (= upbedload for u/u_d = sqrt(Theta/Theta_d))
//   T_sat = sqrt(mu_s/mu_d) 2 rho_p d / (3 C_d^inf rho_f u_d)   (linearisation)
//   L_sat = (2/3) rho_p d / (C_d^inf rho_f) ( sqrt(mu_s/mu_d) u/u_d - 1 )
//         = T_sat u^p*
//
// Saltation (grain acceleration by the wind, drag length s d):
//   du^p/dt = (3/4) C_d^inf rho_f / (rho_p d) (u - u^p)^2      (unlabelled)
//   L_sat propto rho_p d / (C_d^inf rho_f)                      (eq:lsatsal)
// with an unknown prefactor c_lsat (depends on the restitution coefficient,
// Andreotti 2004), explicit here.
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306.
// Validity: constant drag coefficient C_d^inf (Reynolds-number dependence
// neglected), Archimedes neglected; bed load: 0 <= u^p <= u (the drag term
// is written as (u - u^p)|u - u^p|, the paper's (u - u^p)^2 in that range).
// Units (tab:units): velocity sqrt(g d), time sqrt(d/g), length d,
// acceleration g; s = rho_p / rho_f.
#include <cstddef>
#include <optional>
#include <vector>

#include "models/bedload.hpp"
#include "models/drag.hpp"

namespace sedrans::models {

// T_sat for bed load, in sqrt(d/g). Uses u_d from eq. ud.
double tsat_bedload(const BedloadParams& p);

// The same linearisation of (accgrainbedload) without neglecting the
// Reynolds-number dependence of the drag: with C_d(R_u) of CdofR at the
// grain's slip w = u - u^p, R_u = w Re / sqrt(s-1) (Re the paper's R_e),
//     du^p/dt = (3 / (4 s)) [ C_d(R_u) w^2 - (4/3) mu_d (s-1) ],
// and C_d w^2 = (a w + b sqrt(w))^2 with a = sqrt(C_d^inf),
// b = sqrt(R_u^c sqrt(s-1) / Re). The steady slip w* solves
// a w* + b sqrt(w*) = S = sqrt(4 mu_d (s-1) / 3), and
//     T_sat(Re) = 2 s / ( 3 S (a + b / (2 sqrt(w*))) ),
// which is tsat_bedload (independent of mu_s) as Re -> infinity. Not the
// paper's formula (it neglects the Reynolds dependence "for the sake of the
// argument"): the model evaluated inside the drag regime of the runs.
// Uses p.mu_d, p.s and law (its cd_inf, r_c); throws for re <= 0.
double tsat_bedload_at_re(const BedloadParams& p, double re, const DragLaw& law);

// Steady grain velocity u^p* = u - sqrt(mu_d/mu_s) u_d for a flow velocity u
// (sqrt(g d)) around the grains. Throws for u < 0.
double up_steady_bedload(const BedloadParams& p, double u);

// L_sat for bed load, in d, for a flow velocity u (sqrt(g d), u >= 0).
double lsat_bedload_u(const BedloadParams& p, double u);

// L_sat for bed load at Shields number theta, using the model's undisturbed
// flow u/u_d = sqrt(Theta/Theta_d). Throws for theta < theta_d.
double lsat_bedload(const BedloadParams& p, double theta);

// eq:lsatsal, in d: c_lsat s / C_d^inf. Throws for s <= 1, cd_inf <= 0,
// c_lsat <= 0.
double lsat_saltation(double s, double cd_inf, double c_lsat);

// (accgrainbedload) du^p/dt in units of g, for flow velocity u and grain
// velocity up in sqrt(g d).
double accgrainbedload(const BedloadParams& p, double u, double up);

// Saltation grain acceleration du^p/dt = (3/4)(C_d^inf/s)(u - u^p)|u - u^p|,
// in g (d = 1).
double accgrainsaltation(double s, double cd_inf, double u, double up);

struct GrainVelocityHistory {
  std::vector<double> t;   // sqrt(d/g), t[0] = 0
  std::vector<double> up;  // sqrt(g d)
};

// Integrates accgrainbedload at constant flow velocity u from up(0) = up0
// to t_end, sampled at n_out + 1 equally spaced times, with GSL's adaptive
// Runge-Kutta-Prince-Dormand (8,9) (gsl_odeiv2), relative/absolute tolerance
// `tol`. Throws std::invalid_argument for t_end <= 0, n_out < 1, tol <= 0;
// std::runtime_error if the integrator fails.
GrainVelocityHistory integrate_accgrainbedload(const BedloadParams& p, double u, double up0,
                                               double t_end, std::size_t n_out,
                                               double tol = 1e-12);

// The bed-load parameters from the steady states at two Shields numbers
// theta_1 < theta_2 (the inverse of nbedload and upbedload): n linear in
// Theta gives mu_d = 1/((pi/6) dn/dTheta) and Theta_d (its zero); u_bar
// linear in sqrt(Theta) gives u_d = (u_2 - u_1) sqrt(Theta_d)/(sqrt(theta_2)
// - sqrt(theta_1)), and ud then mu_s = 3 C_d^inf u_d^2/(4 (s - 1)).
// phi_b, cd_inf, s are passed through. Empty when the values give no
// positive slope of n, no Theta_d in (0, theta_1) or no u_d > 0.
std::optional<BedloadParams> bedload_params_from_two_shields(double theta_1, double theta_2, double n_1, double n_2,
                                                            double u_1, double u_2, double phi_b, double cd_inf,
                                                            double s);

}  // namespace sedrans::models
