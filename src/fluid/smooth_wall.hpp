#pragma once
// Smooth wall (paper section "Smooth surface"), in wall units: z+ = z u_*/nu,
// u+ = u/u_*, tau+ = 1, nu = 1. u+(z+) from eq:tauf_u with either van Driest
// (eq:l2, started at the wall u = 0) or the differential mixing length (eq:l,
// started at z+_0 on its near-wall asymptote l+ = kappa^2 z+^3/(9 R_c), u+ = z+).
//
// Far field: u+ = ln(z+)/kappa + B, z0+ = exp(-kappa B). B(z+) = u+ - ln(z+)/kappa
// approaches its limit like 1/(2 kappa^2 z+) (du+/dz+ = 1/l+ - 1/(2 l+^2) + ...),
// so B is reported at every decade with its change over the last one.
#include <vector>

#include "fluid/column.hpp"

namespace sedrans::fluid {

struct SmoothWallCase {
  Closure closure{};
  double z_start = 1e-2;     // z+_0 for the differential closure (van Driest starts at 0)
  double z_top = 1e6;        // top of the column, z+
  double dz_lin = 0.02;      // uniform steps up to z_lin_end (resolves the sublayer)
  double z_lin_end = 5.0;    // z+
  double growth = 1.02;      // exponential steps above
};

struct LogLawPoint {
  double z = 0.0;  // z+
  double b = 0.0;  // u+ - ln(z+)/kappa
};

struct SmoothWallResult {
  ColumnProfile profile;     // wall units
  double b = 0.0;            // intercept at the top of the column
  double z0_plus = 0.0;      // exp(-kappa b)
  std::vector<LogLawPoint> b_by_decade;  // z+ = 10, 100, ..., z_top
  double b_change_last_decade = 0.0;     // |B(z_top) - B(z_top/10)|
  bool converged = false;                // b_change_last_decade < 1e-3
  double error_estimate = 0.0;           // verification (0 when switched off)
};

SmoothWallResult solve_smooth_wall(const SmoothWallCase& c, const SolverOptions& o = {});

// u+ - ln(z+)/kappa of a profile at height z+ (log interpolation).
double log_law_intercept(const ColumnProfile& p, double z, double kappa);

// Best R_c of eq:l for van Driest (eq:l2): minimises the RMS of u+_diff - u+_vD
// over n log-spaced z+ in [z_min, z_max] with gsl_min_fminimizer_brent on
// R_c in [r_c_lo, r_c_hi] (paper: R_c = 7 for R_vD = 26).
struct RcFit {
  double r_c = 0.0;
  double rms = 0.0;          // RMS of u+ differences at r_c
  double rms_at_paper = 0.0; // RMS at R_c = 7
  int iterations = 0;
  double z_min = 1.0, z_max = 1000.0;
  int n_points = 0;
};
RcFit fit_rc_to_van_driest(const models::VanDriest& vd = {}, double z_min = 1.0, double z_max = 1000.0,
                           int n_points = 200, const SolverOptions& o = {}, double r_c_lo = 2.0,
                           double r_c_hi = 20.0);

// RMS of u+ differences between the differential closure with R_c and van Driest.
double rms_differential_vs_van_driest(double r_c, const models::VanDriest& vd, double z_min,
                                      double z_max, int n_points, const SolverOptions& o);

std::vector<double> log_spaced(double a, double b, int n);

}  // namespace sedrans::fluid
