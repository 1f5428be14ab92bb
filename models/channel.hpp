#pragma once
// Open-channel flow down a slope with a free surface (issue 35; not in the
// paper, whose fluid is a boundary layer driven by a shear stress at the top).
//
// Momentum balance of a clear-water channel of depth h on a slope alpha
// (free surface parallel to the bed, no streamwise pressure gradient):
//   tau(z) = rho_f g sin(alpha) (h - z) = rho_f u_*^2 (1 - z/h),
//   u_*^2 = g h sin(alpha)                                       (bed shear stress)
// With grains, the fluid column of the coupling (src/coupling/column.cpp)
// integrates dtau/dz = phi/(1-phi) <F_drag> - rho_f g sin(alpha) (eq:dtauf2
// plus the fluid's weight along the slope) up to tau = 0 at the free surface.
//
// Mixing length near the free surface: the damping of Nezu & Nakagawa (1993,
// "Turbulence in open-channel flows", IAHR monograph, sec. 2.4) in the form
// of Yade's HydroForceEngine option ilm = 1 (Maurin et al. 2015, Phys. Fluids
// 27, 113302, appendix: "parabolic profile (free surface flows)"):
//   l(z) = l_0(z) sqrt(1 - z/h)                                   (free-surface damping)
// l_0 the wall (or bed) mixing length. With l_0 = kappa z and tau = u_*^2
// (1 - z/h), l^2 (du/dz)^2 = tau gives du/dz = u_*/(kappa z) over the whole
// depth: the log law is exact up to the surface, and u is finite there
// (du/dz = u_*/(kappa h) at z = h, the eddy viscosity kappa u_* z (1 - z/h)
// is the parabolic one of open-channel hydraulics).
//
// Rough bed, inviscid (closed form): l_0 = kappa (z + z0), u(0) = 0:
//   u(z)/u_* = (1/kappa) ln(1 + z/z0),
//   U/u_* = (1/h) int_0^h u dz / u_* = (1/kappa) [(1 + z0/h) ln(1 + h/z0) - 1].
// Smooth bed (quadrature, channel.cpp): l_0 = kappa z [1 - exp(-z+/R_vD)]
// (eq:l2, van Driest), wall units, u(0) = 0; eq:tauf_u solved for du/dz.
//
// Lateral wall friction of a narrow flume of width W (quasi-2D; Maurin et al.
// 2015 sec. II.B, as coded in Yade's HydroForceEngine::fluidResolution): a
// sink of fluid momentum per unit volume (per rho_f)
//   S_w = (2/W) (f/8) |u| u,     f: Darcy-Weisbach friction factor of the walls,
//   1/sqrt(f) = a ln(Re_W sqrt(f)) + b,   Re_W = |u| W / nu.
// Yade writes a = 2 with the natural logarithm and b = 0.32 and cites Graf &
// Altinakar (1993, "Hydraulique fluviale"); the Prandtl-von Karman smooth-pipe
// law (e.g. Schlichting, Boundary-layer theory, eq. 20.30) is a = 2/ln 10 =
// 0.8686, b = -0.8. The defaults are the peer's, so that the two codes share
// the sink term.
//
// Hindered drag (Richardson & Zaki 1954, as used by Maurin et al. 2015 eq. 5
// with exponent 3.1 and Yade's expoRZ): the drag on a grain multiplied by
//   (1 - phi)^(-n).
//
// Units: any set in which rho_f = 1 (lengths and velocities consistent).
// Pure functions; GSL only in channel.cpp.
#include <algorithm>
#include <cmath>
#include <vector>

