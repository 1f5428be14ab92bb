#include "coupling/solver.hpp"

#include <omp.h>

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
  const double L = sys.domain().length_x;
  if (l.segments < 1 || !(L / l.segments >= 2.0)) {
    std::ostringstream e;
    e << "coupling layers: segments = " << l.segments << " (allowed 1 to L/2 = " << std::floor(L / 2.0)
      << ": a segment must be at least 2 d long)";
    throw InputError(e.str());
  }
  BinGrid g;
  g.dz = l.dz;
  g.z0 = std::floor((z_surface - start_depth - 1.0) / l.dz) * l.dz;
  g.n = static_cast<std::size_t>(std::ceil((z_surface + l.height - g.z0) / l.dz));
  // A = L x 1 d in quasi-2D; a segment's bins hold its share of the box
  g.area = L / l.segments * sys.domain().width_y;
  return g;
}
}  // namespace

CoupledSolver::CoupledSolver(dem::System& sys, const FlowParams& flow, const ColumnSpec& column,
                             const LayerSpec& layers, const Schedule& schedule, double z_surface)
    : sys_(sys), flow_(flow), col_spec_(column), sched_(schedule), law_(FluidForceLaw::from(flow)), z_surface_(z_surface) {
  const BinGrid g = make_grid(sys, layers, z_surface, column.start_depth);
  col_ = CoupledColumn(flow, column, z_surface, g);
  seg_.resize(static_cast<std::size_t>(layers.segments));
  seg_len_ = sys.domain().length_x / static_cast<double>(layers.segments);
  fixed_in_feedback_ = layers.fixed_in_feedback;
  reset_segments(g);
  flow_.validate();
  sched_.validate();
  t_dz_ = layers.table_dz;
}

void CoupledSolver::reset_segments(const BinGrid& g) {
  for (auto& sg : seg_) sg = Segment{FeedbackBins(g, flow_.force_density_to_column(), flow_.u_star()), {}, {}, {}, {}, {}, {}, {}, {}};
}

std::size_t CoupledSolver::segment_of(double x) const {
  const auto k = static_cast<std::size_t>(sys_.domain().offset_x(x, 0.0) / seg_len_);
  return std::min(k, seg_.size() - 1);  // offset a rounding hair below L
}

double CoupledSolver::segment_u(const Segment& sg, double z) const {
  std::size_t k = 0;
  double w = 0;
  const int where = table_locate(z, k, w);
  if (where < 0) return 0.0;  // below the start: u ~ u_s exp(-|dz|/lambda) ~ 0
  if (where > 0)
    return flow_.u_star() * fluid::interpolate(sg.sol.z, sg.sol.u, std::min(z, sg.sol.z.back()), fluid::Interpolation::log_z);
  return sg.t_u[k] + w * (sg.t_u[k + 1] - sg.t_u[k]);
}

double CoupledSolver::segment_dtau(const Segment& sg, double z) const {
  std::size_t k = 0;
  double w = 0;
  // above the layers there are no grains to push the fluid
  if (table_locate(z, k, w) != 0) return 0.0;
  return sg.t_g[k] + w * (sg.t_g[k + 1] - sg.t_g[k]);
}

void CoupledSolver::tabulate_hindrance_and_wall_load(Segment& sg) const {
  sg.t_h.clear();
  sg.t_n.clear();
  const bool hind = flow_.hindered(), walls = gwall_.enabled();
  if ((!hind && !walls) || !sg.cf.ready) return;
  const auto& mesh = col_.mesh();
  const auto& phi = sg.cf.phi;  // at the evaluation points: 2i node i, 2i+1 the midpoint of [z_i, z_i+1]
  auto z_e = [&](std::size_t e) { return e % 2 == 0 ? mesh[e / 2] : 0.5 * (mesh[e / 2] + mesh[e / 2 + 1]); };
  const std::size_t nt = sg.t_u.size(), ne = phi.size();
  // walls: the granular pressure P = cos(alpha) int_z^top phi dz' at the
  // evaluation points (models::grain_pressure)
  std::vector<double> pres;
  if (walls) {
    pres = models::grain_pressure(mesh, phi, std::cos(flow_.slope));
    sg.t_n.assign(nt, 0.0);
  }
  if (hind) sg.t_h.assign(nt, 1.0);
  std::size_t e = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double z = t_z0_ + t_dz_ * static_cast<double>(k);
    while (e + 2 < ne && z_e(e + 1) < z) ++e;
    const double w = std::clamp((z - z_e(e)) / (z_e(e + 1) - z_e(e)), 0.0, 1.0);
    const double ph = phi[e] + w * (phi[e + 1] - phi[e]);
    // (phi < 0.95: a grain overlapping a packed layer cannot make the factor infinite)
    if (hind) sg.t_h[k] = models::richardson_zaki_hindrance(std::clamp(ph, 0.0, 0.95), flow_.hindrance_exponent);
    if (walls) sg.t_n[k] = models::grain_wall_load(gwall_, pres[e] + w * (pres[e + 1] - pres[e]), ph, flow_.s);
  }
}

