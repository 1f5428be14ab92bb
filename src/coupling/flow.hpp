#pragma once
// Control parameters of the fluid and the unit conversions the coupling needs.
//
// DEM units (paper tab:units): length d, time sqrt(d/g), velocity sqrt(g d),
// mass m = (pi/6) rho_p d^3, force m g, stress (rho_p - rho_f) g d.
// Column units (src/fluid): length d, velocity u_*, stress rho_f u_*^2,
// nu_col = nu/(u_* d) = 1/Re_*.
//
// With s = rho_p/rho_f (models/conversions.hpp):
//   u_*  = sqrt(Theta (s - 1))             [sqrt(g d)]
//   nu   = sqrt(s - 1)/Re                  [d sqrt(g d)]
//   rho_f u_*^2 = Theta                    [(rho_p - rho_f) g d]
// Forces on a grain of diameter d_i (in d), slip w = u - u^p in sqrt(g d):
//   eq:drag   f = (pi/8) rho_f d_i^2 C_d |w| w / (m g) = (3/(4 s)) d_i^2 C_d(R_u)|w| w,
//             R_u = |w| d_i/nu;
//   eq:arch   f = (pi/6) d_i^3 (dtau_f/dz e_x - rho_f g) / (m g)
//             = d_i^3 [ (1 - 1/s) Theta dtau_col/dz e_x + (1/s) e_z ],
//   gravity   -d_i^3 e_z (applied by the DEM).
// Grain force density -> column stress gradient: a force density D [m g/d^3]
// is D (pi/6) rho_p g d/(rho_f u_*^2) = D (pi/6) s/(Theta (s-1)) [rho_f u_*^2/d].
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "models/drag.hpp"
#include "models/mixing_length.hpp"

namespace sedrans::coupling {

struct FlowParams {
  double s = 2.0;       // rho_p/rho_f
  double theta = 0.3;   // Shields number rho_f u_*^2/((rho_p - rho_f) g d)
  double re = 10.0;     // (d/nu) sqrt((s-1) g d); paper: 10
  models::DragLaw drag{};                       // CdofR: C_d^inf = 0.5, R_u^c = 24
  models::DifferentialMixingLength closure{};   // eq:l: kappa = 0.4, R_c = 7
  // Slope angle alpha of an open channel [rad] (0: the paper's horizontal
  // bed). The grains' gravity is (sin alpha, 0, -cos alpha) [g] and the
  // hydrostatic buoyancy of eq:arch is normal to the bed, rho_f g cos(alpha);
  // the fluid's weight along the slope drives the column (ColumnSpec::
  // channel_depth), whose stress gradient gives eq:arch's streamwise part.
  double slope = 0.0;
  // Richardson-Zaki hindrance of the drag (not in the paper; Maurin et al.
  // 2015, Phys. Fluids 27, 113302, eq. 5, exponent 3.1, as Yade's expoRZ):
  // the drag of eq:drag on a grain, and with it its feedback on the column,
  // multiplied by (1 - phi)^(-n), phi the time-averaged volume fraction of
  // the column at the grain's centre (models::richardson_zaki_hindrance).
  // 0: no hindrance (the paper's drag).
  double hindrance_exponent = 0.0;
  bool hindered() const { return hindrance_exponent > 0.0; }

  double u_star() const { return std::sqrt(theta * (s - 1.0)); }   // [sqrt(g d)]
  double nu() const { return std::sqrt(s - 1.0) / re; }            // [d sqrt(g d)]
  double nu_col() const { return 1.0 / (re * std::sqrt(theta)); }  // 1/Re_*
  double re_star() const { return re * std::sqrt(theta); }
  // [m g/d^3] -> [rho_f u_*^2/d]
  double force_density_to_column() const { return M_PI / 6.0 * s / (theta * (s - 1.0)); }

  // InputError naming the parameter (section coupling/transport keys).
  void validate() const {
    std::ostringstream e;
    if (!(s > 1.0) || !std::isfinite(s)) e << "s = " << s << " (allowed > 1); ";
    if (!(theta > 0.0) || !std::isfinite(theta)) e << "theta = " << theta << " (allowed > 0); ";
    if (!(re > 0.0) || !std::isfinite(re)) e << "Re = " << re << " (allowed > 0); ";
    if (!(drag.cd_inf > 0.0)) e << "cd_inf = " << drag.cd_inf << " (allowed > 0); ";
    if (!(drag.r_c >= 0.0)) e << "R_u_c = " << drag.r_c << " (allowed >= 0); ";
    if (!(closure.kappa > 0.0 && closure.kappa < 1.0)) e << "kappa = " << closure.kappa << " (allowed (0, 1)); ";
    if (!(closure.r_c > 0.0)) e << "R_c = " << closure.r_c << " (allowed > 0); ";
    if (!(slope >= 0.0 && slope < 0.5 * M_PI)) e << "slope = " << slope << " rad (allowed [0, pi/2)); ";
    if (!(hindrance_exponent >= 0.0 && hindrance_exponent <= 10.0))
      e << "hindrance_exponent = " << hindrance_exponent << " (allowed [0, 10]); ";
    if (!e.str().empty()) throw InputError("flow parameters: " + e.str());
  }
};

}  // namespace sedrans::coupling
