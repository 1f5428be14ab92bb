// Aeolian saltation over a non-erodible bed (issue 34, item 1) beside the
// erodible bed of the paper, against the scaling laws of the wind-tunnel
// experiments (data/external/nonerodible_saltation_scaling.tsv: Ho, Valance,
// Dupont & Ould El Moctar 2011, PRL 106, 094501; Martin & Kok 2017).
//
// Setup: the air scenes (s = 2000, Re = 10, initial kick), a Theta sweep over
// the erodible bed (transport_air.toml) and over a rigid bed of the same
// grains frozen, fed by a finite stock of mobile grains
// (saltation_rigid_bed_air.toml, grains.bed = "rigid"), in the same box.
// u* = sqrt(Theta (s - 1)) in sqrt(g d).
//
// Claims with a verdict (the experiments state a direction, not a number):
//  - over the rigid bed the grain velocity u-bar grows with u*: the slope of
//    a weighted straight line u-bar(u*) is positive (error metric -slope <= 0;
//    its margin is the slope in error bars), per stock;
//  - over the erodible bed u-bar is "almost invariant" (Ho11): its slope is
//    less than half the rigid bed's (error metric slope_e/slope_r <= 0.5,
//    the midpoint between invariant, 0, and the rigid bed's growth, 1);
//  - the transport layer is wider over the rigid bed: lambda_e/lambda_r,
//    averaged over the Shields numbers of both sweeps, is below 1.
// Informative rows: the log-slopes of q_sat against u* (Ho11: cubic over a
// rigid bed, quadratic over an erodible one; a finite stock caps q at
// stock u-bar/(L phi_b), so the rigid bed's exponent is not expected to
// reach 3 when every grain of the stock is airborne), z0 over both beds, q_sat
// against the stock (full tier: three stocks), and z0 of the bare rigid bed
// (no stock, fluid at rest over the frozen grains) against the rough-wall
// law z0 = d/30 (data/external/rough_wall_z0.tsv; Re* = Re sqrt(Theta) is
// of order 1 here, transitional, so the fully rough value is only a scale).
//
// Tiers: quick L = 100 d, three Shields numbers, one stock (half a layer),
// 150 sqrt(d/g) per run (the kick's burst decays over the first ~50; the
// statistics come from the rest, so the quick tier shows the direction of
// each claim, not its converged value); full L =
// 200 d, six Shields numbers, stocks of a quarter, half and one layer,
// 400 sqrt(d/g) per run.
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "driver.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
namespace tr = sedrans::validation::transport;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Series {
  std::string key, label;  // "rigid_stock_25", "rigid, stock 25"
  bool rigid = false;
  long stock = 0;
  std::vector<tr::Point> pts;  // completed runs, by Theta
};

struct Fit {
  double slope = kNaN, err = kNaN;
};

Fit ubar_slope(const Series& s) {
  std::vector<double> x, y, e;
  for (const auto& p : s.pts) {
    x.push_back(p.get("u_star"));
    y.push_back(p.get("u_bar"));
    e.push_back(p.get("u_bar_err"));
  }
  if (x.size() < 2) return {};
  if (x.size() == 2) {  // (no scatter to inflate the errors with: the two runs' own)
    const double sl = (y[1] - y[0]) / (x[1] - x[0]);
    return {sl, std::hypot(e[0], e[1]) / std::fabs(x[1] - x[0])};
  }
  const auto f = tr::fit_linear_honest(x, y, e);
  return {f.slope, f.slope_err};
}

