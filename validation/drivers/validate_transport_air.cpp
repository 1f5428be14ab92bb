// Claims (paper, sections "Saturated transport" and "Interpretation", air,
// s = rho_p/rho_f = 2000, Re = 10): a Theta sweep of steady aeolian saltation
// regenerates figQ(b), figQZ(b), figTauZ(b), figUZ(b), figZ0, the air points
// of figNU and figUU and the air curve of fig1, each against the saltation
// model of models/saltation.hpp and the focal-point roughness of
// models/roughness.hpp with their parameters fitted to the runs:
//   Theta_d ~ 0.004 from q linear in Theta (fit_threshold),
//   q_sat/Theta flattening (q_sat ~ Theta - Theta_d, qsatsaltation),
//   lambda ~ 50 d roughly independent of u* (figQZ b inset),
//   mu_d ~ 1 from n linear in Theta - Theta_d (nsaltation, figNU),
//   u-bar roughly independent of u* (upsaltation, figUU),
//   z0 = H_f exp(-kappa U_f/u*) (z0focalpoint, figZ0),
//   the momentum balance tau_f + tau_p = rho_f u*^2 in the transport layer.
// Every value is measured on the runs; paper numbers appear only as the
// reference / paper_value of a row.
//
// Tiers: quick (default) 4 Theta values on the paper's domain (L = 1000 d,
// 15000 grains; the scene's own 100 d box holds only 3-8 saltating grains,
// too few for a steady state or a fit: transport can die out at Theta =
// 0.01 there), run by continuation from the highest Theta down (the first
// from a kicked bed at rest, each later one from its neighbour's final
// state: one bed preparation and no spin-up from rest), 250 sqrt(d/g)
// each; full: 8 values, 1000 sqrt(d/g) each, from rest.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "driver.hpp"
#include "models/bedload.hpp"
#include "models/fits.hpp"
#include "models/roughness.hpp"
#include "models/saltation.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
namespace tr = sedrans::validation::transport;
using validation::fmt;
namespace fs = std::filesystem;

