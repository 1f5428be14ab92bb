#pragma once
// Slot contact.tangential = "coulomb_spring" (needs contact history).
//
// Paper, "Contact forces": a tangential elastic force proportional to the
// accumulated relative tangential displacement xi, limited by Coulomb
// friction mu |F_n| (the contact then slides). Torques follow from the
// tangential force at the contact point (eq:motion).
//     xi   <- xi projected onto the current tangent plane (turns with the contact),
//     xi   += v_t dt,
//     F_t   = -k_t xi - gamma_t v_t,
//     |F_t| > mu |F_n|  =>  F_t <- mu |F_n| F_t/|F_t|, xi <- -(F_t + gamma_t v_t)/k_t.
//
// k_t = 2/7 k_n (default). Why: for spheres with I = m d^2/10 the tangential
// contact-point velocity responds to a tangential force with the effective
// mass (2/7) m_eff (translation + rotation of both grains), so k_t = 2/7 k_n
// gives the same undamped period to the normal and tangential oscillations
// (the usual choice, e.g. Schafer, Dippel & Wolf 1996; it is also LAMMPS'
// default for gran/hooke/history). gamma_t = 0 (default): the paper names a
// single restitution coefficient, tied to the normal dashpot; tangential
// dissipation comes from Coulomb sliding. A sticking contact then has the
// closed-form tangential restitution beta = -cos(omega_0 t_c), tested in
// tests/dem.
// Units: k_t [m g/d], gamma_t [m sqrt(g/d)], mu [-], xi [d].
#include <cmath>

namespace sedrans::dem {

struct TangentialSpring {
  double k_t = 5000.0 * 2.0 / 7.0;
  double gamma_t = 0.0;
  double mu = 0.5;  // paper: mu = 0.5

  // Kernels are written select-style (no branch) so that the batched contact
  // loops in system.cpp vectorise with them inlined.

  // 2D kernel (quasi-2D layout): scalar displacement along the tangent t;
  // in the x-z plane the tangent turns with n, so the history rotates exactly.
  // Returns F_t along t.
  double force_2d(double& xi, double v_t, double dt, double fn_abs) const {
    const double x = xi + v_t * dt;
    const double ft = -k_t * x - gamma_t * v_t;
    const double fmax = mu * fn_abs;
    const bool slide = std::abs(ft) > fmax;
    const double fc = slide ? std::copysign(fmax, ft) : ft;
    xi = slide ? -(fc + gamma_t * v_t) / k_t : x;
    return fc;
  }

  // 3D kernel. (nx, ny, nz): unit normal; (vx, vy, vz): tangential relative
  // velocity (orthogonal to n); (hx, hy, hz): history (in/out); (fx, fy, fz): force.
  void force_3d(double& hx, double& hy, double& hz, double nx, double ny, double nz, double vx, double vy,
                double vz, double dt, double fn_abs, double& fx, double& fy, double& fz) const {
    // Rotate the stored displacement with the contact: project it onto the
    // current tangent plane. The normal turns by ~|v_t| dt/d per step
    // (< 1e-4 rad), so the magnitude lost by projecting instead of rotating is
    // ~1e-8 relative per step; we skip the rescaling (saves a sqrt and a
    // division per contact).
    const double xn = hx * nx + hy * ny + hz * nz;
    const double x = hx - xn * nx + vx * dt, y = hy - xn * ny + vy * dt, z = hz - xn * nz + vz * dt;
    double tx = -k_t * x - gamma_t * vx, ty = -k_t * y - gamma_t * vy, tz = -k_t * z - gamma_t * vz;
    const double f2 = tx * tx + ty * ty + tz * tz;
    const double fmax = mu * fn_abs;
    const bool slide = f2 > fmax * fmax;
    const double s = slide ? fmax / std::sqrt(f2) : 1.0;
    tx *= s; ty *= s; tz *= s;
    const double ik = 1.0 / k_t;
    hx = slide ? -(tx + gamma_t * vx) * ik : x;
    hy = slide ? -(ty + gamma_t * vy) * ik : y;
    hz = slide ? -(tz + gamma_t * vz) * ik : z;
    fx = tx; fy = ty; fz = tz;
  }
};

}  // namespace sedrans::dem
