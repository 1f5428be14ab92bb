#include "scene/runner.hpp"

#include "scene/inflow_run.hpp"
#include "scene/physical.hpp"
#include "scene/transport_case.hpp"
#include "scene/summary_units.hpp"
#include "scene/transport_checkpoint.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <exception>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

#include "core/build_info.hpp"
#include "core/checkpoint.hpp"
#include "core/errors.hpp"
#include "core/run_folder.hpp"
#include "core/progress.hpp"
#include "coupling/dem_access.hpp"
#include "diagnostics/health.hpp"
#include "diagnostics/vtk.hpp"
#include "coupling/settling.hpp"
#include "coupling/solver.hpp"
#include "dem/bed.hpp"
#include "diagnostics/transport.hpp"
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
  t.columns = {"z[" + zunit + "]",        "u[" + uunit + "]",       "l[" + zunit + "]", "tau_f[rho_f*u_*^2]",
               "tau_visc[rho_f*u_*^2]", "tau_turb[rho_f*u_*^2]", "phi[-]"};
  for (std::size_t i : pick_rows(p, n))
    t.rows.push_back({p.z[i], p.u[i], p.l[i], p.tau[i], p.tau_visc[i], p.tau_turb[i], p.phi.empty() ? 0.0 : p.phi[i]});
  return t;
}

// A prepared scene: run into the output folder, filling the summary, with the
// run's options (quiet, resume, signals, ...).
using Job = std::function<void(const fs::path&, core::Summary&, const RunOptions&)>;

// A run time for messages: 6 digits (t - t_start carries the round-off of
// the summed steps, 2.0000000000002 for 2).
std::string short_time(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", t);
  return b;
}


