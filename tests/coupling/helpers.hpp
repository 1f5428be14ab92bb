#pragma once
// Shared fixtures of the coupling tests: a static hexagonal bed of mobile
// grains (no relaxation needed: the tests hold the grains still).
#include <cmath>

#include "coupling/solver.hpp"

namespace sedrans::test {

// Quasi-2D hexagonal layers of unit grains, L = length; returns the height
// of the top of the packing (a stand-in for the surface phi = phi_b/2).
inline double hex_bed(dem::System& sys, int layers, int per_layer) {
  const double dz = std::sqrt(3.0) / 2.0;
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < per_layer; ++i) sys.add({i + 0.5 * (j % 2) + 0.25, 0.5, 0.5 + j * dz}, 1.0);
  return 0.5 + (layers - 1) * dz + 0.5;
}

inline dem::Domain quasi2d(double length) {
  dem::Domain d;
  d.length_x = length;
  return d;
}

}  // namespace sedrans::test
