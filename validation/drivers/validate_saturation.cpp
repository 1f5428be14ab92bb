// Claims (paper, section "Saturation transient", subsection "Saturation
// length and time", and the Conclusions' "further work": "direct
// measurements of L_sat and T_sat"):
//  (a) T_sat: in bed load the number of moving grains adapts at once and the
//      grain velocity relaxes on T_sat = sqrt(mu_s/mu_d) 2 rho_p d/(3 C_d^inf
//      rho_f u_d) (linearised accgrainbedload), "on the order of few
//      sqrt(d/g)". Measured here: the periodic box at s = 2 under a square
//      wave of Theta (validation/scenes/tsat_water.toml, transport.theta_step,
//      run by `sedrans run`): Theta_1 to steady state, then Theta_2 and
//      Theta_1 in turn, many times; the phase-averaged flux q(t) (and n,
//      u_bar) of timeseries.dat after each step is fitted with an exponential
//      relaxation (models::fit_cycle_relaxation).
//  (b) L_sat: the flux grows downstream of an inflow of zero flux over
//      L_sat = (2/3) rho_p d/(C_d^inf rho_f) (sqrt(mu_s/mu_d) u/u_d - 1) in bed
//      load ("a few grain diameters"), and L_sat propto rho_p d/(C_d^inf rho_f)
//      in saltation (eq:lsatsal, prefactor unknown). Measured here: an inflow
//      of zero flux in the periodic box (src/coupling/inflow.hpp: a sink takes
//      out the grains in transport that arrive at a strip of still fluid);
//      q(x) time-averaged downstream of the strip is fitted with
//      q(x) = q_sat + (q_0 - q_sat) exp(-x/L_sat) (q_0 free, expected ~ 0;
//      saltation: from x_50 on, x measured from x_50, see diagnostics::fit_lsat_profile).
// Model parameters (mu_s, mu_d, Theta_d) are given twice: the paper's water
// values (models::paper_water_bedload) and values measured in (a) from the
// plateaus at Theta_1 and Theta_2 (nbedload: n = (Theta - Theta_d)/((pi/6)
// mu_d) -> mu_d, Theta_d; upbedload: u_bar = u_d (sqrt(Theta/Theta_d) -
// sqrt(mu_d/mu_s)) -> u_d -> mu_s = 3 C_d^inf u_d^2/(4 (s-1)) from ud).
// The fluid of (b): one 1D column per x segment (LayerSpec::segments, local
// equilibrium, no streamwise momentum transport), so that the fluid over the
// entry is that of a bed without transport and the far field that of the
// periodic box at the same Theta. One horizontally averaged column (the
// paper's) sees the strip, the
// growth region and the saturated part averaged together: the flow is
// homogeneous while the transport is not. Still a limitation: the paper
// notes that inhomogeneous situations need a finer fluid (2D RANS).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/compare.hpp"
#include "core/output.hpp"
#include "cli_run.hpp"
#include "driver.hpp"
#include "models/fits.hpp"
#include "models/saturation.hpp"
#include "scene/schema.hpp"
#include "scene/inflow_run.hpp"
#include "lsat_verdict.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
using validation::Row;
namespace fs = std::filesystem;

