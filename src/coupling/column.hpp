#pragma once
// The fluid column of the coupled run (paper eq:taufp, eq:taup, eq:tauf_u,
// eq:l), integrated from inside the bed as the paper describes: exponential
// start at z_s (several d below the bed surface), the paper's mesh (uniform
// steps a fraction of min(lambda_b, nu/u_*) in and near the bed, then
// exponentially growing steps), linear interpolation between nodes.
//
// Two schedules of the grain feedback (FeedbackMode):
//  implicit (default): the stress is a state of the integration,
//      dtau/dz = (A0(z) + A1(z) u)/(1 - phi(z))        (eq:dtauf2, linearised drag)
//      du/dz   = 2 tau/(nu + sqrt(nu^2 + 4 l^2|tau|))  (eq:tauf_u)
//      dl/dz   = kappa [1 - exp(-sqrt(u l/(nu R_c)))]   (eq:l)
//    and the velocity is shot until tau = rho_f u_*^2 above the grains: the
//    static-bed procedure of src/fluid/static_bed with the measured drag.
//    Below z_m (match_depth under the surface) the same equations are linear
//    (viscous, linearised drag) and are solved through a Riccati transform
//    from the exponential start (stable; see column.cpp), so noise of the
//    measured drag deep in the bed is not amplified by the growing mode. At a steady state the measured and linearised drags agree,
//    so tau_f = rho_f u_*^2 - tau_p holds with the measured tau_p.
//  prescribed: tau_f(z) = 1 - tau_p(z) from the measured mean drag (eq:taufp)
//    handed to fluid::solve_prescribed_stress, start u_s = lambda tau_f(z_s)/nu.
//    Explicit in the grains' drag: inside the bed the loop gain of this
//    fixed point is ~ (depth/lambda_b)^2 >> 1 (the drag of the static grains
//    responds instantly to u), so it oscillates and diverges unless the
//    relaxation is below ~ (lambda_b/depth)^2; kept to show what breaks.
// Units: column units (flow.hpp): z in d (DEM coordinates), u in u_*,
// tau in rho_f u_*^2, nu = 1/Re_*.
#include <cstddef>
#include <string>
#include <vector>

#include "coupling/feedback.hpp"
#include "coupling/flow.hpp"
#include "models/channel.hpp"

