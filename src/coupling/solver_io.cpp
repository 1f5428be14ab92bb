// Checkpoint of the coupled solver and its feedback bins (declared in
// solver.hpp / feedback.hpp; format: core/checkpoint.hpp). Saved: all state
// that changes during a run. Not saved: what the scene rebuilds identically
// (flow parameters, column mesh, schedule, bin grid), which load() compares
// with the checkpoint's copy instead, so a checkpoint of a different set-up
// is refused even when the scene hash is not checked.
#include <cmath>
#include <string>

#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "coupling/solver.hpp"

namespace sedrans::coupling {

namespace {
void require(core::CheckpointReader& r, bool ok, const std::string& what) {
  if (!ok) r.fail(what);
}
bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

void FeedbackBins::save(core::CheckpointWriter& w) const {
  w.begin_section("feedback_bins");
  w.put("z0", g_.z0);
  w.put("dz", g_.dz);
  w.put("n", static_cast<std::uint64_t>(g_.n));
  w.put("area", g_.area);
  w.put("vol", vol_);
  w.put("fx", fx_);
  w.put("gx", gx_);
  w.put("block_drag", bd_);
  w.put("block_sens", bg_);
  w.put("block_phi", bphi_);
  w.put("samples", static_cast<std::int64_t>(samples_));
  w.end_section();
}

void FeedbackBins::load(core::CheckpointReader& r) {
  r.begin_section("feedback_bins");
  const double z0 = r.get<double>("z0"), dz = r.get<double>("dz");
  const auto n = r.get<std::uint64_t>("n");
  const double area = r.get<double>("area");
  require(r, z0 == g_.z0 && dz == g_.dz && n == g_.n && area == g_.area,
          "scene mismatch: feedback layers (z0 " + std::to_string(z0) + ", dz " + std::to_string(dz) + ", " +
              std::to_string(n) + " layers) differ from the scene's (" + std::to_string(g_.z0) + ", " +
              std::to_string(g_.dz) + ", " + std::to_string(g_.n) + ")");
  auto vol = r.get_vector<double>("vol", g_.n), fx = r.get_vector<double>("fx", g_.n),
       gx = r.get_vector<double>("gx", g_.n), bd = r.get_vector<double>("block_drag", g_.n),
       bg = r.get_vector<double>("block_sens", g_.n), bphi = r.get_vector<double>("block_phi", g_.n);
  const auto samples = r.get<std::int64_t>("samples");
  require(r, samples >= 0, "negative feedback sample count");
  require(r, finite(vol) && finite(fx) && finite(gx) && finite(bd) && finite(bg) && finite(bphi),
          "non-finite feedback sums");
  r.end_section();
  vol_ = std::move(vol); fx_ = std::move(fx); gx_ = std::move(gx);
  bd_ = std::move(bd); bg_ = std::move(bg); bphi_ = std::move(bphi);
  samples_ = static_cast<long>(samples);
}

namespace {
void refuse_segmented(std::size_t segments) {
  if (segments > 1)
    throw InputError("coupled solver checkpoint: a fluid of " + std::to_string(segments) +
                     " segments (LayerSpec::segments) has no checkpoint format; only the horizontally averaged "
                     "column (1 segment) is saved and restored");
}
}  // namespace

void CoupledSolver::save(core::CheckpointWriter& w) const {
  refuse_segmented(seg_.size());
  const Segment& sg = seg_.front();
  const auto& cf_ = sg.cf;
  const auto& sol_ = sg.sol;
  w.begin_section("coupled_solver");
  w.put("theta", flow_.theta);
  w.put("z_surface", z_surface_);
  w.put("mesh_size", static_cast<std::uint64_t>(col_.mesh().size()));
  w.put("cf_a0", cf_.a0);
  w.put("cf_a1", cf_.a1);
  w.put("cf_phi", cf_.phi);
  w.put("cf_drag", cf_.drag);
  w.put("cf_top_node", static_cast<std::uint64_t>(cf_.top_node));
  w.put("cf_ready", cf_.ready);
  for (const auto& [name, v] : {std::pair{"sol_z", &sol_.z}, {"sol_u", &sol_.u}, {"sol_l", &sol_.l},
                                {"sol_tau", &sol_.tau}, {"sol_dudz", &sol_.dudz}, {"sol_dtaudz", &sol_.dtaudz}})
    w.put(name, *v);
  w.put("sol_u_s", sol_.u_s);
  w.put("sol_lambda_s", sol_.lambda_s);
  w.put("sol_shoot_solves", static_cast<std::int64_t>(sol_.shoot_solves));
  w.put("sol_tau_top", sol_.tau_top);
  w.put("sol_shoot_slope", sol_.shoot_slope);
  w.put("sol_ok", sol_.ok);
  w.put("table_z0", t_z0_);
  w.put("table_dz", t_dz_);
  w.put("table_u", sg.t_u);
  w.put("table_g", sg.t_g);
  w.put("fluid_solves", static_cast<std::int64_t>(stats_.fluid_solves));
  w.put("shoot_solves", static_cast<std::int64_t>(stats_.shoot_solves));
  w.put("fluid_wall_s", stats_.fluid_wall_s);
  w.put("dem_wall_s", stats_.dem_wall_s);
  w.put("grains_above_layers", static_cast<std::int64_t>(stats_.grains_above_layers));
  w.end_section();
  sg.fb.save(w);
  // only with fluctuations (their scene section changes the scene hash, so a
  // checkpoint of a run without them is never read by a run with them)
  if (fl_.enabled) fl_.state.save(w);
}

void CoupledSolver::load(core::CheckpointReader& r) {
  refuse_segmented(seg_.size());
  Segment& sg = seg_.front();
  r.begin_section("coupled_solver");
  const double theta = r.get<double>("theta"), zs = r.get<double>("z_surface");
  require(r, theta == flow_.theta, "scene mismatch: Shields number " + std::to_string(theta) + " in the checkpoint, " +
                                       std::to_string(flow_.theta) + " in the scene");
  require(r, zs == z_surface_, "scene mismatch: bed surface " + std::to_string(zs) + " d, solver built at " +
                                   std::to_string(z_surface_) + " d");
  const std::size_t nm = col_.mesh().size();
  const auto mesh = r.get<std::uint64_t>("mesh_size");
  require(r, mesh == nm, "scene mismatch: fluid column of " + std::to_string(mesh) + " nodes, the scene's has " +
                             std::to_string(nm));
  ColumnFeedback cf;
  cf.a0 = r.get_vector<double>("cf_a0");
  const std::size_t ne = cf.a0.size();
  require(r, ne == 0 || ne == 2 * nm - 1, "averaged feedback has " + std::to_string(ne) + " points, expected 0 or " +
                                              std::to_string(2 * nm - 1));
  cf.a1 = r.get_vector<double>("cf_a1", ne);
  cf.phi = r.get_vector<double>("cf_phi", ne);
  cf.drag = r.get_vector<double>("cf_drag", ne);
  const auto top = r.get<std::uint64_t>("cf_top_node");
  require(r, top < nm, "averaged feedback top node " + std::to_string(top) + " beyond the column");
  cf.top_node = static_cast<std::size_t>(top);
  cf.ready = r.get_flag("cf_ready");
  require(r, !cf.ready || ne > 0, "averaged feedback marked ready but empty");
  ColumnSolution sol;
  sol.z = r.get_vector<double>("sol_z");
  const std::size_t ns = sol.z.size();
  require(r, ns == 0 || ns >= 2, "column solution of a single node");
  sol.u = r.get_vector<double>("sol_u", ns);
  sol.l = r.get_vector<double>("sol_l", ns);
  sol.tau = r.get_vector<double>("sol_tau", ns);
  sol.dudz = r.get_vector<double>("sol_dudz", ns);
  sol.dtaudz = r.get_vector<double>("sol_dtaudz", ns);
  sol.u_s = r.get<double>("sol_u_s");
  sol.lambda_s = r.get<double>("sol_lambda_s");
  sol.shoot_solves = static_cast<int>(r.get<std::int64_t>("sol_shoot_solves"));
  sol.tau_top = r.get<double>("sol_tau_top");
  sol.shoot_slope = r.get<double>("sol_shoot_slope");
  sol.ok = r.get_flag("sol_ok");
  require(r, !sol.ok || ns == nm, "column solution marked ok with " + std::to_string(ns) + " nodes, the column has " +
                                      std::to_string(nm));
  const double tz0 = r.get<double>("table_z0"), tdz = r.get<double>("table_dz");
  require(r, tdz == t_dz_, "scene mismatch: u(z) table step " + std::to_string(tdz));
  auto tu = r.get_vector<double>("table_u");
  auto tg = r.get_vector<double>("table_g", tu.size());
  require(r, std::isfinite(tz0) && finite(tu) && finite(tg) && finite(cf.a0) && finite(cf.a1) && finite(cf.phi) &&
                 finite(cf.drag) && finite(sol.z) && finite(sol.u) && finite(sol.l) && finite(sol.tau) &&
                 finite(sol.dudz) && finite(sol.dtaudz),
          "non-finite fluid state");
  require(r, tu.empty() || (sol.ok && tu.size() >= 2), "u(z) table without a column solution");
  SolverStats st;
  st.fluid_solves = static_cast<long>(r.get<std::int64_t>("fluid_solves"));
  st.shoot_solves = static_cast<long>(r.get<std::int64_t>("shoot_solves"));
  st.fluid_wall_s = r.get<double>("fluid_wall_s");
  st.dem_wall_s = r.get<double>("dem_wall_s");
  st.grains_above_layers = static_cast<long>(r.get<std::int64_t>("grains_above_layers"));
  r.end_section();
  sg.fb.load(r);
  sg.cf = std::move(cf);
  sg.sol = std::move(sol);
  t_z0_ = tz0;
  sg.t_u = std::move(tu);
  sg.t_g = std::move(tg);
  stats_ = st;
  if (fl_.enabled) {
    fl_.state.load(r);
    if (sg.sol.ok && !sg.t_u.empty()) tabulate_fluctuation_scales(sg);
  }
  if (sg.sol.ok && !sg.t_u.empty()) tabulate_hindrance_and_wall_load(sg);
}

}  // namespace sedrans::coupling
