#pragma once
// Shared set-ups for the DEM verification tests.
#include <cmath>
#include <vector>

#include "dem/collision_experiment.hpp"
#include "dem/system.hpp"

namespace sedrans::dem::test {

inline Domain open_box_3d(double L = 20.0, double W = 20.0) { return collision_box_3d(L, W); }

using dem::Collision;
using dem::collide;

inline double reduced_mass(double d0, double d1) {
  const double a = d0 * d0 * d0, b = d1 * d1 * d1;
  return a * b / (a + b);
}

}  // namespace sedrans::dem::test
