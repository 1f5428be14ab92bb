#include "scene/inflow_run.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/progress.hpp"
#include "coupling/dem_access.hpp"
#include "coupling/solver.hpp"
#include "diagnostics/health.hpp"
#include "diagnostics/inflow.hpp"

namespace sedrans::scene {

namespace fs = std::filesystem;

InflowCase inflow_case(const Scene& s, TransportCase& c) {
  InflowCase in;
  in.strip.x0 = s.real("inflow", "x0");
  in.strip.width = s.real("inflow", "width");
  in.strip.catch_length = s.real("inflow", "catch_length");
  in.strip.cut = s.real("inflow", "cut");
  in.strip.v_catch = s.real("inflow", "v_catch");
  in.strip.fixed_depth = s.real("inflow", "fixed_depth");
  in.feed = s.boolean("inflow", "feed");
  in.feeder.segment = s.real("inflow", "feed_segment");
  in.feeder.interval = s.real("inflow", "feed_interval");
  in.feeder.max_rate = s.real("inflow", "feed_max_rate");
  in.fluid_segment = s.real("inflow", "fluid_segment");
  in.spin_up = s.real("inflow", "spin_up");
  in.bin = s.real("inflow", "bin");
  in.batches = static_cast<int>(s.integer("inflow", "batches"));
  in.from_x50 = s.str("inflow", "fit") == "from_x50";
  in.level_segment = s.real("inflow", "level_segment");
  // (its checks against the box and the transport keys: cross_checks, sections.cpp, with the scene's other problems)
  const double L = c.bed.length_x;
  if (in.fluid_segment > 0.0) c.layers.segments = std::max(1, static_cast<int>(std::lround(L / in.fluid_segment)));
  return in;
}

void run_inflow(const TransportCase& c, const InflowCase& in, const fs::path& out, core::Summary& sum,
                const RunOptions& opt) {
  PreparedBed bed = prepare_transport_bed(c);
  dem::System& sys = bed.sys;
  coupling::CoupledSolver solver(sys, c.flow, c.column, c.layers, c.schedule, bed.phi0.z_surface);
  solver.set_fluctuations(c.fluctuations);
  solver.initialise();
  const long kicked = c.kick > 0 ? static_cast<long>(solver.kick_surface(c.kick)) : 0;
  coupling::InflowStrip strip(solver, in.strip);
  std::unique_ptr<coupling::BedFeeder> feeder;
  if (in.feed) feeder = std::make_unique<coupling::BedFeeder>(sys, strip, bed.phi0.z_surface, bed.phi0.phi_b, in.feeder);
  const double phi_b = bed.phi0.phi_b, L = c.bed.length_x, W = c.bed.width_y;
  // the growth region ends where the catch zone begins
  const double span = L - in.strip.width - in.strip.catch_length;
  diagnostics::InflowSampler sampler(span, in.bin, in.batches, c.duration);
  // Blow-up detection as in a transport run (non-finite state, deep
  // overlaps, a grain above the column), except the floor: a grain that
  // falls through the base (next to the bed the feeder moves) leaves the growth
  // region's flux and bed level unchanged; it is counted in summary.json
  // (grains_below_base) instead of stopping the run.
  diagnostics::HealthLimits lim;
  lim.z_max = c.column.z_top;
  double z_base = 1e300;
  for (std::size_t i = 0; i < sys.particles().size(); ++i)
    z_base = std::min(z_base, coupling::dem_access::grain(sys.particles(), i).z);
  const long every = std::max(1L, std::lround(c.diag.sample_interval / sys.dt()));
  long step = 0, spin_step = 0;
  bool measuring = false;
  double t_start = 0;
  core::Progress progress("inflow s=" + core::format_double(c.flow.s) + " Theta=" + core::format_double(c.flow.theta),
                          in.spin_up + c.duration, opt.quiet);
  const double t0 = sys.time();
  // the sink and the feeder act after every DEM step; q(x) is sampled every
  // transport.sample_interval of the averaging
  auto observe = [&](const coupling::CoupledSolver& cs) {
    strip.apply(sys);
    if (feeder) feeder->apply(sys);
    // health and progress in both phases (a blow-up in the spin-up stops the
    // run too); q(x) only while measuring, on its own step count
    if (!measuring) {
      if (++spin_step % every == 0) {
        diagnostics::check_health(cs.system(), lim);
        progress.update(cs.system().time() - t0);
      }
      return;
    }
    if (++step % every != 0) return;
    diagnostics::check_health(cs.system(), lim);
    progress.update(cs.system().time() - t0);
    sampler.sample(cs.system().particles(), strip, cs.system().time() - t_start);
  };
  // bed level per level_segment downstream of the strip: the grain volume
  // over phi_b segment W, plus the lift of the base by the feeder
  const double seg = in.level_segment;
  const auto nseg = static_cast<std::size_t>(std::floor(span / seg));
  auto level = [&]() {
    std::vector<double> v(nseg, 0.0);
    const auto& p = sys.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      const double x = strip.downstream(g.x);
      if (!g.mobile || x >= span) continue;
      const auto k = static_cast<std::size_t>(x / seg);
      if (k < nseg) v[k] += M_PI / 6.0 * 8.0 * g.r * g.r * g.r / (phi_b * seg * W);
    }
    if (feeder)
      for (std::size_t k = 0; k < nseg; ++k)
        v[k] += feeder->lift_at(std::fmod(in.strip.x0 + in.strip.width + (static_cast<double>(k) + 0.5) * seg, L));
    return v;
  };
  const auto level0 = level();
  solver.run(in.spin_up, 1, observe);
  const auto level_m = level();
  measuring = true;
  t_start = sys.time();
  solver.run(c.duration, 1, observe);
  const auto level_e = level();
  progress.finish();

