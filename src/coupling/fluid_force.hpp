#pragma once
// Slot coupling.drag = "cdofr" and coupling.archimedes = "hydrostatic_shear":
// the hydrodynamic force on one grain (paper eq:fluid = eq:drag + eq:arch),
// a tiny stateless kernel in DEM units (see flow.hpp for the derivation).
//
//   drag  f = k d_i^2 g(a) w,  k = 3/(4 s),  a = |w|, w = u(z) e_x - u^p,
//         g(a) = C_d(R_u) a = s1^2 a + 2 s1 s2 sqrt(a) + s2^2,
//         s1 = sqrt(C_d^inf), s2 = sqrt(R_u^c nu/d_i)      (CdofR; finite at a = 0)
//   Arch  f = d_i^3 [(1 - 1/s) Theta dtau_col/dz e_x + (1/s) e_z]   (eq:arch)
//
// Also returns dfx/du (the sensitivity of the horizontal drag to the fluid
// velocity at fixed grain velocity), which the coupling uses to make the
// column solve implicit in the grains' drag (see column.hpp):
//   dfx/du = k d_i^2 [g(a) + g'(a) w_x^2/a],  g'(a) = s1^2 + s1 s2/sqrt(a).
#include <cmath>

#include "coupling/flow.hpp"

namespace sedrans::coupling {

struct FluidForceLaw {
  double k_drag = 0;        // 3/(4 s)
  double s1 = 0;            // sqrt(C_d^inf)
  double rc_nu = 0;         // R_u^c nu  [d sqrt(g d)]
  double arch_x = 0;        // (1 - 1/s) Theta
  double arch_z = 0;        // cos(alpha)/s
  bool hindered = false;    // FlowParams::hindrance_exponent > 0: the batch reads its factors h

  static FluidForceLaw from(const FlowParams& f) {
    FluidForceLaw l;
    l.k_drag = 0.75 / f.s;
    l.s1 = std::sqrt(f.drag.cd_inf);
    l.rc_nu = f.drag.r_c * f.nu();
    l.arch_x = (1.0 - 1.0 / f.s) * f.theta;
    l.arch_z = std::cos(f.slope) / f.s;  // (cos 0 = 1 exactly: the horizontal bed's 1/s)
    l.hindered = f.hindered();
    return l;
  }
};

struct GrainFluidForce {
  double drag_x = 0, drag_y = 0, drag_z = 0;  // [m g]
  double arch_x = 0, arch_z = 0;              // [m g]
  double ddrag_x_du = 0;                      // [m g / sqrt(g d)]
};

// u: fluid velocity at the grain centre [sqrt(g d)]; dtau_col_dz: column
// stress gradient there [rho_f u_*^2/d]; d: grain diameter [d]; hindrance:
// the Richardson-Zaki factor (1 - phi)^(-n) of the drag and its sensitivity
// (FlowParams::hindrance_exponent; 1: none), not of eq:arch.
inline GrainFluidForce fluid_force(const FluidForceLaw& law, double d, double vx, double vy, double vz,
                                   double u, double dtau_col_dz, double hindrance = 1.0) {
  GrainFluidForce f;
  const double wx = u - vx, wy = -vy, wz = -vz;
  const double a2 = wx * wx + wy * wy + wz * wz;
  const double d2 = d * d, d3 = d2 * d;
  const double s2 = std::sqrt(law.rc_nu / d);
  const double k = law.k_drag * d2 * hindrance;
  if (a2 > 0.0) {
    const double a = std::sqrt(a2), ra = std::sqrt(a);
    const double g = law.s1 * law.s1 * a + 2.0 * law.s1 * s2 * ra + s2 * s2;
    const double gp = law.s1 * law.s1 + law.s1 * s2 / ra;
    f.drag_x = k * g * wx;
    f.drag_y = k * g * wy;
    f.drag_z = k * g * wz;
    f.ddrag_x_du = k * (g + gp * wx * wx / a);
  } else {
    f.ddrag_x_du = k * s2 * s2;  // Stokes limit
  }
  f.arch_x = d3 * law.arch_x * dtau_col_dz;
  f.arch_z = d3 * law.arch_z;
  return f;
}

// The same law over a batch of grains, in plain arrays so that the compiler
// vectorises it (fluid_force.cpp: AVX-512 / AVX2 / SSE2 clones chosen at run
// time). Inputs: diameter d, slip w = u - u^p (wx, wy, wz), dtau_col/dz (gr),
// the hindrance factor h (read only where law.hindered);
// outputs: total force (drag + Archimedes) fx, fy, fz and drag x-component
// dx and sensitivity dfx/du (dfdu). Equal to fluid_force() element by
// element (tests/coupling/test_forces.cpp checks it to 1e-15).
struct FluidForceBatch {
  static constexpr int size = 256;
  alignas(64) double d[size], wx[size], wy[size], wz[size], gr[size], h[size];
  alignas(64) double fx[size], fy[size], fz[size], dx[size], dfdu[size];
};
void fluid_force_batch(const FluidForceLaw& law, FluidForceBatch& b, int n);

}  // namespace sedrans::coupling
