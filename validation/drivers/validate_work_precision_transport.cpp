// Work-precision of the transport statistics: the statistical error of
// q_sat and lambda against CPU time, for the water scene (s = 2, Theta = 0.3, Re = 10), sweeping the two knobs that set
// it: the domain length L (grains in proportion, 15 per d, as the scene) and
// the averaging time T. Each setting is one `sedrans run` of duration
// t_transient + T (the steady-state test of the diagnostics then picks the
// start of the average, so the actual averaging time D - t_ss is reported
// beside the nominal T). Errors shown: the run's own error bar (autocorrelation) of
// q_sat and block error of lambda (relative), and the deviation from the
// largest and longest run. The cheapest setting (CPU time) that meets the
// stated tolerances is reported, and the setting of the quick tier of
// validate_transport_water (L = 100 d, 250 sqrt(d/g)) is placed on the plot.
//
// Tolerances: 2 % (1 sigma) on q_sat: the flux law of figQ is read to a few
// per cent; 5 % on lambda: lambda is a profile moment read from 20 time
// blocks and the paper reads it off figQZ to one figure.
//
// Also the time step for a steady flux: q_sat at dt = t_c/N, N = 5 ... 50
// (quick) or 100 (full).
//
// Tiers: quick: L = 25, 50, 100, 200 d x T = 50, 100, 200 sqrt(d/g) (12 runs)
// + 8 dt runs on L = 200 d, T = 200 (N = 5, 10, 20, 50 x 2 seeds; N = 100,
// the costliest, only in the full tier); full: L = 50 ... 800 d x T = 100 ...
// 800, N = 5 ... 100 and 4 seeds per N.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "driver.hpp"
#include "models/fits.hpp"
#include "scene/schema.hpp"
#include "scene/transport_checkpoint.hpp"

using namespace sedrans;
namespace cli = sedrans::validation::cli;