namespace sedrans::models {

// sqrt(1 - z/h), clamped to [0, 1] (1 below the bed z < 0, 0 above the surface).
inline double free_surface_damping(double z, double h) {
  const double x = 1.0 - z / h;
  return x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : std::sqrt(x);
}

// u_*^2 = g h sin(alpha) (any consistent units).
inline double channel_u_star_squared(double g, double h, double slope_angle) {
  return g * h * std::sin(slope_angle);
}

// Rough-bed closed form: u(z)/u_* and the depth average U/u_* (z0 > 0, h > 0).
inline double rough_channel_velocity(double z, double z0, double kappa) { return std::log1p(z / z0) / kappa; }
inline double rough_channel_depth_average(double h, double z0, double kappa) {
  return ((1.0 + z0 / h) * std::log1p(h / z0) - 1.0) / kappa;
}

// Smooth-bed channel in wall units (nu = u_* = 1): u+(z+) at the nodes z_plus
// (increasing, >= 0, <= h_plus) and the depth average U+ = (1/h+) int_0^h+ u+
// dz+ = (1/h+) int_0^h+ (h+ - z+) du+/dz+ dz+, by adaptive quadrature
// (gsl_integration_qag, relative error 1e-10). damping = false: the wall
// boundary layer at constant stress (tau = 1, no free-surface damping), the
// reference whose log-law intercept B = lim u+ - ln(z+)/kappa the channel
// shares.
struct SmoothChannel {
  double h_plus = 1e4;  // depth in wall units u_* h / nu
  double kappa = 0.4;
  double r_vd = 26.0;   // van Driest damping constant of eq:l2
  bool damping = true;  // free-surface damping and tau = 1 - z/h (false: tau = 1, l = l_0)
};
double smooth_channel_shear_rate(const SmoothChannel& c, double z_plus);
std::vector<double> smooth_channel_velocity(const SmoothChannel& c, const std::vector<double>& z_plus);
double smooth_channel_depth_average(const SmoothChannel& c);
// Log-law intercept of the constant-stress wall layer with this closure:
// u+(z+) - ln(z+)/kappa at z+ = z_far (its far-field limit, error ~ R_vD/z_far).
double smooth_wall_intercept(double kappa, double r_vd, double z_far = 1e6);

// Lateral wall friction: friction factor f(Re_W) from 1/sqrt(f) = a ln(Re_W
// sqrt f) + b (Newton on x = 1/sqrt f; 0 where the law has no positive
// root, i.e. laminar Re_W), and the sink S_w = f |u| u/(4 W).
struct WallFrictionLaw {
  double a = 2.0;   // Yade's HydroForceEngine (natural logarithm)
  double b = 0.32;
};
double wall_friction_factor(const WallFrictionLaw& law, double re_w);
inline double wall_friction_sink(const WallFrictionLaw& law, double u, double width, double nu) {
  const double f = wall_friction_factor(law, std::fabs(u) * width / nu);
  return f * std::fabs(u) * u / (4.0 * width);
}

// Richardson-Zaki hindrance (1 - phi)^(-n), phi in [0, 1).
inline double richardson_zaki_hindrance(double phi, double n) { return std::pow(1.0 - phi, -n); }

// Friction of the lateral walls of a quasi-2D flume on the grains (a model,
// not in the paper; issue 35). Frey's flume is 6.5 mm wide for 6 mm beads:
// the grains touch both walls. Yade's validation of it (validMaurin2015.py)
// resolves the walls as two planes of the grains' material (ViscElMat,
// friction 0.4); sedrans' quasi-2D box has no lateral degree of freedom, so
// the walls' normal load is modelled instead, as in Janssen's silo: the
// lateral stress is K times the vertical one, the buoyant weight of the
// grains above,
//   sigma_yy(z) = K P(z),   P(z) = cos(alpha) int_z^inf phi dz'   [(rho_p - rho_f) g d],
// shared by the grains at that height: with phi grains' volume per box
// volume in a box W wide, a grain takes the wall area (pi/6) d^2/(phi W) on
// each of the two walls, so its normal load on them together is
//   N = 2 K P (1 - 1/s)/(phi W)                                   [m g]
// and the Coulomb friction -mu_w N v/|v| opposes its slip (in the x-z plane
// of the box, v + omega x r = v at a wall of normal y for a rotation about
// y). Regularised below v_reg (-mu_w N v/v_reg: no stick state, a resting
// grain feels no friction). K: Jaky's 1 - sin(30 deg) = 0.5 by default
// (an at-rest coefficient; the active and passive Rankine values are 0.33
// and 3). Units: DEM units (d, sqrt(g d), m g).
struct GrainWallFriction {
  double mu = 0.0;       // wall-grain friction coefficient (0: none)
  double k_janssen = 0.5;
  double v_reg = 1e-3;   // [sqrt(g d)]
  double width = 1.0;    // box width W [d]
  bool enabled() const { return mu > 0.0; }
};
// Normal load N of the walls on one grain [m g] at granular pressure P
// [(rho_p - rho_f) g d] and volume fraction phi (floored at 0.05: in the
// dilute top of the layer P -> 0 faster than phi, and a lone grain there
// does not touch both walls in a state this model describes).
inline double grain_wall_load(const GrainWallFriction& w, double pressure, double phi, double s) {
  return 2.0 * w.k_janssen * std::max(pressure, 0.0) * (1.0 - 1.0 / s) / (std::max(phi, 0.05) * w.width);
}
// The granular pressure P(z) = cos(alpha) int_z^top phi dz' of the Janssen
// load above, on a mesh z_0 < ... < z_m with phi at its evaluation points
// (2i: node i, 2i + 1: the midpoint of [z_i, z_i+1]; 2m + 1 values): at the
// nodes by Simpson's rule over each interval (exact for phi quadratic on an
// interval), at the midpoints by the trapezoid of the upper half interval
// added to the node above (exact for phi linear there); P = 0 at the top
// node. Returns the 2m + 1 values at the evaluation points.
inline std::vector<double> grain_pressure(const std::vector<double>& mesh, const std::vector<double>& phi,
                                          double cos_slope) {
  std::vector<double> pres(phi.size(), 0.0);
  for (std::size_t i = mesh.size() - 1; i > 0; --i) {
    const double h = mesh[i] - mesh[i - 1];
    const std::size_t e = 2 * i;
    pres[e - 2] = pres[e] + cos_slope * h / 6.0 * (phi[e - 2] + 4.0 * phi[e - 1] + phi[e]);
    pres[e - 1] = pres[e] + cos_slope * 0.25 * h * (phi[e - 1] + phi[e]);
  }
  return pres;
}
// The friction force (fx, fz) [m g] on a grain of velocity (vx, vz) under the load n.
inline void grain_wall_friction(const GrainWallFriction& w, double n, double vx, double vz, double& fx, double& fz) {
  const double v = std::sqrt(vx * vx + vz * vz);
  const double c = w.mu * n / std::max(v, w.v_reg);
  fx = -c * vx;
  fz = -c * vz;
}

}  // namespace sedrans::models
