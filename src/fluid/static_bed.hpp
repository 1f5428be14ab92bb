#pragma once
// Turbulent flow over and into a static granular bed (paper section "Static
// bed", figure fig_z0), in grain units: lengths in d, velocities in u_*,
// stresses in rho_f u_*^2, nu = 1/Re_* with Re_* = d u_*/nu.
//
// The column starts at z_s (4-5 d below the surface z = 0 where phi = phi_b/2)
// on the in-bed asymptote u = u_s exp((z - z_s)/lambda_b), tau = nu u_s/lambda_b,
// l = kappa^2 lambda_b^2 u_s/(nu R_c), and integrates eq:tauf_u, eq:l and
// dtau/dz = phi/(1-phi) (3/4) C_d |u| u upward. ln u_s is shot with
// gsl_root_fsolver_brent until tau = 1 above the grains (tau_top increases
// monotonically with u_s). z0/d from u = ln(z/z0)/kappa at two heights.
//
// Mesh (paper): uniform steps dz = max(dz_fraction * min(lambda_b, nu), dz_min)
// from z_s to z_lin_end, exponential steps above up to
// z_top = top_factor * max(1, nu) (the log region needs z >> d and z >> nu/u_*).
// The mesh is the output grid; the adaptive stepper controls the accuracy
// between nodes, so dz_min only coarsens the output at large Re_*.
#include <string>
#include <vector>

#include "fluid/column.hpp"

namespace sedrans::fluid {

struct StaticBedCase {
  std::string name = "static bed";
  double re_star = 10.0;                        // d u_*/nu
  VolumeFraction phi = AnalyticVolumeFraction{};  // erfc, phi_b = 0.6, w = 0.5 d
  models::DifferentialMixingLength closure{};     // eq:l (van Driest has no wall in a bed)
  models::DragLaw drag{};
  double z_s = -5.0;           // start depth, d
  double top_factor = 1e5;     // z_top = top_factor * max(1, nu)
  double dz_fraction = 0.05;   // of min(lambda_b, nu)
  double dz_min = 2e-3;        // d
  double z_lin_end = 3.0;      // d, top of the uniform mesh
  double growth = 1.03;        // exponential mesh ratio
  double shoot_tol = 1e-10;    // |ln tau_top| accepted (or 100 rel_tol if larger)
  int max_shoot_iterations = 200;
  double z0_tol = 1e-3;        // relative change of z0 between z_top/10 and z_top
  // The start must lie where the in-bed asymptote holds: Stokes drag, viscous
  // stress and small mixing-length Reynolds number. At large Re_* turbulence
  // penetrates several d into the bed (eq:l has no bed-specific damping), so
  // z_s = -5 is too shallow at Re_* = 1e4; with auto_deepen the start is moved
  // down until start_asymptote_error(...) < asymptote_tol, otherwise a
  // violated asymptote throws NumericalError.
  double asymptote_tol = 1e-3;
  bool auto_deepen = true;
  int max_deepen = 20;
};

struct StaticBedResult {
  ColumnProfile profile;        // stats: totals over the shooting and the final solve
  double nu = 0.0, lambda_b = 0.0, phi_b = 0.0, z_top = 0.0;
  double u_s = 0.0;             // converged start velocity at z_s
  double tau_top = 0.0;         // should be 1
  int shoot_iterations = 0;     // column solves over all shootings
  double z_s = 0.0;             // start depth actually used (after auto_deepen)
  double asymptote_error = 0.0; // start_asymptote_error at the converged start
  double z0 = 0.0;              // z0/d at z_top
  double z0_low = 0.0;          // z0/d at z_top/10
  double z0_plus = 0.0;         // z0 u_*/nu = z0 Re_*
  bool z0_converged = false;    // |z0/z0_low - 1| < z0_tol
  double error_estimate = 0.0;  // verification (0 when switched off)
};

StaticBedResult solve_static_bed(const StaticBedCase& c, const SolverOptions& o = {});

// Largest relative deviation, at the start state, of the in-bed asymptote
// from the full equations: drag (C_d|u|u vs 24 nu u), closure (1 - e^-x vs x,
// x = sqrt(u l/(nu R_c))), and turbulent vs viscous stress (l^2 u'/nu).
double start_asymptote_error(const StaticBedCase& c, double u_s);

// z0 as ln(z) - kappa u at height z (log interpolation on the profile).
double log_law_z0(const ColumnProfile& p, double z, double kappa);

// Figure fig_z0: z0/d against Re_*, with the smooth-wall line 0.1/Re_*.
struct Z0Point {
  double re_star = 0.0;
  double z0_over_d = 0.0;
  double z0_plus = 0.0;
  double z0_low_over_d = 0.0;
  bool converged = false;
  double smooth_line_over_d = 0.0;  // 0.1 nu/u_* in d: 0.1/Re_*
  double wall_s = 0.0;
  int shoot_iterations = 0;
  double z_s = 0.0;                 // start depth used
};
std::vector<Z0Point> sweep_z0(const StaticBedCase& base, const std::vector<double>& re_star,
                              const SolverOptions& o = {});

// Prescribed-stress mode for the coupling: tau_f(z) = u_*^2 - tau_p(z) given
// (eq:taufp, eq:taup); u and l are integrated upward from `start` on `grid`.
// In a bed, start with bed_start(...) at a depth where tau_f is viscous.
struct PrescribedStressCase {  // (verified like the other solve_* when o.verify_factor > 0)
  std::string name = "prescribed stress";
  double nu = 1.0;
  Closure closure{};
  std::function<double(double)> tau_f;
  ColumnState start{};
  std::vector<double> grid;  // grid.front() == start.z
};
ColumnProfile solve_prescribed_stress(const PrescribedStressCase& c, const SolverOptions& o = {});

// The static-bed mesh of a case (exposed so the coupling can reuse it).
std::vector<double> static_bed_mesh(const StaticBedCase& c);

}  // namespace sedrans::fluid
