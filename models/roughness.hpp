#pragma once
// Hydrodynamic roughness from the focal-point assumption, paper subsection
// "Grain feedback on the flow".
//
// In saltation the grains' feedback makes the wind profiles for all u_*
// cross at a focal point (z = H_f, u = U_f); above it the log profile
// u = (u_*/kappa) ln(z/z0) is recovered, which gives
//
//   z0 = H_f exp( -kappa U_f / u_* )                           (z0focalpoint)
//
// Inverse problem: ln z0 = ln H_f - kappa U_f (1/u_*) is linear in 1/u_*, so
// (H_f, U_f) follow from a linear least-squares fit of ln z0 against 1/u_*
// (GSL gsl_fit_linear / gsl_fit_wlinear, in roughness.cpp).
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306, after
// Li & Dong 2004, Rasmussen & Sorensen 2008, Creyssels et al. 2009.
// kappa ~ 0.4 (von Karman constant, paper eq:l).
// Validity: saltation, s = rho_p/rho_f >~ 10 (no focal point in bed load,
// Fig. figZ0); u_* > 0.
// Units: any consistent set; in the paper's units z0, H_f in d and U_f, u_*
// in sqrt(g d).
#include <cmath>
#include <span>

#include "models/domain.hpp"

namespace sedrans::models {

inline constexpr double kVonKarman = 0.4;  // paper, after eq:l: kappa ~ 0.4

// (z0focalpoint)
inline double z0focalpoint(double h_f, double u_f, double u_star, double kappa = kVonKarman) {
  detail::require_positive("z0focalpoint", "h_f", h_f);
  detail::require_finite("z0focalpoint", "u_f", u_f);
  detail::require_positive("z0focalpoint", "u_star", u_star);
  detail::require_positive("z0focalpoint", "kappa", kappa);
  return h_f * std::exp(-kappa * u_f / u_star);
}

struct FocalPointFit {
  double h_f;         // focal height H_f (units of z0)
  double h_f_err;     // standard error, first-order: H_f * err(ln H_f)
  double u_f;         // focal velocity U_f (units of u_*)
  double u_f_err;     // standard error
  double cov_h_f_u_f; // covariance of (H_f, U_f), first order
  double ln_h_f;      // fitted intercept ln H_f and its standard error
  double ln_h_f_err;
  double chi2;        // sum of squared (weighted) residuals of ln z0
  int dof;            // samples - 2
  double chi2_dof;    // chi2 / dof
};

// Unweighted fit: the covariance is estimated from the scatter of ln z0
// around the line (residual variance), as gsl_fit_linear does.
// Throws std::invalid_argument for fewer than 3 samples, unequal lengths,
// u_star <= 0, z0 <= 0, or all u_star equal.
FocalPointFit fit_focal_point(std::span<const double> u_star, std::span<const double> z0,
                              double kappa = kVonKarman);

// Weighted fit with known standard errors sigma_z0 of z0 (sigma of ln z0 =
// sigma_z0/z0); covariance from the weights alone (not rescaled by chi2/dof,
// which is reported as a goodness-of-fit check).
FocalPointFit fit_focal_point(std::span<const double> u_star, std::span<const double> z0,
                              std::span<const double> sigma_z0, double kappa = kVonKarman);

}  // namespace sedrans::models