namespace sedrans::coupling {

enum class FeedbackMode { implicit_drag, prescribed_stress };

struct ColumnSpec {
  double start_depth = 5.0;    // z_s = z_surface - start_depth [d] (paper: 4-5 grains)
  double dz_fraction = 0.05;   // uniform step / min(lambda_b, nu/u_*)
  // false: the uniform step is dz_fraction lambda_b, without the viscous
  // length nu/u_* (a rough bed at Re_* >> 1, where nu/u_* is far below the
  // grain and the penetration length and no viscous sublayer forms above
  // the grains; the peer scene: nu/u_* = 7e-4 d, lambda_b = 0.19 d). The
  // step must still resolve the Brinkman length of the turbulent drag in
  // the pores, sqrt(nu d/(C_d |u|)) (~0.02 d at Re_* ~ 1000): dz_fraction
  // <= 0.02 (tests/coupling channel suite).
  bool viscous_mesh = true;
  double z_lin_above = 3.0;    // uniform mesh up to z_surface + this [d]
  double growth = 1.03;        // exponential mesh ratio above
  double z_top = 1e4;          // top of the column above the surface [d]
  double match_depth = 1.5;    // z_m = z_surface - match_depth: below, the column is
                               // solved as a linear viscous BVP (l^2 |u'| << nu there)
  // |tau_top - 1| accepted [rho_f u*^2]: 5e5 times under the momentum-balance
  // tolerance (0.05) and under the ~1e-6 roughness of tau_top(u_m) on the
  // fixed-step mesh (solve_implicit); a tighter tolerance only costs shooting
  // trials.
  double shoot_tol = 1e-7;
  int max_shoot = 80;
  // Open channel (issue 35, models/channel.hpp; channel_depth = 0: the
  // paper's boundary layer, and the column is unchanged). The column ends at
  // the free surface z_fs = z_surface + channel_depth (z_top is unused), the
  // fluid's weight along the slope drives it,
  //   dtau/dz = (A0 + A1 u)/(1 - phi) - 1/channel_depth + S_w(u)
  // (column units: u_*^2 = g h sin(alpha), so rho_f g sin(alpha) =
  // 1/channel_depth [rho_f u_*^2/d]), the mixing length of eq:l is damped as
  // l sqrt(1 - (z - z_surface)/channel_depth) above the bed surface
  // (free-surface damping, models::free_surface_damping), and the shooting
  // puts tau = 0 at z_fs.
  double channel_depth = 0;  // water depth above the bed surface [d]
  // Lateral walls of a quasi-2D flume (0: none): the sink S_w =
  // f(Re_W) |u| u/(4 W) of models::wall_friction_sink, Re_W = |u| W/nu.
  double wall_width = 0;     // [d]
  models::WallFrictionLaw wall_law{2.0 / M_LN10, -0.8};  // Prandtl-von Karman smooth walls
  bool channel() const { return channel_depth > 0.0; }
};

// The time-averaged, linearised feedback on the column's evaluation points:
// index 2i is mesh node i, 2i+1 the midpoint of [z_i, z_i+1] (the points RK4
// and Simpson use), so the column's quadrature of the drag is the same as the
// one of the grain stress tau_p, and at a steady state
//   A0 + A1 u = <D>  exactly  =>  tau_f + tau_p = rho_f u_*^2.
// Exponential moving averages with weight a = fluid_interval/averaging_time:
//   phi, D, A1 <- (1 - a) X + a X_block,  A0 <- (1 - a) A0 + a (D_b - G_b u_b),
// u_b the column velocity during the block (nodes; mean of the two nodes at a
// midpoint).
struct ColumnFeedback {
  std::vector<double> a0, a1, phi, drag;
  std::size_t top_node = 0;  // first node above every point holding grains
  bool ready = false;
};

struct ColumnSolution {
  std::vector<double> z, u, l, tau, dudz, dtaudz;  // at the mesh nodes
  double u_s = 0, lambda_s = 0;                    // start velocity and in-bed decay length
  int shoot_solves = 0;
  int shoot_bisections = 0;  // solves of the bisection fallback (0: Illinois converged)
  double shoot_slope = 0;    // d tau_top/dx at the root, x = asinh(u_m/1e-12) (0: none); seeds the next solve
  double tau_top = 1.0;
  // open channel with walls: int_z^z_fs S_w dz' at the nodes, the stress the
  // walls take (empty otherwise)
  std::vector<double> tau_wall;
  bool ok = false;
};

class CoupledColumn {
 public:
  CoupledColumn() = default;
  // z_surface: bed surface (phi = phi_b/2) in DEM coordinates; grid: the
  // feedback layers (the mesh step is capped at grid.dz where grains can be).
  CoupledColumn(const FlowParams& flow, const ColumnSpec& spec, double z_surface, const BinGrid& grid);

  const std::vector<double>& mesh() const { return mesh_; }
  double z_start() const { return mesh_.front(); }
  double nu() const { return nu_; }

  // Fold the last block means of `fb` into the averages; `current` is the
  // column the grains saw during the block (not ok: u = 0). a in (0, 1].
  void fold(const FeedbackBins& fb, const ColumnSolution& current, double a, ColumnFeedback& cf) const;

  // Solve with the averaged feedback. `previous` (may be not ok) seeds the
  // shooting. Throws NumericalError naming the case on failure.
  ColumnSolution solve(const ColumnFeedback& cf, FeedbackMode mode, const ColumnSolution& previous) const;

  // The stress tau_f + tau_p carries without walls: rho_f u_*^2 (1 in column
  // units) for the boundary layer; (z_fs - z)/channel_depth in an open
  // channel (the fluid's weight along the slope above z, in the pores of
  // the bed too: dtau/dz has the term -1/channel_depth at every z).
  double driving_stress(double z) const {
    if (!spec_.channel()) return 1.0;
    return std::max(0.0, (z_surface_ + spec_.channel_depth - z) / spec_.channel_depth);
  }
  const ColumnSpec& spec() const { return spec_; }
  // tau_p(z) at the mesh nodes from the averaged mean drag (eq:taup), Simpson.
  std::vector<double> grain_stress(const ColumnFeedback& cf) const;

 private:
  ColumnSolution solve_implicit(const ColumnFeedback& cf, const ColumnSolution& prev) const;
  ColumnSolution solve_prescribed(const ColumnFeedback& cf) const;
  double lambda_start(const ColumnFeedback& cf) const;

  FlowParams flow_;
  ColumnSpec spec_;
  double nu_ = 0.1;
  double z_surface_ = 0;
  std::vector<double> mesh_;
  std::size_t i_match_ = 1;
};

}  // namespace sedrans::coupling