namespace {
double mean_of(const std::vector<double>& v) {
  double s = 0;
  int c = 0;
  for (double x : v)
    if (std::isfinite(x)) { s += x; ++c; }
  return c ? s / c : tr::kNaN;
}
// Standard error of the mean from the scatter between runs.
double sem_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double ss = 0;
  int c = 0;
  for (double x : v)
    if (std::isfinite(x)) { ss += (x - m) * (x - m); ++c; }
  return c > 1 ? std::sqrt(ss / (c - 1) / c) : tr::kNaN;
}
}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("transport_air", argc, argv, true);
  const double nan = tr::kNaN;
  const double s = 2000.0;
  const double kappa = models::kVonKarman;
  const std::string scene_file = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_air.toml";
  const bool full = drv.full();
  // every tier on the paper's domain (L = 100 d holds only 3-8 saltating grains)
  const std::vector<double> thetas = full ? std::vector<double>{0.006, 0.008, 0.01, 0.015, 0.02, 0.03, 0.04, 0.05}
                                          : std::vector<double>{0.01, 0.02, 0.03, 0.05};
  const double duration = full ? 1000.0 : 250.0;
  // Quick tier by continuation: one bed preparation instead of four, and
  // only the first run carries the transient of the kicked bed, which at
  // the lower Theta is not over within 250 sqrt(d/g) (from rest, q_sat at
  // Theta = 0.01 came out 15 % low with a 20 % error bar; continued, within
  // 1 % of the full tier's 1000 sqrt(d/g) run, error bar 1.7 %). From rest
  // a shorter window was no lever (180 instead of 250 moved q_sat ~
  // Theta^b by noise); the continued runs' narrower error bars leave room
  // for shorter continued runs, which are not measured yet. A target error
  // (transport.target_rel_error) cannot stop a run before its steady part
  // is ~10 tau_int long, and q_sat's tau_int is 12-50 sqrt(d/g) here.
  const auto ts = tr::tier_setup(drv, duration, {},
                                 full ? ", surface kicked at t = 0"
                                      : ", by continuation from the highest Theta down (the first from a kicked bed "
                                        "at rest, each later one from its neighbour's final state)",
                                 true);
  const auto& ov = ts.overrides;
  const std::string& setup = ts.description;

  // ---- run the sweep -------------------------------------------------------
  const auto sweep = tr::run_sweep(drv, scene_file, thetas, ov, tr::reuse_runs(argc, argv), !full);
  const auto& ok = sweep.ok;
  const double wall_total = sweep.wall_total, wall_max = sweep.wall_max, wall_mean = sweep.wall_mean;
  if (ok.size() < 3) {
    drv.add({"at least 3 completed runs for the fits", "runs", static_cast<double>(ok.size()), 0, 3, "sweep", nan, 0,
             wall_total, setup});
    return drv.finish();
  }

  const tr::SweepColumns cols(ok);
  const auto& [th, q, qe, n, ne, ub, ube, lam, lame, ustar, phib, z0, z0e] = cols;
  const double phi_b = mean_of(phib);
  int n_steady = 0;
  for (const auto& p : ok) n_steady += p.get("steady") > 0.5 ? 1 : 0;
  drv.add({"runs with a detected steady state (air sweep)", "steady runs / runs", static_cast<double>(n_steady), 0,
           static_cast<double>(ok.size()), "diagnostics steady-state test", nan, nan, wall_mean,
           setup + "; a run without one averages its last half"});

  // ---- Theta_d: q linear in Theta (saltation, figQ b) ----------------------
  // Tolerance 30 %: the paper gives "Theta_d ~ 0.004", one
  // figure (a +-0.001 reading), extrapolated from Theta >= 0.003 on a
  // 1000 d bed; the quick tier extrapolates from Theta >= 0.01.
  const auto thr = tr::add_threshold_rows(drv, "dynamic threshold from q_sat linear in Theta (figQ b)",
                                          models::ThresholdFitMethod::linear_q, th, q, qe, 0.004, 0.3, wall_mean, setup);
  const double theta_d = thr.theta_d, theta_d_err = thr.theta_d_err, q_slope = thr.slope, q_slope_err = thr.slope_err;
  const bool have_theta_d = thr.fitted;

  // q_sat ~ Theta^b over the sweep; reference: qsatsaltation's own local
  // exponent over the same Theta with the paper's Theta_d (-> 1, i.e.
  // q/Theta flat, for Theta >> Theta_d).
  {
    std::vector<double> ym;
    models::SaltationParams pp;
    pp.mu_s = 1.0;  // only a_u u_d enters the exponent: any normalisation
    pp.s = s;
    pp.theta_d = 0.004;
    pp.phi_b = 0.6;
    pp.c_f = 1.0;
    pp.a_u = 1.0;
    for (double t : th) ym.push_back(models::qsatsaltation(pp, t));
    const auto [b, be] = tr::log_slope(th, q);
    const auto [bm, bme] = tr::log_slope(th, ym);
    (void)bme;
    // Tolerance 15 % on the exponent: tells Theta^1-type growth
    // (saltation) from Theta^{3/2} (bed load, and the u*^3 of models
    // without feedback).
    drv.add({"q_sat ~ Theta^b over the sweep (q_sat/Theta flattening, figQ b)", "b", b, be, bm,
             "qsatsaltation (paper Theta_d = 0.004) at the same Theta", 1.0, tr::claim_tolerance(0.15),
             wall_mean, "paper_value 1 is the asymptote Theta >> Theta_d"});
  }

  // ---- mu_d from n (nsaltation, figNU) ---------------------------------------
  double mu_d = nan, mu_d_err = nan, c_f = nan;
  try {
    const auto f = tr::fit_linear_honest(th, n, ne);
    // n d^2 = (1 - 1/s)(Theta - Theta_d)/((pi/6) c_f); mu_d = c_f s/(s-1) (figNU's reading)
    c_f = (1.0 - 1.0 / s) * 6.0 / (std::numbers::pi * f.slope);
    mu_d = c_f * s / (s - 1.0);
    mu_d_err = mu_d * f.slope_err / std::fabs(f.slope);
    // Tolerance 30 %: the paper quotes mu_d "~ 1" (one figure) for both regimes.
    drv.add({"effective friction mu_d from n linear in Theta - Theta_d (nsaltation, figNU)", "mu_d", mu_d, mu_d_err,
             1.0, "paper, section Number of transported grains", 1.0, tr::claim_tolerance(0.3),
             wall_mean, "slope of n against Theta: " + fmt(f.slope) + " +- " + fmt(f.slope_err) + " /d^2, chi2/dof = " + fmt(f.chi2_dof)});
  } catch (const std::exception& e) {
    drv.add({"effective friction mu_d (nsaltation, figNU)", "mu_d", nan, 0, 1.0, "paper", 1.0, 0.3, wall_mean,
             std::string("fit failed: ") + e.what()});
  }

  // ---- u-bar roughly independent of u* (upsaltation, figUU) ----------------
  std::vector<double> x_ratio;
  for (double t : th) x_ratio.push_back(std::sqrt(t / theta_d));
  double ub_mean = mean_of(ub), ub_thr = nan;
  try {
    const auto f = tr::fit_linear_honest(x_ratio, ub, ube);
    ub_thr = f.intercept + f.slope;  // at sqrt(Theta/Theta_d) = 1
    const double rel = f.slope * (x_ratio.back() - x_ratio.front()) / ub_mean;
    drv.add({"mean grain velocity nearly independent of u* (upsaltation, figUU)",
             "relative change of u-bar over the sweep", rel, std::fabs(f.slope_err * (x_ratio.back() - x_ratio.front()) / ub_mean),
             0, "", nan, nan, wall_mean,
             "informative; u-bar from " + fmt(ub.front()) + " to " + fmt(ub.back()) + " sqrt(g d) while u* grows by " +
                 fmt(ustar.back() / ustar.front()) + "x"});
    drv.add({"grain velocity at the threshold against sqrt((s-1) g d) (figUU crossing)", "u-bar(Theta_d)/sqrt((s-1)gd)",
             ub_thr / std::sqrt(s - 1.0), std::sqrt(f.intercept_err * f.intercept_err + f.slope_err * f.slope_err +
                                                    2 * f.cov_intercept_slope) / std::sqrt(s - 1.0),
             0, "", nan, nan, wall_mean, "informative (paper: a prefactor slightly smaller than unity, both regimes)"});
  } catch (const std::exception& e) {
    drv.add({"mean grain velocity nearly independent of u*", "slope", nan, 0, 0, "", nan, nan, wall_mean, e.what()});
  }
  // qsatsaltation with the fitted parameters: c_f from n, a_u u_d = mean u-bar.
  models::SaltationParams fitted;
  fitted.mu_s = 1.0;  // normalisation of u_d only: a_u is set so that a_u u_d = mean u-bar
  fitted.s = s;
  fitted.theta_d = theta_d;
  fitted.phi_b = phi_b;
  fitted.c_f = c_f;
  fitted.a_u = ub_mean / models::ud(1.0, 0.5, s);
  const bool model_ok = have_theta_d && std::isfinite(c_f) && c_f > 0 && ub_mean > 0;
  {
    double ss = 0;
    for (std::size_t i = 0; i < th.size(); ++i) {
      const double m = model_ok && th[i] > theta_d ? models::qsatsaltation(fitted, th[i]) : 0.0;
      const double r = m > 0 ? (q[i] - m) / m : 1.0;
      ss += r * r;
    }
    // Informative: with c_f fitted to n and a_u u_d the mean u-bar of the
    // same runs, qsatsaltation is (qsatnup) of the fitted n line and a
    // constant u-bar, and q = (pi/6) n u-bar / phi_b holds by definition
    // (defnumn, defnumup): the deviation measures the fits (n linear, u-bar
    // constant: those claims have rows of their own), not the flux model.
    drv.add({"q_sat against qsatsaltation with Theta_d, c_f (from n) and a_u u_d (mean u-bar) fitted (figQ b)",
             "rms relative deviation", std::sqrt(ss / th.size()), 0, 0, "models::qsatsaltation (fitted parameters)", nan,
             nan, wall_mean, "informative: q = (pi/6) n u-bar / phi_b by definition, so this measures the fitted n line "
             "and the constant u-bar; c_f = " + fmt(c_f) + ", a_u u_d = " + fmt(ub_mean) + " sqrt(g d), phi_b = " + fmt(phi_b), true});
  }

  // ---- transport layer lambda ~ 50 d (figQZ b inset) -----------------------
  {
    const double m = mean_of(lam), e = sem_of(lam);
    std::string per;
    for (std::size_t i = 0; i < th.size(); ++i) per += (i ? ", " : "") + fmt(lam[i]) + " +- " + fmt(lame[i], 2);
    // Tolerance 50 % (decided one error bar from its bound): the paper reads "lambda ~ 50 d roughly
    // independent of the shear velocity" off an inset.
    drv.add({"transport-layer thickness, mean over the sweep (figQZ b inset)", "lambda/d", m, e, 50.0,
             "paper, section Transport layer", 50.0, tr::claim_tolerance(0.5), wall_mean,
             "per run: " + per});
  }

  // ---- momentum balance tau_f + tau_p = rho_f u*^2 ------------------------
  tr::add_momentum_balance(drv, ok, wall_mean);

  // ---- height where tau_f reaches tau_d (figTauZ b) -------------------------
  std::vector<double> z_tau;
  for (const auto& p : ok) {
    const auto z = tr::Point::column(p.fluid_profile, 0), tf = tr::Point::column(p.fluid_profile, 4);
    double zc = nan;
    for (std::size_t j = 1; j < z.size(); ++j) {
      if (z[j] <= 0) continue;
      const double a = tf[j - 1] * p.theta / theta_d - 1.0, b = tf[j] * p.theta / theta_d - 1.0;
      if (a < 0 && b >= 0) { zc = z[j - 1] + (z[j] - z[j - 1]) * (-a) / (b - a); break; }
    }
    z_tau.push_back(zc);
  }
  {
    std::string per;
    for (std::size_t i = 0; i < th.size(); ++i) per += (i ? ", " : "") + fmt(z_tau[i]);
    drv.add({"height above the bed where tau_f reaches tau_d (figTauZ b), mean over the sweep", "z/d", mean_of(z_tau),
             sem_of(z_tau), 0, "", 10.0, nan, wall_mean, "informative (paper: z ~ 10 d); per run: " + per});
  }

  // ---- focal point: z0 against u* (figZ0) and the crossing of u(z) (figUZ b)
  double h_f = nan, u_f = nan;
  try {
    std::vector<double> us, zz, ze;
    bool weights = true;
    for (std::size_t i = 0; i < th.size(); ++i)
      if (std::isfinite(z0[i]) && z0[i] > 0) {
        us.push_back(ustar[i]);
        zz.push_back(z0[i]);
        ze.push_back(z0e[i]);
        weights = weights && std::isfinite(z0e[i]) && z0e[i] > 0;
      }
    auto f = weights ? models::fit_focal_point(us, zz, ze, kappa) : models::fit_focal_point(us, zz, kappa);
    if (weights && f.chi2_dof > 1.0) {  // scatter beyond the block error bars: inflate (as fit_linear_honest)
      f.h_f_err *= std::sqrt(f.chi2_dof);
      f.u_f_err *= std::sqrt(f.chi2_dof);
    }
    h_f = f.h_f;
    u_f = f.u_f;
    drv.add({"focal-point fit of z0(u*) (z0focalpoint, figZ0): focal height", "H_f/d", f.h_f, f.h_f_err, 0, "", nan, nan,
             wall_mean, "informative (the paper gives no number); chi2/dof = " + fmt(f.chi2_dof)});
    drv.add({"focal-point fit of z0(u*) (z0focalpoint, figZ0): focal velocity", "U_f/sqrt(g d)", f.u_f, f.u_f_err, 0, "",
             nan, nan, wall_mean, "informative; z0 from " + fmt(zz.front()) + " to " + fmt(zz.back()) + " d"});
  } catch (const std::exception& e) {
    drv.add({"focal-point fit of z0(u*) (figZ0)", "H_f/d", nan, 0, 0, "", nan, nan, wall_mean,
             std::string("fit failed: ") + e.what()});
  }
  {
    // Crossing of the u(z) profiles of the lowest and highest Theta above z = 1 d.
    const auto& a = ok.front();
    const auto& b = ok.back();
    const auto za = tr::Point::column(a.fluid_profile, 0), ua = tr::Point::column(a.fluid_profile, 2);
    const auto zb = tr::Point::column(b.fluid_profile, 0), ub2 = tr::Point::column(b.fluid_profile, 2);
    double zc = nan, uc = nan;
    double prev = nan, zprev = nan;
    for (std::size_t j = 0; j < za.size(); ++j) {
      if (za[j] < 1.0) continue;
      const double d = ua[j] - core::interp_linear(zb, ub2, za[j]);
      if (std::isfinite(prev) && prev * d < 0) {
        zc = zprev + (za[j] - zprev) * prev / (prev - d);
        uc = core::interp_linear(za, ua, zc);
        break;
      }
      prev = d;
      zprev = za[j];
    }
    drv.add({"crossing of u(z) at the lowest and highest Theta (figUZ b focal point)", "z/d at crossing", zc, 0, 0, "",
             nan, nan, wall_mean,
             "informative; u there = " + fmt(uc) + " sqrt(g d); focal-point fit of z0: H_f = " + fmt(h_f) + " d, U_f = " +
                 fmt(u_f) + " sqrt(g d); none found means the profiles do not cross above 1 d"});
  }
  std::vector<double> u1;
  for (const auto& p : ok) u1.push_back(tr::at(p.fluid_profile, 0, 2, 1.0));
  drv.add({"saltation: flow speed at z = 1 d barely follows u* (figUZ b inset)", "u(1 d) highest/lowest Theta",
           u1.back() / u1.front(), 0, 0, "", nan, nan, wall_mean,
           "informative; u* ratio over the sweep " + fmt(ustar.back() / ustar.front()) + " (bed load: u(1 d) ~ u*)"});
  {
    // how long each run lasted and why it stopped, and where its averaging began
    std::string per;
    double total = 0;
    for (const auto& p : ok) {
      const auto* why = p.summary.find("stop_reason");
      const auto* w = why ? std::get_if<std::string>(why) : nullptr;
      total += p.get("duration");
      per += (per.empty() ? "" : "; ") + fmt(p.theta) + ": " + fmt(p.get("duration"), 3) + " (" + (w ? *w : "?") +
             ", t_steady " + fmt(p.get("t_steady"), 3) + ")";
    }
    drv.add({"simulated time of the sweep (sum over the runs)", "sqrt(d/g)", total, 0, 0, "", nan, nan, wall_mean,
             "informative; per run (Theta: length, why it stopped, start of the averaging): " + per});
  }
  drv.add({"wall time per run (mean of the sweep)", "s", wall_mean, 0, 0, "", nan, nan, wall_max,
           setup + "; longest " + fmt(wall_max) + " s, total " + fmt(wall_total) + " s"});

  // ---- data files -----------------------------------------------------------
  core::Table sw;
  sw.title = "air sweep (s = 2000, Re = 10): steady-state values per run";
  sw.comments = {setup, "Theta_d (this sweep) = " + core::format_double(theta_d) + " +- " + core::format_double(theta_d_err),
                 "mu_d = " + core::format_double(mu_d) + " +- " + core::format_double(mu_d_err) +
                     ", H_f = " + core::format_double(h_f) + ", U_f = " + core::format_double(u_f)};
  sw.columns = {"Theta[-]",          "sqrt_Theta[-]",   "sqrt_Theta_over_Theta_d[-]", "q_sat[d*sqrt(g*d)]",
                "q_sat_err[d*sqrt(g*d)]", "q_scaled[-]",  "q_scaled_err[-]",            "n[1/d^2]",
                "n_err[1/d^2]",      "u_bar[sqrt(g*d)]", "u_bar_err[sqrt(g*d)]",       "u_bar_scaled[-]",
                "lambda[d]",         "lambda_err[d]",   "u_1d[sqrt(g*d)]",            "u_star[sqrt(g*d)]",
                "z0[d]",             "z0_err[d]",       "Theta_minus_Theta_d[-]",     "u_bar_scaled_err[-]",
                "z_tau_f_eq_tau_d[d]", "wall[s]"};
  sw.comments.push_back("q_scaled = q_sat/(Theta sqrt(s-1)), u_bar_scaled = u_bar/sqrt(s-1), u_1d = u(1 d), "
                        "z_tau_f_eq_tau_d: height where tau_f = tau_d");
  auto fin = [](double v) { return std::isfinite(v) ? v : 0.0; };
  for (std::size_t i = 0; i < ok.size(); ++i) {
    const double sc = th[i] * std::sqrt(s - 1.0);
    sw.rows.push_back({th[i], std::sqrt(th[i]), std::sqrt(th[i] / theta_d), q[i], fin(qe[i]), q[i] / sc, fin(qe[i]) / sc,
                       n[i], fin(ne[i]), ub[i], fin(ube[i]), ub[i] / std::sqrt(s - 1.0), lam[i], fin(lame[i]), u1[i],
                       ustar[i], fin(z0[i]), fin(z0e[i]), th[i] - theta_d, fin(ube[i]) / std::sqrt(s - 1.0), fin(z_tau[i]),
                       ok[i].wall_s});
  }
  drv.write_table("sweep.dat", sw);

  core::Table md;
  md.title = "saltation model curves (models/saltation.hpp, models/roughness.hpp)";
  md.comments = {"fitted: Theta_d, c_f (from n), a_u u_d = mean u-bar, phi_b measured; H_f, U_f from the z0(u*) fit"};
  md.columns = {"Theta[-]",
                "sqrt_Theta[-]",
                "qsatsaltation_fitted_scaled[-]",
                "Theta_minus_Theta_d[-]",
                "nsaltation_fitted[1/d^2]",
                "sqrt_Theta_over_Theta_d[-]",
                "upsaltation_fitted_scaled[-]",
                "u_star[sqrt(g*d)]",
                "z0focalpoint[d]"};
  md.comments.push_back("*_scaled: q / (Theta sqrt(s-1)) and u / sqrt(s-1)");
  for (double t = 0.003; t <= 0.06; t += 0.0005) {
    const double sc = t * std::sqrt(s - 1.0);
    const double qf = model_ok && t > theta_d ? models::qsatsaltation(fitted, t) / sc : 0.0;
    const double nf = model_ok ? models::nsaltation(fitted, t) : 0.0;
    const double uf = model_ok && t >= theta_d ? models::upsaltation(fitted, t) / std::sqrt(s - 1.0) : 0.0;
    const double us = std::sqrt(t * (s - 1.0));
    const double zf = std::isfinite(h_f) && h_f > 0 && std::isfinite(u_f) ? models::z0focalpoint(h_f, u_f, us, kappa) : 0.0;
    md.rows.push_back({t, std::sqrt(t), qf, t - theta_d, nf, std::sqrt(t / theta_d), uf, us, zf});
  }
  drv.write_table("model.dat", md);

  // Water sweep of the sibling driver (same --out parent), for the figures
  // that show both density ratios (fig1, figNU, figUU, figZ0).
  const fs::path water = drv.dir().parent_path() / "transport_water";
  bool have_water = false;
  try {
    if (fs::exists(water / "sweep.dat")) {
      fs::copy_file(water / "sweep.dat", drv.dir() / "water_sweep.dat", fs::copy_options::overwrite_existing);
      have_water = true;
    }
    const fs::path wp = water / "runs" / "theta_0.3" / "transport_profile.dat";
    if (fs::exists(wp)) fs::copy_file(wp, drv.dir() / "water_profile.dat", fs::copy_options::overwrite_existing);
  } catch (const std::exception&) {
    have_water = false;
  }
  const bool have_water_profile = fs::exists(drv.dir() / "water_profile.dat");

  // ---- figures --------------------------------------------------------------
  const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"};
  auto label = [&](const tr::Point& p) { return "({/Symbol Q}/{/Symbol Q}_d)^{1/2} = " + fmt(std::sqrt(p.theta / theta_d), 3); };
  auto per_run = [&](const std::string& file, const std::function<std::string(const tr::Point&)>& using_expr) {
    std::string pl;
    for (std::size_t i = 0; i < ok.size(); ++i)
      pl += (i ? ", \\\n  " : "plot ") + std::string("'") + ok[i].name + "/" + file + "' u " + using_expr(ok[i]) +
            " w l lw 2 lc rgb '" + colors[i % 8] + "' t '" + label(ok[i]) + "'";
    return pl;
  };
  drv.add_figure("figQ_air",
                 "figQ(b): rescaled saturated flux q_sat/(Theta sqrt((s-1) g d^3)) against sqrt(Theta), air (s = 2000); "
                 "line: qsatsaltation with Theta_d = " + fmt(theta_d) + " +- " + fmt(theta_d_err, 2) + " (q linear in Theta, slope " +
                     fmt(q_slope) + " +- " + fmt(q_slope_err, 2) + "), c_f = " + fmt(c_f) + ", a_u u_d = " + fmt(ub_mean) + " fitted",
                 "set xlabel '{/Symbol Q}^{1/2}'\nset ylabel 'q_{sat} / ({/Symbol Q} ((s-1)gd^3)^{1/2})'\nset key bottom right\n"
                 "set xrange [0:0.25]\nset yrange [0:*]\n"
                 "plot 'sweep.dat' u 2:6:7 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', \\\n"
                 "  'model.dat' u 2:($3 > 0 ? $3 : 1/0) w l lw 2 lc rgb 'red' t 'qsatsaltation, fitted'");
  drv.add_figure("figQZ_air", "figQZ(b): flux density theta(z) for several sqrt(Theta/Theta_d), air (z = 0 where phi = phi_b/2)",
                 "set xlabel 'z/d'\nset ylabel '{/Symbol J}(z) [(gd)^{1/2}]'\nset logscale y\nset format y '10^{%L}'\nset xrange [0:200]\nset key top right\n" +
                     per_run("transport_profile.dat", [](const tr::Point&) { return std::string("1:($4 > 0 ? $4 : 1/0)"); }));
  drv.add_figure("figQZ_air_lambda",
                 "figQZ(b) inset: transport-layer thickness lambda against sqrt(Theta/Theta_d), air; paper: ~50 d",
                 "set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'\nset ylabel '{/Symbol l}/d'\nset yrange [0:*]\nset key top left\n"
                 "plot 'sweep.dat' u 3:13:14 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', 50 w l dt 2 lc rgb 'gray' t 'paper: 50 d'");
  drv.add_figure("figTauZ_air",
                 "figTauZ(b): fluid shear stress tau_f/tau_d against z, air, tau_d = Theta_d (s-1) g d with Theta_d of this sweep",
                 "set ylabel 'z/d'\nset xlabel '{/Symbol t}^f/{/Symbol t}_d'\nset logscale y\nset yrange [0.1:1000]\nset xrange [0:*]\nset key top left\n" +
                     per_run("fluid_profile.dat", [&](const tr::Point& p) {
                       return "($5*" + core::format_double(p.theta / theta_d) + "):($1 > 0 ? $1 : 1/0)";
                     }));
  drv.add_figure("figUZ_air",
                 "figUZ(b): flow velocity u(z) for several sqrt(Theta/Theta_d), air; the profiles meet near a focal point "
                 "(focal-point fit of z0: H_f = " + fmt(h_f) + " d, U_f = " + fmt(u_f) + " sqrt(g d))",
                 "set xlabel 'u/(gd)^{1/2}'\nset ylabel 'z/d'\nset logscale y\nset yrange [0.1:1000]\nset xrange [0:200]\nset key top left\n" +
                     per_run("fluid_profile.dat", [](const tr::Point&) { return std::string("3:($1 > 0 ? $1 : 1/0)"); }) +
                     (std::isfinite(h_f) && std::isfinite(u_f)
                          ? ", \\\n  '+' u (" + core::format_double(u_f) + "):(" + core::format_double(h_f) +
                                ") w p pt 3 ps 3 lc rgb 'black' t 'focal point (z0 fit)'"
                          : std::string()));
  drv.add_figure("figUZ_air_inset", "figUZ(b) inset: flow speed at z = 1 d against sqrt(Theta/Theta_d), air",
                 "set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'\nset ylabel 'u(z = 1d)/(gd)^{1/2}'\nset yrange [0:*]\nset key top left\n"
                 "plot 'sweep.dat' u 3:15 w lp pt 7 ps 1.2 lc rgb 'black' t 'sedrans'");
  drv.add_figure("figZ0",
                 "figZ0: roughness z0/d against u*/sqrt(g d); air runs with the focal-point fit z0focalpoint (H_f = " + fmt(h_f) +
                     " d, U_f = " + fmt(u_f) + " sqrt(g d))" + (have_water ? "; water runs of transport_water for comparison" : ""),
                 "set xlabel 'u_*/(gd)^{1/2}'\nset ylabel 'z_0/d'\nset logscale xy\nset key top left\n"
                 "plot 'sweep.dat' u 16:17:18 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'air (s = 2000)', \\\n"
                 "  'model.dat' u 8:($9 > 0 ? $9 : 1/0) w l lw 2 lc rgb 'red' t 'z0focalpoint, fitted'" +
                     std::string(have_water ? ", \\\n  'water_sweep.dat' u 16:20:21 w yerrorbars pt 5 ps 1.2 lc rgb 'blue' t 'water (s = 2)'" : ""));
  drv.add_figure("figNU_air",
                 "figNU: transported grains per unit area n d^2 against Theta - Theta_d; air with nsaltation (mu_d = " + fmt(mu_d) +
                     " +- " + fmt(mu_d_err, 2) + ")" + (have_water ? ", water points of transport_water" : ""),
                 "set xlabel '{/Symbol Q} - {/Symbol Q}_d'\nset ylabel 'n d^2'\nset key top left\nset logscale xy\n"
                 "plot 'sweep.dat' u 19:8:9 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'air (s = 2000)', \\\n"
                 "  'model.dat' u 4:($4 > 0 ? $5 : 1/0) w l lw 2 lc rgb 'red' t 'nsaltation, fitted', \\\n"
                 "  x*6/pi w l dt 2 lc rgb 'gray' t '{/Symbol m}_d = 1'" +
                     std::string(have_water ? ", \\\n  'water_sweep.dat' u 22:8:9 w yerrorbars pt 5 ps 1.2 lc rgb 'blue' t 'water (s = 2)'" : ""));
  drv.add_figure("figUU_air",
                 "figUU: mean grain velocity u-bar/sqrt((s-1) g d) against sqrt(Theta/Theta_d); air with upsaltation (constant, fitted)" +
                     std::string(have_water ? ", water points of transport_water" : ""),
                 "set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'\nset ylabel 'u^p/((s-1)gd)^{1/2}'\nset key top left\nset xrange [1:*]\nset yrange [0:*]\n"
                 "plot 'sweep.dat' u 3:12:20 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'air (s = 2000)', \\\n"
                 "  'model.dat' u 6:($7 > 0 ? $7 : 1/0) w l lw 2 lc rgb 'red' t 'upsaltation, fitted'" +
                     std::string(have_water ? ", \\\n  'water_sweep.dat' u 3:12:($11/1.0) w yerrorbars pt 5 ps 1.2 lc rgb 'blue' t 'water (s = 2)'" : ""));
  std::size_t ia = 0;
  for (std::size_t i = 0; i < ok.size(); ++i)
    if (std::fabs(ok[i].theta - 0.02) < std::fabs(ok[ia].theta - 0.02)) ia = i;
  drv.add_figure("fig1_air",
                 "fig1: flux density theta(z) (thick) and volume fraction phi(z) (thin), air at Theta = " +
                     core::format_double(ok[ia].theta) + " (dashed)" +
                     (have_water_profile ? "; water at Theta = 0.3 of transport_water (solid)" : ""),
                 "set ylabel 'z/d'\nset logscale x\nset yrange [-2:150]\nset key top right\n"
                 "set xlabel '{/Symbol J}(z) [(gd)^{1/2}], {/Symbol f}(z)'\nset xrange [1e-6:2]\nset format x '10^{%L}'\n"
                 "plot '" + ok[ia].name + "/transport_profile.dat' u ($4 > 0 ? $4 : 1/0):1 w l lw 3 dt 2 lc rgb 'red' t '{/Symbol J}, air', \\\n"
                 "  '' u ($2 > 0 ? $2 : 1/0):1 w l lw 1 dt 2 lc rgb 'red' t '{/Symbol f}, air'" +
                     std::string(have_water_profile ? ", \\\n  'water_profile.dat' u ($4 > 0 ? $4 : 1/0):1 w l lw 3 lc rgb 'blue' t '{/Symbol J}, water', \\\n"
                                                      "  '' u ($2 > 0 ? $2 : 1/0):1 w l lw 1 lc rgb 'blue' t '{/Symbol f}, water'" : ""));
  return drv.finish();
}
