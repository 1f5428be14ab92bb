// Claims (paper, sections "Saturated transport" and "Interpretation", water,
// s = rho_p/rho_f = 2, Re = 10): a Theta sweep of steady bed-load transport
// regenerates figQ(a), figQZ(a), figTauZ(a), figUZ(a), figNU, figUU,
// fig_hydro, fig1 (water curve) and figExt, each against the bed-load model
// of models/bedload.hpp with its parameters fitted to the runs:
//   Theta_d ~ 0.12 from q^{2/3} linear in Theta (fit_threshold),
//   mu_d ~ 1 from n = (Theta - Theta_d)/((pi/6) mu_d) (nbedload),
//   mu_s ~ 6 mu_d from u-bar = u_d (sqrt(Theta/Theta_d) - sqrt(mu_d/mu_s)) (upbedload, ud),
//   q_sat/Theta rising like Theta^{1/2} (qsatbedload),
//   lambda from ~d/2 to ~d (figQZ inset), T_ex ~ 70 sqrt(d/g) (figExt),
//   and the momentum balance tau_f + tau_p = rho_f u*^2 in the transport layer.
// Every value is measured on the runs; paper numbers appear only as the
// reference / paper_value of a row.
//
// Tiers: quick (default) 6 Theta values, L = 100 d, 1500 grains, 250 sqrt(d/g)
// each (about 40 s per run on one core); full: 8 values, the paper's
// L = 1000 d, 15000 grains, 1000 sqrt(d/g).
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "driver.hpp"
#include "models/bedload.hpp"
#include "models/fits.hpp"
#include "models/paper_consistency.hpp"
#include "scene/schema.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
namespace tr = sedrans::validation::transport;
using validation::fmt;