double fin(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("nonerodible", argc, argv, true);
  const bool full = drv.full();
  const bool reuse = tr::reuse_runs(argc, argv);
  const std::string dir = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/";
  const double length = full ? 200.0 : 100.0, duration = full ? 400.0 : 150.0;
  // Grains per d of length: 7 for both beds (~6 d deep: the fluid column
  // starts 5 d under the surface, coupling.start_depth, and must find grains
  // there; saltation in air moves only the top layer or two of an erodible bed).
  const long erodible_count = std::lround(7.0 * length), rigid_count = erodible_count;
  // Above ~3 Theta_d (paper: Theta_d ~ 0.004 in air): nearer the threshold
  // the saturated n ~ (Theta - Theta_d)/((pi/6) mu_d) leaves one or two
  // saltating grains in the quick tier's box, and its saltation dies out.
  const std::vector<double> thetas = full ? std::vector<double>{0.008, 0.012, 0.02, 0.03, 0.045, 0.06}
                                          : std::vector<double>{0.015, 0.025, 0.04};
  // A layer of the quasi-2D box holds ~length grains.
  const std::vector<long> stocks = full ? std::vector<long>{std::lround(0.25 * length), std::lround(0.5 * length), std::lround(length)}
                                        : std::vector<long>{std::lround(0.5 * length)};
  std::vector<std::string> common = {"grains.length=" + core::format_double(length),
                                     "transport.duration=" + core::format_double(duration)};
  // The column solve is ~90 % of a run of this size (one solve costs the
  // same at any box length): the quick tier solves every 0.4 sqrt(d/g),
  // still ~250 times shorter than the air's drag and saturation times
  // (~10^2 sqrt(d/g), src/coupling/solver.hpp), the full tier at the air
  // scenes' 0.2. Both beds alike.
  if (!full) common.push_back("coupling.fluid_interval=0.4");
  const std::string setup = "air s = 2000, Re = 10, kicked; L = " + validation::fmt(length) + " d, " + validation::fmt(duration) +
                            " sqrt(d/g) per run; erodible bed " + std::to_string(erodible_count) + " grains, rigid bed " +
                            std::to_string(rigid_count) + " frozen grains; tier " + drv.tier();

  std::vector<Series> series;
  {
    Series e;
    e.key = "erodible";
    e.label = "erodible";
    series.push_back(e);
    for (long st : stocks) {
      Series r;
      r.key = "rigid_stock_" + std::to_string(st);
      r.label = "rigid, stock " + std::to_string(st);
      r.rigid = true;
      r.stock = st;
      series.push_back(r);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  double wall_total = 0;
  int failed = 0;
  for (auto& s : series) {
    std::vector<std::string> ov = common;
    ov.push_back("grains.count=" + std::to_string(s.rigid ? rigid_count : erodible_count));
    if (s.rigid) ov.push_back("grains.stock=" + std::to_string(s.stock));
    const std::string scene = dir + (s.rigid ? "saltation_rigid_bed_air.toml" : "transport_air.toml");
    for (double th : thetas) {
      auto p = tr::run_point(drv, scene, th, ov, reuse, "runs/" + s.key + "/theta_" + core::format_double(th));
      wall_total += p.wall_s;
      if (!p.ok) {
        ++failed;
        if (!drv.listing())
          drv.add({s.label + ": run at Theta = " + core::format_double(th) + " completes", "run", 0, 0, 1, "sedrans run", kNaN,
                   0, p.wall_s, p.error});
        continue;
      }
      // No transport layer above the bed surface (lambda < 1 d): the
      // saltation died out in this box, q = 0 is not a point of the flux law.
      if (!(p.get("lambda") >= 1.0)) {
        drv.add({s.label + ": run at Theta = " + core::format_double(th) + ": saltation died out, left out of the fits",
                 "lambda [d]", p.get("lambda"), 0, 0, "", kNaN, kNaN, p.wall_s,
                 "q_sat = " + validation::fmt(p.get("q_sat")) + ", u-bar = " + validation::fmt(p.get("u_bar")) + "; " + setup});
        continue;
      }
      std::cout << "nonerodible: " << s.label << ", Theta = " << th << ": q_sat = " << p.get("q_sat")
                << ", u_bar = " << p.get("u_bar") << ", lambda = " << p.get("lambda") << ", " << p.wall_s << " s" << std::endl;
      s.pts.push_back(std::move(p));
    }
  }
  // The bare rigid bed: no stock, the fluid over the frozen grains alone
  // (a short run: nothing moves, the column is the static-bed fixed point).
  const double theta_mid = thetas[thetas.size() / 2];
  auto bare = tr::run_point(drv, dir + "saltation_rigid_bed_air.toml", theta_mid,
                            {"grains.length=" + core::format_double(length), "grains.count=" + std::to_string(rigid_count),
                             "grains.stock=0", "transport.initial_kick=0", "transport.duration=2"},
                            reuse, "runs/rigid_bare/theta_" + core::format_double(theta_mid));
  wall_total += bare.wall_s;
  if (drv.listing()) return drv.finish();
  const double total = validation::Driver::seconds_since(t0);
  drv.add({"runs completed (erodible and rigid sweeps)", "failed runs", static_cast<double>(failed), 0, 0, "", kNaN, kNaN,
           wall_total, setup});

  const std::string src = "Ho et al. 2011 (data/external/nonerodible_saltation_scaling.tsv)";
  const Series& ero = series.front();
  const Fit fe = ubar_slope(ero);
  drv.add({"erodible bed: d u-bar / d u* (Ho11: almost invariant)", "slope [-]", fe.slope, fin(fe.err), 0, src, kNaN, kNaN,
           total, "informative: weighted line through " + std::to_string(ero.pts.size()) + " runs; " + setup});
  for (std::size_t k = 1; k < series.size(); ++k) {
    const Series& r = series[k];
    const Fit fr = ubar_slope(r);
    drv.add({r.label + ": u-bar grows with u* (Ho11: varies significantly over a non-erodible bed)",
             "-(d u-bar / d u*) [-]", -fr.slope, fin(fr.err), 0, src, kNaN, 0.0, total,
             "slope " + validation::fmt(fr.slope) + " +- " + validation::fmt(fr.err, 2) + " (weighted line, errors inflated by the "
             "scatter); passes for a positive slope, its margin is the slope in error bars; " + setup,
             true});
    if (std::isfinite(fe.slope) && std::isfinite(fr.slope) && fr.slope != 0) {
      const double ratio = fe.slope / fr.slope;
      const double ratio_err = std::fabs(ratio) * std::hypot(fe.err / fe.slope, fr.err / fr.slope);
      drv.add({r.label + ": u-bar grows less with u* over the erodible bed (Ho11: almost invariant there)",
               "slope_erodible / slope_rigid", ratio, fin(ratio_err), 0, src, kNaN, 0.5, total,
               "tolerance 0.5: midway between invariant (0) and the rigid bed's own growth (1); " + setup, true});
    }
    // lambda: the ratio at every Theta both sweeps completed, then its mean
    double sw = 0, swx = 0;
    int m = 0;
    for (const auto& pr : r.pts)
      for (const auto& pe : ero.pts)
        if (pe.theta == pr.theta) {
          const double le = pe.get("lambda"), lr = pr.get("lambda");
          if (!(le > 0) || !(lr > 0)) continue;
          const double q = le / lr;
          const double qe = q * std::hypot(fin(pe.get("lambda_err")) / le, fin(pr.get("lambda_err")) / lr);
          const double w = qe > 0 ? 1.0 / (qe * qe) : 1.0;
          sw += w;
          swx += w * q;
          ++m;
        }
    if (m > 0) {
      const double q = swx / sw;
      double qe = 1.0 / std::sqrt(sw);
      // Error bar inflated by the scatter of the per-Theta ratios about their
      // mean (sqrt(chi2/dof) when above 1, as fit_linear_honest): with a few
      // saltating grains in the box the run-to-run spread of lambda (over bed
      // seeds) is several times its autocorrelation error, and the Shields
      // numbers of the sweep are the only replicas the driver has.
      double chi2 = 0;
      for (const auto& pr : r.pts)
        for (const auto& pe : ero.pts)
          if (pe.theta == pr.theta) {
            const double le = pe.get("lambda"), lr = pr.get("lambda");
            if (!(le > 0) || !(lr > 0)) continue;
            const double qi = le / lr;
            const double qie = qi * std::hypot(fin(pe.get("lambda_err")) / le, fin(pr.get("lambda_err")) / lr);
            if (qie > 0) chi2 += (qi - q) * (qi - q) / (qie * qie);
          }
      const double chi2_dof = m > 1 ? chi2 / (m - 1) : 0.0;
      if (chi2_dof > 1.0) qe *= std::sqrt(chi2_dof);
      // The quick tier's box holds a few saltating grains: an ensemble of bed
      // seeds at one Shields number gives a ratio within about one error bar
      // of 1 (validation/README.md, non-erodible bed), so its verdict would
      // rest on the seed; the claim is decided in the full tier.
      const double tol = full ? 1.0 : kNaN;
      drv.add({r.label + ": the transport layer is wider over the rigid bed than over the erodible bed (issue 34; Ho11: "
                         "longer saltation over a non-erodible bed)",
               "lambda_erodible / lambda_rigid (weighted mean over Theta)", q, qe, 0, src, kNaN, tol, total,
               std::to_string(m) + " Shields numbers, error inflated by their scatter (chi2/dof " + validation::fmt(chi2_dof, 2) + ")" +
                   (full ? "" : "; quick tier: undetermined, the run-to-run spread over bed seeds is as large as the "
                                "distance from 1 (validation/README.md), decided in the full tier") +
                   "; " + setup,
               true});
    }
    // flux exponent against u*
    std::vector<double> us, qs;
    for (const auto& p : r.pts) { us.push_back(p.get("u_star")); qs.push_back(p.get("q_sat")); }
    if (us.size() >= 3) {
      const auto [b, be] = tr::log_slope(us, qs);
      drv.add({r.label + ": exponent of q_sat against u* (Ho11: 3, Bagnold, over a non-erodible bed)", "d ln q / d ln u*", b,
               fin(be), 3.0, src, kNaN, kNaN, total,
               "informative: the stock caps q at stock u-bar / (L phi_b) once it is all airborne; " + setup});
    }
  }
  {
    std::vector<double> us, qs;
    for (const auto& p : ero.pts) { us.push_back(p.get("u_star")); qs.push_back(p.get("q_sat")); }
    if (us.size() >= 3) {
      const auto [b, be] = tr::log_slope(us, qs);
      drv.add({"erodible bed: exponent of q_sat against u* (Ho11: 2, q ~ u*^2 - u_th^2)", "d ln q / d ln u*", b, fin(be), 2.0,
               src, kNaN, kNaN, total,
               "informative: u*^2 - u_th^2 has a local log-slope 2 u*^2/(u*^2 - u_th^2) > 2 near the threshold; " + setup});
    }
  }
  // z0 and q_sat at the middle Shields number, rigid against erodible
  auto at_theta = [&](const Series& s, double th) -> const tr::Point* {
    for (const auto& p : s.pts)
      if (p.theta == th) return &p;
    return nullptr;
  };
  const tr::Point* em = at_theta(ero, theta_mid);
  for (std::size_t k = 1; k < series.size(); ++k) {
    const tr::Point* rm = at_theta(series[k], theta_mid);
    if (!em || !rm) continue;
    const double ze = em->get("z0"), zr = rm->get("z0");
    drv.add({series[k].label + ": z0 over the rigid bed at Theta = " + core::format_double(theta_mid) + " against the erodible bed",
             "z0_rigid / z0_erodible", zr / ze, fin(zr / ze * std::hypot(fin(rm->get("z0_err")) / zr, fin(em->get("z0_err")) / ze)),
             0, "", kNaN, kNaN, total, "informative: z0 (rigid) = " + validation::fmt(zr) + " d, z0 (erodible) = " + validation::fmt(ze) + " d"});
    // grain velocity and the wind near the bed: the fluid feedback of both beds
    const double ube = em->get("u_bar"), ubr = rm->get("u_bar");
    drv.add({series[k].label + ": u-bar over the rigid bed at Theta = " + core::format_double(theta_mid) +
                 " against the erodible bed (Ho11: faster over the rigid bed at high u*)",
             "u_bar_rigid / u_bar_erodible", ubr / ube,
             fin(ubr / ube * std::hypot(fin(rm->get("u_bar_err")) / ubr, fin(em->get("u_bar_err")) / ube)), 0, src, kNaN, kNaN,
             total, "informative: autocorrelation errors of one run each"});
    if (!em->fluid_profile.empty() && !rm->fluid_profile.empty()) {
      // fluid_profile.dat: z [d] (0 at the bed surface), u [u*], u_dem [sqrt(g d)]
      const double z_near = 5.0;
      const double fe5 = tr::at(em->fluid_profile, 0, 2, z_near), fr5 = tr::at(rm->fluid_profile, 0, 2, z_near);
      drv.add({series[k].label + ": wind speed 5 d above the bed surface at Theta = " + core::format_double(theta_mid) +
                   ", rigid against erodible bed",
               "u_f(5 d)_rigid / u_f(5 d)_erodible", fr5 / fe5, 0, 0, "", kNaN, kNaN, total,
               "informative: below 1 when the saltation over the rigid bed slows the wind near the bed more; u_f(5 d) = " +
                   validation::fmt(fr5) + " (rigid), " + validation::fmt(fe5) + " (erodible) sqrt(g d)"});
    }
    const double qe = em->get("q_sat"), qr = rm->get("q_sat");
    drv.add({series[k].label + ": q_sat over the rigid bed at Theta = " + core::format_double(theta_mid) + " against the erodible bed",
             "q_rigid / q_erodible", qr / qe,
             fin(qr / qe * std::hypot(fin(rm->get("q_sat_err")) / qr, fin(em->get("q_sat_err")) / qe)), 0, "", kNaN, kNaN, total,
             "informative: supply-limited below saturation when the stock is small"});
  }
  if (bare.ok) {
    const double z0b = bare.get("z0");
    drv.add({"bare rigid bed (no stock): z0 against the rough-wall law z0 = d/30", "z0 [d]", z0b, fin(bare.get("z0_err")), 1.0 / 30.0,
             "Nikuradse 1933 (data/external/rough_wall_z0.tsv)", kNaN, kNaN, bare.wall_s,
             "informative: Re* = " + validation::fmt(bare.get("Re_star")) +
                 " is transitional, not fully rough; the frozen grains give the fluid of the same bed at rest (test "
                 "fluid_over_a_frozen_bed_is_the_fluid_over_the_same_bed_at_rest)"});
  } else {
    drv.add({"bare rigid bed (no stock): run completes", "run", 0, 0, 1, "sedrans run", kNaN, 0, bare.wall_s, bare.error});
  }

  // ---- data files and figures -------------------------------------------------
  std::string pl_ub, pl_lam, pl_q, pl_z0, pl_prof;
  const char* colors[] = {"black", "red", "blue", "dark-green", "orange"};
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    core::Table t;
    t.title = "saltation over the " + s.label + " bed: steady-state values per run";
    t.comments = {setup};
    t.columns = {"Theta[-]", "u_star[sqrt(g*d)]", "u_bar[sqrt(g*d)]", "u_bar_err[sqrt(g*d)]", "lambda[d]", "lambda_err[d]",
                 "q_sat[d*sqrt(g*d)]", "q_sat_err[d*sqrt(g*d)]", "z0[d]", "z0_err[d]", "n[1/d^2]"};
    for (const auto& p : s.pts)
      t.rows.push_back({p.theta, fin(p.get("u_star")), fin(p.get("u_bar")), fin(p.get("u_bar_err")), fin(p.get("lambda")),
                        fin(p.get("lambda_err")), fin(p.get("q_sat")), fin(p.get("q_sat_err")), fin(p.get("z0")),
                        fin(p.get("z0_err")), fin(p.get("n"))});
    const std::string file = s.key + ".dat";
    drv.write_table(file, t);
    const std::string sep = k ? ", \\\n  " : "plot ";
    const std::string style = std::string(" pt ") + std::to_string(5 + 2 * static_cast<int>(k)) + " lc rgb '" + colors[k % 5] +
                              "' t '" + s.label + "'";
    pl_ub += sep + "'" + file + "' u 2:3:4 w yerrorlines" + style;
    pl_lam += sep + "'" + file + "' u 2:5:6 w yerrorlines" + style;
    pl_q += sep + "'" + file + "' u 2:7:8 w yerrorlines" + style;
    pl_z0 += sep + "'" + file + "' u 2:9:10 w yerrorlines" + style;
    if (const tr::Point* p = at_theta(s, theta_mid))
      pl_prof += std::string(pl_prof.empty() ? "plot " : ", \\\n  ") + "'" + p->name + "/transport_profile.dat' u 1:($4 > 0 ? $4 : 1/0) w l lw 2 lc rgb '" +
                 colors[k % 5] + "' t '" + s.label + "'";
  }
  if (!series.front().pts.empty()) {
    drv.add_figure("nonerodible_ubar", "Grain velocity u-bar against u* over the erodible and the rigid bed (" + setup + ")",
                   "set xlabel 'u_* [(gd)^{1/2}]'\nset ylabel 'u-bar [(gd)^{1/2}]'\nset key top left\n" + pl_ub);
    drv.add_figure("nonerodible_lambda", "Transport-layer thickness lambda against u* (" + setup + ")",
                   "set xlabel 'u_* [(gd)^{1/2}]'\nset ylabel '{/Symbol l}/d'\nset yrange [0:*]\nset key top left\n" + pl_lam);
    drv.add_figure("nonerodible_q", "Saturated flux q_sat against u*, log-log (Ho11: slope 3 over a rigid bed, ~2 over an erodible one) (" +
                                        setup + ")",
                   "set xlabel 'u_* [(gd)^{1/2}]'\nset ylabel 'q_{sat} [d (gd)^{1/2}]'\nset logscale xy\nset key top left\n" + pl_q);
    drv.add_figure("nonerodible_z0", "Hydrodynamic roughness z0 against u* (" + setup + ")",
                   "set xlabel 'u_* [(gd)^{1/2}]'\nset ylabel 'z_0/d'\nset logscale y\nset key top left\n" + pl_z0);
  }
  if (!pl_prof.empty())
    drv.add_figure("nonerodible_profiles", "Flux density theta(z) at Theta = " + core::format_double(theta_mid) +
                                               " over both beds (z = 0 at the bed surface, phi = phi_b/2)",
                   "set xlabel 'z/d'\nset ylabel '{/Symbol J}(z) [(gd)^{1/2}]'\nset logscale y\nset format y '10^{%L}'\nset key top right\n" +
                       pl_prof);
  return drv.finish();
}