double CoupledSolver::segment_table(const std::vector<double>& t, double z, double above) const {
  if (t.empty()) return above;
  std::size_t k = 0;
  double w = 0;
  const int where = table_locate(z, k, w);
  if (where < 0) return t.front();
  if (where > 0) return above;
  return t[k] + w * (t[k + 1] - t[k]);
}

void CoupledSolver::set_grain_wall_friction(const models::GrainWallFriction& w) {
  if (w.enabled()) {
    if (sys_.domain().is_3d())
      throw InputError("grain-wall friction: the lateral walls of a quasi-2D box; this box is 3D (periodic in y)");
    if (!(w.k_janssen > 0.0) || !(w.v_reg > 0.0) || !(w.width > 0.0) || !(w.mu <= 10.0))
      throw InputError("grain-wall friction: mu <= 10, k_janssen > 0, v_reg > 0 and width > 0 are required");
  }
  gwall_ = w;
  for (auto& sg : seg_)
    if (sg.sol.ok) tabulate_hindrance_and_wall_load(sg);
}

void CoupledSolver::segment_at(const Segment& sg, double z, double& u, double& gr) const {
  std::size_t k = 0;
  double w = 0;
  const int where = table_locate(z, k, w);
  if (where == 0) {
    u = sg.t_u[k] + w * (sg.t_u[k + 1] - sg.t_u[k]);
    gr = sg.t_g[k] + w * (sg.t_g[k + 1] - sg.t_g[k]);
  } else if (where > 0) {
    u = segment_u(sg, z);  // above the table: the log-z interpolation of the solution
  }
}

template <class F>
double CoupledSolver::mean_over_segments(F&& f) const {
  if (seg_.size() == 1) return f(seg_.front());
  double s = 0;
  for (const auto& sg : seg_) s += f(sg);
  return s / static_cast<double>(seg_.size());
}

double CoupledSolver::fluid_u(double z) const {
  return mean_over_segments([&](const Segment& sg) { return segment_u(sg, z); });
}

double CoupledSolver::fluid_dtau_col_dz(double z) const {
  return mean_over_segments([&](const Segment& sg) { return segment_dtau(sg, z); });
}

