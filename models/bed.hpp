#pragma once
// Flow inside a static granular bed, paper subsection "Static bed".
//
// Deep in a static bed of volume fraction phi_b the viscous drag
// 18 rho_f nu u / d^2 per grain volume balances viscous diffusion, so
//   d^2u/dz^2 = (phi_b / (1 - phi_b)) (18 / d^2) u,
// and the velocity decays as exp((z - z_s)/lambda_b) with the penetration
// length
//
//   lambda_b = d sqrt( (1 - phi_b) / (18 phi_b) ).
//
// (The companion asymptote of the mixing length in the bed,
// l = kappa^2 lambda_b^2 u / (nu R_c), is differential_length_in_bed in
// models/mixing_length.hpp; it takes lambda_b from here.)
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306,
// subsection "Static bed" (unlabelled equations). phi_b ~ 0.6 gives
// lambda_b ~ 0.2 d.
// Validity: 0 < phi_b < 1; static, homogeneous bed (u^p = 0), viscous drag.
// Units: lengths in d.
#include <cmath>

#include "models/domain.hpp"

namespace sedrans::models {

// lambda_b / d. Throws std::invalid_argument unless 0 < phi_b < 1.
inline double penetration_length(double phi_b) {
  detail::require_open_interval("penetration_length", "phi_b", phi_b, 0.0, 1.0, "(0, 1)");
  return std::sqrt((1.0 - phi_b) / (18.0 * phi_b));
}

}  // namespace sedrans::models
