#include "scene/inflow_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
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

void write_inflow_summary(core::Summary& sum, const InflowSummary& in) {
  sum.set("grains_below_base", in.below_base);
  sum.set("grains_kicked", in.kicked);
  sum.set("inflow_fixed", in.fixed);
  sum.set("inflow_caught", in.caught);
  sum.set("inflow_caught_volume", in.caught_volume);
  sum.set("feeder_max_lift", in.feeder_max_lift);
  sum.set("feeder_mean_lift", in.feeder_mean_lift);
  sum.set("fluid_segments", in.fluid_segments);
  sum.set("inflow_bins", in.bins);
  const auto& f = in.fit;
  sum.set("inflow_x_max", f.x_max);
  sum.set("q_far", f.q_far);
  sum.set("q_far_err", f.q_far_err);
  sum.set("q_far_first", f.far_first);
  sum.set("q_far_last", f.far_last);
  sum.set("x10", f.x10);
  sum.set("x50", f.x50);
  sum.set("lsat_fit_ok", f.ok);
  sum.set("lsat_fit_failure", f.failure);
  sum.set("lsat_fit_x0", f.fit_x0);
  sum.set("l_sat", f.l_sat);
  sum.set("l_sat_err", f.l_err);
  sum.set("lsat_q_sat", f.q_sat);
  sum.set("lsat_q0", f.q0);
  sum.set("lsat_chi2_dof", f.chi2_dof);
  sum.set("lsat_loo_rejected", static_cast<long long>(f.loo_rejected));
  sum.set("l_sat_err_source", std::string(models::error_source_name(f.l_err_source)));
  sum.set("inflow_batch_length", in.batches.batch_length);
  sum.set("q_far_tau_int", in.batches.tau_int);
  sum.set("inflow_batches_correlated", in.batches.correlated);
  sum.set("grains_mobile_end", in.mobile_end);
  sum.set("scour", in.scour.scour);
  sum.set("far_change", in.scour.far_change);
}

InflowSummary read_inflow_summary(const core::Summary& sum) {
  // a number as written (double or count) or as read back from the file (double)
  auto number = [&](const char* k) {
    const auto* v = sum.find(k);
    if (!v) return std::numeric_limits<double>::quiet_NaN();
    if (const auto* d = std::get_if<double>(v)) return *d;
    if (const auto* n = std::get_if<long long>(v)) return static_cast<double>(*n);
    throw InputError(std::string("summary of an [inflow] run: ") + k + " is not a number");
  };
  auto count = [&](const char* k) {
    const double v = number(k);
    if (!std::isfinite(v)) throw InputError(std::string("summary of an [inflow] run: no count ") + k);
    return static_cast<long long>(std::llround(v));
  };
  InflowSummary in;
  in.below_base = count("grains_below_base");
  in.kicked = count("grains_kicked");
  in.fixed = count("inflow_fixed");
  in.caught = count("inflow_caught");
  in.caught_volume = number("inflow_caught_volume");
  in.feeder_max_lift = number("feeder_max_lift");
  in.feeder_mean_lift = number("feeder_mean_lift");
  in.fluid_segments = count("fluid_segments");
  in.bins = count("inflow_bins");
  auto& f = in.fit;
  f.x_max = number("inflow_x_max");
  f.q_far = number("q_far");
  f.q_far_err = number("q_far_err");
  f.far_first = number("q_far_first");
  f.far_last = number("q_far_last");
  f.x10 = number("x10");
  f.x50 = number("x50");
  const auto* ok = sum.find("lsat_fit_ok");
  if (!ok || !std::get_if<bool>(ok)) throw InputError("summary of an [inflow] run: no flag lsat_fit_ok");
  f.ok = std::get<bool>(*ok);
  if (const auto* v = sum.find("lsat_fit_failure"))
    if (const auto* str = std::get_if<std::string>(v)) f.failure = *str;
  f.fit_x0 = number("lsat_fit_x0");
  f.l_sat = number("l_sat");
  f.l_err = number("l_sat_err");
  f.q_sat = number("lsat_q_sat");
  f.q0 = number("lsat_q0");
  f.chi2_dof = number("lsat_chi2_dof");
  f.loo_rejected = static_cast<int>(count("lsat_loo_rejected"));
  if (const auto* v = sum.find("l_sat_err_source"))
    if (const auto* str = std::get_if<std::string>(v))
      f.l_err_source = *str == models::error_source_name(models::ErrorSource::jackknife) ? models::ErrorSource::jackknife
                                                                                         : models::ErrorSource::fit;
  in.batches.batch_length = number("inflow_batch_length");
  in.batches.tau_int = number("q_far_tau_int");
  if (const auto* v = sum.find("inflow_batches_correlated"))
    if (const auto* flag = std::get_if<bool>(v)) in.batches.correlated = *flag;
  const double mobile_end = number("grains_mobile_end");  // (absent from summaries written before it was)
  in.mobile_end = std::isfinite(mobile_end) ? std::llround(mobile_end) : -1;
  in.scour.scour = number("scour");
  in.scour.far_change = number("far_change");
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
  InflowSummary is;
  is.below_base = below;
  is.kicked = kicked;
  is.fixed = static_cast<long long>(strip.stats().fixed);
  is.caught = static_cast<long long>(strip.stats().caught);
  is.caught_volume = strip.stats().caught_volume;
  is.feeder_max_lift = feeder ? feeder->max_lift() : 0.0;
  is.feeder_mean_lift = feeder ? feeder->mean_lift() : 0.0;
  is.fluid_segments = c.layers.segments;
  is.bins = static_cast<long long>(prof.x.size());
  is.fit = fit;
  is.scour = sc;
  is.batches = sampler.batch_correlation();
  is.mobile_end = static_cast<long long>(sys.particles().mobile_count());
  set_flow_summary(sum, c, sys);
  write_inflow_summary(sum, is);
  // fixed and caught grains leave the mobile count: `grains` is the box's
  sum.set("grains", static_cast<long long>(c.bed.n_grains));
  sum.set("spin_up", in.spin_up);
  sum.set("duration", c.duration);
  sum.set("dt", sys.dt());
  sum.set("bed_relax_time", bed.report.settle_time);
  sum.set("bed_wall_s", bed.wall_s);
  sum.set("phi_b_initial", phi_b);
  sum.set("z_surface_initial", bed.phi0.z_surface);
}

}  // namespace sedrans::scene
