#include "coupling/solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "coupling/dem_access.hpp"
#include "fluid/column.hpp"

namespace sedrans::coupling {

void Schedule::validate() const {
  std::ostringstream e;
  if (!(fluid_interval > 0.0)) e << "fluid_interval = " << fluid_interval << " (allowed > 0 sqrt(d/g)); ";
  if (!(averaging_time > 0.0)) e << "averaging_time = " << averaging_time << " (allowed > 0 sqrt(d/g)); ";
  if (sample_every < 1) e << "sample_every = " << sample_every << " (allowed >= 1); ";
  if (!(relaxation > 0.0 && relaxation <= 1.0)) e << "relaxation = " << relaxation << " (allowed (0, 1]); ";
  if (initial_iterations < 1) e << "initial_iterations = " << initial_iterations << " (allowed >= 1); ";
  if (!e.str().empty()) throw InputError("coupling schedule: " + e.str());
}

namespace {
// Marks a grain of the still band in the batch (no feedback sample).
constexpr double kNoSample = -1e300;

BinGrid make_grid(const dem::System& sys, const LayerSpec& l, double z_surface, double start_depth) {
  if (!(l.dz > 0.0 && l.dz <= 1.0) || !(l.height > 2.0) || !(l.table_dz > 0.0 && l.table_dz <= l.dz))
    throw InputError("coupling layers: dz in (0, 1] d, height > 2 d and 0 < table_dz <= dz are required");
  BinGrid g;
  g.dz = l.dz;
  g.z0 = std::floor((z_surface - start_depth - 1.0) / l.dz) * l.dz;
  g.n = static_cast<std::size_t>(std::ceil((z_surface + l.height - g.z0) / l.dz));
  g.area = sys.domain().length_x * sys.domain().width_y;  // A = L x 1 d in quasi-2D
  return g;
}
}  // namespace

CoupledSolver::CoupledSolver(dem::System& sys, const FlowParams& flow, const ColumnSpec& column,
                             const LayerSpec& layers, const Schedule& schedule, double z_surface)
    : sys_(sys), flow_(flow), col_spec_(column), sched_(schedule), law_(FluidForceLaw::from(flow)), z_surface_(z_surface),
      fb_(make_grid(sys, layers, z_surface, column.start_depth), flow.force_density_to_column(), flow.u_star()),
      col_(flow, column, z_surface, fb_.grid()) {
  flow_.validate();
  sched_.validate();
  t_dz_ = layers.table_dz;
}

double CoupledSolver::fluid_u(double z) const {
  std::size_t k = 0;
  double w = 0;
  const int where = table_locate(z, k, w);
  if (where < 0) return 0.0;  // below the start: u ~ u_s exp(-|dz|/lambda) ~ 0
  if (where > 0)
    return flow_.u_star() * fluid::interpolate(sol_.z, sol_.u, std::min(z, sol_.z.back()), fluid::Interpolation::log_z);
  return t_u_[k] + w * (t_u_[k + 1] - t_u_[k]);
}

double CoupledSolver::fluid_dtau_col_dz(double z) const {
  std::size_t k = 0;
  double w = 0;
  // above the layers there are no grains to push the fluid
  if (table_locate(z, k, w) != 0) return 0.0;
  return t_g_[k] + w * (t_g_[k + 1] - t_g_[k]);
}

void CoupledSolver::set_still_band(double x0, double width) {
  const double L = sys_.domain().length_x;
  if (!(width >= 0.0 && width < L) || !(x0 >= 0.0 && x0 < L)) {
    std::ostringstream e;
    e << "still-fluid band: x0 = " << x0 << " (allowed [0, L) d), width = " << width << " (allowed [0, L) d), L = " << L;
    throw InputError(e.str());
  }
  band_x0_ = x0;
  band_w_ = width;
}

bool CoupledSolver::in_still_band(double x) const {
  if (!(band_w_ > 0.0)) return false;
  return sys_.domain().offset_x(x, band_x0_) < band_w_;
}

void CoupledSolver::add_fluid_forces(const dem::Particles& p, dem::ForceView v, bool sample) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = p.size();
  const double top = fb_.grid().top();
  // Batches of mobile grains: gather (the fluid tables, scalar), the force
  // law (vectorised, fluid_force_batch), scatter + feedback sample in grain order.
  FluidForceBatch& b = batch_;
  std::uint32_t idx[FluidForceBatch::size];
  double zc[FluidForceBatch::size];
  std::size_t i = 0;
  while (i < n) {
    int m = 0;
    for (; i < n && m < FluidForceBatch::size; ++i) {
      const auto g = dem_access::grain(p, i);
      if (!g.mobile) continue;
      // fluid_u() and fluid_dtau_col_dz() with one table lookup
      double u = 0.0, gr = 0.0;  // below the column start: fluid at rest
      std::size_t k = 0;
      double w = 0;
      const bool still = in_still_band(g.x);
      const int where = still ? -1 : table_locate(g.z, k, w);
      if (where == 0) {
        u = t_u_[k] + w * (t_u_[k + 1] - t_u_[k]);
        gr = t_g_[k] + w * (t_g_[k + 1] - t_g_[k]);
      } else if (where > 0) {
        u = fluid_u(g.z);  // above the table: the log-z interpolation of the solution
      }
      idx[m] = static_cast<std::uint32_t>(i);
      zc[m] = still ? kNoSample : g.z;
      b.d[m] = 2.0 * g.r;
      b.wx[m] = u - g.vx;
      b.wy[m] = -g.vy;
      b.wz[m] = -g.vz;
      b.gr[m] = gr;
      ++m;
    }
    fluid_force_batch(law_, b, m);
    for (int q = 0; q < m; ++q) {
      dem_access::add_force(v, idx[q], b.fx[q], b.fy[q], b.fz[q]);
      if (sample) {
        if (zc[q] == kNoSample) continue;  // in the still band: not part of the feedback
        if (zc[q] > top) { ++stats_.grains_above_layers; continue; }
        const double d = b.d[q];
        fb_.add(zc[q], 0.5 * d, M_PI / 6.0 * d * d * d, b.dx[q], b.dfdu[q]);
      }
    }
  }
  if (sample) fb_.end_sample();
  stats_.force_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void CoupledSolver::tabulate() {
  const auto& g = fb_.grid();
  t_z0_ = sol_.z.front();
  const auto nt = static_cast<std::size_t>(std::ceil((g.top() - t_z0_) / t_dz_)) + 1;
  std::vector<double> u(nt), gr(nt);
  std::size_t j = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double z = t_z0_ + t_dz_ * static_cast<double>(k);
    while (j + 2 < sol_.z.size() && sol_.z[j + 1] < z) ++j;
    const double w = std::clamp((z - sol_.z[j]) / (sol_.z[j + 1] - sol_.z[j]), 0.0, 1.0);
    u[k] = flow_.u_star() * (sol_.u[j] + w * (sol_.u[j + 1] - sol_.u[j]));
    gr[k] = sol_.dtaudz[j] + w * (sol_.dtaudz[j + 1] - sol_.dtaudz[j]);
  }
  const double om = sched_.relaxation;
  if (om < 1.0 && t_u_.size() == nt) {
    for (std::size_t k = 0; k < nt; ++k) {
      u[k] = t_u_[k] + om * (u[k] - t_u_[k]);
      gr[k] = t_g_[k] + om * (gr[k] - t_g_[k]);
    }
  }
  t_u_ = std::move(u);
  t_g_ = std::move(gr);
}