namespace {

const double kNaN = std::nan("");

// ---- (a) step change of Theta ---------------------------------------------
struct StepSeries {
  std::vector<double> tau;                 // time since the step [sqrt(d/g)]
  std::vector<std::vector<double>> q;      // per cycle
  std::vector<std::vector<double>> n, ub;  // per cycle
};

// The relaxation of q (which 0), n (1) or u_bar (2) after the steps,
// phase-averaged over the cycles.
using RelaxFit = models::CycleRelaxationFit;
RelaxFit fit_relaxation(const StepSeries& st, int which = 0) {
  return models::fit_cycle_relaxation(st.tau, which == 0 ? st.q : which == 1 ? st.n : st.ub);
}

// Plateau (second half of each half-period), one value per cycle.
validation::MeanErr plateau(const std::vector<std::vector<double>>& c) {
  std::vector<double> v;
  for (const auto& x : c) {
    double a = 0;
    const std::size_t i0 = x.size() / 2;
    for (std::size_t i = i0; i < x.size(); ++i) a += x[i];
    v.push_back(a / static_cast<double>(x.size() - i0));
  }
  return validation::mean_err(v);
}

struct Measured {
  models::BedloadParams p;
  double mu_s_err = kNaN, mu_d_err = kNaN, theta_d_err = kNaN, tsat = kNaN, tsat_err = kNaN;
  bool ok = false;
};

// mu_d, Theta_d from n at two Shields numbers (nbedload); u_d from u_bar
// (upbedload), mu_s from ud. Errors by Monte Carlo over the plateau errors.
Measured bedload_params(double th1, double th2, validation::MeanErr n1, validation::MeanErr n2, validation::MeanErr u1,
                        validation::MeanErr u2, double phi_b, double cd_inf, double s) {
  auto solve = [&](double a1, double a2, double b1, double b2, models::BedloadParams& p) {
    const auto q = models::bedload_params_from_two_shields(th1, th2, a1, a2, b1, b2, phi_b, cd_inf, s);
    if (q) p = *q;
    return q.has_value();
  };
  Measured m;
  if (!solve(n1.mean, n2.mean, u1.mean, u2.mean, m.p)) return m;
  m.ok = true;
  m.tsat = models::tsat_bedload(m.p);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<double> ms, md, td, ts;
  for (int k = 0; k < 2000; ++k) {
    models::BedloadParams q;
    if (!solve(n1.mean + n1.err * z(rng), n2.mean + n2.err * z(rng), u1.mean + u1.err * z(rng), u2.mean + u2.err * z(rng), q))
      continue;
    ms.push_back(q.mu_s); md.push_back(q.mu_d); td.push_back(q.theta_d); ts.push_back(models::tsat_bedload(q));
  }
  auto sd = [](const std::vector<double>& v) {
    const auto me = validation::mean_err(v);
    return me.err * std::sqrt(static_cast<double>(v.size()));
  };
  m.mu_s_err = sd(ms); m.mu_d_err = sd(md); m.theta_d_err = sd(td); m.tsat_err = sd(ts);
  return m;
}

// The step run: tsat_water.toml (transport.theta_step) through `sedrans run`.
// Its timeseries.dat (q, n, u_bar and the imposed Theta, a sample every
// transport.sample_interval) is cut into the plateaus after the switches,
// which fall on samples (scene::ThetaSquareWave): plateau j holds the
// samples of the DEM steps n0 + j ni + 1 .. n0 + (j + 1) ni (n0, ni: the
// step_start and step_interval of summary.json over dt). Even plateaus
// follow a step up, odd ones a step down; only complete cycles are kept.
struct StepRun {
  StepSeries up, down;              // per cycle
  std::vector<double> tq, qq, thq;  // the full time series and the imposed Theta
  double phi_b = kNaN, run_s = 0, step_interval = kNaN;
  std::string error;  // why the run gave no result (empty: it did)
};

StepRun read_steps(const validation::cli::Result& res) {
  StepRun r;
  r.run_s = res.wall_s;
  if (res.exit_status != 0 || !res.has_summary) {
    r.error = "sedrans run exited with status " + std::to_string(res.exit_status) + ": " + res.message();
    return r;
  }
  auto get = [&](const char* k) { return validation::transport::summary_value(res.summary, k); };
  const double dt = get("dt");
  r.phi_b = get("phi_b_initial");
  r.step_interval = get("step_interval");
  const long n0 = std::lround(get("step_start") / dt), ni = std::lround(r.step_interval / dt);
  if (!(dt > 0.0) || !(ni > 0) || !(r.phi_b > 0.0)) {
    r.error = "summary.json of the step run has no dt, step_interval or phi_b_initial";
    return r;
  }
  struct Sample { double tau, q, n, ub; long step; };
  std::vector<std::vector<Sample>> plateaus;
  try {
    for (const auto& row : core::read_table((res.dir / "timeseries.dat").string())) {
      if (row.size() < 7) throw std::runtime_error("timeseries.dat of the step run has no theta column");
      r.tq.push_back(row[0]);
      r.qq.push_back(row[1]);
      r.thq.push_back(row[6]);
      const long k = std::lround(row[0] / dt);
      if (k <= n0) continue;
      const auto j = static_cast<std::size_t>((k - n0 - 1) / ni);
      if (plateaus.size() <= j) plateaus.resize(j + 1);
      plateaus[j].push_back({static_cast<double>(k - n0 - static_cast<long>(j) * ni) * dt, row[1], row[2], row[3], k});
    }
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  // a plateau is complete when its last sample is the step of the next switch
  auto complete = [&](std::size_t j) {
    return j < plateaus.size() && !plateaus[j].empty() && plateaus[j].back().step == n0 + static_cast<long>(j + 1) * ni;
  };
  for (std::size_t c = 0; complete(2 * c) && complete(2 * c + 1); ++c)
    for (int leg = 0; leg < 2; ++leg) {
      StepSeries& s = leg == 0 ? r.up : r.down;
      s.q.emplace_back(); s.n.emplace_back(); s.ub.emplace_back();
      for (const auto& x : plateaus[2 * c + leg]) {
        if (c == 0 && leg == 0) s.tau.push_back(x.tau);
        s.q.back().push_back(x.q); s.n.back().push_back(x.n); s.ub.back().push_back(x.ub);
      }
    }
  if (r.up.q.empty()) {
    r.error = "the step run has no complete cycle (step up and down) in its timeseries.dat";
    return r;
  }
  r.down.tau = r.up.tau;
  const std::size_t n_min = std::min(r.up.q.front().size(), r.down.q.front().size());
  for (auto* s : {&r.up, &r.down}) {
    s->tau.resize(n_min);
    for (auto* v : {&s->q, &s->n, &s->ub})
      for (auto& x : *v) x.resize(n_min);
  }
  return r;
}

// ---- (b) inflow strip: a transport scene with [inflow], run by `sedrans run`
// (src/scene/inflow_run.hpp); q(x), its fit (diagnostics::fit_lsat_profile)
// and the bed level are read back from the run folder.
struct LsatRun : validation::LsatFit {
  std::vector<double> x, q, q_err;  // bin centres downstream of the strip [d], q(x) [d sqrt(g d)]
  scene::InflowSummary in;          // the scalars of summary.json (fit, sink, feeder, scour)
  double run_s = 0;
  // bed level per 5 d segment downstream: t = 0, end of the spin-up, end
  std::vector<double> seg_x, level0, level_m, level_e;
  double cd_inf = kNaN;  // coupling.cd_inf of the run's resolved scene
  std::string error;  // why the run gave no result (empty: it did)
};

LsatRun read_lsat(const validation::cli::Result& res) {
  LsatRun r;
  r.run_s = res.wall_s;
  if (res.exit_status != 0 || !res.has_summary) {
    r.error = "sedrans run exited with status " + std::to_string(res.exit_status) + ": " + res.message();
    return r;
  }
  try {
    for (const auto& row : core::read_table((res.dir / "inflow_profile.dat").string())) {
      r.x.push_back(row.at(0));
      r.q.push_back(row.at(1));
      r.q_err.push_back(row.at(2));
    }
    for (const auto& row : core::read_table((res.dir / "bed_level.dat").string())) {
      r.seg_x.push_back(row.at(0));
      r.level0.push_back(row.at(1));
      r.level_m.push_back(row.at(2));
      r.level_e.push_back(row.at(3));
    }
    r.cd_inf = scene::load_scene((res.dir / "scene.resolved.toml").string()).real("coupling", "cd_inf");
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  try {
    r.in = scene::read_inflow_summary(res.summary);
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  const auto& f = r.in.fit;
  r.ok = f.ok;
  r.failure = f.failure;
  r.x_max = f.x_max;
  r.l_sat = f.l_sat;
  r.l_err = f.l_err;
  r.x10 = f.x10;
  r.q_far = f.q_far;
  r.q_far_err = f.q_far_err;
  r.far_first = f.far_first;
  r.far_last = f.far_last;
  r.fit_x0 = f.fit_x0;
  return r;
}
// ---- the runs ---------------------------------------------------------------

// (b)'s cases: water in both tiers, the saltation side (s = 20, 50) in the full one.
struct LCase {
  std::string name, scene;
  double s, theta, length, spin, meas, bin;
  int grains;
  bool bedload;
  double segment;  // inflow.fluid_segment [d]
};

std::vector<LCase> lsat_cases(bool full) {
  std::vector<LCase> lcases;
  // Theta = 0.3 (~2.5 Theta_d measured in (a)); the scour downstream of the strip is reported below.
  // 240 sqrt(d/g) in both tiers: the sink takes out bed at q_sat, so a longer run digs a deeper scour
  // (600 in the full tier, before the sink, would take out ~2.5 times as much)
  // (a first quick run at 0.25 with 120 sqrt(d/g) of averaging was dominated by the intermittency of the
  // flux near threshold: 0.3 and 240)
  const double thw = 0.3;
  // The fluid: one column per 10 d segment (LayerSpec::segments, local
  // equilibrium), short against L_sat. One horizontally averaged column
  // averages the unsaturated entry with the far field: the whole box runs
  // under a faster fluid, and L_sat then depends on the domain length.
  lcases.push_back({"water", "lsat_water.toml", 2.0, thw, full ? 600.0 : 200.0, 30, 240.0, 2.0,
                    full ? 9000 : 3000, true, 10.0});
  if (full) {
    // saltation-side cases: L_sat ~ c s d/C_d with c unknown (eq:lsatsal): domains of ~ 20 s d,
    // at about twice our dynamic threshold. theta_d_guess (the paper's two end points joined in
    // log-log) undershoots our thresholds at intermediate s by 2-2.5x (quick density sweep:
    // Theta_d(10) = 0.099 against 0.054, Theta_d(100) = 0.041 against 0.017; full sweep: the flux
    // died out at s = 20, Theta = 0.077 = 2 x the guess), so 5 x the guess, not 2 x.
    // Domains: 20 s d leaves both fluxes still growing at the end (x_50 at a
    // third and at two thirds of the domain): 50 s d at s = 20, 30 s d at
    // s = 50. Fluid segments of s/2 d, 15 grains per d.
    for (double s : {20.0, 50.0}) {
      const double len = (s < 30.0 ? 50.0 : 30.0) * s;
      lcases.push_back({"s = " + core::format_double(s), "lsat_air.toml", s, 5.0 * validation::theta_d_guess(s), len,
                        200.0, 600.0, 0.05 * s, static_cast<int>(15 * len), false, 0.5 * s});
    }
  }
  return lcases;
}

constexpr double kStripWidth = 20.0;  // still fluid; its upstream half and 5 d before it catch the arriving flux

struct Runs {
  StepRun steps;               // (a)
  std::vector<LsatRun> lsat;  // (b), one per case (those run)
};

// The cases' runs: `sedrans run` of the scene with the case's keys, --jobs
// of them at a time (make validate RESUME=1: a complete run of the same
// resolved scene is taken as it is; make validate-jobs lists them).
// (and the step run of (a), first). only_case: run that L_sat case alone.
Runs run_all(validation::Driver& drv, const std::string& scene_a, const std::vector<std::string>& ova,
             const std::vector<LCase>& lcases, const char* only_case, bool reuse) {
  Runs all;
  all.lsat.resize(lcases.size());
  StepRun& sa = all.steps;
  std::vector<LsatRun>& runs = all.lsat;
  const std::size_t step_job = lcases.size();
  std::vector<std::size_t> todo = {step_job};
  for (std::size_t i = 0; i < lcases.size(); ++i)
    if (!only_case || lcases[i].name == only_case) todo.push_back(i);
  std::atomic<std::size_t> next{0};
  std::mutex out;
  auto worker = [&] {
    for (std::size_t j; (j = next++) < todo.size();) {
      if (todo[j] == step_job) {
        sa = read_steps(validation::cli::run(scene_a, drv.dir() / "runs" / "tsat_steps", ova, reuse, &drv));
        std::lock_guard<std::mutex> lock(out);
        std::cout << "saturation: step run (a): " << (sa.error.empty() ? "done" : sa.error) << ", " << sa.run_s << " s"
                  << std::endl;
        continue;
      }
      const auto& lc = lcases[todo[j]];
      std::vector<std::string> sets = {
          "transport.s=" + core::format_double(lc.s),          "transport.theta=" + core::format_double(lc.theta),
          "grains.length=" + core::format_double(lc.length),   "grains.count=" + std::to_string(lc.grains),
          "transport.duration=" + core::format_double(lc.meas), "inflow.spin_up=" + core::format_double(lc.spin),
          "inflow.bin=" + core::format_double(lc.bin),         "inflow.fluid_segment=" + core::format_double(lc.segment),
          "inflow.width=" + core::format_double(kStripWidth)};
      if (!lc.bedload) sets.push_back("coupling.layer_height=" + core::format_double(std::max(30.0, 0.3 * lc.s)));
      for (const auto& o : drv.scene_overrides()) sets.push_back(o);
      const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + lc.scene;
      const fs::path dir = drv.dir() / "runs" / ("lsat_s" + core::format_double(lc.s));
      runs[todo[j]] = read_lsat(validation::cli::run(scene, dir, sets, reuse, &drv));
      std::lock_guard<std::mutex> lock(out);
      std::cout << "saturation: L_sat case " << lc.name << ": " << (runs[todo[j]].error.empty() ? "done" : runs[todo[j]].error)
                << ", " << runs[todo[j]].run_s << " s" << std::endl;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(drv.jobs(), static_cast<int>(todo.size())); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return all;
}

// ---- (a)'s rows, tables and figures; what (b) compares with ---------------
struct StepResult {
  double th1 = kNaN, th2 = kNaN;
  double t_comb = kNaN, t_comb_err = kNaN;  // T_sat, up and down combined
  validation::MeanErr u1, u2;              // u_bar on the two plateaus
  Measured meas;                           // bed-load parameters from the plateaus
  bool n_slower = false;                   // T_n > 2 T_u: the flux relaxes on the time of n
  std::string n_slower_why;
};

StepResult tsat_part(validation::Driver& drv, StepRun& sa, const scene::TransportCase& ca) {
  const double th1 = ca.flow.theta, th2 = ca.theta_wave.other;
  if (!sa.error.empty()) {
    drv.add({"T_sat step run completes", "run", 0, 0, 1, "sedrans run", kNaN, 0, sa.run_s, sa.error});
    sa.up.q = sa.down.q = sa.up.n = sa.down.n = sa.up.ub = sa.down.ub = {std::vector<double>(1, kNaN)};
    sa.up.tau = sa.down.tau = {kNaN};
  }
  StepSeries& up = sa.up;
  StepSeries& down = sa.down;
  const std::vector<double>& tq = sa.tq;
  const std::vector<double>& qq = sa.qq;
  const std::vector<double>& thq = sa.thq;
  const double phi_b = sa.phi_b;
  const std::size_t npts = std::min(up.q.front().size(), down.q.front().size());
  const int cycles = static_cast<int>(up.q.size());
  const double half = ca.theta_wave.interval;  // (as the scene gives it; the run rounds it to whole samples)
  const std::string len = core::format_double(ca.bed.length_x), cnt = std::to_string(ca.bed.n_grains);
  const double run_a = sa.run_s;
  const auto fu = fit_relaxation(up), fd = fit_relaxation(down);
  const auto fun = fit_relaxation(up, 1), fdn = fit_relaxation(down, 1);
  const auto fuu = fit_relaxation(up, 2), fdu = fit_relaxation(down, 2);
  const auto n1 = plateau(down.n), n2 = plateau(up.n), u1 = plateau(down.ub), u2 = plateau(up.ub);
  const auto meas = bedload_params(th1, th2, n1, n2, u1, u2, phi_b, ca.flow.drag.cd_inf, ca.flow.s);
  const auto paper = models::paper_water_bedload();
  const double tsat_paper = models::tsat_bedload(paper);

  const std::string setup_a = "s = 2, Re = 10, L = " + len + " d, " + cnt + " grains, Theta " + core::format_double(th1) +
                              " <-> " + core::format_double(th2) + ", " + std::to_string(cycles) + " cycles of 2 x " +
                              core::format_double(half) + " sqrt(d/g), phase-averaged, error bar: jackknife over cycles";
  // combined T_sat (up and down steps, inverse-variance weighted)
  double t_comb = kNaN, t_comb_err = kNaN;
  if (fu.ok && fd.ok && fu.t_err > 0 && fd.t_err > 0) {
    const double wu = 1 / (fu.t_err * fu.t_err), wd = 1 / (fd.t_err * fd.t_err);
    t_comb = (wu * fu.t + wd * fd.t) / (wu + wd);
    t_comb_err = 1 / std::sqrt(wu + wd);
  }
  // The model's T_sat with the drag coefficient at the grains' slip (CdofR
  // at R_u), the run's own drag law and Re: the model inside the drag regime
  // of the runs, beside the paper's turbulent-limit form.
  const double tsat_slip = models::tsat_bedload_at_re(paper, ca.flow.re, ca.flow.drag);
  // T_n and T_u, the relaxation times of n and u_bar (up and down averaged):
  // the model assumes n adapts at once (T_n << T_u), so where the runs show
  // T_n > 2 T_u the flux relaxes on the time of n and a flux T_sat compared
  // with the model's grain-velocity time lies outside the model's assumption.
  const double tn_mean = 0.5 * (fun.t + fdn.t), tu_mean = 0.5 * (fuu.t + fdu.t);
  const bool n_slower = std::isfinite(tn_mean) && std::isfinite(tu_mean) && tn_mean > 2.0 * tu_mean;
  const std::string n_slower_why =
      "the model's T_sat is the grain-velocity time with n adapting at once, but here n relaxes on T_n = " +
      validation::num3(tn_mean) + " > 2 T_u = " + validation::num3(2.0 * tu_mean) +
      " sqrt(d/g) (rows 'relaxation time of n' and 'T_n / T_u' of this driver): the flux follows n, outside the "
      "model's assumption; the model is compared inside it on T_u";
  drv.add({"T_sat, flux relaxation after a step up of Theta (bed load, s = 2)", "T_sat [sqrt(d/g)]", fu.t, fu.t_err, kNaN, "",
           kNaN, kNaN, run_a, setup_a + (fu.ok ? "" : "; fit failed: " + fu.note)});
  drv.add({"T_sat, flux relaxation after a step down of Theta (bed load, s = 2)", "T_sat [sqrt(d/g)]", fd.t, fd.t_err, kNaN, "",
           kNaN, kNaN, run_a, setup_a + (fd.ok ? "" : "; fit failed: " + fd.note)});
  for (const auto* f : {&fun, &fdn, &fuu, &fdu}) {
    const bool isn = f == &fun || f == &fdn, isup = f == &fun || f == &fuu;
    drv.add({std::string("relaxation time of ") + (isn ? "n (number of moving grains)" : "u_bar (mean grain velocity)") +
                 " after a step " + (isup ? "up" : "down") + " of Theta",
             isn ? "T_n [sqrt(d/g)]" : "T_u [sqrt(d/g)]", f->t, f->t_err, kNaN, "", kNaN, kNaN, run_a,
             std::string(isn ? "the model assumes n adapts at once (T_n << T_sat)" : "the model's T_sat is the relaxation time of u_bar") +
                 (f->ok ? "" : "; fit failed: " + f->note)});
  }
  {
    double tu = kNaN, tu_err = kNaN;
    if (fuu.ok && fdu.ok && fuu.t_err > 0 && fdu.t_err > 0) {
      const double wu = 1 / (fuu.t_err * fuu.t_err), wd = 1 / (fdu.t_err * fdu.t_err);
      tu = (wu * fuu.t + wd * fdu.t) / (wu + wd);
      tu_err = 1 / std::sqrt(wu + wd);
    }
    // The metric's error bar: d|ln(T_u/T)|/ln 2 = (sigma_Tu / T_u) / ln 2.
    const double metric_err = std::isfinite(tu_err) ? tu_err / tu / std::log(2.0) : 0.0;
    drv.add({"grain-velocity relaxation time (u_bar, up and down combined) within a factor 2 of tsat_bedload, paper parameters",
             "|ln(T_u / T_sat,model)| / ln 2", validation::factor2_metric(tu, tsat_paper), metric_err, tsat_paper,
             "models::tsat_bedload(paper_water_bedload)", kNaN, 1.0, run_a,
             "T_u = " + validation::num3(tu) + " +- " + validation::num3(tu_err) +
                 " sqrt(d/g); the model's T_sat is derived for the grain velocity (accgrainbedload) with C_d^inf, the "
                 "paper's form",
             true});
    drv.add({"the same with the drag coefficient at the grains' slip (CdofR at R_u, tsat_bedload_at_re), paper mu_d",
             "|ln(T_u / T_sat,model)| / ln 2", validation::factor2_metric(tu, tsat_slip), metric_err, tsat_slip,
             "models::tsat_bedload_at_re(paper mu_d, Re of the run)", kNaN, kNaN, run_a,
             "informative (the paper's formula is the C_d^inf form above; this is the model inside the runs' drag "
             "regime): model T_sat = " + validation::num3(tsat_slip) + " sqrt(d/g) against " + validation::num3(tsat_paper) +
                 " with C_d^inf, T_u / model = " + validation::num3(tu / tsat_slip) +
                 ": the Reynolds-dependent drag makes the model's relaxation faster, so it is not what separates T_u "
                 "from the model",
             true});
  }
  {
    const double tn = 0.5 * (fun.t + fdn.t), tu = 0.5 * (fuu.t + fdu.t);
    drv.add({"bed-load model assumption: the number of moving grains adapts at once (T_n << T_u)", "T_n / T_u", tn / tu, 0, kNaN,
             "", kNaN, kNaN, run_a,
             "mean of the up and down steps; > 1 means n (erosion/deposition) is the slower process and sets the flux relaxation"});
  }
  // the tables and figures of (a), where the step run gave samples
  if (sa.error.empty()) {
    const double tn = 0.5 * (fun.t + fdn.t), tu = 0.5 * (fuu.t + fdu.t);
    core::Table t;
    t.title = "normalised relaxation (x - x_inf)/(x_0 - x_inf) of q, n and u_bar after the steps (fitted x_0, x_inf)";
    t.columns = {"t_since_step[sqrt(d/g)]", "q_up[-]", "n_up[-]", "u_bar_up[-]", "q_down[-]", "n_down[-]", "u_bar_down[-]"};
    auto nz = [](const RelaxFit& f, std::size_t i) {
      return f.ok && f.x0 != f.x_inf ? (f.mean[i] - f.x_inf) / (f.x0 - f.x_inf) : 0.0;
    };
    for (std::size_t i = 0; i < npts; ++i)
      t.rows.push_back({up.tau[i], nz(fu, i), nz(fun, i), nz(fuu, i), nz(fd, i), nz(fdn, i), nz(fdu, i)});
    drv.write_table("tsat_components.dat", t);
    drv.add_figure("tsat_components",
                   "Relaxation of the flux q, the number of moving grains n and their mean velocity u_bar after the steps of Theta "
                   "(s = 2), each normalised by its own exponential fit, log scale: u_bar relaxes on T_u = " +
                       validation::num3(tu) + ", n on T_n = " + validation::num3(tn) + " sqrt(d/g); model tsat_bedload " +
                       validation::num3(tsat_paper),
                   "set logscale y\nset yrange [0.02:1.5]\nset xlabel 't - t_{step} [(d/g)^{1/2}]'\n"
                   "set ylabel '(x - x_{inf})/(x_0 - x_{inf})'\n"
                   "plot 'tsat_components.dat' u 1:2 w l lw 2 lc rgb 'black' t 'q up', '' u 1:3 w l lw 2 lc rgb 'red' t 'n up', "
                   "'' u 1:4 w l lw 2 lc rgb 'blue' t 'mean u_p up', '' u 1:5 w l dt 2 lc rgb 'black' t 'q down', "
                   "'' u 1:6 w l dt 2 lc rgb 'red' t 'n down', '' u 1:7 w l dt 2 lc rgb 'blue' t 'mean u_p down', "
                   "exp(-x/" + validation::num3(tsat_paper) + ") w l lc rgb 'gray50' t 'exp(-t/T_{sat,model})'");
  }
  {
    validation::Row r{"measured T_sat (up and down steps combined) within a factor 2 of tsat_bedload, paper water parameters",
                      "|ln(T_sat / T_sat,model)| / ln 2", validation::factor2_metric(t_comb, tsat_paper),
                      std::isfinite(t_comb_err) ? t_comb_err / t_comb / std::log(2.0) : 0.0, tsat_paper,
                      "models::tsat_bedload(paper_water_bedload): mu_s = 6, mu_d = 1, C_d = 0.5, s = 2", kNaN, 1.0, run_a,
                      "T_sat = " + core::format_double(t_comb) + " +- " + core::format_double(t_comb_err) + " vs model " +
                          core::format_double(tsat_paper) +
                          " sqrt(d/g). Tolerance: factor 2, the model is a linearised one-grain equation (constant C_d, no "
                          "Archimedes, n adapting at once), the paper claims only 'on the order of few sqrt(d/g)'",
                      true};
    if (n_slower) r.explained = n_slower_why;
    drv.add(r);
  }
  if (meas.ok) {
    drv.add({"bed-load mu_d measured from n at Theta_1, Theta_2 (nbedload)", "mu_d", meas.p.mu_d, meas.mu_d_err, 1.0,
             "paper (figNU)", 1.0, kNaN, run_a, "n = " + core::format_double(n1.mean) + ", " + core::format_double(n2.mean) + " 1/d^2"});
    drv.add({"bed-load Theta_d measured from n at Theta_1, Theta_2 (nbedload)", "Theta_d", meas.p.theta_d, meas.theta_d_err, 0.12,
             "paper (figQ)", 0.12, kNaN, run_a, ""});
    drv.add({"bed-load mu_s measured from u_bar at Theta_1, Theta_2 (upbedload, ud)", "mu_s", meas.p.mu_s, meas.mu_s_err, 6.0,
             "paper", 6.0, kNaN, run_a,
             "u_bar = " + core::format_double(u1.mean) + ", " + core::format_double(u2.mean) + " sqrt(g d)"});
    validation::Row r{"measured T_sat within a factor 2 of tsat_bedload with the bed-load parameters measured here",
                      "|ln(T_sat / T_sat,model)| / ln 2", validation::factor2_metric(t_comb, meas.tsat),
                      std::isfinite(t_comb_err) ? t_comb_err / t_comb / std::log(2.0) : 0.0, meas.tsat,
                      "models::tsat_bedload(mu_s, mu_d, Theta_d measured in this run)", kNaN, 1.0, run_a,
                      "model T_sat = " + core::format_double(meas.tsat) + " +- " + core::format_double(meas.tsat_err) +
                          " sqrt(d/g)",
                      true};
    if (n_slower) r.explained = n_slower_why;
    drv.add(r);
  } else {
    drv.add({"bed-load parameters from the plateaus", "ok", 0, 0, 0, "", kNaN, kNaN, run_a,
             "n or u_bar did not give mu_d, Theta_d, mu_s > 0 (n1 = " + core::format_double(n1.mean) +
                 ", n2 = " + core::format_double(n2.mean) + ")"});
  }
  drv.add({"saturation vs exchange time: paper T_ex / measured T_sat", "T_ex,paper / T_sat", 70.0 / t_comb, 0, kNaN, "", kNaN,
           kNaN, run_a, "paper figExt: T_ex ~ 70 sqrt(d/g), 'larger at least by one order of magnitude than the saturation time'"});

  if (sa.error.empty()) {
    core::Table t;
    t.title = "phase-averaged flux after a step of Theta (s = 2), with the exponential fits";
    t.comments = {setup_a, "up: Theta " + core::format_double(th1) + " -> " + core::format_double(th2) + ", T_sat = " +
                               core::format_double(fu.t) + " +- " + core::format_double(fu.t_err),
                  "down: Theta " + core::format_double(th2) + " -> " + core::format_double(th1) + ", T_sat = " +
                      core::format_double(fd.t) + " +- " + core::format_double(fd.t_err)};
    t.columns = {"t_since_step[sqrt(d/g)]", "q_up[d*sqrt(g*d)]", "q_up_fit[d*sqrt(g*d)]", "q_down[d*sqrt(g*d)]", "q_down_fit[d*sqrt(g*d)]"};
    for (std::size_t i = 0; i < npts; ++i) {
      const double x = up.tau[i];
      t.rows.push_back({x, fu.mean[i], fu.ok ? models::expo_decay_nt(x, fu.x0, fu.x_inf, fu.t) : 0.0, fd.mean[i],
                        fd.ok ? models::expo_decay_nt(x, fd.x0, fd.x_inf, fd.t) : 0.0});
    }
    drv.write_table("tsat_relaxation.dat", t);
    core::Table s;
    s.title = "flux time series of the step run";
    s.comments = {setup_a};
    s.columns = {"t[sqrt(d/g)]", "q[d*sqrt(g*d)]", "Theta[-]"};
    for (std::size_t i = 0; i < tq.size(); i += 4) s.rows.push_back({tq[i], qq[i], thq[i]});
    drv.write_table("tsat_timeseries.dat", s);
  const std::string tlab = "T_sat up = " + validation::num3(fu.t) + " +- " + validation::num3(fu.t_err) + ", down = " +
                           validation::num3(fd.t) + " +- " + validation::num3(fd.t_err) + " sqrt(d/g); model tsat_bedload: " +
                           validation::num3(tsat_paper) + " (paper parameters), " + validation::num3(meas.tsat) +
                           " (parameters measured here)";
  drv.add_figure("tsat_relaxation",
                 "Direct measurement of T_sat: flux q(t) after a step of the Shields number (s = 2, Theta " +
                     core::format_double(th1) + " <-> " + core::format_double(th2) +
                     "), phase-averaged over the cycles, with exponential fits; " + tlab,
                 "set xlabel 't - t_{step} [(d/g)^{1/2}]'\nset ylabel 'q [d (gd)^{1/2}]'\nset key right center\n"
                 "plot 'tsat_relaxation.dat' u 1:2 w p pt 7 ps 0.4 lc rgb 'red' t 'step up', \\\n"
                 "  '' u 1:3 w l lw 2 lc rgb 'dark-red' t 'fit up', \\\n"
                 "  '' u 1:4 w p pt 7 ps 0.4 lc rgb 'blue' t 'step down', \\\n"
                 "  '' u 1:5 w l lw 2 lc rgb 'navy' t 'fit down'");
  drv.add_figure("tsat_timeseries", "Flux time series of the T_sat run: spin-up at Theta_1, then steps Theta_1 <-> Theta_2",
                 "set xlabel 't [(d/g)^{1/2}]'\nset ylabel 'q [d (gd)^{1/2}]'\nset y2label '{/Symbol Q}'\nset y2tics\nset ytics nomirror\n"
                 "plot 'tsat_timeseries.dat' u 1:2 w l lc rgb 'black' t 'q(t)', '' u 1:3 axes x1y2 w l lc rgb 'red' t '{/Symbol Q}(t)'");
  }

  StepResult a;
  a.th1 = th1;
  a.th2 = th2;
  a.t_comb = t_comb;
  a.t_comb_err = t_comb_err;
  a.u1 = u1;
  a.u2 = u2;
  a.meas = meas;
  a.n_slower = n_slower;
  a.n_slower_why = n_slower_why;
  return a;
}

// ---- (b)'s rows, tables and figures -----------------------------------------
void lsat_part(validation::Driver& drv, const std::vector<LCase>& lcases, std::vector<LsatRun>& runs, const StepResult& a,
               const char* only_case, bool full) {
  const auto paper = models::paper_water_bedload();
  const double th1 = a.th1, th2 = a.th2, t_comb = a.t_comb, t_comb_err = a.t_comb_err;
  const auto& u1 = a.u1;
  const auto& u2 = a.u2;
  const auto& meas = a.meas;
  const bool n_slower = a.n_slower;
  const std::string& n_slower_why = a.n_slower_why;
  core::Table lt;
  lt.title = "time-averaged flux q(x) downstream of an inflow strip of zero flux";
  lt.columns = {"x[d]", "q_over_q_sat[-]", "q_err_over_q_sat[-]", "q_fit_over_q_sat[-]", "case[-]"};
  std::string plot = "set xlabel 'x downstream of the inflow [d]'\nset ylabel 'q(x) / q_{sat} (fitted, or far-field mean)'\nset key bottom right\nplot ";
  int ci = 0;
  std::vector<double> c_lsat_s, c_lsat, c_lsat_err;
  for (std::size_t li = 0; li < lcases.size(); ++li) {
    const auto& lc = lcases[li];
    if (only_case && lc.name != only_case) continue;
    LsatRun& r = runs[li];
    if (!r.error.empty()) {
      drv.add({"L_sat run completes (" + lc.name + ")", "run", 0, 0, 1, "sedrans run", kNaN, 0, r.run_s, r.error});
      ++ci;
      continue;
    }
    const std::string setup = "s = " + core::format_double(lc.s) + ", Theta = " + core::format_double(lc.theta) + ", L = " +
                              core::format_double(lc.length) + " d, " + std::to_string(lc.grains) + " grains, strip " +
                              core::format_double(kStripWidth) + " d, q(x) averaged over " + core::format_double(lc.meas) +
                              " sqrt(d/g) after " + core::format_double(lc.spin) + ", " + std::to_string(r.in.caught) +
                              " grains caught by the inflow sink (" + validation::num3(r.in.caught_volume) +
                              " d^3), bed fed from below by up to " + validation::num3(r.in.feeder_max_lift) + " d (mean " +
                              validation::num3(r.in.feeder_mean_lift) + " d), " + std::to_string(r.in.below_base) +
                              " grains fell through the base; error bar: jackknife over 8 time batches; fluid: one 1D column per " +
                              core::format_double(lc.segment) + " d segment (local equilibrium)" +
                              (lc.bedload ? "" : "; fitted from x_50 = " + validation::num3(r.fit_x0) +
                                                     " d on (the approach to saturation, after the splash avalanche)");
    // an undetermined L_sat is reported without a value (empty cell, the
    // factor-2 rows below FAIL) and with the reason; summary.json keeps the raw fit
    r.bin = lc.bin;
    const std::string undetermined = validation::lsat_undetermined(r);
    const bool determined = undetermined.empty();
    const double l_val = determined ? r.l_sat : kNaN, l_bar = determined ? r.l_err : kNaN;
    drv.add({"L_sat, flux growth downstream of a zero-flux inflow (" + lc.name + ")", "L_sat [d]", l_val, l_bar, kNaN, "", kNaN,
             kNaN, r.run_s,
             (determined ? "" : "undetermined: " + undetermined + ". ") + setup +
                 (r.ok ? "; fit q_sat = " + validation::num3(r.in.fit.q_sat) + ", q_0 = " + validation::num3(r.in.fit.q0) +
                             ", chi2/dof = " + validation::num3(r.in.fit.chi2_dof) : "") +
                 (r.in.fit.loo_rejected ? "; " + std::to_string(r.in.fit.loo_rejected) + " of 8 leave-one-out fits left the domain or failed" : "")});
    drv.add({"entry length: first x where q exceeds 10 % of the far-field flux (" + lc.name + ")", "x_10 [d]", r.x10, 0, kNaN, "",
             kNaN, kNaN, r.run_s,
             "far-field flux (mean over the downstream half) " + validation::num3(r.q_far) +
                 " d sqrt(g d); for q_sat (1 - exp(-x/L_sat)) x_10 = 0.105 L_sat"});
    drv.add({"entry length: first x where q exceeds 50 % of the far-field flux (" + lc.name + ")", "x_50 [d]", r.in.fit.x50, 0, kNaN, "",
             kNaN, kNaN, r.run_s,
             "for q_sat (1 - exp(-x/L_sat)) x_50 = 0.69 L_sat"});
    drv.add({"bed-level drop (scour) downstream of the strip during the L_sat run (" + lc.name + ")", "scour depth [d]", r.in.scour.scour, 0,
             kNaN, "", kNaN, kNaN, r.run_s,
             "largest drop of the bed level within 3 L_sat of the strip from t = 0 to the end; far-field change " +
                 validation::num3(r.in.scour.far_change) + " d. Grains in a scour hole sit lower in their segment's horizontally averaged flow "
                 "(sheltered): a scour of order d biases L_sat upward"});
    if (lc.bedload) {
      const double lp = models::lsat_bedload(paper, lc.theta);
      validation::Row paper_row{"measured L_sat within a factor 2 of lsat_bedload, paper water parameters (Theta = " +
                   core::format_double(lc.theta) + ")",
               "|ln(L_sat / L_sat,model)| / ln 2", determined ? validation::factor2_metric(r.l_sat, lp) : kNaN,
               determined && r.l_err > 0 ? r.l_err / r.l_sat / std::log(2.0) : 0.0, lp,
               "models::lsat_bedload(paper_water_bedload, Theta)", kNaN, 1.0, r.run_s,
               (determined ? "L_sat = " + core::format_double(r.l_sat) + " +- " + core::format_double(r.l_err) + " d"
                           : std::string("L_sat undetermined (see the L_sat row)")) + " vs model " +
                   core::format_double(lp) + " d; tolerance: factor 2 (same linearised model as T_sat; undisturbed u = u_d (Theta/Theta_d)^{1/2})",
               true};
      if (n_slower) paper_row.explained = "lsat_bedload is T_sat u^p of the same model; " + n_slower_why;
      drv.add(paper_row);
      if (meas.ok && lc.theta > meas.p.theta_d) {
        const double lm = models::lsat_bedload(meas.p, lc.theta);
        validation::Row row{"measured L_sat within a factor 2 of lsat_bedload with the parameters measured in (a)",
                            "|ln(L_sat / L_sat,model)| / ln 2", determined ? validation::factor2_metric(r.l_sat, lm) : kNaN,
                            determined && r.l_err > 0 ? r.l_err / r.l_sat / std::log(2.0) : 0.0, lm,
                            "models::lsat_bedload(mu_s, mu_d, Theta_d measured in (a))", kNaN, 1.0, r.run_s,
                            "model L_sat = " + core::format_double(lm) + " d", true};
        // lsat_bedload = T_sat u^p*, the same linearised model with n
        // adapting at once: outside its assumption where (a) shows T_n > 2 T_u.
        if (n_slower) row.explained = "lsat_bedload is T_sat u^p of the same model; " + n_slower_why;
        drv.add(row);
      }
      // Kinematic cross-check of the two direct measurements: a flux that
      // relaxes in time on T_sat, carried by grains at u_bar, relaxes in space
      // on ~ u_bar T_sat. u_bar at this Theta: between the plateaus of (a),
      // linear in sqrt(Theta) (upbedload's form).
      const double wq = (std::sqrt(lc.theta) - std::sqrt(th1)) / (std::sqrt(th2) - std::sqrt(th1));
      const double ub = u1.mean + wq * (u2.mean - u1.mean);
      const double ub_err = std::hypot((1.0 - wq) * u1.err, wq * u2.err);
      const double lk = ub * t_comb, lk_err = lk * std::hypot(ub_err / ub, t_comb_err / t_comb);
      if (determined && std::isfinite(lk) && lk > 0.0)
        drv.add({"L_sat against the kinematic estimate u_bar T_sat (both measured here)", "L_sat / (u_bar T_sat)", r.l_sat / lk,
                 (r.l_sat / lk) * std::hypot(r.l_err / r.l_sat, lk_err / lk), kNaN, "", kNaN, kNaN, r.run_s,
                 "u_bar(Theta = " + core::format_double(lc.theta) + ") = " + validation::num3(ub) + " +- " +
                     validation::num3(ub_err) + " sqrt(g d) (plateaus of (a), linear in sqrt(Theta)), T_sat = " +
                     validation::num3(t_comb) + " sqrt(d/g): u_bar T_sat = " + validation::num3(lk) + " +- " +
                     validation::num3(lk_err) + " d"});
    } else if (determined) {
      const double c_fit = r.l_sat * r.cd_inf / lc.s;
      c_lsat_s.push_back(lc.s); c_lsat.push_back(c_fit); c_lsat_err.push_back(r.l_err * r.cd_inf / lc.s);
      drv.add({"eq:lsatsal prefactor c = L_sat C_d^inf / (s d) (" + lc.name + ")", "c_lsat", c_fit, c_lsat_err.back(), kNaN, "",
               kNaN, kNaN, r.run_s, "the paper leaves the prefactor unknown (depends on e, Andreotti 2004)"});
    }
    {
      core::Table bl;
      bl.title = "bed level downstream of the inflow strip (" + lc.name +
                 "): grain volume per 5 d segment / (phi_b 5 d W) + lift of the base by the bed feeder";
      bl.columns = {"x[d]", "level_t0[d]", "level_spin_up_end[d]", "level_end[d]"};
      for (std::size_t k = 0; k < r.seg_x.size(); ++k) bl.rows.push_back({r.seg_x[k], r.level0[k], r.level_m[k], r.level_e[k]});
      drv.write_table("lsat_bed_level_" + std::to_string(ci) + ".dat", bl);
    }
    for (std::size_t k = 0; k < r.x.size(); ++k) {
      // undetermined: q over its far-field mean, no fit curve (column 4 repeats column 2)
      const double qs = determined && r.in.fit.q_sat > 0 ? r.in.fit.q_sat : (r.q_far > 0 ? r.q_far : 1.0);
      lt.rows.push_back({r.x[k], r.q[k] / qs, (std::isfinite(r.q_err[k]) ? r.q_err[k] : 0.0) / qs,
                         determined && r.x[k] >= r.fit_x0 ? models::expo_decay_nt(r.x[k] - r.fit_x0, r.in.fit.q0, r.in.fit.q_sat, r.l_sat) / qs
                                                          : r.q[k] / qs,
                         static_cast<double>(ci)});
    }
    plot += std::string(ci ? ", \\\n  " : "") + "'lsat_profile.dat' u ($5 == " + std::to_string(ci) +
            " ? $1 : 1/0):2:3 w yerr pt 7 ps 0.5 lc " + std::to_string(ci + 1) + " t '" + lc.name +
            (determined ? " (L_{sat} = " + validation::num3(r.l_sat) + " d)'" : " (L_{sat} undetermined; q / far-field q)'");
    if (determined)  // the fit curve over its own range (saltation: from x_50 on)
      plot += ", '' u ($5 == " + std::to_string(ci) + " && $1 >= " + core::format_double(r.fit_x0) +
              " ? $1 : 1/0):4 w l lw 2 lc " + std::to_string(ci + 1) + " notitle";
    ++ci;
  }
  lt.comments = {"q and fit divided by the fitted q_sat of each case (by the far-field mean where L_sat is undetermined; "
                 "the fit column then repeats q, as it does upstream of a saltation fit's start x_50); case index in the "
                 "last column (0: water, s = 2)"};
  drv.write_table("lsat_profile.dat", lt);
  drv.add_figure("lsat_profile",
                 "Direct measurement of L_sat: time-averaged flux q(x)/q_sat downstream of an inflow strip of zero flux, "
                 "with the fits q_sat + (q_0 - q_sat) exp(-x/L_sat) (saltation: from x_50 on, x measured from there). "
                 "Fluid: one 1D column per x segment (local equilibrium).",
                 plot);
  drv.add_figure("lsat_bed_level",
                 "Bed level downstream of the inflow strip in the water L_sat run (grain volume per 5 d segment / (phi_b 5 d W), "
                 "plus the lift of the base by the bed feeder, which feeds the bed from below where the flux takes grains away) at "
                 "t = 0, at the end of the spin-up and at the end",
                 "set xlabel 'x downstream of the inflow [d]'\nset ylabel 'bed level [d]'\nset key bottom right\n"
                 "plot 'lsat_bed_level_0.dat' u 1:2 w lp pt 7 ps 0.5 t 't = 0', '' u 1:3 w lp pt 7 ps 0.5 t 'end of spin-up', "
                 "'' u 1:4 w lp pt 7 ps 0.5 t 'end'");
  if (!full)
    drv.add({"L_sat in saltation (eq:lsatsal prefactor)", "not run", 0, 0, 0, "", kNaN, kNaN, 0,
             "quick tier: water only; TIER=full runs s = 20 and 50 on domains of 50 s d and 30 s d (L_sat ~ c s d/C_d)"});
}

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("saturation", argc, argv, true);  // (every run is a `sedrans run`)
  const bool full = drv.full();
  const bool reuse = validation::transport::reuse_runs(argc, argv);

  // ---------------- (a) T_sat: steps of Theta, s = 2 (tsat_water.toml) ----------------
  // Theta 0.2 <-> 0.4 (~2 and ~4 x the sedrans water threshold, figQ, ~0.1) after 30
  // sqrt(d/g) at 0.2; half-period: the first runs (15 sqrt(d/g) half-periods) showed a
  // flux relaxation time ~ 20 sqrt(d/g), not the model's ~ 1.6: 80 gives ~ 4 times it.
  // The quick tier is the scene file as it is (4 cycles of 2 x 80 on L = 100 d); the
  // run lasts 1 sqrt(d/g) more than the cycles, so that the last plateau is complete
  // whichever way the switches round to the samples (the extra samples are left out).
  std::vector<std::string> ova;
  if (full)
    ova = {"grains.length=1000", "grains.count=15000", "transport.step_interval=100", "transport.duration=3231"};
  for (const auto& o : drv.scene_overrides()) ova.push_back(o);
  const std::string scene_a = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/tsat_water.toml";
  const auto ca = scene::transport_case(scene::load_scene(scene_a, ova));

  // ---------------- (b) L_sat: inflow of zero flux ----------------
  const auto lcases = lsat_cases(full);
  // SEDRANS_SATURATION_LSAT_CASE=<name> ("water", "s = 20", ...): run that L_sat
  // case only, e.g. in a second folder beside a running driver, whose
  // runs/lsat_s<s>/ part is then copied into the main folder and taken by a
  // --reuse-runs rerun there (the per-point route of the sweep drivers).
  const char* only_case = std::getenv("SEDRANS_SATURATION_LSAT_CASE");
  if (only_case) {
    bool known = false;
    for (const auto& lc : lcases) known = known || lc.name == only_case;
    if (!known) {
      std::cerr << "saturation: SEDRANS_SATURATION_LSAT_CASE = '" << only_case << "' names no L_sat case of the "
                << (full ? "full" : "quick") << " tier (";
      for (const auto& lc : lcases) std::cerr << "'" << lc.name << "' ";
      std::cerr << ")" << std::endl;
      return 2;
    }
  }
  Runs runs = run_all(drv, scene_a, ova, lcases, only_case, reuse);
  const StepResult a = tsat_part(drv, runs.steps, ca);
  lsat_part(drv, lcases, runs.lsat, a, only_case, full);
  return drv.finish();
}
