#include "coupling/column.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "fluid/column.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/volume_fraction.hpp"

namespace sedrans::coupling {

namespace {

// The largest |tau_top - 1| [rho_f u*^2] accepted where the shooting bracket
// closed to adjacent doubles of u_m (CoupledColumn::solve_implicit): the
// floor that round-off leaves there, 50 times under the 0.05 of the drivers'
// momentum-balance check (validation/drivers/transport_sweep.hpp).
constexpr double kResolvedResidual = 1e-3;

std::string num(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

}  // namespace

CoupledColumn::CoupledColumn(const FlowParams& flow, const ColumnSpec& spec, double z_surface, const BinGrid& grid)
    : flow_(flow), spec_(spec), nu_(flow.nu_col()), z_surface_(z_surface) {
  flow_.validate();
  if (!(spec.start_depth > 0.5) || !(spec.dz_fraction > 0.0 && spec.dz_fraction <= 0.5) || !(spec.growth >= 1.0) ||
      !(spec.z_top > spec.z_lin_above))
    throw InputError("coupled column: start_depth = " + num(spec.start_depth) + " (> 0.5 d), dz_fraction = " +
                     num(spec.dz_fraction) + " (in (0, 0.5]), growth = " + num(spec.growth) + " (>= 1), z_top = " +
                     num(spec.z_top) + " (> z_lin_above)");
  // Paper's mesh: uniform in and near the bed (a fraction of the smallest of
  // lambda_b and nu/u_*), exponential above; the step is capped at the layer
  // thickness while grains can be there so the drag profile is resolved.
  double lambda_b = fluid::penetration_length(0.6);
  // Hindered drag (FlowParams::hindrance_exponent): the bed's drag is
  // (1 - phi_b)^(-n) times larger, its Darcy penetration length
  // sqrt(nu (1 - phi_b)/A1) shorter by (1 - phi_b)^(n/2) (0.24 at n = 3.1):
  // the mesh step and the matching depth scale with it (below).
  const double hind_scale = flow.hindered() ? std::pow(1.0 - 0.6, 0.5 * flow.hindrance_exponent) : 1.0;
  if (flow.hindered()) lambda_b *= hind_scale;
  const double dz_lin = spec.viscous_mesh ? spec.dz_fraction * std::min(lambda_b, nu_) : spec.dz_fraction * lambda_b;
  const double z_s = z_surface - spec.start_depth;
  if (z_s < grid.z0)
    throw InputError("coupled column: the start z_s = " + num(z_s) + " d lies below the feedback layers (from " +
                     num(grid.z0) + " d); use a thicker bed or a smaller start_depth");
  if (spec.channel() && !(spec.channel_depth > 4.0 * dz_lin))
    throw InputError("coupled column: channel_depth = " + num(spec.channel_depth) + " d is thinner than the mesh step");
  if (spec.wall_width < 0.0 || !std::isfinite(spec.wall_width))
    throw InputError("coupled column: wall_width = " + num(spec.wall_width) + " d (allowed >= 0; 0: no walls)");
  // (open channel: the column ends at the free surface)
  const double z_top = spec.channel() ? z_surface + spec.channel_depth : z_surface + spec.z_top;
  const double z_lin_end = std::min(z_surface + spec.z_lin_above, z_top);
  const auto nl = static_cast<std::size_t>(std::ceil((z_lin_end - z_s) / dz_lin));
  const double h = (z_lin_end - z_s) / static_cast<double>(nl);
  for (std::size_t i = 0; i <= nl; ++i) mesh_.push_back(z_s + h * static_cast<double>(i));
  if (spec.channel()) mesh_.back() = z_lin_end;  // (ends on the free surface when it is that close)
  // Each step is `growth` times the one before; the cap holds the step, not
  // only the node (capped, the growth restarts from grid.dz above the
  // layers: an uncapped counter grown through thousands of capped steps
  // had put the next node straight at z_top, leaving no mesh between the
  // layer top and z_top for the log region and z0).
  double step = h;
  while (mesh_.back() < z_top) {
    step *= spec.growth;
    if (mesh_.back() < grid.top()) step = std::min(step, grid.dz);
    const double next = mesh_.back() + step;
    if (next >= z_top || z_top - next < 0.5 * step) { mesh_.push_back(z_top); break; }
    mesh_.push_back(next);
  }
  // Matching height between the in-bed linear solve and the full column.
  // Above z_m the column is shot upward, and its growing in-bed mode
  // exp((z_surface - z_m)/lambda) amplifies the residual of tau_top: with
  // the unhindered lambda_b ~ 0.19 d, match_depth = 1.5 d gives e^8; the
  // hindered lambda ~ 0.046 d would give e^32 ~ 1e14, past what the
  // shooting can resolve in double precision. Hindered, z_m moves up with
  // the penetration length (the same e^8); the stable Riccati solve covers
  // the bed below.
  double match_depth = spec.match_depth;
  if (flow.hindered()) match_depth *= hind_scale;
  const double z_m = z_surface - match_depth;
  i_match_ = 1;
  while (i_match_ + 1 < mesh_.size() && mesh_[i_match_] < z_m) ++i_match_;
}

void CoupledColumn::fold(const FeedbackBins& fb, const ColumnSolution& cur, double a, ColumnFeedback& cf) const {
  const std::size_t nm = mesh_.size(), ne = 2 * nm - 1;
  if (!cf.ready) {
    for (auto* v : {&cf.a0, &cf.a1, &cf.phi, &cf.drag}) v->assign(ne, 0.0);
    a = 1.0;
  }
  const bool have_u = cur.ok && cur.u.size() == nm;
  const double top = fb.grid().top();
  std::size_t top_e = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const std::size_t i = e / 2;
    const double z = e % 2 == 0 ? mesh_[i] : 0.5 * (mesh_[i] + mesh_[i + 1]);
    if (z > top && cf.phi[e] == 0.0) continue;
    const double D = fb.at(fb.drag(), z), G = fb.at(fb.sensitivity(), z), ph = fb.at(fb.phi(), z);
    const double u = !have_u ? 0.0 : e % 2 == 0 ? cur.u[i] : 0.5 * (cur.u[i] + cur.u[i + 1]);
    cf.phi[e] += a * (ph - cf.phi[e]);
    cf.drag[e] += a * (D - cf.drag[e]);
    cf.a1[e] += a * (G - cf.a1[e]);
    cf.a0[e] += a * (D - G * u - cf.a0[e]);
    if (cf.phi[e] > 0.0) top_e = e;
  }
  cf.top_node = std::min(nm - 1, top_e / 2 + 2);
  cf.ready = true;
}

double CoupledColumn::lambda_start(const ColumnFeedback& cf) const {
  const double z_s = mesh_.front();
  double s1 = 0, sa = 0;
  for (std::size_t i = 0; i < mesh_.size() && mesh_[i] <= z_s + 1.0; ++i) {
    s1 += 1.0 - cf.phi[2 * i];
    sa += cf.a1[2 * i];
  }
  if (!(sa > 0.0))
    throw NumericalError("coupled column: no grains around the start z_s = " + num(z_s) +
                         " d; the bed must extend below the start of the fluid column");
  return std::sqrt(nu_ * s1 / sa);
}

std::vector<double> CoupledColumn::grain_stress(const ColumnFeedback& cf) const {
  const std::size_t nm = mesh_.size();
  std::vector<double> tp(nm, 0.0);
  auto q = [&](std::size_t e) { return cf.drag[e] / (1.0 - cf.phi[e]); };
  for (std::size_t i = nm - 1; i > 0; --i) {
    const double h = mesh_[i] - mesh_[i - 1];
    tp[i - 1] = tp[i] + h / 6.0 * (q(2 * i - 2) + 4.0 * q(2 * i - 1) + q(2 * i));
  }
  return tp;
}

ColumnSolution CoupledColumn::solve(const ColumnFeedback& cf, FeedbackMode mode, const ColumnSolution& prev) const {
  if (!cf.ready) throw NumericalError("coupled column: no feedback measured yet");
  return mode == FeedbackMode::implicit_drag ? solve_implicit(cf, prev) : solve_prescribed(cf);
}

ColumnSolution CoupledColumn::solve_implicit(const ColumnFeedback& cf, const ColumnSolution& prev) const {
  const double nu = nu_;
  const auto& cl = flow_.closure;
  const double lam = lambda_start(cf);
  const std::size_t nm = mesh_.size();
  const std::size_t im = i_match_;
  // ---- in the bed (z_s .. z_m): linear viscous balance with the linearised drag,
  //   u' = tau/nu,  tau' = a(z) + b(z) u,  a = A0/(1-phi), b = A1/(1-phi).
  // Shooting upward from z_s on this system is ill-conditioned: the growing
  // mode amplifies any noise of the measured drag deep in the bed by
  // exp((z_m - z_s)/lambda_b) ~ 1e10. The Riccati transform tau = R u + Q,
  //   R' = b - R^2/nu,  Q' = a - R Q/nu,  R(z_s) = nu/lambda_s, Q(z_s) = 0
  // (the paper's exponential start), is stable upward; u then follows
  // downward from z_m (stable direction) as u = u_m Phi + Psi.
  std::vector<double> R(im + 1), Q(im + 1), Phi(im + 1), Psi(im + 1);
  // a, b at evaluation point e (2i: node i, 2i+1: midpoint)
  // open channel: the fluid's weight along the slope, -1/channel_depth in
  // dtau/dz at every z (ColumnSpec), drives a seepage flow deep in the bed
  const bool channel = spec_.channel();
  const double drive = channel ? 1.0 / spec_.channel_depth : 0.0;
  auto ab = [&](std::size_t e, double& a, double& b) {
    const double w = 1.0 / (1.0 - cf.phi[e]);
    a = cf.a0[e] * w;
    b = cf.a1[e] * w;
    if (channel) a -= drive;
  };
  {
    // Start: tau = R (u - u_D), u_D = -a/b the velocity at which the drag
    // balances the drive deep in the bed (the seepage velocity of a channel;
    // 0 in the boundary layer, whose start is the paper's exponential one).
    double y[2] = {nu / lam, 0.0};
    if (channel) {
      double a0, b0;
      ab(0, a0, b0);
      y[1] = b0 > 0.0 ? y[0] * a0 / b0 : 0.0;
    }
    R[0] = y[0]; Q[0] = y[1];
    auto f = [&](std::size_t e, const double* v, double* o) {
      double a, b;
      ab(e, a, b);
      o[0] = b - v[0] * v[0] / nu;
      o[1] = a - v[0] * v[1] / nu;
    };
    double k1[2], k2[2], k3[2], k4[2], t[2];
    for (std::size_t i = 0; i < im; ++i) {
      const double h = mesh_[i + 1] - mesh_[i];
      f(2 * i, y, k1);
      for (int c = 0; c < 2; ++c) t[c] = y[c] + 0.5 * h * k1[c];
      f(2 * i + 1, t, k2);
      for (int c = 0; c < 2; ++c) t[c] = y[c] + 0.5 * h * k2[c];
      f(2 * i + 1, t, k3);
      for (int c = 0; c < 2; ++c) t[c] = y[c] + h * k3[c];
      f(2 * i + 2, t, k4);
      for (int c = 0; c < 2; ++c) y[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
      R[i + 1] = y[0]; Q[i + 1] = y[1];
    }
    // downward, trapezoid (A-stable): y_i (1 + h c_i/2) = y_{i+1} (1 - h c_{i+1}/2) - h/2 (d_i + d_{i+1})
    Phi[im] = 1.0; Psi[im] = 0.0;
    for (std::size_t i = im; i > 0; --i) {
      const double h = mesh_[i] - mesh_[i - 1];
      const double c0 = R[i - 1] / nu, c1 = R[i] / nu;
      const double den = 1.0 + 0.5 * h * c0;
      Phi[i - 1] = Phi[i] * (1.0 - 0.5 * h * c1) / den;
      Psi[i - 1] = (Psi[i] * (1.0 - 0.5 * h * c1) - 0.5 * h * (Q[i - 1] + Q[i]) / nu) / den;
    }
  }
  const double c_l = models::differential_length_in_bed(cl, lam, 1.0, nu);  // l = c_l u deep in the bed
  // open channel: the free-surface damping of l above the bed surface and
  // the walls' sink (ColumnSpec); the drive is in ab()
  auto z_of = [&](std::size_t e) { return e % 2 == 0 ? mesh_[e / 2] : 0.5 * (mesh_[e / 2] + mesh_[e / 2 + 1]); };
  auto rhs = [&](std::size_t e, const double* y, double* f) {
    double a, b;
    ab(e, a, b);
    if (!channel) {
      f[0] = models::shear_rate_from_stress(y[2], y[1], nu);
      f[1] = models::differential_length_rate(cl, y[0], std::max(y[1], 0.0), nu);
      f[2] = a + b * y[0];
      return;
    }
    const double damp = models::free_surface_damping(z_of(e) - z_surface_, spec_.channel_depth);
    f[0] = models::shear_rate_from_stress(y[2], y[1] * damp, nu);
    f[1] = models::differential_length_rate(cl, y[0], std::max(y[1], 0.0), nu);
    f[2] = a + b * y[0];
    if (spec_.wall_width > 0.0) f[2] += models::wall_friction_sink(spec_.wall_law, y[0], spec_.wall_width, nu);
  };
  // One trial: u_m at z_m. Bed part from Phi/Psi/R/Q, l integrated upward
  // through it; then RK4 on (u, l, tau) above z_m up to node n_end.
  auto integrate = [&](double u_m, std::size_t n_end, ColumnSolution* out) {
    if (out) {
      out->z.assign(mesh_.begin(), mesh_.begin() + static_cast<long>(n_end));
      out->u.assign(n_end, 0.0); out->l.assign(n_end, 0.0); out->tau.assign(n_end, 0.0);
    }
    double l = c_l * std::fabs(u_m * Phi[0] + Psi[0]);
    for (std::size_t i = 0; i <= im; ++i) {
      const double u0 = u_m * Phi[i] + Psi[i];
      if (out) { out->u[i] = u0; out->l[i] = l; out->tau[i] = R[i] * u0 + Q[i]; }
      if (i == im) break;
      const double u1 = u_m * Phi[i + 1] + Psi[i + 1], uh = 0.5 * (u0 + u1), h = mesh_[i + 1] - mesh_[i];
      const double k1 = models::differential_length_rate(cl, u0, l, nu);
      const double k2 = models::differential_length_rate(cl, uh, l + 0.5 * h * k1, nu);
      const double k3 = models::differential_length_rate(cl, uh, l + 0.5 * h * k2, nu);
      const double k4 = models::differential_length_rate(cl, u1, l + h * k3, nu);
      l += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    double y[3] = {u_m, l, R[im] * u_m + Q[im]};
    double k1[3], k2[3], k3[3], k4[3], t[3];
    for (std::size_t i = im; i + 1 < n_end; ++i) {
      const double h = mesh_[i + 1] - mesh_[i];
      rhs(2 * i, y, k1);
      for (int c = 0; c < 3; ++c) t[c] = y[c] + 0.5 * h * k1[c];
      rhs(2 * i + 1, t, k2);
      for (int c = 0; c < 3; ++c) t[c] = y[c] + 0.5 * h * k2[c];
      rhs(2 * i + 1, t, k3);
      for (int c = 0; c < 3; ++c) t[c] = y[c] + h * k3[c];
      rhs(2 * i + 2, t, k4);
      for (int c = 0; c < 3; ++c) y[c] += h / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
      if (out) { out->u[i + 1] = y[0]; out->l[i + 1] = y[1]; out->tau[i + 1] = y[2]; }
    }
    return y[2];
  };
  // Shooting only needs the column up to the highest grains (tau is constant
  // above); an open channel shoots for tau = 0 at the free surface.
  const std::size_t n_shoot = channel ? nm : std::max(im + 2, std::min(nm, cf.top_node + 1));
  const double tau_target = channel ? 0.0 : 1.0;
  int solves = 0;
  // x = asinh(u_m/eps): logarithmic for |u_m| >> eps, either sign allowed.
  constexpr double eps = 1e-12;
  // (the last two trials are kept for the slope handed to the next solve)
  double x_last[2] = {0.0, 0.0}, f_last[2] = {0.0, 0.0};
  auto r = [&](double x) {
    ++solves;
    double v = integrate(eps * std::sinh(x), n_shoot, nullptr) - tau_target;
    if (!std::isfinite(v)) v = 1e300;
    x_last[0] = x_last[1]; f_last[0] = f_last[1];
    x_last[1] = x; f_last[1] = v;
    return v;
  };
  double a = prev.ok ? std::asinh(prev.u_s / eps) : std::asinh(0.01 / eps);
  double fa = r(a);
  // First step of the bracket search: 1.3 x the Newton step from the slope
  // d tau_top/dx at the previous root (the Newton step tends to fall short
  // of the root by about a fifth), so that the bracket closes past the root
  // and Illinois starts on a short interval: fewer shooting trials per solve
  // than a fixed first step. Between two solves of a coupled run the root
  // moves by a few 1e-2 in x. Without a slope (first solve, or none
  // measured) the fixed step.
  double step = prev.ok ? 0.05 : 1.0;
  if (prev.ok && prev.shoot_slope > 0.0 && std::isfinite(prev.shoot_slope))
    step = std::clamp(1.3 * std::fabs(fa) / prev.shoot_slope, 1e-5, 1.0);
  const double dir = fa > 0.0 ? -1.0 : 1.0;
  double b = a + dir * step, fb_ = r(b);
  for (int i = 0; i < 40 && (fa > 0.0) == (fb_ > 0.0); ++i) {
    a = b; fa = fb_;
    step *= 2.0;
    b = a + dir * step;
    fb_ = r(b);
  }
  if ((fa > 0.0) == (fb_ > 0.0))
    throw NumericalError("coupled column: could not bracket u at z_m = " + num(mesh_[im]) + " d (tau_top - 1 = " +
                         num(fb_) + " at u_m = " + num(eps * std::sinh(b)) + ")");
  // Illinois (modified regula falsi): superlinear, keeps the bracket.
  double x = b, fx = fb_;
  for (int it = 0; it < spec_.max_shoot && std::fabs(fx) > spec_.shoot_tol && std::fabs(b - a) > 1e-13; ++it) {
    x = b - fb_ * (b - a) / (fb_ - fa);
    fx = r(x);
    if ((fx > 0.0) != (fb_ > 0.0)) { a = b; fa = fb_; } else { fa *= 0.5; }
    b = x; fb_ = fx;
  }
  // Bisection fallback on the bracket Illinois kept. Illinois stalls when
  // tau_top(u_m) is very steep and asymmetric in the bracket: a thick layer of
  // grains slower than the fluid above a nearly stagnant, laminar near-bed
  // flow (saltation start-up at large s) amplifies the growing mode of
  //   tau' = A1 u/(1 - phi),  u' = tau/(nu + l^2|u'|)
  // by ~ exp(int sqrt(b/nu_t) dz) ~ 1e7-1e8 from z_m to the top, and a far
  // end of the bracket can hold tau_top - 1 ~ -1e9 (viscous column, l frozen
  // where u < 0). tau_top is still continuous and monotonic there, so halving
  // the bracket converges to the floating-point resolution of u_m. Only runs
  // where Illinois failed the acceptance test below: every solve accepted
  // before is unchanged. Seen once in the s = 1e4, Theta = 0.02 start-up
  // (validate_extremes s_1e4): root u_m = -6.698e-5 u_* with
  // dtau_top/du_m ~ 1.3e8 (tau_top - 1 = -1.1e9 at u_m = -1e-3, +56 at +1e-3);
  // Illinois left tau_top - 1 = 0.07 after 80 steps, 25 bisections reach 4e-10.
  int bisections = 0;
  if (!(std::fabs(fx) <= 1e3 * spec_.shoot_tol) && !(!(std::fabs(b - a) > 1e-13) && std::fabs(fx) <= 1e-4)) {
    const bool a_pos = fa > 0.0;  // (fa may be Illinois-scaled: only its sign is used)
    for (int it = 0; it < 200 && std::fabs(fx) > spec_.shoot_tol && std::fabs(b - a) > 1e-13; ++it, ++bisections) {
      const double m = 0.5 * (a + b), fm = r(m);
      if (std::fabs(fm) < std::fabs(fx)) { x = m; fx = fm; }
      if ((fm > 0.0) == a_pos) a = m; else b = m;
    }
  }
  // Bisection in u_m itself, down to adjacent doubles, where the bracket in
  // x collapsed (|b - a| <= 1e-13) with the residual still above the 1e-4
  // accepted below. x = asinh(u_m/eps) spends ~4 bits of the mantissa on its
  // integer part (x ~ 19 at u_m ~ 1e-4 u_*): its adjacent doubles are ~30
  // times farther apart in u_m than u_m's own. That resolution is what a very
  // steep tau_top(u_m) needs: a rigid bed (grains.bed = "rigid") with a stock
  // of two layers (grains.stock = 2 L) during the kick's burst gave
  // dtau_top/du_m ~ 5e14 (tau_top - 1 = +9.5e-5 and -3.1e-4 at two adjacent
  // x, u_m = 1.2513e-4): the growing mode above z_m, amplified by the stock
  // (it stays as steep with z_m raised 1 to 3 d, above the stock's packing,
  // so the saltating stock contributes, not its packing alone). It runs only
  // where the secant/bracket solve fails, so a solve that converges there
  // is not changed by it.
  double u_root = eps * std::sinh(x);
  int refinements = 0;
  bool u_resolved = false;  // the u_m bracket closed to adjacent doubles
  if (!(std::fabs(fx) <= 1e3 * spec_.shoot_tol) && !(std::fabs(b - a) > 1e-13) && !(std::fabs(fx) <= 1e-4)) {
    auto f_of_u = [&](double u) {
      ++solves;
      const double v = integrate(u, n_shoot, nullptr) - tau_target;
      return std::isfinite(v) ? v : 1e300;
    };
    double ua = eps * std::sinh(a), ub = eps * std::sinh(b);
    const double fua = f_of_u(ua);  // (fa may be Illinois-scaled: the end's own residual)
    if (std::fabs(fua) < std::fabs(fx)) { u_root = ua; fx = fua; }
    const bool a_pos = fua > 0.0;
    for (int it = 0; it < 200 && std::fabs(fx) > spec_.shoot_tol; ++it, ++refinements) {
      const double um = 0.5 * (ua + ub);
      if (!(um > std::min(ua, ub) && um < std::max(ua, ub))) {  // ua, ub adjacent doubles
        u_resolved = true;
        break;
      }
      const double fm = f_of_u(um);
      if (std::fabs(fm) < std::fabs(fx)) { u_root = um; fx = fm; }
      if ((fm > 0.0) == a_pos) ua = um; else ub = um;
    }
  }
  // Converged, or the bracket collapsed to round-off: then tau_top(u_s) has no
  // finer root in floating point (the fixed-step column makes it piecewise
  // smooth at the 1e-6 level near threshold), and a residual below 1e-4
  // rho_f u*^2 -- 500x under the momentum-balance tolerance and far under the
  // statistical noise of tau_p -- is accepted; anything larger is an error.
  // Where the bisection in u_m reached adjacent doubles, no double lies
  // nearer the root, and the round-off floor of the shooting, up to
  // kResolvedResidual, is accepted.
  const bool collapsed = !(std::fabs(b - a) > 1e-13);
  if (!(std::fabs(fx) <= 1e3 * spec_.shoot_tol) && !(collapsed && std::fabs(fx) <= 1e-4) &&
      !(u_resolved && std::fabs(fx) <= kResolvedResidual))
    throw NumericalError("coupled column: shooting did not converge, tau_top - 1 = " + num(fx) + " after " +
                         std::to_string(solves) + " solves (" + std::to_string(bisections) + " of them bisections, " +
                         std::to_string(refinements) + " bisections in u_m; bracket u_m in [" + num(eps * std::sinh(std::min(a, b))) + ", " +
                         num(eps * std::sinh(std::max(a, b))) + "] at z_m = " + num(mesh_[im]) + " d)");
  ColumnSolution s;
  s.tau_top = integrate(u_root, nm, &s);
  s.u_s = u_root;  // (u at the matching height z_m: the shooting parameter)
  s.lambda_s = lam;
  s.shoot_solves = solves;
  s.shoot_bisections = bisections;
  // secant slope of the last two trials, when both lie near the root
  if (solves >= 2 && std::fabs(f_last[0]) < 1.0 && std::fabs(f_last[1]) < 1.0 && x_last[1] != x_last[0]) {
    const double k = (f_last[1] - f_last[0]) / (x_last[1] - x_last[0]);
    s.shoot_slope = std::isfinite(k) && k > 0.0 ? k : 0.0;
  }
  s.dudz.resize(nm);
  s.dtaudz.resize(nm);
  for (std::size_t i = 0; i < nm; ++i) {
    double f[3];
    const double y[3] = {s.u[i], s.l[i], s.tau[i]};
    rhs(2 * i, y, f);
    s.dudz[i] = f[0];
    s.dtaudz[i] = f[2];
    if (!std::isfinite(s.u[i]) || !std::isfinite(s.tau[i]))
      throw NumericalError("coupled column: non-finite solution at z = " + num(s.z[i]) + " d");
  }
  if (channel && spec_.wall_width > 0.0) {
    s.tau_wall.assign(nm, 0.0);
    auto sw = [&](std::size_t i) { return models::wall_friction_sink(spec_.wall_law, s.u[i], spec_.wall_width, nu); };
    for (std::size_t i = nm - 1; i > 0; --i)
      s.tau_wall[i - 1] = s.tau_wall[i] + 0.5 * (mesh_[i] - mesh_[i - 1]) * (sw(i) + sw(i - 1));
  }
  s.ok = true;
  return s;
}

ColumnSolution CoupledColumn::solve_prescribed(const ColumnFeedback& cf) const {
  const auto tp = grain_stress(cf);
  std::vector<double> tf(tp.size());
  for (std::size_t i = 0; i < tp.size(); ++i) tf[i] = 1.0 - tp[i];
  const double lam = lambda_start(cf);
  const auto mesh = mesh_;
  fluid::PrescribedStressCase c;
  c.name = "coupled column (prescribed stress)";
  c.nu = nu_;
  c.closure.kind = fluid::ClosureKind::differential;
  c.closure.differential = flow_.closure;
  c.tau_f = [mesh, tf](double z) {
    return fluid::interpolate(mesh, tf, std::clamp(z, mesh.front(), mesh.back()));
  };
  // Exponential start: tau_f = nu u_s/lambda; the measured stress deep in the
  // bed can be ~0 or negative (noise), floored to keep the start physical.
  const double u_s = std::max(lam * tf.front() / nu_, 1e-12);
  c.start = fluid::bed_start(flow_.closure, 0.6, nu_, mesh.front(), u_s);
  c.start.l = models::differential_length_in_bed(flow_.closure, lam, u_s, nu_);
  c.grid = mesh;
  fluid::SolverOptions o;
  o.rel_tol = 1e-8;
  o.abs_tol = 1e-10;
  const auto p = fluid::solve_prescribed_stress(c, o);
  ColumnSolution s;
  s.z = p.z; s.u = p.u; s.l = p.l; s.tau = p.tau; s.dudz = p.dudz;
  s.dtaudz.assign(s.z.size(), 0.0);
  for (std::size_t i = 1; i + 1 < s.z.size(); ++i)
    s.dtaudz[i] = (tf[i + 1] - tf[i - 1]) / (s.z[i + 1] - s.z[i - 1]);
  s.u_s = u_s;
  s.lambda_s = lam;
  s.shoot_solves = 1;
  s.tau_top = s.tau.back();
  s.ok = true;
  return s;
}

}  // namespace sedrans::coupling