int main(int argc, char** argv) {
  validation::Driver drv("transport_water", argc, argv, true);
  const double nan = tr::kNaN;
  const double s = 2.0;
  const std::string scene_file = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml";
  const bool full = drv.full();
  const std::vector<double> thetas = full ? std::vector<double>{0.14, 0.17, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5}
                                          : std::vector<double>{0.15, 0.2, 0.25, 0.3, 0.4, 0.5};
  const double duration = full ? 1000.0 : 250.0;
  // The exchange ensemble is taken once the flux is steady (bed-load
  // transients last a few 10 sqrt(d/g) here), leaving most of the run to
  // follow the decay of n_t.
  const double t_exchange = full ? 200.0 : 60.0;
  const auto ts = tr::tier_setup(drv, duration, {"transport.exchange_start=" + core::format_double(t_exchange)});
  const auto& ov = ts.overrides;
  const std::string& setup = ts.description;

  // ---- run the sweep -------------------------------------------------------
  const auto sweep = tr::run_sweep(drv, scene_file, thetas, ov, tr::reuse_runs(argc, argv));
  const auto& ok = sweep.ok;
  const double wall_total = sweep.wall_total, wall_max = sweep.wall_max, wall_mean = sweep.wall_mean;
  if (ok.size() < 3) {
    drv.add({"at least 3 completed runs for the fits", "runs", static_cast<double>(ok.size()), 0, 3, "sweep", nan, 0,
             wall_total, setup});
    return drv.finish();
  }

  const tr::SweepColumns cols(ok);
  const auto& [th, q, qe, n, ne, ub, ube, lam, lame, ustar, phib, z0, z0e] = cols;  // z0: not used here
  double phi_b = 0;
  for (double v : phib) phi_b += v;
  phi_b /= static_cast<double>(phib.size());
  int n_steady = 0;
  for (const auto& p : ok) n_steady += p.get("steady") > 0.5 ? 1 : 0;
  drv.add({"runs with a detected steady state (water sweep)", "steady runs / runs", static_cast<double>(n_steady), 0,
           static_cast<double>(ok.size()), "diagnostics steady-state test", nan, nan, wall_mean,
           setup + "; a run without one averages its last half"});

  // ---- Theta_d: q^{2/3} linear in Theta (bed load, figQ a) -----------------
  // Tolerance 20 % (decided one error bar from its bound): the paper gives Theta_d ~ 0.12 to one or two
  // figures from its own extrapolation (a 0.01-0.02 reading error), on a
  // 1000 d bed; the quick tier's 100 d bed and a different random packing
  // move the threshold by some per cent.
  const auto thr = tr::add_threshold_rows(drv, "dynamic threshold from q_sat^{2/3} linear in Theta (figQ a)",
                                          models::ThresholdFitMethod::q_two_thirds, th, q, qe, 0.12, 0.2, wall_mean, setup);
  const double theta_d = thr.theta_d, theta_d_err = thr.theta_d_err;
  const bool have_theta_d = thr.fitted;

  // ---- mu_d from n linear in Theta - Theta_d (figNU) ------------------------
  double mu_d = nan, mu_d_err = nan;
  try {
    const auto f = tr::fit_linear_honest(th, n, ne);
    mu_d = 6.0 / (std::numbers::pi * f.slope);
    mu_d_err = mu_d * f.slope_err / std::fabs(f.slope);
    // Tolerance 30 %: the paper quotes mu_d "~ 1" (one figure) for
    // both regimes.
    drv.add({"effective friction mu_d from n = (Theta - Theta_d)/((pi/6) mu_d) (nbedload, figNU)", "mu_d", mu_d,
             mu_d_err, 1.0, "paper, section Number of transported grains", 1.0,
             tr::claim_tolerance(0.3), wall_mean,
             "slope of n against Theta: " + fmt(f.slope) + " +- " + fmt(f.slope_err) + " /d^2, chi2/dof = " + fmt(f.chi2_dof)});
    const double th_n = -f.intercept / f.slope;
    const double th_n_err = std::sqrt(std::pow(f.intercept_err / f.slope, 2) +
                                      std::pow(f.intercept * f.slope_err / (f.slope * f.slope), 2) -
                                      2.0 * f.intercept / std::pow(f.slope, 3) * f.cov_intercept_slope);
    drv.add({"zero of n(Theta) against the flux threshold (the model has one Theta_d)", "Theta at n = 0", th_n,
             th_n_err, theta_d, "Theta_d from the flux (this sweep)", nan, nan, wall_mean,
             "informative: the paper gives no separate number"});
  } catch (const std::exception& e) {
    drv.add({"effective friction mu_d (figNU)", "mu_d", nan, 0, 1.0, "paper", 1.0, 0.3, wall_mean,
             std::string("fit failed: ") + e.what()});
  }

  // ---- mu_s from u-bar (upbedload with ud, figUU) ------------------------
  // The paper: "fitting the grain density and the mean grain velocity to the
  // simple model of bed load, one can extract mu_d and mu_s". mu_d comes
  // from n (above); with it, upbedload + ud is
  //   u-bar = A (sqrt(mu_s) sqrt(Theta/Theta_d) - sqrt(mu_d)),  A = sqrt(4 (s-1)/(3 C_d^inf)),
  // linear in p = sqrt(mu_s): a one-parameter weighted least-squares fit.
  double mu_s = nan, mu_s_err = nan;
  const double cd_inf = scene::load_scene(scene_file).real("coupling", "cd_inf");  // the runs' C_d^inf (CdofR)
  const double a_ud = std::sqrt(4.0 * (s - 1.0) / (3.0 * cd_inf));
  std::vector<double> x_ratio;
  for (double t : th) x_ratio.push_back(std::sqrt(t / theta_d));
  if (std::isfinite(mu_d) && mu_d > 0) {
    double sxx = 0, sxy = 0, sx = 0;
    for (std::size_t i = 0; i < th.size(); ++i) {
      const double w = std::isfinite(ube[i]) && ube[i] > 0 ? 1.0 / (ube[i] * ube[i]) : 1.0;
      const double xa = a_ud * x_ratio[i];
      sxx += w * xa * xa;
      sxy += w * xa * (ub[i] + a_ud * std::sqrt(mu_d));
      sx += w * x_ratio[i];
    }
    const double pfit = sxy / sxx;
    double chi2 = 0;
    for (std::size_t i = 0; i < th.size(); ++i) {
      const double w = std::isfinite(ube[i]) && ube[i] > 0 ? 1.0 / (ube[i] * ube[i]) : 1.0;
      chi2 += w * std::pow(ub[i] - a_ud * (pfit * x_ratio[i] - std::sqrt(mu_d)), 2);
    }
    const double chi2_dof = chi2 / static_cast<double>(th.size() - 1);
    // statistical error of p (inflated by the scatter, as fit_linear_honest)
    // and the propagated error of mu_d: dp/d sqrt(mu_d) = sum w x / sum w A x^2.
    const double sp_stat = std::sqrt(std::max(1.0, chi2_dof) / sxx);
    const double sp_mud = (sx * a_ud * a_ud / sxx) * mu_d_err / (2.0 * std::sqrt(mu_d)) / a_ud;
    const double sp = std::sqrt(sp_stat * sp_stat + sp_mud * sp_mud);
    mu_s = pfit * pfit;
    mu_s_err = 2.0 * std::fabs(pfit) * sp;
    drv.add({"static friction mu_s, one-parameter fit of upbedload + ud to u-bar (mu_d from figNU, figUU)", "mu_s",
             mu_s, mu_s_err, 0, "", 6.0, nan, wall_mean,
             "informative (the paper gives mu_s/mu_d); u_d = " + fmt(models::ud(mu_s, cd_inf, s)) +
                 " sqrt(g d), C_d^inf = " + fmt(cd_inf) + ", chi2/dof = " + fmt(chi2_dof)});
    const double ratio = mu_s / mu_d;
    // errors of mu_s and mu_d are positively correlated through mu_d's
    // share in mu_s; adding them in quadrature overstates the error a little.
    const double ratio_err = ratio * std::sqrt(std::pow(mu_s_err / mu_s, 2) + std::pow(mu_d_err / mu_d, 2));
    // Tolerance 50 % (decided one error bar from its bound): the paper says "~ 6 times"; mu_s enters as
    // the square of a fitted velocity scale, so its reading is loose.
    // This form imposes (ud) with C_d^inf, so mu_s is set by the grain
    // velocity at threshold: u_th = A (sqrt(mu_s) - sqrt(mu_d)). The paper's
    // own mu_d = 1, mu_s = 6 and C_d^inf = 0.5 give u_th = 2.37 sqrt((s-1)gd)
    // in that form, against its text's "slightly smaller than unity"
    // (models/paper_consistency.hpp, driver paper_open): mu_s = 6 mu_d can
    // not have come from this form, so a disagreement here is explained; the
    // free line below is the reading to compare.
    validation::Row forced{"mu_s / mu_d from the fits of n (figNU) and u-bar (figUU), forced form (ud with C_d^inf)",
                           "mu_s/mu_d", ratio, ratio_err, 6.0, "paper, section Number of transported grains", 6.0,
                           tr::claim_tolerance(0.5), wall_mean,
                           "Theta_d of this sweep used in sqrt(Theta/Theta_d); with the paper's stated threshold "
                           "velocity (prefactor 1) this form gives mu_s/mu_d = " +
                               fmt(models::mu_s_for_threshold_prefactor(1.0, 1.0, cd_inf)) + " at mu_d = 1"};
    forced.explained =
        "this form ties mu_s to the grain velocity at threshold through (ud) with C_d^inf = 0.5, where the paper's own "
        "mu_d = 1, mu_s = 6 mu_d give 2.37 sqrt((s-1)gd) against its text's 'slightly smaller than unity': the paper's "
        "6 cannot come from this form (evidence: paper_open, models/paper_consistency.hpp); compare the free line";
    drv.add(forced);
  }
  try {
    // The two readings of a free straight line u-bar = b x + a (informative):
    // slope b = u_d gives mu_s = 3 C_d b^2/(4 (s-1)); intercept a = -u_d
    // sqrt(mu_d/mu_s) gives mu_s/mu_d = (b/a)^2 without figNU.
    const auto f = tr::fit_linear_honest(x_ratio, ub, ube);
    const double ms = 3.0 * cd_inf * f.slope * f.slope / (4.0 * (s - 1.0));
    drv.add({"mu_s / mu_d with mu_s from the slope of a free line u-bar(sqrt(Theta/Theta_d)) alone", "mu_s(slope)/mu_d",
             ms / mu_d, 0, 0, "", 6.0, nan, wall_mean,
             "informative; slope u_d = " + fmt(f.slope) + " +- " + fmt(f.slope_err) + " sqrt(g d) (paper parameters: " +
                 fmt(models::ud(6.0, cd_inf, s)) + ")"});
    // (b/a)^2 = 1/c^2 with c = -a/b = sqrt(mu_d/mu_s), the line's own
    // parameter (its ratio is well conditioned where (b/a)^2 is not, as a
    // -> 0). Statistical error of c from a, b and their covariance; as a
    // systematic error, the spread of c over the sub-ranges of the sweep
    // (contiguous windows of at least half the points, at least 4): the
    // line is straight only in the model. Both propagated to (b/a)^2.
    const double ratio_free = f.intercept < 0 ? std::pow(f.slope / f.intercept, 2) : nan;
    const double c_full = -f.intercept / f.slope;
    const double c_rel_var = std::pow(f.slope_err / f.slope, 2) + std::pow(f.intercept_err / f.intercept, 2) -
                             2.0 * f.cov_intercept_slope / (f.slope * f.intercept);
    const double c_stat = std::fabs(c_full) * std::sqrt(std::max(0.0, c_rel_var));
    std::vector<double> windows;
    const std::size_t npts = x_ratio.size(), wmin = std::max<std::size_t>(4, (npts + 1) / 2);
    for (std::size_t len = wmin; len < npts; ++len)
      for (std::size_t i0 = 0; i0 + len <= npts; ++i0) {
        try {
          const std::vector<double> xs(x_ratio.begin() + i0, x_ratio.begin() + i0 + len),
              ys(ub.begin() + i0, ub.begin() + i0 + len), es(ube.begin() + i0, ube.begin() + i0 + len);
          const auto g = tr::fit_linear_honest(xs, ys, es);
          windows.push_back(-g.intercept / g.slope);
        } catch (const std::exception&) {
        }
      }
    double c_sys = 0, wlo = nan, whi = nan;
    if (windows.size() >= 2) {
      double m = 0;
      for (double v : windows) m += v;
      m /= static_cast<double>(windows.size());
      for (double v : windows) c_sys += (v - m) * (v - m);
      c_sys = std::sqrt(c_sys / static_cast<double>(windows.size() - 1));
      const auto [mn, mx] = std::minmax_element(windows.begin(), windows.end());
      wlo = *mx > 0 ? 1.0 / (*mx * *mx) : nan;  // largest c: smallest ratio
      whi = *mn > 0 ? 1.0 / (*mn * *mn) : nan;
    }
    const double stat_err = 2.0 * ratio_free * c_stat / c_full, sys_err = 2.0 * ratio_free * c_sys / c_full;
    const double free_err = std::hypot(stat_err, sys_err);
    // Tolerance 50 % (decided one error bar from its bound), as the forced form: the paper's "~ 6 times".
    drv.add({"mu_s / mu_d from slope and intercept of a free line u-bar(sqrt(Theta/Theta_d)) alone (figUU)", "(b/a)^2",
             ratio_free, free_err, 6.0, "paper, section Number of transported grains", 6.0,
             std::isfinite(free_err) ? tr::claim_tolerance(0.5) : nan, wall_mean,
             "intercept a = " + fmt(f.intercept) + " +- " + fmt(f.intercept_err) + " sqrt(g d) (must be < 0); error bar: "
             "statistical " + fmt(stat_err, 2) + " (from the line's a, b and their covariance) and systematic " + fmt(sys_err, 2) +
             " (spread of sqrt(mu_d/mu_s) = -a/b over " + std::to_string(windows.size()) + " sub-ranges of at least " +
             std::to_string(wmin) + " points: (b/a)^2 from " + fmt(wlo) + " to " + fmt(whi) + ") in quadrature"});
  } catch (const std::exception& e) {
    drv.add({"free line u-bar(sqrt(Theta/Theta_d))", "slope", nan, 0, 0, "", nan, nan, wall_mean, e.what()});
  }

  // ---- qsatbedload with the fitted parameters (figQ a) --------------------
  models::BedloadParams fitted;
  fitted.mu_s = mu_s;
  fitted.mu_d = mu_d;
  fitted.theta_d = theta_d;
  fitted.phi_b = phi_b;
  fitted.cd_inf = cd_inf;
  fitted.s = s;
  const models::BedloadParams paper = models::paper_water_bedload();
  const bool model_ok = std::isfinite(mu_s) && std::isfinite(mu_d) && mu_s > 0 && mu_d > 0 && have_theta_d;
  {
    double ss = 0;
    for (std::size_t i = 0; i < th.size(); ++i) {
      const double m = model_ok && th[i] > theta_d ? models::qsatbedload(fitted, th[i]) : 0.0;
      const double r = m > 0 ? (q[i] - m) / m : 1.0;
      ss += r * r;
    }
    const double rms = std::sqrt(ss / th.size());
    // Informative: with Theta_d, mu_d, mu_s fitted to n and u-bar of these
    // runs, qsatbedload is (qsatnup) of the fitted n and u-bar lines, and
    // q = (pi/6) n u-bar / phi_b holds by definition (defnumn, defnumup), so
    // the deviation measures how straight the n and u-bar lines are, not the
    // model. The model is tested with the paper's parameters below.
    drv.add({"q_sat against qsatbedload with the fitted Theta_d, mu_d, mu_s and measured phi_b (figQ a)",
             "rms relative deviation", rms, 0, 0, "models::qsatbedload (fitted parameters)", nan, nan, wall_mean,
             "informative: the fitted model is the product of the fitted n and u-bar lines (q = (pi/6) n u-bar / "
             "phi_b by definition), so this measures the fits' linearity; phi_b = " + fmt(phi_b) + " (mean of the runs)",
             true});
  }
  // q_sat ~ Theta^b over the upper half of the sweep; the model's own local
  // exponent over the same Theta (paper parameters) is the reference: it
  // tends to 3/2 (q/Theta ~ Theta^{1/2}) only for Theta >> Theta_d.
  {
    std::vector<double> xu, yu, ym;
    for (std::size_t i = 0; i < th.size(); ++i)
      if (th[i] >= 0.25) {
        xu.push_back(th[i]);
        yu.push_back(q[i]);
        ym.push_back(models::qsatbedload(paper, th[i]));
      }
    const auto [b, be] = tr::log_slope(xu, yu);
    const auto [bm, bme] = tr::log_slope(xu, ym);
    (void)bme;
    // Tolerance 15 % on the exponent: tells Theta^{3/2}-type growth
    // (model ~ 1.8-2 here) from Theta^1 (saltation).
    drv.add({"q_sat ~ Theta^b for Theta >= 0.25 (q_sat/Theta rising like Theta^{b-1}, figQ a)", "b", b, be, bm,
             "qsatbedload (paper parameters) at the same Theta", 1.5, tr::claim_tolerance(0.15), wall_mean,
             "paper_value 1.5 is the asymptote Theta >> Theta_d"});
  }

  // ---- transport layer thickness lambda (figQZ a inset) -------------------
  {
    const auto lo = std::min_element(th.begin(), th.end()) - th.begin();
    const auto hi = std::max_element(th.begin(), th.end()) - th.begin();
    // Tolerance 50 % (decided one error bar from its bound): the paper reads "from ~ d/2 to ~ d" off an inset.
    drv.add({"transport-layer thickness at the lowest Theta = " + core::format_double(th[lo]) + " (figQZ a inset)",
             "lambda/d", lam[lo], lame[lo], 0.5, "paper, section Transport layer", 0.5,
             tr::claim_tolerance(0.5), ok[lo].wall_s,
             "sqrt(Theta/Theta_d) = " + fmt(std::sqrt(th[lo] / theta_d))});
    drv.add({"transport-layer thickness at the highest Theta = " + core::format_double(th[hi]) + " (figQZ a inset)",
             "lambda/d", lam[hi], lame[hi], 1.0, "paper, section Transport layer", 1.0,
             tr::claim_tolerance(0.5), ok[hi].wall_s,
             "sqrt(Theta/Theta_d) = " + fmt(std::sqrt(th[hi] / theta_d))});
  }

  // ---- momentum balance tau_f + tau_p = rho_f u*^2 ------------------------
  tr::add_momentum_balance(drv, ok, wall_mean);

  // ---- figTauZ(a): tau_f reaches tau_d at the bed surface -----------------
  // The bed-load model saturates when tau^p = rho_f u*^2 - tau_d at the
  // surface of the static bed, i.e. tau_f(z = 0) = tau_d (paper, "Grain
  // feedback on the flow": the profiles "converge to the threshold value
  // very close to the surface"). Per run tau_f(0)/tau_d = tau_f(0)[rho_f u*^2]
  // Theta/Theta_d (z = 0 where phi = phi_b/2); the claim is on the mean
  // over the sweep, its error bar the standard error of the runs' values
  // (their spread includes what the surface's definition leaves open).
  // Tolerance 25 % (decided one error bar from its bound): the paper reads it off a figure, and the
  // surface z = 0 is one convention among several for a rough bed.
  if (have_theta_d) {
    std::vector<double> ratio_0;
    std::string per;
    for (const auto& p : ok) {
      if (p.fluid_profile.empty()) continue;
      const double r = tr::at(p.fluid_profile, 0, 4, 0.0) * p.theta / theta_d;
      if (!std::isfinite(r)) continue;
      ratio_0.push_back(r);
      per += (per.empty() ? "" : ", ") + fmt(std::sqrt(p.theta / theta_d)) + ": " + fmt(r);
    }
    const auto me = validation::mean_err(ratio_0);
    if (ratio_0.size() >= 2)
      drv.add({"fluid stress at the bed surface equals the threshold, tau_f(z = 0) = tau_d (figTauZ a)",
               "tau_f(0)/tau_d, mean over the sweep", me.mean, me.err, 1.0,
               "bed-load saturation (tau^p = rho_f u*^2 - tau_d at the surface)", 1.0,
               tr::claim_tolerance(0.25), wall_mean,
               "per run, sqrt(Theta/Theta_d): tau_f(0)/tau_d = " + per + "; z = 0 where phi = phi_b/2"});
  }

  // ---- exchange time (figExt) ----------------------------------------------
  std::vector<double> ratio_inf;
  {
    // A fit measures T_ex only when the decay is seen: T_ex shorter than the
    // observation window (duration - t_E) and n_inf >= 0; other fits are
    // listed but not averaged.
    const double window = duration - t_exchange;
    std::vector<double> good;
    std::string per, dropped;
    for (const auto& p : ok) {
      const double t = p.get("T_ex"), e = p.get("T_ex_err"), ni = p.get("n_t_inf");
      per += (per.empty() ? "" : ", ") + fmt(std::sqrt(p.theta)) + ": " + fmt(t) + " +- " + fmt(e, 2);
      if (!std::isfinite(t)) { dropped += (dropped.empty() ? "" : ", ") + core::format_double(p.theta) + " (no fit)"; continue; }
      if (t > window || !(ni >= 0)) {
        dropped += (dropped.empty() ? "" : ", ") + core::format_double(p.theta) + " (T_ex > window or n_inf < 0)";
        continue;
      }
      good.push_back(t);
    }
    double mean = 0, var = 0;
    for (double t : good) mean += t;
    const int c = static_cast<int>(good.size());
    if (c > 0) mean /= c;
    for (double t : good) var += (t - mean) * (t - mean);
    // Error: the scatter between runs (larger than the single-fit errors).
    const double sem = c > 1 ? std::sqrt(var / (c - 1) / c) : nan;
    // Tolerance 50 % (decided one error bar from its bound): "T_ex roughly constant, mean ~ 70 sqrt(d/g)"
    // read off figExt(c); the quick tier follows n_t for only ~2-3 T_ex.
    drv.add({"exchange time T_ex, mean over the sweep (ExpoDecaynt fit, figExt c)", "T_ex [sqrt(d/g)]",
             c ? mean : nan, sem, 70.0, "paper, section Exchange time", 70.0, tr::claim_tolerance(0.5),
             wall_mean,
             std::to_string(c) + " runs averaged; per sqrt(Theta): " + per + (dropped.empty() ? "" : "; not averaged: " + dropped) +
                 "; ensemble from t_E = " + core::format_double(t_exchange) + " sqrt(d/g), window " + core::format_double(window)});
    for (const auto& p : ok) {  // the same fits as averaged for T_ex
      const double n0 = p.get("n_t0"), ni = p.get("n_t_inf"), t = p.get("T_ex");
      const bool seen = std::isfinite(t) && t <= window && ni >= 0;
      ratio_inf.push_back(seen && std::isfinite(n0) && n0 > 0 ? ni / n0 : nan);
    }
    std::string per_r;
    for (std::size_t i = 0; i < ok.size(); ++i)
      per_r += (i ? ", " : "") + fmt(std::sqrt(ok[i].theta)) + ": " + fmt(ratio_inf[i]);
    double mr = 0;
    int cr = 0;
    for (double r : ratio_inf)
      if (std::isfinite(r)) { mr += r; ++cr; }
    drv.add({"re-entrained fraction n_inf/n_0 (figExt b), mean over the sweep", "n_inf/n_0", cr ? mr / cr : nan, 0, 0,
             "", nan, nan, wall_mean, "informative (paper: weak dependence on sqrt(Theta), -> 0 at threshold); fits as for T_ex; per sqrt(Theta): " + per_r});
  }

  // ---- u at the point of maximum transport (figUZ a inset) ----------------
  std::vector<double> u1;
  for (const auto& p : ok) u1.push_back(tr::at(p.fluid_profile, 0, 2, 1.0));
  try {
    // u ~ c u*: least squares through the origin and the fit with intercept.
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < u1.size(); ++i) { sxy += ustar[i] * u1[i]; sxx += ustar[i] * ustar[i]; }
    const double c = sxy / sxx;
    double ss = 0;
    for (std::size_t i = 0; i < u1.size(); ++i) ss += std::pow((u1[i] - c * ustar[i]) / (c * ustar[i]), 2);
    const auto f = models::fit_linear(ustar, u1);
    drv.add({"bed load: flow speed at z = 1 d proportional to u* (figUZ a inset)", "u(1 d)/u*", c, 0, 0, "", nan, nan,
             wall_mean,
             "informative (paper: dashed fit u ~ u*); rms relative deviation from c u*: " + fmt(std::sqrt(ss / u1.size())) +
                 "; free fit intercept " + fmt(f.intercept) + " +- " + fmt(f.intercept_err) + " sqrt(g d)"});
  } catch (const std::exception& e) {
    drv.add({"bed load: flow speed at z = 1 d proportional to u*", "u(1 d)/u*", nan, 0, 0, "", nan, nan, wall_mean, e.what()});
  }
  {
    std::string per;
    double z0max = 0;
    for (std::size_t i = 0; i < ok.size(); ++i) {
      per += (i ? ", " : "") + fmt(ok[i].get("z0"));
      z0max = std::max(z0max, ok[i].get("z0"));
    }
    drv.add({"bed load: roughness z0 stays well below d", "max z0/d", z0max, 0, 0, "", nan, nan, wall_mean,
             "informative (figZ0, paper: z0 substantially smaller than d); per run: " + per});
  }
  drv.add({"wall time per run (mean of the sweep)", "s", wall_mean, 0, 0, "", nan, nan, wall_max,
           setup + "; longest " + fmt(wall_max) + " s, total " + fmt(wall_total) + " s"});

  // ---- data files -----------------------------------------------------------
  core::Table sw;
  sw.title = "water sweep (s = 2, Re = 10): steady-state values per run";
  sw.comments = {setup, "Theta_d (this sweep) = " + core::format_double(theta_d) + " +- " + core::format_double(theta_d_err),
                 "mu_d = " + core::format_double(mu_d) + " +- " + core::format_double(mu_d_err) + ", mu_s = " +
                     core::format_double(mu_s) + " +- " + core::format_double(mu_s_err) + ", phi_b = " + core::format_double(phi_b)};
  sw.columns = {"Theta[-]",          "sqrt_Theta[-]",   "sqrt_Theta_over_Theta_d[-]", "q_sat[d*sqrt(g*d)]",
                "q_sat_err[d*sqrt(g*d)]", "q_scaled[-]",  "q_scaled_err[-]",            "n[1/d^2]",
                "n_err[1/d^2]",      "u_bar[sqrt(g*d)]", "u_bar_err[sqrt(g*d)]",       "u_bar_scaled[-]",
                "lambda[d]",         "lambda_err[d]",   "u_1d[sqrt(g*d)]",            "u_star[sqrt(g*d)]",
                "T_ex[sqrt(d/g)]",   "T_ex_err[sqrt(d/g)]", "n_inf_over_n_0[-]",      "z0[d]",
                "z0_err[d]",         "Theta_minus_Theta_d[-]", "wall[s]",             "T_ex_averaged[0/1]"};
  sw.comments.push_back("q_scaled = q_sat/(Theta sqrt(s-1)), u_bar_scaled = u_bar/sqrt(s-1), u_1d = u(1 d), all in the units above");
  auto fin = [](double v) { return std::isfinite(v) ? v : 0.0; };
  for (std::size_t i = 0; i < ok.size(); ++i) {
    const double sc = th[i] * std::sqrt(s - 1.0);
    sw.rows.push_back({th[i], std::sqrt(th[i]), std::sqrt(th[i] / theta_d), q[i], fin(qe[i]), q[i] / sc, fin(qe[i]) / sc,
                       n[i], fin(ne[i]), ub[i], fin(ube[i]), ub[i] / std::sqrt(s - 1.0), lam[i], fin(lame[i]), u1[i],
                       ustar[i], fin(ok[i].get("T_ex")), fin(ok[i].get("T_ex_err")), fin(ratio_inf[i]), fin(ok[i].get("z0")),
                       fin(ok[i].get("z0_err")), th[i] - theta_d, ok[i].wall_s, std::isfinite(ratio_inf[i]) ? 1.0 : 0.0});
  }
  drv.write_table("sweep.dat", sw);

  core::Table md;
  md.title = "bed-load model curves (models/bedload.hpp) against Theta";
  md.comments = {"fitted: Theta_d, mu_d, mu_s of this sweep, phi_b measured; paper: mu_s = 6, mu_d = 1, Theta_d = 0.12, phi_b = 0.6"};
  md.columns = {"Theta[-]",
                "sqrt_Theta[-]",
                "qsatbedload_fitted_scaled[-]",
                "qsatbedload_paper_scaled[-]",
                "sqrt_Theta_over_Theta_d_fitted[-]",
                "upbedload_fitted_scaled[-]",
                "sqrt_Theta_over_0_12[-]",
                "upbedload_paper_scaled[-]",
                "Theta_minus_Theta_d_fitted[-]",
                "nbedload_fitted[1/d^2]",
                "nbedload_paper[1/d^2]",
                "Theta_minus_0_12[-]",
                "u_1d_fit[sqrt(g*d)]"};
  md.comments.push_back("*_scaled: q / (Theta sqrt(s-1)) and u / sqrt(s-1); u_1d_fit: c u_* fitted to u(1 d)");
  double cfit = 0;
  {
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < u1.size(); ++i) { sxy += ustar[i] * u1[i]; sxx += ustar[i] * ustar[i]; }
    cfit = sxy / sxx;
  }
  for (double t = 0.1; t <= (full ? 0.55 : 0.55); t += 0.005) {
    const double sc = t * std::sqrt(s - 1.0);
    const double qf = model_ok && t > theta_d ? models::qsatbedload(fitted, t) / sc : 0.0;
    const double qp = t > paper.theta_d ? models::qsatbedload(paper, t) / sc : 0.0;
    const double uf = model_ok && t >= theta_d ? models::upbedload(fitted, t) / std::sqrt(s - 1.0) : 0.0;
    const double up = t >= paper.theta_d ? models::upbedload(paper, t) / std::sqrt(s - 1.0) : 0.0;
    const double nf = model_ok ? models::nbedload(fitted, t) : 0.0;
    md.rows.push_back({t, std::sqrt(t), qf, qp, std::sqrt(t / theta_d), uf, std::sqrt(t / 0.12), up, t - theta_d, nf,
                       models::nbedload(paper, t), t - 0.12, cfit * std::sqrt(t * (s - 1.0))});
  }
  drv.write_table("model.dat", md);

  // ---- figures --------------------------------------------------------------
  const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"};
  auto label = [&](const tr::Point& p) { return "({/Symbol Q}/{/Symbol Q}_d)^{1/2} = " + fmt(std::sqrt(p.theta / theta_d), 3); };
  auto per_run = [&](const std::string& file, const std::function<std::string(const tr::Point&)>& using_expr) {
    std::string pl;
    for (std::size_t i = 0; i < ok.size(); ++i) {
      pl += (i ? ", \\\n  " : "plot ") + std::string("'") + ok[i].name + "/" + file + "' u " + using_expr(ok[i]) +
            " w l lw 2 lc rgb '" + colors[i % 8] + "' t '" + label(ok[i]) + "'";
    }
    return pl;
  };
  const std::string tdl = "{/Symbol Q}_d = " + fmt(theta_d) + " +- " + fmt(theta_d_err, 2);
  drv.add_figure("figQ_water",
                 "figQ(a): rescaled saturated flux q_sat/(Theta sqrt((s-1) g d^3)) against sqrt(Theta), water (s = 2); "
                 "line: qsatbedload with Theta_d = " + fmt(theta_d) + " +- " + fmt(theta_d_err, 2) + ", mu_d = " + fmt(mu_d) +
                     " +- " + fmt(mu_d_err, 2) + ", mu_s = " + fmt(mu_s) + " +- " + fmt(mu_s_err, 2) + " fitted to the runs; dashed: paper parameters",
                 "set xlabel '{/Symbol Q}^{1/2}'\nset ylabel 'q_{sat} / ({/Symbol Q} ((s-1)gd^3)^{1/2})'\nset key top left\n"
                 "set xrange [0.3:0.75]\nset yrange [0:*]\n"
                 "plot 'sweep.dat' u 2:6:7 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans, " + tdl + "', \\\n"
                 "  'model.dat' u 2:($3 > 0 ? $3 : 1/0) w l lw 2 lc rgb 'red' t 'qsatbedload, fitted', \\\n"
                 "  'model.dat' u 2:($4 > 0 ? $4 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t 'qsatbedload, paper parameters'");
  drv.add_figure("figQZ_water",
                 "figQZ(a): flux density theta(z) for several sqrt(Theta/Theta_d), water (z = 0 where phi = phi_b/2)",
                 "set xlabel 'z/d'\nset ylabel '{/Symbol J}(z) [(gd)^{1/2}]'\nset xrange [-3:5]\nset key top right\n" +
                     per_run("transport_profile.dat", [](const tr::Point&) { return std::string("1:4"); }));
  drv.add_figure("figQZ_water_lambda",
                 "figQZ(a) inset: transport-layer thickness lambda against sqrt(Theta/Theta_d), water; paper: from ~d/2 to ~d",
                 "set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'\nset ylabel '{/Symbol l}/d'\nset yrange [0:1.5]\nset key top left\n"
                 "plot 'sweep.dat' u 3:13:14 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', 0.5 w l dt 2 lc rgb 'gray' t 'd/2', 1 w l dt 2 lc rgb 'gray40' t 'd'");
  drv.add_figure("figTauZ_water",
                 "figTauZ(a): fluid shear stress tau_f/tau_d against z, water, tau_d = Theta_d (s-1) g d with Theta_d of this sweep",
                 "set ylabel 'z/d'\nset xlabel '{/Symbol t}^f/{/Symbol t}_d'\nset yrange [-3:6]\nset xrange [0:*]\nset key bottom right\n" +
                     per_run("fluid_profile.dat", [&](const tr::Point& p) {
                       return "($5*" + core::format_double(p.theta / theta_d) + "):1";
                     }));
  drv.add_figure("figUZ_water", "figUZ(a): flow velocity u(z) for several sqrt(Theta/Theta_d), water",
                 "set xlabel 'u/(gd)^{1/2}'\nset ylabel 'z/d'\nset logscale y\nset yrange [0.05:30]\nset key top left\n" +
                     per_run("fluid_profile.dat", [](const tr::Point&) { return std::string("3:1"); }));
  drv.add_figure("figUZ_water_inset",
                 "figUZ(a) inset: flow speed at z = 1 d against sqrt(Theta/Theta_d), water; line: least-squares fit u = c u* (c = " +
                     fmt(cfit) + ")",
                 "set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'\nset ylabel 'u(z = 1d)/(gd)^{1/2}'\nset key top left\n"
                 "plot 'sweep.dat' u 3:15 w p pt 7 ps 1.2 lc rgb 'black' t 'sedrans', 'model.dat' u 5:13 w l dt 2 lw 2 lc rgb 'red' t 'u = c u_*'");
  drv.add_figure("figNU_water",
                 "figNU (water): transported grains per unit area n d^2 against Theta - Theta_d; line: nbedload with mu_d = " +
                     fmt(mu_d) + " +- " + fmt(mu_d_err, 2) + " (fitted); dashed: paper mu_d = 1, Theta_d = 0.12",
                 "set xlabel '{/Symbol Q} - {/Symbol Q}_d'\nset ylabel 'n d^2'\nset key top left\nset xrange [0:*]\nset yrange [0:*]\n"
                 "plot 'sweep.dat' u 22:8:9 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', \\\n"
                 "  'model.dat' u 9:($9 > 0 ? $10 : 1/0) w l lw 2 lc rgb 'red' t 'nbedload, fitted', \\\n"
                 "  'model.dat' u 12:($12 > 0 ? $11 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t 'nbedload, paper'");
  drv.add_figure("figUU_water",
                 "figUU (water): mean grain velocity u-bar/sqrt((s-1) g d) against sqrt(Theta/Theta_d); line: upbedload with mu_s = " +
                     fmt(mu_s) + ", mu_d = " + fmt(mu_d) + " (fitted); dashed: paper parameters",
                 "set xlabel '({/Symbol Q}/{/Symbol Q}_d)^{1/2}'\nset ylabel 'u^p/((s-1)gd)^{1/2}'\nset key top left\nset xrange [1:*]\n"
                 "plot 'sweep.dat' u 3:12:($11/1.0) w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'sedrans', \\\n"
                 "  'model.dat' u 5:($6 > 0 ? $6 : 1/0) w l lw 2 lc rgb 'red' t 'upbedload, fitted', \\\n"
                 "  'model.dat' u 7:($8 > 0 ? $8 : 1/0) w l lw 2 dt 2 lc rgb 'blue' t 'upbedload, paper'");
  // fig_hydro at the run nearest Theta = 0.3.
  std::size_t ih = 0;
  for (std::size_t i = 0; i < ok.size(); ++i)
    if (std::fabs(ok[i].theta - 0.3) < std::fabs(ok[ih].theta - 0.3)) ih = i;
  const std::string hd = ok[ih].name;
  drv.add_figure("fig_hydro",
                 "fig_hydro: steady transport at s = 2, Theta = " + core::format_double(ok[ih].theta) +
                     ": phi/phi_b, u+ = u/u*, l/d, tau_f+, viscous and turbulent shear stress (z = 0 where phi = phi_b/2)",
                 "set xlabel 'profile'\nset ylabel 'z/d'\nset yrange [-3:5]\nset xrange [0:2]\nset key bottom right\n"
                 "plot '" + hd + "/transport_profile.dat' u 3:1 w l lw 2 lc rgb 'black' t '{/Symbol f}/{/Symbol f}_b', \\\n"
                 "  '" + hd + "/fluid_profile.dat' u ($2/10):1 w l lw 2 lc rgb 'red' t 'u^+/10', \\\n"
                 "  '' u 4:1 w l lw 2 lc rgb 'blue' t 'l/d', '' u 5:1 w l lw 2 lc rgb 'dark-green' t '{/Symbol t}^{f+}', \\\n"
                 "  '' u 6:1 w l dt 2 lw 2 lc rgb 'dark-green' t '{/Symbol t}^{f+}_{/Symbol n}', '' u 7:1 w l dt 3 lw 2 lc rgb 'dark-green' t '{/Symbol t}^{f+}_t', \\\n"
                 "  '' u 9:1 w l dt 4 lc rgb 'gray40' t '{/Symbol t}^{f+} + {/Symbol t}^{p+}'");
  drv.add_figure("fig1_water",
                 "fig1 (water curve): flux density theta(z) and volume fraction phi(z) at Theta = " + core::format_double(ok[ih].theta) +
                     " (the air curve is in transport_air/fig1_air)",
                 "set xlabel 'profile'\nset ylabel 'z/d'\nset yrange [-3:6]\nset key top right\n"
                 "plot '" + hd + "/transport_profile.dat' u 4:1 w l lw 2 lc rgb 'black' t '{/Symbol J}(z) [(gd)^{1/2}]', \\\n"
                 "  '' u 2:1 w l lw 2 dt 2 lc rgb 'blue' t '{/Symbol f}(z)'");
  // figExt: n_t decay with the ExpoDecaynt fit per run; T_ex and n_inf/n_0 against sqrt(Theta).
  {
    // (a run reused from data/full_tier/ has no exchange table: not drawn)
    std::string pl;
    for (std::size_t i = 0; i < ok.size(); ++i) {
      if (ok[i].exchange.empty()) continue;
      const std::string f = "'" + ok[i].name + "/exchange.dat'";
      pl += (pl.empty() ? "plot " : ", \\\n  ") + f + " u 1:2 w l lw 1 lc rgb '" + colors[i % 8] + "' t '" + label(ok[i]) +
            "', " + f + " u 1:($3 > 0 ? $3 : 1/0) w l lw 2 dt 2 lc rgb '" + colors[i % 8] + "' notitle";
    }
    if (!pl.empty())
      drv.add_figure("figExt_water",
                   "figExt(a): n_t of the grains faster than sqrt(g d)/2 at t_E = " + core::format_double(t_exchange) +
                       " sqrt(d/g), against t - t_E, water; dashed: ExpoDecaynt fits (models::fit_expo_decay_nt)",
                   "set xlabel '(t - t_E)/(d/g)^{1/2}'\nset ylabel 'n_t d^2'\nset key top right\n" + pl);
    drv.add_figure("figExt_water_Tex",
                   "figExt(b, c): ratio n_inf/n_0 and exchange time T_ex (with fit errors) against sqrt(Theta), water; open symbols: fits not averaged (decay not seen within the window); paper: T_ex ~ 70 sqrt(d/g)",
                   "set xlabel '{/Symbol Q}^{1/2}'\nset ylabel 'T_{ex}/(d/g)^{1/2}'\nset y2label 'n_{/Symbol \\245}/n_0'\n"
                   "set y2tics\nset ytics nomirror\nset yrange [0:*]\nset y2range [0:1.2]\nset key top right\n"
                   "plot 'sweep.dat' u 2:($17 > 0 && $24 > 0 ? $17 : 1/0):18 w yerrorbars pt 7 ps 1.2 lc rgb 'black' t 'T_{ex}', \\\n"
                   "  'sweep.dat' u 2:($17 > 0 && $24 == 0 ? $17 : 1/0):18 w yerrorbars pt 6 ps 1.2 lc rgb 'gray40' t 'T_{ex}, not averaged (T_{ex} > window or n_{/Symbol \\245} < 0)', \\\n"
                   "  70 w l dt 2 lc rgb 'gray' t 'paper: 70', 'sweep.dat' u 2:($19 > 0 ? $19 : 1/0) axes x1y2 w lp pt 6 ps 1.2 lc rgb 'red' t 'n_{/Symbol \\245}/n_0'");
  }
  return drv.finish();
}