  const auto prof = diagnostics::make_inflow_profile(sampler.batch_profiles(phi_b, W), in.bin);
  const auto fit = diagnostics::fit_lsat_profile(prof, in.from_x50);
  std::vector<double> seg_x;
  for (std::size_t k = 0; k < nseg; ++k) seg_x.push_back((static_cast<double>(k) + 0.5) * seg);
  const auto sc = diagnostics::bed_scour(seg_x, level0, level_e, fit.l_sat);

  const std::string setup = "s = " + core::format_double(c.flow.s) + ", Theta = " + core::format_double(c.flow.theta) +
                            ", Re = " + core::format_double(c.flow.re) + "; box L = " + core::format_double(L) +
                            " d, " + std::to_string(c.bed.n_grains) + " grains; strip of still fluid " +
                            core::format_double(in.strip.width) + " d at x0 = " + core::format_double(in.strip.x0) +
                            " d, catch zone " + core::format_double(in.strip.catch_length) + " d upstream";
  {
    core::Table t;
    t.title = "time-averaged grain flux q(x) downstream of the zero-flux inflow ([inflow]), per bin of " +
              core::format_double(in.bin) + " d";
    t.comments = {setup,
                  "x from the strip's downstream end; averaged over transport.duration = " +
                      core::format_double(c.duration) + " sqrt(d/g) after inflow.spin_up = " +
                      core::format_double(in.spin_up) + "; q_err: standard error over the " +
                      std::to_string(in.batches) + " time batches q_b0 ...",
                  "fluid: " + (c.layers.segments > 1 ? "one 1D column per " + core::format_double(L / c.layers.segments) +
                                                           " d segment (local equilibrium)"
                                                     : std::string("one horizontally averaged column"))};
    t.columns = {"x[d]", "q[d*sqrt(g*d)]", "q_err[d*sqrt(g*d)]"};
    for (int b = 0; b < in.batches; ++b) t.columns.push_back("q_b" + std::to_string(b) + "[d*sqrt(g*d)]");
    for (std::size_t k = 0; k < prof.x.size(); ++k) {
      std::vector<double> row = {prof.x[k], prof.q[k], prof.q_err[k]};
      for (const auto& qb : prof.batches) row.push_back(qb[k]);
      t.rows.push_back(std::move(row));
    }
    core::write_file_atomic(out / "inflow_profile.dat", t.to_string());
  }
  {
    core::Table t;
    t.title = "bed level downstream of the inflow strip: grain volume per " + core::format_double(seg) +
              " d segment / (phi_b segment W) + lift of the base by the bed feeder";
    t.comments = {setup};
    t.columns = {"x[d]", "level_t0[d]", "level_spin_up_end[d]", "level_end[d]"};
    for (std::size_t k = 0; k < nseg; ++k) t.rows.push_back({seg_x[k], level0[k], level_m[k], level_e[k]});
    core::write_file_atomic(out / "bed_level.dat", t.to_string());
  }
  // (an undefined scalar is NaN here: null in summary.json, listed under "undetermined")
  long long below = 0;
  for (std::size_t i = 0; i < sys.particles().size(); ++i) {
    const auto g = coupling::dem_access::grain(sys.particles(), i);
    if (g.mobile && g.z < z_base - 2.0) ++below;
  }
  sum.set("complete", true);
  sum.set("grains_below_base", below);
  sum.set("grains_kicked", static_cast<long long>(kicked));
  sum.set("inflow_fixed", static_cast<long long>(strip.stats().fixed));
  sum.set("inflow_caught", static_cast<long long>(strip.stats().caught));
  sum.set("inflow_caught_volume", strip.stats().caught_volume);
  sum.set("feeder_max_lift", feeder ? feeder->max_lift() : 0.0);
  sum.set("feeder_mean_lift", feeder ? feeder->mean_lift() : 0.0);
  sum.set("fluid_segments", static_cast<long long>(c.layers.segments));
  sum.set("inflow_bins", static_cast<long long>(prof.x.size()));
  sum.set("inflow_x_max", fit.x_max);
  sum.set("q_far", fit.q_far);
  sum.set("q_far_err", fit.q_far_err);
  sum.set("q_far_first", fit.far_first);
  sum.set("q_far_last", fit.far_last);
  sum.set("x10", fit.x10);
  sum.set("x50", fit.x50);
  sum.set("lsat_fit_ok", fit.ok);
  sum.set("lsat_fit_failure", fit.failure);
  sum.set("lsat_fit_x0", fit.fit_x0);
  sum.set("l_sat", fit.l_sat);
  sum.set("l_sat_err", fit.l_err);
  sum.set("lsat_q_sat", fit.q_sat);
  sum.set("lsat_q0", fit.q0);
  sum.set("lsat_chi2_dof", fit.chi2_dof);
  sum.set("lsat_loo_rejected", static_cast<long long>(fit.loo_rejected));
  sum.set("l_sat_err_source", std::string(models::error_source_name(fit.l_err_source)));
  const auto bc = sampler.batch_correlation();
  sum.set("inflow_batch_length", bc.batch_length);
  sum.set("q_far_tau_int", bc.tau_int);
  sum.set("inflow_batches_correlated", bc.correlated);
  sum.set("scour", sc.scour);
  sum.set("far_change", sc.far_change);
  sum.set("s", c.flow.s);
  sum.set("theta", c.flow.theta);
  sum.set("Re", c.flow.re);
  sum.set("u_star", c.flow.u_star());
  sum.set("grains", static_cast<long long>(c.bed.n_grains));
  sum.set("grains_mobile_end", static_cast<long long>(sys.particles().mobile_count()));
  sum.set("length", L);
  sum.set("spin_up", in.spin_up);
  sum.set("duration", c.duration);
  sum.set("dt", sys.dt());
  sum.set("bed_relax_time", bed.report.settle_time);
  sum.set("bed_wall_s", bed.wall_s);
  sum.set("phi_b_initial", phi_b);
  sum.set("z_surface_initial", bed.phi0.z_surface);
}

}  // namespace sedrans::scene