// The number NNNNN of a snapshot file vtk/grains_NNNNN.vtu (-1: none).
long long snapshot_number(const std::string& file) {
  const auto dot = file.rfind(".vtu"), us = file.rfind('_');
  if (dot == std::string::npos || us == std::string::npos || us + 1 >= dot) return -1;
  try {
    return std::stoll(file.substr(us + 1, dot - us - 1));
  } catch (const std::exception&) {
    return -1;
  }
}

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
  return [c, opt, closure, &s](const fs::path& out, core::Summary& sum, const RunOptions&) {
  const auto r = fluid::solve_smooth_wall(c, opt);
  auto t = profile_table(r.profile, static_cast<std::size_t>(s.real("output", "profile_points")),
                         "smooth wall, closure " + closure + ", wall units", "nu/u_*", "u_*");
  t.comments.push_back("log-law intercept B = " + core::format_double(r.b) + ", z0+ = " + core::format_double(r.z0_plus));
  core::write_file_atomic(out / "profile.dat", t.to_string());
  core::Table b;
  b.title = "log-law intercept B(z+) = u+ - ln(z+)/kappa, by decade";
  b.columns = {"z_plus[-]", "B[-]"};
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
  return [c, opt, &s](const fs::path& out, core::Summary& sum, const RunOptions&) {
  const auto r = fluid::solve_static_bed(c, opt);
  auto t = profile_table(r.profile, static_cast<std::size_t>(s.real("output", "profile_points")),
                         "static bed, Re* = " + core::format_double(c.re_star) + ", grain units", "d", "u_*");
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


// ---- coupled transport (scene -> case: transport_case.cpp) -----------------
// Checkpoints (transport_checkpoint.hpp): after every checkpoint_interval of
// simulated time, and when the run is stopped early (SIGINT/SIGTERM through
// RunOptions::interrupt, or the testing option stop_after), the state is
// written to DIR/checkpoint.bin, only after the health check has passed, so
// a blow-up never replaces the last good checkpoint. A resumed run continues
// the same step loop (CoupledSolver::run_steps) from the saved step.
// A transport scene with [inflow]: the zero-flux inflow of the L_sat
// measurement (inflow_run.hpp), its own step loop, no checkpoints.
Job prepare_inflow(const Scene& s) {
  TransportCase c = transport_case(s);
  const InflowCase in = inflow_case(s, c);
  check_transport_memory(c);
  return [c, in](const fs::path& out, core::Summary& sum, const RunOptions& opt) { run_inflow(c, in, out, sum, opt); };
}

Job prepare_transport(const Scene& s) {
  if (s.has("inflow")) return prepare_inflow(s);
  const TransportCase c = transport_case(s);
  const double vtk_interval = s.real("transport", "vtk_interval");
  const double ckpt_interval = s.real("transport", "checkpoint_interval");
  const std::uint64_t hash = scene_hash(s);
  const std::string source = s.source;
  check_transport_memory(c);
  const std::uint64_t ckpt_max = transport_memory(c).checkpoint_max;
  return [c, vtk_interval, ckpt_interval, hash, source, ckpt_max](const fs::path& out, core::Summary& sum, const RunOptions& opt) {
    auto set_phase = [&](RunPhase p) {
      if (opt.phase) *opt.phase = p;
    };
    const fs::path ckpt_path = out / "checkpoint.bin";
    RestoredTransport run;
    TransportRunState& st = run.state;
    if (opt.resume) {
      core::CheckpointExpect ex;
      ex.scene_hash = hash;
      ex.max_bytes = ckpt_max;
      auto reader = core::CheckpointReader::from_file(ckpt_path, ex);
      run = restore_transport(c, reader);
      if (!opt.quiet)
        std::cerr << "sedrans: resuming " << ckpt_path.string() << " at t = " << run.sys->time() - st.t_start << " of "
                  << c.duration << " sqrt(d/g)\n";
    } else {
      const bool continued = !c.start_from.empty();
      st.source = source;
      if (continued) {
        // the neighbour's final state, with its bed reference (the same bed
        // at rest for every point of a sweep) and its health limit
        auto cs = continuation_start(c);
        run.sys = std::move(cs.sys);
        st.z_surface = cs.z_surface;
        st.phi_b = cs.phi_b;
        st.bed_relax_time = cs.bed_relax_time;
        st.z_min = cs.z_min;
      } else {
        PreparedBed bed = prepare_transport_bed(c);
        run.sys = std::make_unique<dem::System>(std::move(bed.sys));
        st.z_surface = bed.phi0.z_surface;
        st.phi_b = bed.phi0.phi_b;
        st.bed_relax_time = bed.report.settle_time;
        st.bed_wall_s = bed.wall_s;
      }
      // the Theta of the first step (transport.theta; theta_step where the steps start at 0)
      coupling::FlowParams flow0 = c.flow;
      flow0.theta = c.theta_wave.after(0, run.sys->dt(), sample_steps(c, *run.sys));
      run.solver = std::make_unique<coupling::CoupledSolver>(*run.sys, flow0, c.column, c.layers, c.schedule, st.z_surface);
      run.solver->set_fluctuations(c.fluctuations);
      run.solver->set_grain_wall_friction(c.grain_walls);
      run.solver->initialise();
      st.kicked = c.kick > 0 && !continued ? static_cast<long long>(run.solver->kick_surface(c.kick)) : 0;
      run.diag = std::make_unique<diagnostics::TransportDiagnostics>(*run.solver, c.diag, st.phi_b);
      if (!continued) {
        // Blow-up detection every sample: a grain may not leave the fluid
        // column nor fall through the base (2 d below the lowest grain of the bed).
        double zlo = 1e300;
        for (std::size_t i = 0; i < run.sys->particles().size(); ++i)
          zlo = std::min(zlo, coupling::dem_access::grain(run.sys->particles(), i).z);
        st.z_min = zlo - 2.0;
      }
      st.t_start = run.sys->time();
      st.next_vtk = st.t_start;
      st.steps_total = std::llround(c.duration / run.sys->dt());
    }
    dem::System& sys = *run.sys;
    coupling::CoupledSolver& solver = *run.solver;
    diagnostics::TransportDiagnostics& diag = *run.diag;
    sum.set("scene", st.source);
    sum.set("grains_kicked", st.kicked);
    if (!c.start_from.empty()) sum.set("start_from", c.start_from);
    const long every = sample_steps(c, sys);
    diagnostics::HealthLimits lim;
    lim.z_max = c.column.z_top;
    lim.z_min = st.z_min;
    core::Progress progress("transport s=" + core::format_double(c.flow.s) + " Theta=" + core::format_double(c.flow.theta),
                            c.duration, opt.quiet);
    // ParaView series DIR/snapshots.pvd (diagnostics/vtk.hpp): a resumed run
    // keeps the entries of the snapshots before its checkpoint and writes
    // the later ones again, under the same numbers.
    std::vector<diagnostics::PvdEntry> pvd;
    if (vtk_interval > 0) {
      core::ensure_writable_dir(out / "vtk");
      if (opt.resume)
        for (auto& e : diagnostics::read_pvd(out / "snapshots.pvd"))
          if (snapshot_number(e.file) < st.vtk_index) pvd.push_back(std::move(e));
    }
    const long ckpt_every = ckpt_interval > 0 ? std::max(1L, std::lround(ckpt_interval / sys.dt())) : 0;
    double ckpt_wall = 0, last_ckpt_t = -1;
    bool stopped = false, injected = false, raised = false;
    auto write_checkpoint = [&](long step) {
      const auto t0 = std::chrono::steady_clock::now();
      diagnostics::check_health(sys, lim);  // never save a bad state over a good one
      st.steps_done = step;
      set_phase(run_phase_checkpoint);  // (a signal now waits for the write)
      const std::string bytes = transport_checkpoint(hash, st, solver, diag);
      if (opt.raise_in_checkpoint > 0 && !raised) {
        raised = true;
        std::raise(opt.raise_in_checkpoint);
        std::raise(opt.raise_in_checkpoint);
      }
      core::write_file_atomic(ckpt_path, bytes);
      set_phase(run_phase_loop);
      last_ckpt_t = sys.time() - st.t_start;
      const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ckpt_wall += w;
      if (!opt.quiet)
        std::cerr << "\nsedrans: checkpoint at t = " << short_time(last_ckpt_t) << " sqrt(d/g): " << bytes.size() << " bytes, "
                  << std::lround(w * 1e3) << " ms\n";
    };
    const double half_dt = 0.5 * sys.dt();
    // Stop at the error asked for: the error bars are looked at only on the
    // steps of target_check_times (a function of the step alone, so that a
    // resumed run looks at the same steps and stops where the uninterrupted
    // one would).
    const bool adaptive = c.target_rel_error > 0;
    std::vector<long> check_steps;
    if (adaptive)
      for (double tc : diagnostics::target_check_times(c.min_duration, c.duration))
        check_steps.push_back(std::lround(tc / sys.dt()));
    bool target_met = false;
    auto observe = [&](const coupling::CoupledSolver& cs) {
      diag.sample(cs);
      diagnostics::check_health(cs.system(), lim);
      progress.update(cs.system().time() - st.t_start);
      if (vtk_interval > 0 && cs.system().time() >= st.next_vtk - 1e-12) {
        // the clock of timeseries.dat: time since the flow started
        const double tv = cs.system().time() - st.t_start;
        char grains[32], fluid[32];
        std::snprintf(grains, sizeof grains, "grains_%05d.vtu", static_cast<int>(st.vtk_index));
        std::snprintf(fluid, sizeof fluid, "fluid_%05d.vtu", static_cast<int>(st.vtk_index));
        ++st.vtk_index;
        diagnostics::write_grains_vtu(out / "vtk" / grains, cs.system(), tv,
                                      [&cs](double x, double z) { return cs.fluid_u_at(x, z); });
        diagnostics::write_fluid_vtu(out / "vtk" / fluid, cs, tv);
        pvd.push_back({tv, 0, "grains", std::string("vtk/") + grains});
        pvd.push_back({tv, 1, "fluid", std::string("vtk/") + fluid});
        core::write_file_atomic(out / "snapshots.pvd", diagnostics::pvd_text(pvd));
        st.next_vtk += vtk_interval;
      }
    };
    auto after = [&](long step) {
      // a step of Theta (transport.theta_step) before this step's checkpoint,
      // so that a run resumed from it goes on under the new Theta
      if (c.theta_wave.switches_after(step, sys.dt(), every) && step < st.steps_total)
        solver.set_theta(c.theta_wave.after(step, sys.dt(), every));
      const double t = sys.time() - st.t_start;
      stopped = (opt.interrupt && *opt.interrupt != 0) || (opt.stop_after >= 0 && t >= opt.stop_after - half_dt);
      const auto look = adaptive ? std::lower_bound(check_steps.begin(), check_steps.end(), step) : check_steps.end();
      if (look != check_steps.end() && *look == step && look != check_steps.begin()) {
        // times of this look and the one before, as the samples' clock has them
        const double t_look = static_cast<double>(step) * sys.dt() + half_dt;
        const double t_prev = static_cast<double>(*(look - 1)) * sys.dt() + half_dt;
        if (diag.target_reached(c.target_quantities, c.target_rel_error, t_look, t_prev)) {
          target_met = true;
          return false;  // a finished run: no checkpoint
        }
      }
      if ((ckpt_every > 0 && step % ckpt_every == 0) || (stopped && step < st.steps_total)) write_checkpoint(step);
      if (!injected && opt.inject_blowup_at >= 0 && t >= opt.inject_blowup_at - half_dt) {
        injected = true;
        auto& p = sys.mutable_particles();
        for (std::size_t i = 0; i < p.size(); ++i)
          if (p.mot[i].inv_mass > 0) { p.mot[i].vx = std::numeric_limits<double>::quiet_NaN(); break; }
      }
      return !stopped;
    };
    long done = 0;
    set_phase(run_phase_loop);
    try {
      done = solver.run_steps(static_cast<long>(st.steps_done), static_cast<long>(st.steps_total), every, observe, after);
    } catch (const NumericalError& e) {
      if (last_ckpt_t < 0 && !opt.resume) throw;
      const double tk = last_ckpt_t >= 0 ? last_ckpt_t : -1;
      throw NumericalError(std::string(e.what()) + "; the last good checkpoint " + ckpt_path.string() +
                           (tk >= 0 ? " (t = " + short_time(tk) + " sqrt(d/g))" : std::string(" (the one resumed from)")) +
                           " is kept: sedrans run --resume " + out.string() + " continues from it");
    }
    // The outputs (a few tables and summary.json, well under a second) are
    // written with signals held, like the checkpoint: a stopped run's
    // checkpoint is on disk, and a signal now waits for its outputs
    // (and until the caller has reported it: run_scene leaves it held).
    const bool complete = done >= st.steps_total || target_met;
    // the final state, for a continuation (transport.start_from) to start from
    if (complete && c.end_checkpoint && last_ckpt_t != sys.time() - st.t_start) write_checkpoint(done);
    set_phase(run_phase_checkpoint);
    progress.finish();
    // under steps of Theta the fluid profiles are those of transport.theta
    // (TransportSpec::fluid_theta): the outputs are made with the solver there
    if (c.theta_wave.on() && solver.flow().theta != c.theta_wave.base) solver.set_theta(c.theta_wave.base);
    sum.set("complete", complete);
    if (!complete) sum.set("stopped_at_t", sys.time() - st.t_start);
    if (complete)
      sum.set("stop_reason", std::string(!adaptive ? "duration" : target_met ? "target_rel_error" : "max_duration"));
    sum.set("vtk_snapshots", st.vtk_index);
    // the imposed Theta of each sample (the Theta of the DEM step that ends at it)
    auto finish = [&]() {
      auto res = diag.finish(solver);
      if (c.theta_wave.on())
        for (double t : res.t) res.theta_imposed.push_back(c.theta_wave.after(std::lround(t / sys.dt()) - 1, sys.dt(), every));
      return res;
    };
    if (complete) {
      const auto res = finish();
      diagnostics::TransportDiagnostics::write(out, res, solver, sum);
    } else {
      // outputs so far, where the few samples allow them (a block without
      // samples has no profile); the checkpoint is written either way
      try {
        const auto res = finish();
        diagnostics::TransportDiagnostics::write(out, res, solver, sum);
      } catch (const NumericalError& e) {
        if (!opt.quiet) std::cerr << "sedrans: outputs so far not written (" << e.what() << ")\n";
        // the cost so far still (what a timed window of a run reads)
        const auto& cost = solver.stats();
        sum.set("fluid_wall_s", cost.fluid_wall_s);
        sum.set("dem_wall_s", cost.dem_wall_s);
      }
    }
    set_flow_summary(sum, c, sys);
    if (c.theta_wave.on()) {
      // the steps as run: the switches fall on the samples (ThetaSquareWave)
      const auto& w = c.theta_wave;
      sum.set("theta_step", w.other);
      sum.set("step_start", static_cast<double>(w.first_step(sys.dt(), every)) * sys.dt());
      const long ni = w.interval_steps(sys.dt(), every);
      sum.set("step_interval", ni > 0 ? static_cast<double>(ni) * sys.dt() : -1.0);
    }
    if (adaptive) {
      // the run's length, and the target it was given
      sum.set("duration", sys.time() - st.t_start);
      sum.set("min_duration", c.min_duration);
      sum.set("max_duration", c.duration);
      sum.set("target_rel_error", c.target_rel_error);
      std::string names;
      for (const auto& q : c.target_quantities) names += (names.empty() ? "" : ",") + q;
      sum.set("target_quantities", names);
      // the error reached at the end (the final estimates: as at the last
      // check when the target stopped the run)
      const auto fin = diag.precision(c.target_quantities, c.target_rel_error);
      sum.set("target_rel_error_reached", std::isfinite(fin.worst_rel_error) ? fin.worst_rel_error : -1.0);
      sum.set("target_worst_quantity", fin.worst);
      sum.set("target_window_not_found", fin.window_not_found);
      const auto checks = std::upper_bound(check_steps.begin(), check_steps.end(), done) - check_steps.begin();
      sum.set("target_checks", static_cast<long long>(checks));
    } else {
      sum.set("duration", c.duration);
    }
    sum.set("dt", sys.dt());
    sum.set("bed_relax_time", st.bed_relax_time);
    sum.set("bed_wall_s", st.bed_wall_s);
    sum.set("phi_b_initial", st.phi_b);
    sum.set("z_surface_initial", st.z_surface);
    sum.set("checkpoint_wall_s", ckpt_wall);
    if (c.column.channel()) {
      // the open channel's control numbers (models/channel.hpp): Theta
      // above is rho_f g h sin(alpha)/((rho_p - rho_f) g d); its form with
      // the bed-normal gravity divides by cos(alpha); Re above is the
      // Galileo number (d/nu) sqrt((s-1) g d) of the full gravity
      const double h = c.column.channel_depth, a = c.flow.slope;
      sum.set("channel_slope", a);
      sum.set("channel_water_depth", h);
      sum.set("channel_wall_width", c.column.wall_width);
      sum.set("channel_theta_normal", c.flow.theta / std::cos(a));
      sum.set("channel_galileo", c.flow.re);
      sum.set("channel_relative_depth", h);  // h/d
      sum.set("channel_re_flow", c.flow.re_star() * h);  // u_* h/nu
    }
  };
}

Job prepare_settling(const Scene& s) {
  coupling::SettlingCase c;
  c.flow.s = s.real("settling", "s");
  c.flow.re = s.real("settling", "Re");
  c.flow.drag.cd_inf = s.real("settling", "cd_inf");
  c.flow.drag.r_c = s.real("settling", "R_u_c");
  c.flow.validate();
  c.diameter = s.real("settling", "diameter");
  c.duration = s.real("settling", "duration");
  const double tol = s.real("settling", "tolerance");
  return [c, tol](const fs::path& out, core::Summary& sum, const RunOptions&) {
    const auto r = coupling::run_settling(c);
    core::Table t;
    t.title = "single grain settling in still fluid: settling speed against time";
    t.comments = {"s = " + core::format_double(c.flow.s) + ", Re = " + core::format_double(c.flow.re) +
                      ", d = " + core::format_double(c.diameter),
                  "models::settling_velocity: w = " + core::format_double(r.w_model) + " sqrt(g d)"};
    t.columns = {"t[sqrt(d/g)]", "w[sqrt(g*d)]", "w_over_w_model[-]"};
    for (std::size_t i = 0; i < r.t.size(); ++i) t.rows.push_back({r.t[i], r.w[i], r.w[i] / r.w_model});
    core::write_file_atomic(out / "settling.dat", t.to_string());
    sum.set("w_terminal", r.w_terminal);
    sum.set("w_model", r.w_model);
    sum.set("rel_error", r.rel_error);
    sum.set("tolerance", tol);
    sum.set("pass", std::fabs(r.rel_error) <= tol);
    sum.set("relaxation_time", r.relaxation_time);
    sum.set("duration", r.duration);
    sum.set("steps", static_cast<long long>(r.steps));
  };
}
}  // namespace

namespace {
// Scene -> job: every conversion and cross-key check, nothing run or written.
Job prepare_job(const Scene& scene) {
  const std::string kind = scene.kind();
  if (kind == "smooth_wall") return prepare_smooth_wall(scene);
  if (kind == "static_bed") return prepare_static_bed(scene);
  if (kind == "transport") return prepare_transport(scene);
  if (kind == "settling") return prepare_settling(scene);
  throw InputError("scene kind [" + kind + "] has no runner in this build");
}
}  // namespace

void check_scene(const Scene& scene) { (void)prepare_job(scene); }

core::Summary run_scene(const Scene& scene, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string kind = scene.kind();
  Job job = prepare_job(scene);
  if (opt.resume && kind != "transport")
    throw InputError(scene.source + ": --resume continues transport runs only; a [" + kind +
                     "] scene finishes in seconds and writes no checkpoint");
  if (opt.resume && scene.has("inflow"))
    throw InputError(scene.source + ": --resume continues transport runs only; a transport scene with [inflow] "
                     "writes no checkpoint (its strip, sink and feeder are not part of one): run it again");
  if (opt.resume && !fs::exists(opt.out_dir / "checkpoint.bin"))
    throw InputError("--resume " + opt.out_dir.string() + ": " + (opt.out_dir / "checkpoint.bin").string() +
                     " is missing (the run wrote no checkpoint: transport.checkpoint_interval = 0, or it stopped "
                     "before the first one)");
  const bool existed = fs::exists(opt.out_dir);
  core::FolderLock lock(opt.out_dir);
  const std::size_t stale = core::remove_stale_temporaries(opt.out_dir);
  if (stale > 0 && !opt.quiet)
    std::cerr << "sedrans: removed " << stale << " temporary file" << (stale > 1 ? "s" : "") << " left in "
              << opt.out_dir.string() << " by a run that was killed while writing\n";
  if (!opt.resume) {
    const auto held = core::run_files(opt.out_dir);
    if (!held.empty() && !opt.force) {
      std::string names;
      for (std::size_t i = 0; i < held.size() && i < 4; ++i) names += (i ? ", " : "") + held[i].string();
      if (held.size() > 4) names += ", ... (" + std::to_string(held.size()) + " files)";
      throw InputError("output folder '" + opt.out_dir.string() + "' holds a run (" + names +
                       "); nothing was run or written: --force replaces it (its sedrans files are removed first), "
                       "sedrans run --resume " + opt.out_dir.string() + " continues it, --out DIR writes elsewhere");
    }
    if (!held.empty()) core::remove_run_files(opt.out_dir);
    core::write_file_atomic(opt.out_dir / "scene.resolved.toml", scene.to_toml());
  }
  core::Summary sum;
  sum.set("scene", scene.source);
  sum.set("kind", scene.kind());
  // Provenance: which program, built from which tree, ran which resolved
  // scene (the checkpoint's hash, hex), when and on which CPU.
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(scene_hash(scene)));
  sum.set("sedrans_version", std::string(core::program_version()));
  sum.set("git_commit", core::git_commit());
  sum.set("compiler", core::compiler());
  sum.set("scene_hash", std::string(hash));
  sum.set("start_time_utc", core::utc_now_iso8601());
  sum.set("cpu_model", core::cpu_model());
  struct Reset {
    const RunOptions& o;
    ~Reset() {
      // a failed run has nothing left to protect; a transport run that
      // returns leaves its signals held (its caller reports and exits)
      if (o.phase && std::uncaught_exceptions() > 0) *o.phase = run_phase_other;
    }
  } reset{opt};
  try {
    job(opt.out_dir, sum, opt);
  } catch (const InputError&) {
    // Exit 2 means nothing written: a bad input found only once the run had
    // begun takes back what this run wrote (the folder held no run files when
    // it began; a resume reads its checkpoint before it writes anything).
    if (!opt.resume) {
      core::remove_run_files(opt.out_dir);
      std::error_code ec;
      if (!existed) {
        fs::remove(opt.out_dir / core::lock_file_name, ec);
        fs::remove(opt.out_dir, ec);  // (only if empty)
      }
    }
    throw;
  }
  add_si_results(scene, sum);  // no-op without [physical]
  sum.set("run_time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  attach_summary_units(sum);
  core::write_file_atomic(opt.out_dir / "summary.json", sum.to_json());
  return sum;
}

}  // namespace sedrans::scene