double CoupledSolver::fluid_u_at(double x, double z) const {
  return segment_u(seg_.size() == 1 ? seg_.front() : seg_[segment_of(x)], z);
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

void CoupledSolver::set_fluctuations(const FluctuationSpec& spec) {
  fl_ = Fluct{};
  if (!spec.enabled) return;
  spec.validate();
  const auto& p = sys_.particles();
  std::size_t tags = 0;
  for (std::size_t i = 0; i < p.size(); ++i) tags = std::max<std::size_t>(tags, dem_access::tag(p, i) + 1u);
  fl_.enabled = true;
  fl_.state = GrainFluctuations(spec, tags);
  for (auto& sg : seg_)
    if (sg.sol.ok) tabulate_fluctuation_scales(sg);
}

namespace {

// The fluctuations' scales at height z between the column solution's nodes j
// and j + 1 (clamped to them), linear in z: u_tau = l |du/dz| (eq:l's mixing
// length, models::local_friction_velocity) and the shear rate, both in the
// units of u_star. The one interpolation of the table and of the heights above it.
void scales_between_nodes(const ColumnSolution& sol, std::size_t j, double z, double u_star, double& u_tau, double& dudz) {
  const double w = std::clamp((z - sol.z[j]) / (sol.z[j + 1] - sol.z[j]), 0.0, 1.0);
  const double l = sol.l[j] + w * (sol.l[j + 1] - sol.l[j]);
  const double g = sol.dudz[j] + w * (sol.dudz[j + 1] - sol.dudz[j]);  // [u_*/d]
  u_tau = u_star * models::local_friction_velocity(l, g);
  dudz = u_star * g;
}

}  // namespace

void CoupledSolver::tabulate_fluctuation_scales(Segment& sg) const {
  const auto& sol = sg.sol;
  const std::size_t nt = sg.t_u.size();
  sg.t_ut.assign(nt, 0.0);
  sg.t_s.assign(nt, 0.0);
  const double us = flow_.u_star();
  std::size_t j = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double z = t_z0_ + t_dz_ * static_cast<double>(k);
    while (j + 2 < sol.z.size() && sol.z[j + 1] < z) ++j;
    scales_between_nodes(sol, j, z, us, sg.t_ut[k], sg.t_s[k]);
  }
}

void CoupledSolver::segment_scales(const Segment& sg, double z, double& u_tau, double& dudz) const {
  std::size_t k = 0;
  double w = 0;
  u_tau = dudz = 0.0;
  const int where = table_locate(z, k, w);
  if (where < 0 || sg.t_ut.empty()) return;
  if (where == 0) {
    u_tau = sg.t_ut[k] + w * (sg.t_ut[k + 1] - sg.t_ut[k]);
    dudz = sg.t_s[k] + w * (sg.t_s[k + 1] - sg.t_s[k]);
    return;
  }
  // above the table: linear in z between the solution's nodes (top: its last node)
  const auto& sol = sg.sol;
  const double zc = std::min(z, sol.z.back());
  const auto it = std::upper_bound(sol.z.begin(), sol.z.end(), zc);
  const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - sol.z.begin(), 1)) - 1,
                                              sol.z.size() - 2);
  scales_between_nodes(sol, j, zc, flow_.u_star(), u_tau, dudz);
}

void CoupledSolver::fluctuation_scales(double z, double& u_tau, double& dudz) const {
  segment_scales(seg_.front(), z, u_tau, dudz);
}

struct CoupledSolver::ForcePass {
  bool sample = false;
  // Fluctuations (set_fluctuations): advanced once per DEM step, to the step
  // the system is at (a second pass at the same step reuses the states).
  bool fluct = false, fl_advance = false;
  long fl_step = 0;
  double fl_dt = 0;
  const models::FluctuationConstants* fl_c = nullptr;
  double top = 0, bottom = 0;  // of the feedback layers
  bool single = true;          // one column
};

namespace {
// Grains per range of a threaded force pass: one batch, so that a thread
// the host slows down leaves its last ranges to the others (the values do
// not depend on the cut).
constexpr std::size_t kForceRange = FluidForceBatch::size;
}  // namespace

