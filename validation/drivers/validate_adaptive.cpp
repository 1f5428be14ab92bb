// Time to a trustworthy number: runs that stop at the error asked for
// (transport.target_rel_error, docs/runs.md) and sweeps by continuation
// (transport.start_from), each checked against the fixed-length runs from a
// bed at rest that the other drivers make. Bed load under water (s = 2,
// Re = 10) in a small quasi-2D box.
//
// Part A, an ensemble of bed seeds at Theta = 0.3: for each seed a long
// fixed run (duration T_f) and a run with a target relative error on q_sat
// (between T_min and T_f). Being the same scene and seed up to the stopping
// keys, the adaptive run is the start of the fixed one, step for step, so
//  - bias: the mean over seeds of (adaptive - fixed) q_sat, with the
//    standard error of that mean from the seeds' own scatter: a stopping
//    rule that picked lucky moments would shift it (claim: within 2 % of
//    q_sat, given its error bar);
//  - coverage: the adaptive estimate against the fixed run's own later part
//    [T_stop, T_f] (disjoint samples of the same bed, independent beyond the
//    correlation time): z = difference / both error bars in quadrature; the
//    rms of z is ~1 when the adaptive error bar describes the scatter
//    (claim: rms z <= 2, a factor 2 on the error bar);
//  - the run time saved (INFO).
// Part B, a Theta sweep 0.5, 0.4, 0.3 with the same target, once from a bed
// at rest per point and once by continuation (each point from its
// predecessor's final state): q_sat agrees within two error bars in
// quadrature per point, and the spin-up (t_steady) and run length saved are
// reported (INFO).
//
// The same test on the fixed runs alone (their two halves against each
// other) tells the error bars of batch means in general from the stopping
// rule's (INFO).
//
// Error bars: models::autocorrelation_mean (summary.json's q_sat_err).
// Tiers: quick 4 seeds (target 5 %, T_min = 120, T_f = 360) and 3 Theta,
// L = 30 d, 450 grains; full 10 seeds (target 4 %, T_min = 100, T_f = 400),
// L = 100 d, 1500 grains.
#include <atomic>
#include <cmath>
#include <functional>
#include <iostream>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "driver.hpp"
#include "models/fits.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
namespace tr = sedrans::validation::transport;
using validation::fmt;

