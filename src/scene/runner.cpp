#include "scene/runner.hpp"

#include <chrono>
#include <cmath>
#include <functional>

#include "core/errors.hpp"
#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"

namespace sedrans::scene {

namespace fs = std::filesystem;

namespace {

fluid::SolverOptions solver_options(const Scene& s) {
  fluid::SolverOptions o;
  o.stepper = fluid::stepper_from_name(s.str("solver", "stepper"));
  o.rel_tol = s.real("solver", "rel_tol");
  o.abs_tol = s.real("solver", "abs_tol");
  return o;
}

// Down-sample a profile to about n rows (log-spaced where z > 0) for the table.
std::vector<std::size_t> pick_rows(const fluid::ColumnProfile& p, std::size_t n) {
  std::vector<std::size_t> idx;
  if (p.size() <= n) {
    for (std::size_t i = 0; i < p.size(); ++i) idx.push_back(i);
    return idx;
  }
  const double stride = static_cast<double>(p.size() - 1) / static_cast<double>(n - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>(std::llround(k * stride));
    if (idx.empty() || idx.back() != i) idx.push_back(i);
  }
  return idx;
}

core::Table profile_table(const fluid::ColumnProfile& p, std::size_t n, const std::string& title,
                          const std::string& zunit, const std::string& uunit) {
  core::Table t;
  t.title = title;
  t.columns = {"z [" + zunit + "]", "u [" + uunit + "]", "l [" + zunit + "]", "tau_f [rho_f u*^2]",
               "tau_visc [rho_f u*^2]", "tau_turb [rho_f u*^2]", "phi [-]"};
  for (std::size_t i : pick_rows(p, n))
    t.rows.push_back({p.z[i], p.u[i], p.l[i], p.tau[i], p.tau_visc[i], p.tau_turb[i], p.phi.empty() ? 0.0 : p.phi[i]});
  return t;
}

using Job = std::function<void(const fs::path&, core::Summary&)>;

// Each prepare_* converts the scene into the solver's case (any InputError is
// raised here, before the output folder is touched) and returns the job.
Job prepare_smooth_wall(const Scene& s) {
  fluid::SmoothWallCase c;
  const std::string closure = s.str("smooth_wall", "closure");
  c.closure.kind = closure == "van_driest" ? fluid::ClosureKind::van_driest : fluid::ClosureKind::differential;
  c.closure.van_driest.kappa = c.closure.differential.kappa = s.real("smooth_wall", "kappa");
  c.closure.van_driest.r_vd = s.real("smooth_wall", "R_vD");
  c.closure.differential.r_c = s.real("smooth_wall", "R_c");
  c.z_top = s.real("smooth_wall", "z_plus_max");
  const auto opt = solver_options(s);
  return [c, opt, closure, &s](const fs::path& out, core::Summary& sum) {
  const auto r = fluid::solve_smooth_wall(c, opt);
  auto t = profile_table(r.profile, static_cast<std::size_t>(s.real("output", "profile_points")),
                         "smooth wall, closure " + closure + ", wall units", "nu/u*", "u*");
  t.comments.push_back("log-law intercept B = " + core::format_double(r.b) + ", z0+ = " + core::format_double(r.z0_plus));
  core::write_file_atomic(out / "profile.dat", t.to_string());
  core::Table b;
  b.title = "log-law intercept B(z+) = u+ - ln(z+)/kappa, by decade";
  b.columns = {"z_plus [-]", "B [-]"};
  for (const auto& pt : r.b_by_decade) b.rows.push_back({pt.z, pt.b});
  core::write_file_atomic(out / "log_intercept.dat", b.to_string());
  sum.set("closure", closure);
  sum.set("log_intercept_B", r.b);
  sum.set("z0_plus", r.z0_plus);
  sum.set("B_change_last_decade", r.b_change_last_decade);
  sum.set("converged", r.converged);
  sum.set("n_rhs", static_cast<long long>(r.profile.stats.n_rhs));
  sum.set("solve_wall_s", r.profile.stats.wall_s);
  };
}

Job prepare_static_bed(const Scene& s) {
  fluid::StaticBedCase c;
  c.re_star = s.real("static_bed", "Re_star");
  if (s.str("static_bed", "profile") == "file") {
    c.phi = fluid::read_volume_fraction_table(s.str("static_bed", "profile_file"));
  } else {
    fluid::AnalyticVolumeFraction a;
    a.phi_b = s.real("static_bed", "phi_b");
    a.width = s.real("static_bed", "profile_width");
    c.phi = a;
  }
  c.closure.kappa = s.real("static_bed", "kappa");
  c.closure.r_c = s.real("static_bed", "R_c");
  c.drag.cd_inf = s.real("static_bed", "cd_inf");
  c.drag.r_c = s.real("static_bed", "R_u_c");
  c.z_s = s.real("static_bed", "z_start");
  c.dz_fraction = s.real("solver", "dz_fraction");
  fluid::validate(c.phi);
  const auto opt = solver_options(s);
  return [c, opt, &s](const fs::path& out, core::Summary& sum) {
  const auto r = fluid::solve_static_bed(c, opt);
  auto t = profile_table(r.profile, static_cast<std::size_t>(s.real("output", "profile_points")),
                         "static bed, Re* = " + core::format_double(c.re_star) + ", grain units", "d", "u*");
  t.comments.push_back("z = 0 where phi = phi_b/2; z0/d = " + core::format_double(r.z0) +
                       (r.z0_converged ? " (converged)" : " (NOT converged)"));
  core::write_file_atomic(out / "profile.dat", t.to_string());
  sum.set("Re_star", c.re_star);
  sum.set("phi_b", r.phi_b);
  sum.set("lambda_b_over_d", r.lambda_b);
  sum.set("z0_over_d", r.z0);
  sum.set("z0_over_d_at_top_over_10", r.z0_low);
  sum.set("z0_plus", r.z0_plus);
  sum.set("z0_converged", r.z0_converged);
  sum.set("log_intercept_B", -std::log(r.z0_plus) / c.closure.kappa);
  sum.set("tau_top", r.tau_top);
  sum.set("u_start", r.u_s);
  sum.set("z_start_used", r.z_s);
  sum.set("shoot_iterations", static_cast<long long>(r.shoot_iterations));
  sum.set("n_rhs", static_cast<long long>(r.profile.stats.n_rhs));
  sum.set("solve_wall_s", r.profile.stats.wall_s);
  };
}

}  // namespace

core::Summary run_scene(const Scene& scene, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string kind = scene.kind();
  Job job;
  if (kind == "smooth_wall") job = prepare_smooth_wall(scene);
  else if (kind == "static_bed") job = prepare_static_bed(scene);
  else throw InputError("scene kind [" + kind + "] has no runner in this build");
  core::ensure_writable_dir(opt.out_dir);
  core::write_file_atomic(opt.out_dir / "scene.resolved.toml", scene.to_toml());
  core::Summary sum;
  sum.set("scene", scene.source);
  sum.set("kind", scene.kind());
  job(opt.out_dir, sum);
  sum.set("run_time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  core::write_file_atomic(opt.out_dir / "summary.json", sum.to_json());
  return sum;
}

}  // namespace sedrans::scene