void CoupledSolver::add_fluid_forces(const dem::Particles& p, dem::ForceView v, bool sample) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = p.size();
  ForcePass c;
  c.sample = sample;
  c.fluct = fl_.enabled && fl_.active;
  c.fl_step = sys_.step_count();
  c.fl_advance = c.fluct && c.fl_step != fl_.state.step();
  c.fl_dt = fl_.state.step() < 0 ? 0.0 : static_cast<double>(c.fl_step - fl_.state.step()) * sys_.dt();
  c.fl_c = c.fluct ? &fl_.state.spec().constants : nullptr;
  c.top = seg_.front().fb.grid().top();
  c.bottom = seg_.front().fb.grid().z0;
  c.single = seg_.size() == 1;
  const std::size_t ranges = (n + kForceRange - 1) / kForceRange;
  const auto threads = ranges > 1 ? std::min<std::size_t>(static_cast<std::size_t>(std::max(1, sys_.threads())), ranges) : 1;
  if (scratch_.size() < threads) scratch_.resize(threads);
  if (threads <= 1) {
    force_range(p, v, 0, n, c, scratch_.front(), nullptr);
  } else {
    if (c.fluct) {
      // room for every state the ranges advance or read (a grain added
      // after set-up), as the one-thread pass makes it grain by grain
      std::uint32_t top_tag = 0;
      for (std::size_t i = 0; i < n; ++i) top_tag = std::max(top_tag, dem_access::tag(p, i));
      if (static_cast<std::size_t>(top_tag) >= fl_.state.grains()) {
        std::uint32_t need = 0;
        bool any = false;
        for (std::size_t i = 0; i < n; ++i) {
          const std::uint32_t tag = dem_access::tag(p, i);
          if (static_cast<std::size_t>(tag) < fl_.state.grains()) continue;
          const auto g = dem_access::grain(p, i);
          if (!g.mobile || in_still_band(g.x)) continue;
          need = std::max(need, tag);
          any = true;
        }
        if (any) fl_.state.ensure(need);
      }
    }
    if (sample && range_samples_.size() < ranges) range_samples_.resize(ranges);
#pragma omp parallel for num_threads(static_cast<int>(threads)) schedule(dynamic, 1)
    for (std::size_t k = 0; k < ranges; ++k) {
      auto* rec = sample ? &range_samples_[k] : nullptr;
      if (rec) rec->clear();
      force_range(p, v, k * kForceRange, std::min(n, (k + 1) * kForceRange), c,
                  scratch_[static_cast<std::size_t>(omp_get_thread_num())], rec);
    }
    if (sample) {
      const auto tb = std::chrono::steady_clock::now();
      bin_samples(ranges, c.top);
      stats_.binning_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
    }
  }
  if (c.fl_advance) fl_.state.finish_step(c.fl_step);
  if (sample)
    for (auto& sg : seg_) sg.fb.end_sample();
  stats_.force_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void CoupledSolver::bin_samples(std::size_t ranges, double top) {
  for (std::size_t k = 0; k < ranges; ++k)
    for (const auto& r : range_samples_[k]) {
      if (r.z > top) { ++stats_.grains_above_layers; continue; }
      seg_[r.seg].fb.add(r.z, 0.5 * r.d, M_PI / 6.0 * r.d * r.d * r.d, r.dx, r.dfdu);
    }
}