namespace {
std::string num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}
struct Setting {
  double L = 0, T = 0;
  cli::Result r;
  double q = 0, qe = 0, lam = 0, lame = 0, t_avg = 0;
  bool ok = false, steady = false;
};
}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("work_precision_transport", argc, argv, true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool full = drv.full();
  const std::string scene = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/transport_water.toml";
  const std::vector<double> Ls = full ? std::vector<double>{50, 100, 200, 400, 800} : std::vector<double>{25, 50, 100, 200};
  const std::vector<double> Ts = full ? std::vector<double>{100, 200, 400, 800} : std::vector<double>{50, 100, 200};
  // Bed-load transients at Theta = 0.3 last a few 10 sqrt(d/g) (figExt,
  // validate_transport_water); the steady-state test starts the average at
  // the earliest 0.1 D it can.
  const double t_transient = 30.0;
  const double tol_q = 0.02, tol_lam = 0.05;

  // One water run of the scene on a box of length L (15 grains per d) for
  // t_transient + T, with extra --set keys; true when it left a summary.
  // RESUME=1 (--reuse-runs): a complete run of the same scene in its folder is
  // taken as it is (cli::stored), so the full tier can span sittings.
  const bool reuse = validation::transport::reuse_runs(argc, argv);
  auto box_sets = [&](double L, double T, const std::vector<std::string>& extra) {
    std::vector<std::string> sets{"grains.length=" + core::format_double(L), "grains.count=" + core::format_double(15.0 * L),
                                  "transport.duration=" + core::format_double(t_transient + T)};
    sets.insert(sets.end(), extra.begin(), extra.end());
    return sets;
  };
  auto run_box = [&](const std::filesystem::path& out, double L, double T, const std::vector<std::string>& extra,
                     cli::Result& r) {
    r = cli::run(scene, out, box_sets(L, T, extra), reuse, &drv);
    return r.exit_status == 0 && r.has_summary;
  };
  auto hash_of = [&](double L, double T, const std::vector<std::string>& extra) {
    return scene::scene_hash(scene::load_scene(scene, box_sets(L, T, extra)));
  };

  // The time-step study below: q_sat at N = t_c/dt steps per contact, reps
  // seeds each, on L = Ldt, T = Tdt.
  const std::vector<int> Ns = full ? std::vector<int>{5, 10, 20, 50, 100} : std::vector<int>{5, 10, 20, 50};
  const int reps = full ? 4 : 2;
  const double Ldt = 200, Tdt = 200;
  auto dt_extra = [](int N, int k) {
    return std::vector<std::string>{"contact.steps_per_contact=" + std::to_string(N), "grains.seed=" + std::to_string(k + 1)};
  };
  auto dt_dir = [&](int N, int k) { return drv.dir() / "runs_dt" / ("N" + std::to_string(N) + "_seed" + std::to_string(k + 1)); };

  std::vector<Setting> runs;
  double cpu_total = 0;
  for (double L : Ls)
    for (double T : Ts) {
      Setting s;
      s.L = L;
      s.T = T;
      s.ok = run_box(drv.dir() / "runs" / ("L" + core::format_double(L) + "_T" + core::format_double(T)), L, T, {}, s.r);
      cpu_total += s.r.cpu_s;
      if (s.ok) {
        s.q = s.r.get("q_sat");
        s.qe = s.r.get("q_sat_err");
        s.lam = s.r.get("lambda");
        s.lame = s.r.get("lambda_err");
        s.steady = s.r.get("steady") > 0.5;
        s.t_avg = t_transient + T - s.r.get("t_steady");
      } else {
        drv.add({"run L = " + core::format_double(L) + " d, T = " + core::format_double(T) + " completes", "exit status",
                 static_cast<double>(s.r.exit_status), 0, 0, "sedrans run", nan, 0, s.r.cpu_s, s.r.message()});
      }
      runs.push_back(std::move(s));
    }

  // make validate-jobs (--list-runs): the runs of the time-step study too,
  // but for the one the grid holds (taken from the grid below), then stop.
  if (drv.listing()) {
    const bool grid_has = std::find(Ls.begin(), Ls.end(), Ldt) != Ls.end() && std::find(Ts.begin(), Ts.end(), Tdt) != Ts.end();
    const auto grid_hash = hash_of(Ldt, Tdt, {});
    for (int N : Ns)
      for (int k = 0; k < reps; ++k) {
        if (grid_has && hash_of(Ldt, Tdt, dt_extra(N, k)) == grid_hash) continue;
        cli::Result r;
        run_box(dt_dir(N, k), Ldt, Tdt, dt_extra(N, k), r);
      }
    return drv.finish();
  }

  // Reference: the largest and longest run.
  const Setting* ref = nullptr;
  for (const auto& s : runs)
    if (s.ok && s.L == Ls.back() && s.T == Ts.back()) ref = &s;
  if (!ref) {
    drv.add({"reference run (largest L, longest T) completes", "runs", 0, 0, 1, "", nan, 0, cpu_total, "no reference"});
    return drv.finish();
  }

  core::Table t;
  t.title = "work-precision of q_sat and lambda, water s = 2, Theta = 0.3, Re = 10";
  t.comments = {"reference: L = " + core::format_double(ref->L) + " d, T = " + core::format_double(ref->T) +
                    " sqrt(d/g): q_sat = " + core::format_double(ref->q) + " +- " + core::format_double(ref->qe) +
                    ", lambda = " + core::format_double(ref->lam) + " +- " + core::format_double(ref->lame),
                "each run: duration = " + core::format_double(t_transient) + " + T; averaging from the detected t_ss"};
  t.columns = {"L[d]",          "T_nominal[sqrt(d/g)]",  "T_averaged[sqrt(d/g)]", "CPU[s]",
               "q_sat[d*sqrt(g*d)]", "q_sat_err[d*sqrt(g*d)]", "q_rel_err[-]",      "q_dev_from_ref[-]",
               "lambda[d]",     "lambda_err[d]",         "lambda_rel_err[-]",     "lambda_dev_from_ref[-]",
               "steady[0/1]",   "L_T_avg[d*sqrt(d/g)]"};
  t.comments.push_back("*_rel_err: error bar / value; *_dev_from_ref: |x - x_ref| / x_ref");
  const Setting* cheapest_q = nullptr;
  const Setting* cheapest_lam = nullptr;
  std::vector<double> lx, lq, ll;
  for (const auto& s : runs) {
    if (!s.ok) continue;
    const double qrel = s.qe / s.q, lrel = s.lame / s.lam;
    const double dq = std::fabs(s.q - ref->q) / ref->q, dl = std::fabs(s.lam - ref->lam) / ref->lam;
    t.rows.push_back({s.L, s.T, s.t_avg, s.r.cpu_s, s.q, s.qe, qrel, dq, s.lam, s.lame, lrel, dl, s.steady ? 1.0 : 0.0, s.L * s.t_avg});
    // A setting meets a tolerance when its own statistical error is within it
    // and it agrees with the reference within it (a check for finite-size
    // bias that the error bar does not show). The reference itself always
    // agrees with itself, so it qualifies on its error bar alone.
    if (qrel <= tol_q && dq <= tol_q && (!cheapest_q || s.r.cpu_s < cheapest_q->r.cpu_s)) cheapest_q = &s;
    if (lrel <= tol_lam && dl <= tol_lam && (!cheapest_lam || s.r.cpu_s < cheapest_lam->r.cpu_s)) cheapest_lam = &s;
    if (qrel > 0 && lrel > 0) {
      lx.push_back(std::log(s.L * s.t_avg));
      lq.push_back(std::log(qrel));
      ll.push_back(std::log(lrel));
    }
  }
  drv.write_table("wp_transport.dat", t);

  auto setting = [&](const Setting* s) {
    return "L = " + core::format_double(s->L) + " d, T = " + core::format_double(s->T) + " sqrt(d/g) (averaged " + num(s->t_avg) +
           "), CPU " + num(s->r.cpu_s) + " s";
  };
  drv.add({"reference run (largest L, longest T): q_sat", "q_sat [d sqrt(gd)]", ref->q, ref->qe, 0, "", nan, nan, ref->r.cpu_s,
           "informative; relative error " + num(100 * ref->qe / ref->q, 2) + " %, lambda = " + num(ref->lam) + " +- " + num(ref->lame, 2) +
               " d; " + setting(ref)});
  drv.add({"cheapest setting with q_sat batch-means error <= 2 % and within 2 % of the reference", "CPU [s]",
           cheapest_q ? cheapest_q->r.cpu_s : nan, 0, 0, "", nan, nan, cheapest_q ? cheapest_q->r.cpu_s : 0,
           cheapest_q ? "informative; " + setting(cheapest_q) + ", q_sat = " + num(cheapest_q->q) + " +- " + num(cheapest_q->qe, 2)
                      : "no setting of this grid meets it"});
  drv.add({"cheapest setting with lambda block error <= 5 % and within 5 % of the reference", "CPU [s]",
           cheapest_lam ? cheapest_lam->r.cpu_s : nan, 0, 0, "", nan, nan, cheapest_lam ? cheapest_lam->r.cpu_s : 0,
           cheapest_lam ? "informative; " + setting(cheapest_lam) + ", lambda = " + num(cheapest_lam->lam) + " +- " + num(cheapest_lam->lame, 2)
                        : "no setting of this grid meets it"});
  // Statistical errors of independent samples fall as 1/sqrt(L T): the slope
  // of ln(rel. error) against ln(L T_avg) should be near -1/2.
  if (lx.size() >= 3) {
    const auto fq = models::fit_linear(lx, lq), fl = models::fit_linear(lx, ll);
    drv.add({"q_sat relative error against L T_avg: log-log slope (independent samples: -1/2)", "slope", fq.slope, fq.slope_err,
             -0.5, "1/sqrt(L T) of independent samples", nan, nan, cpu_total,
             "informative; rel. error ~ " + num(std::exp(fq.intercept)) + " (L T)^" + num(fq.slope) +
                 "; 2 % then needs L T ~ " + num(std::exp((std::log(tol_q) - fq.intercept) / fq.slope), 2) + " d sqrt(d/g)"});
    drv.add({"lambda relative error against L T_avg: log-log slope", "slope", fl.slope, fl.slope_err, -0.5, "", nan, nan, cpu_total,
             "informative; rel. error ~ " + num(std::exp(fl.intercept)) + " (L T)^" + num(fl.slope)});
  }
  // The quick tier of validate_transport_water runs L = 100 d for 250
  // sqrt(d/g): the nearest grid point is L = 100, the longest T.
  for (const auto& s : runs)
    if (s.ok && s.L == 100 && s.T == Ts.back()) {
      drv.add({"setting nearest the transport quick tier (L = 100 d, 250 sqrt(d/g)): q_sat relative error", "q rel. err",
               s.qe / s.q, 0, 0, "", nan, nan, s.r.cpu_s,
               "informative; " + setting(&s) + "; meets 2 %: " + (s.qe / s.q <= tol_q ? "yes" : "no") + "; lambda rel. err " +
                   num(s.lame / s.lam, 2)});
    }

  // ---- dt = t_c/N for a steady flux ------------------------------------------
  // The contact-law study (validate_collisions) fixes N from e and t_c of one
  // collision; here the same knob on the quantity the users want: q_sat of
  // the water run (L = 200 d, T = 200 sqrt(d/g)) at N = 5 (the largest dt
  // the scene accepts), 10, 20 (the scene default), 50 (the engine default)
  // and 100 (full tier only), each N in `reps` replicas (independent beds: grains.seed).
  //
  // Why replicas: one run's own error bar underestimates its true error when
  // the run is not many correlation times long: the bed relaxes on T_ex ~
  // 70-90 sqrt(d/g) (figExt), comparable to T, so single runs at different N
  // can all lie 3-4 times their combined own errors away from a run at
  // N = 100, with no trend in N among themselves.
  //
  // Model: the dt error of the contact law is first order in dt (t_c and e
  // of one collision converge as 1/N, wp_grain-grain.dat of
  // validate_collisions), so q(N) = q_inf + a/N, fitted by least squares
  // over every run. The run-to-run error is taken from the data, the larger
  // of the fit's residual scatter and the scatter between replicas of the
  // same N (pooled), so it neither trusts one run's error bar nor hides a lack
  // of fit. The dt bias at N is a/N; it is below the tolerance at 2 sigma
  // when (|a| + 2 sigma_a)/N <= tol_q q_inf, which gives the cheapest N.
  {
    std::string ns_list;
    for (int N : Ns) ns_list += (ns_list.empty() ? "" : ", ") + std::to_string(N);
    const int scene_default = std::stoi(scene::find_section("contact")->find("steps_per_contact")->default_value);
    struct DtRun {
      int N = 0, rep = 0;
      cli::Result r;
      double q = 0, qe = 0;
      bool ok = false;
    };
    std::vector<DtRun> dr;
    double cpu_dt = 0;
    // The (L, T) grid holds L = Ldt, T = Tdt at the scene's defaults, i.e.
    // N = scene default, seed 1: that run is taken from the grid, not repeated.
    const Setting* same = nullptr;
    for (const auto& g : runs)
      if (g.ok && g.L == Ldt && g.T == Tdt) same = &g;
    const auto same_hash = same ? hash_of(Ldt, Tdt, {}) : 0;
    for (int N : Ns)
      for (int k = 0; k < reps; ++k) {
        DtRun x;
        x.N = N;
        x.rep = k;
        const std::vector<std::string> extra = dt_extra(N, k);
        if (same && hash_of(Ldt, Tdt, extra) == same_hash) {
          x.r = same->r;
          x.ok = true;
        } else {
          x.ok = run_box(dt_dir(N, k), Ldt, Tdt, extra, x.r);
          cpu_total += x.r.cpu_s;  // (a run taken from the grid is counted there)
        }
        cpu_dt += x.r.cpu_s;
        if (x.ok) {
          x.q = x.r.get("q_sat");
          x.qe = x.r.get("q_sat_err");
          x.ok = std::isfinite(x.q) && std::isfinite(x.qe);
        } else {
          drv.add({"run N = " + std::to_string(N) + ", seed " + std::to_string(k + 1) + " completes", "exit status",
                   static_cast<double>(x.r.exit_status), 0, 0, "sedrans run", nan, 0, x.r.cpu_s, x.r.message()});
        }
        dr.push_back(std::move(x));
      }
    std::vector<double> xs, ys;
    double ss_within = 0, mean_batch_err2 = 0;
    int dof_within = 0;
    for (int N : Ns) {
      std::vector<double> v;
      for (const auto& x : dr)
        if (x.ok && x.N == N) { v.push_back(x.q); xs.push_back(1.0 / N); ys.push_back(x.q); mean_batch_err2 += x.qe * x.qe; }
      if (v.size() >= 2) {
        const auto me = validation::mean_err(v);
        for (double q : v) ss_within += (q - me.mean) * (q - me.mean);
        dof_within += static_cast<int>(v.size()) - 1;
      }
    }
    bool fitted = false;
    models::LinearFit f{};
    if (xs.size() >= 4) {
      try {
        f = models::fit_linear(xs, ys);
        fitted = std::isfinite(f.slope) && f.intercept > 0;
      } catch (const std::exception&) {
      }
    }
    if (!fitted) {
      drv.add({"dt study: q_sat = q_inf + a/N fitted", "runs", static_cast<double>(xs.size()), 0, 0, "", nan, nan, cpu_dt,
               "too few completed runs (or a failed fit) for the dt study"});
    } else {
      const double s_fit = std::sqrt(f.chi2_dof);
      const double s_within = dof_within > 0 ? std::sqrt(ss_within / dof_within) : nan;
      const double s_run = std::isfinite(s_within) ? std::max(s_fit, s_within) : s_fit;
      const double scale = s_fit > 0 ? s_run / s_fit : 1.0;  // fit errors scaled to the run-to-run error used
      const double a = f.slope, a_err = f.slope_err * scale, q_inf = f.intercept, q_inf_err = f.intercept_err * scale;
      const double batch_rms = std::sqrt(mean_batch_err2 / static_cast<double>(xs.size()));
      auto bound = [&](double N) { return (std::fabs(a) + 2.0 * a_err) / N / q_inf; };  // 2-sigma bias bound, relative
      int cheapest = -1;
      for (int N : Ns)
        if (bound(N) <= tol_q) { cheapest = N; break; }
      const double n_star = (std::fabs(a) + 2.0 * a_err) / (tol_q * q_inf);
      core::Table td;
      td.title = "q_sat against dt = t_c/N, water s = 2, Theta = 0.3, L = 200 d, T = 200 sqrt(d/g), " + std::to_string(reps) +
                 " replicas (seeds) per N";
      td.comments = {"fit q = q_inf + a/N over all runs: q_inf = " + num(q_inf) + " +- " + num(q_inf_err, 2) + ", a = " + num(a) +
                         " +- " + num(a_err, 2) + " (errors from the run-to-run scatter " + num(s_run, 2) + ")",
                     "q_sat_err: the run's own error (autocorrelation); bias_over_q_inf: the fit's dt bias a/N / q_inf; bias_bound_2sigma: (|a| + 2 sigma_a)/N/q_inf; "
                     "q_dev_from_q_inf: |q - q_inf| / q_inf"};
      td.columns = {"N[-]",           "seed[-]",          "CPU[s]",           "q_sat[d*sqrt(g*d)]",
                    "q_sat_err[d*sqrt(g*d)]", "bias_over_q_inf[-]", "bias_bound_2sigma[-]", "q_dev_from_q_inf[-]"};
      for (const auto& x : dr)
        if (x.ok)
          td.rows.push_back({static_cast<double>(x.N), static_cast<double>(x.rep + 1), x.r.cpu_s, x.q, x.qe, a / x.N / q_inf,
                             bound(x.N), std::fabs(x.q - q_inf) / q_inf});
      drv.write_table("wp_transport_dt.dat", td);
      const std::string fit_note = "q_inf = " + num(q_inf) + " +- " + num(q_inf_err, 2) + ", a = " + num(a) + " +- " + num(a_err, 2) +
                                   " from " + std::to_string(xs.size()) + " runs (" + std::to_string(reps) + " seeds x N = " + ns_list + ")";
      drv.add({"steady flux: dt error of q_sat, q(N) = q_inf + a/N: relative first-order coefficient a/q_inf", "a/q_inf", a / q_inf,
               a_err / q_inf, 0, "", nan, nan, cpu_dt, "informative; " + fit_note});
      drv.add({"steady flux: run-to-run scatter of q_sat (L = 200 d, T = 200 sqrt(d/g)) against the runs' own batch-means error",
               "scatter / batch-means error", s_run / batch_rms, 0, 0, "", nan, nan, cpu_dt,
               "informative; scatter " + num(s_run / q_inf, 2) + " of q (residuals of the fit: " + num(s_fit / q_inf, 2) +
                   ", between seeds of one N: " + num(s_within / q_inf, 2) + "), batch-means error " + num(batch_rms / q_inf, 2) +
                   ": above 1, one run's own error bar underestimates the error of a run this long"});
      drv.add({"cheapest dt = t_c/N on the grid whose dt bias of q_sat is below 2 % (2 sigma)", "N", cheapest < 0 ? nan : cheapest, 0,
               0, "", nan, nan, cpu_dt,
               (cheapest < 0 ? "none of N = " + ns_list + " resolves it at this statistical error; "
                             : std::string("informative; ")) +
                   "continuous bound N >= " + num(n_star, 2) + "; " + fit_note});
      drv.add({"scene default dt = t_c/" + std::to_string(scene_default) +
                   " (set by the collision study): 2-sigma bound of the dt bias of q_sat within 2 %",
               "bias bound / 2 %", bound(scene_default) / tol_q, a_err / scene_default / q_inf / tol_q, 0,
               "models: q(N) = q_inf + a/N fitted here", nan, 1.0, cpu_dt,
               "error bar: the standard error of the bias a/N (the run-to-run spread of the bound); bias a/N = " + num(100 * a / scene_default / q_inf, 2) + " %, bound " + num(100 * bound(scene_default), 2) + " %; " +
                   fit_note,
               true});
      drv.add_figure("wp_transport_dt",
                     "dt = t_c/N for a steady flux (water, L = 200 d, T = 200 sqrt(d/g), " + std::to_string(reps) +
                         " seeds per N): each run's deviation from the fitted q_inf (points) and the 2-sigma bound of the fitted dt "
                         "bias a/N (line) against CPU time; dashed: 2 %",
                     "set logscale xy\nset xlabel 'CPU time of one run [s]'\nset ylabel 'relative deviation of q_{sat}'\nset key left bottom\n"
                     "plot 'wp_transport_dt.dat' u 3:($8 > 0 ? $8 : 1/0) w p pt 7 t '|q - q_{inf}|/q_{inf}, one run', "
                     "'' u 3:($2 == 1 ? $7 : 1/0):(sprintf('N = %d', $1)) w labels offset 0,1 notitle, '' u 3:7 w lp pt 6 t 'bound of the dt bias (2 sigma)', " +
                         core::format_double(tol_q) + " w l dt 2 lc rgb 'black' t '2 %'");
    }
  }
  drv.add({"CPU time of the work-precision sweep", "s", cpu_total, 0, 0, "", nan, nan, cpu_total,
           std::to_string(runs.size()) + " (L, T) runs + the dt runs, tier " + drv.tier()});

  // Figures: one line per L (points along it: T), against CPU time.
  auto plot = [&](int col_err, int col_dev, double tol, const std::string& what) {
    std::string p = "set logscale xy\nset xlabel 'CPU time [s]'\nset ylabel 'relative error of " + what + "'\nset key outside right\n"
                    "set format y '10^{%L}'\nplot ";
    const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"};
    for (std::size_t i = 0; i < Ls.size(); ++i) {
      const std::string sel = "($1==" + core::format_double(Ls[i]) + " ? $4 : 1/0)";
      p += std::string(i ? ", \\\n  " : "") + "'wp_transport.dat' u " + sel + ":" + std::to_string(col_err) + " w lp pt 7 lc rgb '" +
           colors[i % 5] + "' t 'L = " + core::format_double(Ls[i]) + " d, batch-means error', \\\n  'wp_transport.dat' u " + sel +
           ":($" + std::to_string(col_dev) + " > 0 ? $" + std::to_string(col_dev) + " : 1/0) w p pt 6 ps 1.5 lc rgb '" + colors[i % 5] +
           "' t 'L = " + core::format_double(Ls[i]) + " d, |dev. from reference|'";
    }
    p += ", \\\n  " + core::format_double(tol) + " w l dt 2 lc rgb 'black' t 'tolerance " + num(100 * tol) + " %'";
    return p;
  };
  drv.add_figure("wp_transport_q",
                 "work-precision of q_sat (water, s = 2, Theta = 0.3): batch-means relative error (filled, along each line T = " +
                     num(Ts.front()) + " to " + num(Ts.back()) + " sqrt(d/g)) and deviation from the L = " + num(ref->L) + " d, T = " +
                     num(ref->T) + " run (open) against CPU time; dashed: 2 % tolerance",
                 plot(7, 8, tol_q, "q_{sat}"));
  drv.add_figure("wp_transport_lambda",
                 "work-precision of lambda (water, s = 2, Theta = 0.3): block relative error (filled) and deviation from the reference run "
                 "(open) against CPU time; dashed: 5 % tolerance",
                 plot(11, 12, tol_lam, "{/Symbol l}"));
  return drv.finish();
}
