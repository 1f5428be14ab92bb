#pragma once
// Shared fixtures of the coupling tests: a static hexagonal bed of mobile
// grains (no relaxation needed: the tests hold the grains still).
#include <cmath>

#include "coupling/solver.hpp"
#include "dem/bed.hpp"

namespace sedrans::test {

// Quasi-2D hexagonal layers of unit grains, L = per_layer d, each grain
// shifted vertically by a deterministic jitter in [-jitter, jitter] d so that
// the layers are not perfect plates (a stand-in for a disordered bed; the
// grains are held still, overlaps are harmless). Returns the height of the
// top layer's centres + 1/2 d (close to the surface phi = phi_b/2).
inline double hex_bed(dem::System& sys, int layers, int per_layer, double jitter = 0.25) {
  const double dz = std::sqrt(3.0) / 2.0;
  dem::SplitMix64 rng{7};
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < per_layer; ++i)
      sys.add({i + 0.5 * (j % 2) + 0.25, 0.5, 0.5 + j * dz + jitter * (2.0 * rng.uniform() - 1.0)}, 1.0);
  return 0.5 + (layers - 1) * dz + 0.5;
}

inline dem::Domain quasi2d(double length) {
  dem::Domain d;
  d.length_x = length;
  return d;
}

}  // namespace sedrans::test