void CoupledSolver::force_range(const dem::Particles& p, dem::ForceView v, std::size_t i0, std::size_t i1,
                                const ForcePass& c, ForceScratch& s, std::vector<GrainSample>* rec) {
  const bool sample = c.sample, fluct = c.fluct, single = c.single;
  const double top = c.top, bottom = c.bottom;
  // Batches of mobile grains: gather (the fluid tables, scalar), the force
  // law (vectorised, fluid_force_batch), scatter + feedback sample in grain order.
  FluidForceBatch& b = s.b;
  std::uint32_t idx[FluidForceBatch::size];
  double zc[FluidForceBatch::size];
  bool moves[FluidForceBatch::size];  // mobile: gets the force (segmented samples fixed grains too)
  std::uint32_t sa[FluidForceBatch::size];  // segmented: each grain's segment
  FluidForceBatch& bs = s.bs;  // the band grains of a sample at their segments' fluid
  std::size_t i = i0;
  while (i < i1) {
    int m = 0, ns = 0;
    for (; i < i1 && m < FluidForceBatch::size; ++i) {
      const auto g = dem_access::grain(p, i);
      // Segmented, a fixed grain under the top of the layers (the base the
      // bed feeder raises, the fixed bed of the inflow strip; not the parked
      // grains above the flow) is part of its segments' bed: sampled at rest,
      // no force. With one column the fixed grains are left out, as they
      // always were (there they lie below the column start, but for the
      // inflow's strip and the fed base, whose share of the box's column is small),
      // unless the fixed grains are the bed itself (LayerSpec::fixed_in_feedback).
      if (!g.mobile && ((single && !fixed_in_feedback_) || !sample || !(g.z < top && g.z + g.r > bottom))) continue;
      // fluid_u() and fluid_dtau_col_dz() with one table lookup
      double u = 0.0, gr = 0.0;  // below the column start: fluid at rest
      const bool still = in_still_band(g.x);
      if (single) {
        if (!still) segment_at(seg_.front(), g.z, u, gr);
      } else {
        const std::size_t a = segment_of(g.x);
        sa[m] = static_cast<std::uint32_t>(a);
        segment_at(seg_[a], g.z, u, gr);
        // A grain of the still band feels the fluid at rest (as with one
        // column), but its drag at the fluid of its segment enters the
        // segment's feedback (second batch below): the column above the strip
        // is then that of a bed at rest (the inflow), not of clear fluid.
        if (still) {
          if (sample) {
            const int j = ns++;
            s.band[j] = m;
            bs.d[j] = 2.0 * g.r;
            bs.wx[j] = u - g.vx;
            bs.wy[j] = -g.vy;
            bs.wz[j] = -g.vz;
            bs.gr[j] = gr;
            if (law_.hindered) bs.h[j] = segment_table(seg_[a].t_h, g.z, 1.0);
          }
          u = 0.0;
          gr = 0.0;
        }
      }
      double ufx = 0.0, ufy = 0.0, ufz = 0.0;  // fluctuation u'
      if (fluct && g.mobile && !still) {
        const std::uint32_t tag = dem_access::tag(p, i);
        fl_.state.ensure(tag);
        double ut = 0.0, dudz = 0.0;
        segment_scales(single ? seg_.front() : seg_[sa[m]], g.z, ut, dudz);
        if (c.fl_advance) fl_.state.advance(tag, c.fl_step, c.fl_dt, models::inverse_lagrangian_time(*c.fl_c, dudz));
        const auto uf = fl_.state.velocity(tag, ut, dudz);
        ufx = uf.x;
        ufy = uf.y;
        ufz = uf.z;
      }
      idx[m] = static_cast<std::uint32_t>(i);
      moves[m] = g.mobile;
      zc[m] = still && single ? kNoSample : g.z;
      b.d[m] = 2.0 * g.r;
      if (fluct) {
        b.wx[m] = (u + ufx) - g.vx;
        b.wy[m] = ufy - g.vy;
        b.wz[m] = ufz - g.vz;
      } else {
        b.wx[m] = u - g.vx;
        b.wy[m] = -g.vy;
        b.wz[m] = -g.vz;
      }
      b.gr[m] = gr;
      if (law_.hindered) b.h[m] = segment_table((single ? seg_.front() : seg_[sa[m]]).t_h, g.z, 1.0);
      ++m;
    }
    fluid_force_batch(law_, b, m);
    if (ns > 0) {
      // the band grains' drag at their segments' fluid replaces the at-rest one in the sample
      fluid_force_batch(law_, bs, ns);
      for (int j = 0; j < ns; ++j) {
        b.dx[s.band[j]] = bs.dx[j];
        b.dfdu[s.band[j]] = bs.dfdu[j];
      }
    }
    if (gwall_.enabled()) {
      // the walls' friction on the moving grains (not part of the feedback: b.dx stays the drag)
      for (int q = 0; q < m; ++q) {
        if (!moves[q] || zc[q] == kNoSample) continue;
        const auto g = dem_access::grain(p, idx[q]);
        const double nw = segment_table((single ? seg_.front() : seg_[sa[q]]).t_n, g.z, 0.0);
        double wx = 0, wz = 0;
        models::grain_wall_friction(gwall_, nw, g.vx, g.vz, wx, wz);
        b.fx[q] += wx;
        b.fz[q] += wz;
      }
    }
    for (int q = 0; q < m; ++q)
      if (moves[q]) dem_access::add_force(v, idx[q], b.fx[q], b.fy[q], b.fz[q]);
    if (!sample) continue;
    if (rec) {
      for (int q = 0; q < m; ++q)
        if (zc[q] != kNoSample) rec->push_back({zc[q], b.d[q], b.dx[q], b.dfdu[q], single ? 0u : sa[q]});
      continue;
    }
    const auto tb = std::chrono::steady_clock::now();
    for (int q = 0; q < m; ++q) {
      if (zc[q] == kNoSample) continue;  // in the still band: not part of the feedback
      if (zc[q] > top) { ++stats_.grains_above_layers; continue; }
      const double d = b.d[q];
      seg_[single ? 0 : sa[q]].fb.add(zc[q], 0.5 * d, M_PI / 6.0 * d * d * d, b.dx[q], b.dfdu[q]);
    }
    stats_.binning_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
  }
}