void CoupledSolver::update_fluid() {
  const auto t0 = std::chrono::steady_clock::now();
  const double a = std::min(1.0, sched_.fluid_interval / sched_.averaging_time);
  if (fb_.close_block()) col_.fold(fb_, sol_, a, cf_);
  sol_ = col_.solve(cf_, sched_.mode, sol_);
  tabulate();
  ++stats_.fluid_solves;
  stats_.shoot_solves += sol_.shoot_solves;
  stats_.fluid_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double CoupledSolver::static_pass(FeedbackMode mode) {
  sys_.prepare();
  const auto& p = sys_.particles();
  std::vector<dem::Load> scratch(p.size());
  add_fluid_forces(p, dem_access::make_view(scratch), true);
  fb_.close_block();
  col_.fold(fb_, sol_, 1.0, cf_);
  sol_ = col_.solve(cf_, sol_.ok ? mode : FeedbackMode::implicit_drag, sol_);
  tabulate();
  return sol_.u_s;
}

void CoupledSolver::initialise() {
  // Grains at rest: the feedback is the drag of a static bed, a function of
  // u alone, so a few fixed-point passes (each a full implicit solve) converge.
  const double keep = sched_.relaxation;
  sched_.relaxation = 1.0;
  double us_old = 0.0;
  for (int it = 0; it < sched_.initial_iterations; ++it) {
    const double us = static_pass(FeedbackMode::implicit_drag);
    if (us_old > 0.0 && std::fabs(us / us_old - 1.0) < 1e-10) break;
    us_old = us;
  }
  sched_.relaxation = keep;
}

void CoupledSolver::set_theta(double theta) {
  FlowParams f = flow_;
  f.theta = theta;
  f.validate();
  flow_ = f;
  law_ = FluidForceLaw::from(flow_);
  const BinGrid g = fb_.grid();
  fb_ = FeedbackBins(g, flow_.force_density_to_column(), flow_.u_star());
  col_ = CoupledColumn(flow_, col_spec_, z_surface_, g);
  cf_ = ColumnFeedback{};
  sol_ = ColumnSolution{};
  t_u_.clear();
  t_g_.clear();
  initialise();
}

std::size_t CoupledSolver::kick_surface(double speed) {
  auto& p = sys_.mutable_particles();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = dem_access::grain(p, i);
    if (g.mobile && g.z > z_surface_ - 0.5) { dem_access::set_velocity(p, i, speed, 0.5 * speed); ++n; }
  }
  return n;
}

void CoupledSolver::run(double duration, long observe_every,
                        const std::function<void(const CoupledSolver&)>& observe) {
  run_steps(0, std::lround(duration / sys_.dt()), observe_every, observe, {});
}

long CoupledSolver::run_steps(long done, long total, long observe_every,
                              const std::function<void(const CoupledSolver&)>& observe,
                              const std::function<bool(long)>& after) {
  if (!sol_.ok) initialise();
  const double dt = sys_.dt();
  const long per_update = std::max(1L, std::lround(sched_.fluid_interval / dt));
  auto ext = [this](const dem::Particles& p, double, dem::ForceView v) {
    add_fluid_forces(p, v, sample_);
    sample_ = false;
  };
  for (long s = done + 1; s <= total; ++s) {
    const auto t0 = std::chrono::steady_clock::now();
    sample_ = (sys_.step_count() + 1) % sched_.sample_every == 0;
    sys_.step(ext);
    stats_.dem_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (observe && observe_every > 0 && s % observe_every == 0) observe(*this);
    if (s % per_update == 0) update_fluid();
    if (after && !after(s)) return s;
  }
  return total;
}

}  // namespace sedrans::coupling
