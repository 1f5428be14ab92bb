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

  // 2D kernel (quasi-2D layout): scalar displacement along the tangent t;
  // in the x-z plane the tangent turns with n, so the history rotates exactly.
  // Returns F_t along t.
  double force_2d(double& xi, double v_t, double dt, double fn_abs) const {
    xi += v_t * dt;
    double ft = -k_t * xi - gamma_t * v_t;
    const double fmax = mu * fn_abs;
    if (std::abs(ft) > fmax) {
      ft = std::copysign(fmax, ft);
      xi = -(ft + gamma_t * v_t) / k_t;
    }
    return ft;
  }

  // 3D kernel. n: unit normal, vt: tangential relative velocity (already
  // orthogonal to n), xi: history (in/out), ft: force (out).
  void force_3d(double* xi, const double* n, const double* vt, double dt, double fn_abs,
                double* ft) const {
    // Rotate the stored displacement with the contact: project it onto the
    // current tangent plane. The normal turns by ~|v_t| dt/d per step
    // (< 1e-4 rad), so the magnitude lost by projecting instead of rotating is
    // ~1e-8 relative per step; we skip the rescaling (saves a sqrt and a
    // division per contact, the cost that matters here).
    const double xn = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
    xi[0] -= xn * n[0]; xi[1] -= xn * n[1]; xi[2] -= xn * n[2];
    xi[0] += vt[0] * dt; xi[1] += vt[1] * dt; xi[2] += vt[2] * dt;
    ft[0] = -k_t * xi[0] - gamma_t * vt[0];
    ft[1] = -k_t * xi[1] - gamma_t * vt[1];
    ft[2] = -k_t * xi[2] - gamma_t * vt[2];
    const double f2 = ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2];
    const double fmax = mu * fn_abs;
    if (f2 > fmax * fmax) {
      const double s = fmax / std::sqrt(f2);
      for (int c = 0; c < 3; ++c) {
        ft[c] *= s;
        xi[c] = -(ft[c] + gamma_t * vt[c]) / k_t;
      }
    }
  }
};

}  // namespace sedrans::dem