void CoupledSolver::tabulate(Segment& sg) {
  const auto& g = sg.fb.grid();
  const auto& sol = sg.sol;
  t_z0_ = sol.z.front();  // the same for every segment (shared mesh)
  const auto nt = static_cast<std::size_t>(std::ceil((g.top() - t_z0_) / t_dz_)) + 1;
  std::vector<double> u(nt), gr(nt);
  std::size_t j = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double z = t_z0_ + t_dz_ * static_cast<double>(k);
    while (j + 2 < sol.z.size() && sol.z[j + 1] < z) ++j;
    const double w = std::clamp((z - sol.z[j]) / (sol.z[j + 1] - sol.z[j]), 0.0, 1.0);
    u[k] = flow_.u_star() * (sol.u[j] + w * (sol.u[j + 1] - sol.u[j]));
    gr[k] = sol.dtaudz[j] + w * (sol.dtaudz[j + 1] - sol.dtaudz[j]);
  }
  const double om = sched_.relaxation;
  if (om < 1.0 && sg.t_u.size() == nt) {
    for (std::size_t k = 0; k < nt; ++k) {
      u[k] = sg.t_u[k] + om * (u[k] - sg.t_u[k]);
      gr[k] = sg.t_g[k] + om * (gr[k] - sg.t_g[k]);
    }
  }
  sg.t_u = std::move(u);
  sg.t_g = std::move(gr);
  if (fl_.enabled) tabulate_fluctuation_scales(sg);
  tabulate_hindrance_and_wall_load(sg);
}

void CoupledSolver::update_fluid() {
  const auto t0 = std::chrono::steady_clock::now();
  const double a = std::min(1.0, sched_.fluid_interval / sched_.averaging_time);
  for (auto& sg : seg_) {
    if (sg.fb.close_block()) col_.fold(sg.fb, sg.sol, a, sg.cf);
    sg.sol = col_.solve(sg.cf, sched_.mode, sg.sol);
    tabulate(sg);
    stats_.shoot_solves += sg.sol.shoot_solves;
  }
  ++stats_.fluid_solves;
  stats_.fluid_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<double> CoupledSolver::static_pass(FeedbackMode mode) {
  sys_.prepare();
  const auto& p = sys_.particles();
  std::vector<dem::Load> scratch(p.size());
  add_fluid_forces(p, dem_access::make_view(scratch), true);
  std::vector<double> us;
  for (auto& sg : seg_) {
    sg.fb.close_block();
    col_.fold(sg.fb, sg.sol, 1.0, sg.cf);
    sg.sol = col_.solve(sg.cf, sg.sol.ok ? mode : FeedbackMode::implicit_drag, sg.sol);
    tabulate(sg);
    us.push_back(sg.sol.u_s);
  }
  return us;
}

void CoupledSolver::initialise() {
  // Grains at rest: the feedback is the drag of a static bed, a function of
  // u alone, so a few fixed-point passes (each a full implicit solve) converge.
  const double keep = sched_.relaxation;
  sched_.relaxation = 1.0;
  std::vector<double> us_old;
  for (int it = 0; it < sched_.initial_iterations; ++it) {
    const auto us = static_pass(FeedbackMode::implicit_drag);
    bool done = us_old.size() == us.size();
    for (std::size_t k = 0; done && k < us.size(); ++k)
      done = us_old[k] > 0.0 && std::fabs(us[k] / us_old[k] - 1.0) < 1e-10;
    if (done) break;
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
  const BinGrid g = seg_.front().fb.grid();
  col_ = CoupledColumn(flow_, col_spec_, z_surface_, g);
  reset_segments(g);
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
  if (!seg_.front().sol.ok) initialise();
  // the fluctuations act during the run's steps only (set_fluctuations)
  struct Active {
    bool& on;
    explicit Active(bool& b) : on(b) { on = true; }
    ~Active() { on = false; }
  } active(fl_.active);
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