namespace {
// Column 1 (q) of a time series for t_from < t <= t_to.
std::vector<double> flux_between(const std::vector<std::vector<double>>& ts, double t_from, double t_to) {
  std::vector<double> q;
  for (const auto& r : ts)
    if (r.size() > 1 && r[0] > t_from + 1e-9 && r[0] <= t_to + 1e-9) q.push_back(r[1]);
  return q;
}
// Mean of q over (t_from, t_to] of a fixed run, with the error of a part of
// that length from the autocorrelation of the run's whole steady part
// (models::autocorrelation_mean: var(mean) = 2 tau_int var(q) / N): a part
// of a few tau_int is too short to measure its own tau_int, the steady part
// of the same bed measures it better. NaN below 20 samples.
validation::MeanErr part_of(const std::vector<std::vector<double>>& ts, double t_steady, double t_from, double t_to) {
  const auto q = flux_between(ts, t_from, t_to), all = flux_between(ts, t_steady - 1e-9, INFINITY);
  validation::MeanErr m{tr::kNaN, tr::kNaN};
  if (q.size() < 20 || all.size() < 20) return m;
  const auto a = models::autocorrelation_mean(all);
  double mean = 0;
  for (double x : q) mean += x / static_cast<double>(q.size());
  const double nq = static_cast<double>(q.size());
  return {mean, std::sqrt(2.0 * std::max(a.tau_int, 0.5) * a.variance / nq)};
}
}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("adaptive", argc, argv);
  const bool full = drv.full();
  const bool reuse = tr::reuse_runs(argc, argv);
  const double nan = tr::kNaN;
  const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml";
  const int seeds = full ? 10 : 4;
  // The flux of this box has an integrated autocorrelation time of ~12
  // sqrt(d/g) (validation/README.md, "Error bars of time averages"): an
  // error bar needs a steady part of >= 10 tau_int (the automatic window of
  // models::autocorrelation_mean), so no run stops before ~120 + t_steady,
  // and the fixed run's later part [t_stop, T_f], the coverage yardstick,
  // must be as long again. In the quick tier's 30 d box the relative error
  // of q_sat over 135 sqrt(d/g) is ~5.5 %: the target is 5 % there (4 %
  // would stop near 300, leaving no later part before T_f).
  const double length = full ? 100.0 : 30.0, t_fixed = full ? 400.0 : 360.0;
  // The shortest run: two relaxation times of the flux after a change of
  // Theta (~25 sqrt(d/g) in water, validate_saturation), so that the
  // steady-state test sees the transient of a fresh or a continued start,
  // and at least 10 tau_int.
  const double t_min = full ? 100.0 : 120.0;
  const int count = full ? 1500 : 450;
  const double target = full ? 0.04 : 0.05;  // relative error on q_sat asked for
  // |bias| tolerance: 2 % of q_sat in both tiers (half the full tier's target)
  const double bias_tolerance = 0.02;
  const std::vector<double> sweep{0.5, 0.4, 0.3};
  const std::vector<std::string> box{"grains.length=" + core::format_double(length), "grains.count=" + std::to_string(count)};
  const std::vector<std::string> adaptive{"transport.target_rel_error=" + core::format_double(target),
                                          "transport.min_duration=" + core::format_double(t_min),
                                          "transport.max_duration=" + core::format_double(t_fixed),
                                          "transport.duration=" + core::format_double(t_fixed)};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const std::string setup = "water s = 2, L = " + fmt(length) + " d, " + std::to_string(count) +
                            " grains (quasi-2D), target " + fmt(100 * target) + " % on q_sat between " +
                            fmt(t_min) + " and " + fmt(t_fixed) + " sqrt(d/g), tier " + drv.tier();

  // ---- the runs: independent jobs (--jobs N at a time); the continuation
  // chain is one job, its points in order
  std::vector<tr::Point> fixed(static_cast<std::size_t>(seeds)), adapt(static_cast<std::size_t>(seeds)),
      fresh(sweep.size()), cont(sweep.size());
  std::vector<std::function<void()>> jobs;
  for (int k = 0; k < seeds; ++k) {
    const std::string seed = "grains.seed=" + std::to_string(k + 1);
    jobs.push_back([&, k, seed] {
      fixed[static_cast<std::size_t>(k)] = tr::run_point(drv, scene, 0.3, with(box, {seed, "transport.duration=" + core::format_double(t_fixed)}),
                                                        reuse, "runs/fixed/seed_" + std::to_string(k + 1));
    });
    jobs.push_back([&, k, seed] {
      adapt[static_cast<std::size_t>(k)] =
          tr::run_point(drv, scene, 0.3, with(with(box, adaptive), {seed}), reuse, "runs/adaptive/seed_" + std::to_string(k + 1));
    });
  }
  for (std::size_t i = 0; i < sweep.size(); ++i)
    jobs.push_back([&, i] {
      fresh[i] = tr::run_point(drv, scene, sweep[i], with(with(box, adaptive), {"grains.seed=1"}), reuse,
                               "runs/sweep_fresh/theta_" + core::format_double(sweep[i]));
    });
  jobs.push_back([&] {
    for (std::size_t i = 0; i < sweep.size(); ++i) {
      auto ov = with(with(box, adaptive), {"grains.seed=1", "transport.end_checkpoint=true"});
      if (i > 0 && std::filesystem::exists(cont[i - 1].dir / "checkpoint.bin"))
        ov.push_back("transport.start_from=" + std::filesystem::absolute(cont[i - 1].dir / "checkpoint.bin").string());
      cont[i] = tr::run_point(drv, scene, sweep[i], ov, reuse, "runs/sweep_continued/theta_" + core::format_double(sweep[i]));
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t j; (j = next++) < jobs.size();) jobs[j]();
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < drv.jobs(); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  const double total = validation::Driver::seconds_since(t0);
  int failed = 0;
  for (const auto* v : {&fixed, &adapt, &fresh, &cont})
    for (const auto& p : *v)
      if (!p.ok) {
        ++failed;
        std::cerr << p.name << ": " << p.error << "\n";
      }
  drv.add({"runs of the adaptive and continuation study completed", "failed runs", static_cast<double>(failed), 0, 0, "",
           nan, 0, total, setup + "; " + validation::exact_note("a count of runs"), true});
  if (failed) return drv.finish();

  // ---- part A: bias, coverage, time saved -----------------------------------
  std::vector<double> d, z, t_stop;
  int met = 0, no_later = 0;
  double wall_fixed = 0, wall_adapt = 0;
  core::Table tab;
  tab.title = "adaptive (target " + fmt(100 * target) + " %) against fixed-length runs, Theta = 0.3, per bed seed";
  tab.columns = {"seed[-]",       "q_fixed[d*sqrt(g*d)]", "q_fixed_err[d*sqrt(g*d)]", "q_adaptive[d*sqrt(g*d)]",
                 "q_adaptive_err[d*sqrt(g*d)]", "q_later[d*sqrt(g*d)]", "q_later_err[d*sqrt(g*d)]", "t_stop[sqrt(d/g)]",
                 "q_tau_int[sqrt(d/g)]",   "q_n_eff[-]"};
  tab.comments = {"q_later: the fixed run over [t_stop, T_f] (0 where the adaptive run reached T_f), its error from "
                  "the fixed run's tau_int and variance (models::autocorrelation_mean of its steady part); q_tau_int, "
                  "q_n_eff: the adaptive run's"};
  for (int k = 0; k < seeds; ++k) {
    const auto& f = fixed[static_cast<std::size_t>(k)];
    const auto& a = adapt[static_cast<std::size_t>(k)];
    const double ts = a.get("duration");
    t_stop.push_back(ts);
    met += a.summary.find("stop_reason") && std::get<std::string>(*a.summary.find("stop_reason")) == "target_rel_error";
    d.push_back(a.get("q_sat") - f.get("q_sat"));
    const auto g = part_of(f.timeseries, f.get("t_steady"), ts, INFINITY);
    const bool later = std::isfinite(g.mean) && std::isfinite(g.err);  // no later part: the run went to T_f
    if (later)
      z.push_back((a.get("q_sat") - g.mean) / std::hypot(a.get("q_sat_err"), g.err));
    else
      ++no_later;
    wall_fixed += f.wall_s;
    wall_adapt += a.wall_s;
    tab.rows.push_back({static_cast<double>(k + 1), f.get("q_sat"), f.get("q_sat_err"), a.get("q_sat"), a.get("q_sat_err"),
                        later ? g.mean : tr::kNaN, later ? g.err : tr::kNaN, ts, a.get("q_sat_tau_int"), a.get("q_sat_n_eff")});
  }
  drv.write_table("ensemble.dat", tab);
  const auto dm = validation::mean_err(d);
  const auto qf = validation::mean_err(tr::values(fixed, "q_sat"));
  const auto ts = validation::mean_err(t_stop);
  drv.add({"adaptive runs stopped by their target (not by max_duration)", "runs", static_cast<double>(met), 0,
           static_cast<double>(seeds), "", nan, nan, wall_adapt / seeds,
           "mean stop time " + fmt(ts.mean) + " +- " + fmt(ts.err, 2) + " of " + fmt(t_fixed) + " sqrt(d/g); " + setup});
  drv.add({"adaptive stop: CPU saved against the fixed runs (sum of run wall times)", "adaptive / fixed wall",
           wall_adapt / wall_fixed, 0, 0, "", nan, nan, wall_adapt / seeds,
           "fixed " + fmt(wall_fixed) + " s, adaptive " + fmt(wall_adapt) + " s over " + std::to_string(seeds) + " seeds"});
  // Tolerance: 2 % (half the full tier's target). A rule that selected lucky
  // batches stops where the running mean sits low (or high) with a small
  // scatter; its shift would be a sizeable fraction of the target.
  // With an error bar of the bias at or above its tolerance, neither verdict
  // means anything (a true bias of 0 and one of the tolerance are within one
  // error bar): the row is undetermined, informative (INFO); the full tier's
  // ten seeds and longer runs decide it.
  const bool bias_undetermined = !(dm.err / qf.mean < bias_tolerance);
  drv.add({"adaptive q_sat is unbiased against the long fixed runs of the same beds: |mean(adaptive - fixed)| / q_sat",
           "|bias| / q_sat", std::fabs(dm.mean) / qf.mean, dm.err / qf.mean, 0, "fixed-length runs (same seeds)", nan,
           bias_undetermined ? nan : bias_tolerance, wall_adapt / seeds,
           std::string(bias_undetermined ? "undetermined: its error bar is at or above the tolerance with " +
                                               std::to_string(seeds) + " seeds; " : "") +
               "mean difference " + fmt(dm.mean, 3) + " +- " + fmt(dm.err, 2) + " (standard error from the " +
               std::to_string(seeds) + " seeds' scatter of the paired differences); tolerance " + fmt(100 * bias_tolerance) +
               " % (target " + fmt(100 * target) + " %)",
           true});
  double z2 = 0;
  for (double x : z) z2 += x * x;
  const double zrms = z.empty() ? nan : std::sqrt(z2 / static_cast<double>(z.size()));
  // rms z of n standard normals: sqrt(chi2_n / n); its sd ~ 1/sqrt(2 n).
  drv.add({"adaptive error bar covers the scatter: rms of (adaptive - fixed run's later part) / both error bars",
           "rms z", zrms, 1.0 / std::sqrt(2.0 * static_cast<double>(z.size())), 0,
           "1 for honest error bars (independent samples of the same bed)", nan, 2.0, wall_adapt / seeds,
           "z per seed:" + [&] {
             std::string s;
             for (double x : z) s += " " + fmt(x, 2);
             return s;
           }() + "; tolerance 2: the error bar within a factor 2 of the scatter" +
               (no_later ? "; " + std::to_string(no_later) + " seed(s) without a later part (stopped at T_f), left out" : ""),
           true});
  {
    // the fixed runs' halves of their steady part against each other: the
    // same z without any stopping rule
    double h2 = 0;
    std::string zs;
    for (const auto& f : fixed) {
      const double ts0 = f.get("t_steady"), mid = 0.5 * (ts0 + t_fixed);
      const auto a = part_of(f.timeseries, ts0, ts0 - 1e-9, mid), b = part_of(f.timeseries, ts0, mid, INFINITY);
      const double zz = (a.mean - b.mean) / std::hypot(a.err, b.err);
      h2 += zz * zz;
      zs += " " + fmt(zz, 2);
    }
    drv.add({"fixed runs: rms of (first half - second half of the steady part) / both error bars (no stopping rule)",
             "rms z", std::sqrt(h2 / static_cast<double>(fixed.size())), 0, 0, "", nan, nan, wall_fixed / seeds,
             "z per seed:" + zs + "; errors of each half from the run's tau_int and variance; ~1 when they are honest "
             "at this run length"});
  }
  {
    // across beds: the seed-to-seed spread includes the packing of each bed
    const double sd = validation::mean_err(tr::values(adapt, "q_sat")).err * std::sqrt(static_cast<double>(seeds));
    const double eb = validation::mean_err(tr::values(adapt, "q_sat_err")).mean;
    drv.add({"adaptive runs: seed-to-seed spread of q_sat over the mean error bar (beds differ)", "sd / error bar", sd / eb, 0,
             0, "", nan, nan, wall_adapt / seeds,
             "the spread between beds includes each bed's own packing (validate_sensitivity's yardstick), beyond one run's "
             "error bar"});
  }
  drv.add_figure("adaptive_ensemble",
                 "q_sat per bed seed at Theta = 0.3: fixed runs of " + fmt(t_fixed) + " sqrt(d/g), the adaptive runs (target " +
                     fmt(100 * target) + " %) and the fixed runs' later part [t_stop, T_f]; " + setup,
                 "set xlabel 'bed seed'; set ylabel 'q_sat [d sqrt(g d)]'; set key top left; set xrange [0.5:" +
                     std::to_string(seeds) + ".5]\n"
                     "plot 'ensemble.dat' u ($1-0.15):2:3 w yerrorbars pt 7 t 'fixed', "
                     "'' u 1:4:5 w yerrorbars pt 5 t 'adaptive', '' u ($1+0.15):6:7 w yerrorbars pt 9 t 'fixed, after t_stop'");

  // ---- part B: continuation against fresh starts ----------------------------
  core::Table sw;
  sw.title = "Theta sweep from a bed at rest and by continuation (target " + fmt(100 * target) + " %)";
  sw.columns = {"Theta[-]", "q_fresh[d*sqrt(g*d)]", "q_fresh_err[d*sqrt(g*d)]", "q_cont[d*sqrt(g*d)]",
                "q_cont_err[d*sqrt(g*d)]", "t_steady_fresh[sqrt(d/g)]", "t_steady_cont[sqrt(d/g)]",
                "duration_fresh[sqrt(d/g)]", "duration_cont[sqrt(d/g)]"};
  double tss_f = 0, tss_c = 0, dur_f = 0, dur_c = 0, wall_f = 0, wall_c = 0;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const auto& f = fresh[i];
    const auto& c = cont[i];
    sw.rows.push_back({sweep[i], f.get("q_sat"), f.get("q_sat_err"), c.get("q_sat"), c.get("q_sat_err"), f.get("t_steady"),
                       c.get("t_steady"), f.get("duration"), c.get("duration")});
    tss_f += f.get("t_steady");
    tss_c += c.get("t_steady");
    dur_f += f.get("duration");
    dur_c += c.get("duration");
    wall_f += f.wall_s;
    wall_c += c.wall_s;
    if (i == 0) continue;  // the first point of the chain is a fresh start too
    // A two-sided z test of the difference at 2 sigma (both runs' error bars
    // in quadrature): a false failure in about 5 % of honest pairs.
    const double e = std::hypot(f.get("q_sat_err"), c.get("q_sat_err"));
    const double z = std::fabs(c.get("q_sat") - f.get("q_sat")) / e;
    validation::Row row{"continuation at Theta = " + core::format_double(sweep[i]) + " (from Theta = " +
                            core::format_double(sweep[i - 1]) + "): q_sat agrees with the fresh start",
                        "|q_cont - q_fresh| / sigma", z, 0, 0, "fresh start (same bed seed)", nan, 2.0, c.wall_s,
                        "z test at two error bars of both runs in quadrature (q_sat " + fmt(c.get("q_sat")) + " +- " +
                            fmt(c.get("q_sat_err")) + " continued, " + fmt(f.get("q_sat")) + " +- " +
                            fmt(f.get("q_sat_err")) + " fresh); t_steady " + fmt(f.get("t_steady")) + " (fresh) -> " +
                            fmt(c.get("t_steady")) + " (continued)"};
    row.is_error_metric = true;
    drv.add(row);
  }
  drv.write_table("sweep.dat", sw);
  drv.add({"continuation: spin-up saved (sum of t_steady over the sweep, continued / fresh)", "t_steady ratio", tss_c / tss_f,
           0, 0, "", nan, nan, wall_c / static_cast<double>(sweep.size()),
           "t_steady summed: fresh " + fmt(tss_f) + ", continued " + fmt(tss_c) + " sqrt(d/g) (the first point starts from "
           "rest in both); run length summed: fresh " + fmt(dur_f) + ", continued " + fmt(dur_c) +
               " sqrt(d/g); wall: fresh " + fmt(wall_f) + " s, continued " + fmt(wall_c) + " s"});
  drv.add_figure("adaptive_continuation",
                 "q_sat against Theta from a bed at rest and by continuation (each point from its neighbour's final "
                 "state); " + setup,
                 "set xlabel 'Theta'; set ylabel 'q_sat [d sqrt(g d)]'; set key top left\n"
                 "plot 'sweep.dat' u ($1-0.003):2:3 w yerrorbars pt 7 t 'from rest', '' u ($1+0.003):4:5 w yerrorbars pt 5 "
                 "t 'continuation'");
  return drv.finish();
}
