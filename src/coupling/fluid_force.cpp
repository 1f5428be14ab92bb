#include "coupling/fluid_force.hpp"

namespace sedrans::coupling {

// fluid_force() restructured without branches: the a = 0 limit (a grain at
// rest in fluid at rest) is a select, so the loop vectorises; each value is
// computed with the same operations in the same order as fluid_force().
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void fluid_force_batch(const FluidForceLaw& law, FluidForceBatch& b, int n) {
  const double s1 = law.s1, kd = law.k_drag, rc_nu = law.rc_nu, ax = law.arch_x, az = law.arch_z;
  const bool hind = law.hindered;
  for (int q = 0; q < n; ++q) {
    const double d = b.d[q], wx = b.wx[q], wy = b.wy[q], wz = b.wz[q];
    const double a2 = wx * wx + wy * wy + wz * wz;
    const double d2 = d * d, d3 = d2 * d;
    const double s2 = std::sqrt(rc_nu / d);
    // (hind is loop-invariant: off, a select of 1 and an exact multiplication,
    // beside the division and three square roots of the law)
    const double k = kd * d2 * (hind ? b.h[q] : 1.0);
    const bool moving = a2 > 0.0;
    const double a = std::sqrt(moving ? a2 : 1.0), ra = std::sqrt(a);
    const double g = s1 * s1 * a + 2.0 * s1 * s2 * ra + s2 * s2;
    const double gp = s1 * s1 + s1 * s2 / ra;
    const double dxq = moving ? k * g * wx : 0.0;
    b.dx[q] = dxq;
    b.fx[q] = dxq + d3 * ax * b.gr[q];
    b.fy[q] = moving ? k * g * wy : 0.0;
    b.fz[q] = (moving ? k * g * wz : 0.0) + d3 * az;
    b.dfdu[q] = moving ? k * (g + gp * wx * wx / a) : k * s2 * s2;
  }
}

}  // namespace sedrans::coupling
