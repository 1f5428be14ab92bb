// Work-precision of the transport statistics (issue 5, "Error against run
// time"): the statistical error of q_sat and lambda against CPU time, for the
// water scene (s = 2, Theta = 0.3, Re = 10), sweeping the two knobs that set
// it: the domain length L (grains in proportion, 15 per d, as the scene) and
// the averaging time T. Each setting is one `sedrans run` of duration
// t_transient + T (the steady-state test of the diagnostics then picks the
// start of the average, so the actual averaging time D - t_ss is reported
// beside the nominal T). Errors shown: the run's own batch-means error of
// q_sat and block error of lambda (relative), and the deviation from the
// largest and longest run. The cheapest setting (CPU time) that meets the
// stated tolerances is reported, and the setting of the quick tier of
// validate_transport_water (L = 100 d, 250 sqrt(d/g)) is placed on the plot.
//
// Tolerances: 2 % (1 sigma) on q_sat: the flux law of figQ is read to a few
// per cent; 5 % on lambda: lambda is a profile moment read from 20 time
// blocks and the paper reads it off figQZ to one figure.
//
// Also the time step for a steady flux: q_sat at dt = t_c/N, N = 10 ... 100.
//
// Tiers: quick: L = 25, 50, 100, 200 d x T = 50, 100, 200 sqrt(d/g) (12 runs,
// ~3 min CPU) + 5 dt runs on L = 200 d, T = 200 (~3.5 min CPU); full: L = 50 ... 800 d x T = 100 ... 800.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "driver.hpp"
#include "models/fits.hpp"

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
  validation::Driver drv("work_precision_transport", argc, argv);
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
  auto run_box = [&](const std::filesystem::path& out, double L, double T, std::vector<std::string> extra,
                     cli::Result& r) {
    std::vector<std::string> sets{"grains.length=" + core::format_double(L), "grains.count=" + core::format_double(15.0 * L),
                                  "transport.duration=" + core::format_double(t_transient + T)};
    sets.insert(sets.end(), extra.begin(), extra.end());
    r = cli::run(scene, out, sets);
    return r.exit_status == 0 && r.has_summary;
  };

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
  t.columns = {"L [d]", "T nominal [sqrt(d/g)]", "T averaged [sqrt(d/g)]", "CPU [s]", "q_sat [d sqrt(gd)]", "q_sat_err",
               "q rel. err [-]", "|q - q_ref|/q_ref [-]", "lambda [d]", "lambda_err", "lambda rel. err [-]",
               "|lambda - lambda_ref|/lambda_ref [-]", "steady [0/1]", "L T_avg [d sqrt(d/g)]"};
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
  // the water run (L = 200 d, T = 200 sqrt(d/g)) for N = 10, 20 (the
  // scene default), 25, 50 (the engine default) and 100 (the reference). Differences are compared with the
  // combined batch-means error: below it, dt is not what limits q_sat.
  {
    const std::vector<int> Ns = {10, 20, 25, 50, 100};
    struct DtRun {
      int N;
      cli::Result r;
      double q = 0, qe = 0;
      bool ok = false;
    };
    std::vector<DtRun> dr;
    double cpu_dt = 0;
    // L = 200, T = 200: on L = 100, T = 100 two runs of the same N and
    // statistics (other rebuild timings) differed by ~10 %, 3x their
    // batch-means errors (the bed relaxes on T_ex ~ 70 sqrt(d/g)), too noisy
    // to see dt at the few-per-cent level.
    const double Ldt = 200, Tdt = 200;
    for (int N : Ns) {
      DtRun x{N, {}, 0, 0, false};
      x.ok = run_box(drv.dir() / "runs_dt" / ("N" + std::to_string(N)), Ldt, Tdt,
                     {"contact.steps_per_contact=" + std::to_string(N)}, x.r);
      cpu_dt += x.r.cpu_s;
      if (x.ok) {
        x.q = x.r.get("q_sat");
        x.qe = x.r.get("q_sat_err");
      } else {
        drv.add({"run N = " + std::to_string(N) + " completes", "exit status", static_cast<double>(x.r.exit_status), 0, 0,
                 "sedrans run", nan, 0, x.r.cpu_s, x.r.message()});
      }
      dr.push_back(std::move(x));
    }
    const DtRun* dref = dr.back().ok ? &dr.back() : nullptr;
    if (dref) {
      core::Table td;
      td.title = "q_sat against dt = t_c/N, water s = 2, Theta = 0.3, L = 200 d, T = 200 sqrt(d/g)";
      td.comments = {"reference: N = " + std::to_string(dref->N) + ", q_sat = " + num(dref->q) + " +- " + num(dref->qe, 2)};
      td.columns = {"N [-]", "CPU [s]", "q_sat [d sqrt(gd)]", "q_sat_err", "|q - q_ref|/q_ref [-]", "combined rel. error [-]"};
      int cheapest = -1;
      double cheapest_cpu = 0;
      for (const auto& x : dr) {
        if (!x.ok) continue;
        const double dev = std::fabs(x.q - dref->q) / dref->q;
        const double comb = std::hypot(x.qe, &x == dref ? 0.0 : dref->qe) / dref->q;
        td.rows.push_back({static_cast<double>(x.N), x.r.cpu_s, x.q, x.qe, dev, comb});
        drv.add({"steady flux at dt = t_c/" + std::to_string(x.N) + ": deviation of q_sat from N = " + std::to_string(dref->N),
                 "|q - q_ref|/q_ref", dev, comb, 0, "run at N = " + std::to_string(dref->N), nan, nan, x.r.cpu_s,
                 "informative; q_sat = " + num(x.q) + " +- " + num(x.qe, 2) + "; " +
                     (dev <= 2.0 * comb ? "within" : "OUTSIDE") + " 2 sigma of the combined batch-means error"});
        if (&x != dref && dev <= 2.0 * comb && dev <= tol_q && (cheapest < 0 || x.r.cpu_s < cheapest_cpu)) {
          cheapest = x.N;
          cheapest_cpu = x.r.cpu_s;
        }
      }
      drv.write_table("wp_transport_dt.dat", td);
      drv.add({"cheapest dt = t_c/N whose q_sat agrees with N = 100 (2 sigma and 2 %)", "N", cheapest < 0 ? nan : cheapest, 0, 0, "",
               nan, nan, cpu_dt,
               cheapest < 0 ? "none of N = 10, 20, 25, 50" :
                              "informative; the scene default N = 20 is set by the collision study (e and t_c within 0.5 % "
                              "on average over a polydisperse bed: validate_collisions); the flux alone would allow N = " +
                                  std::to_string(cheapest) + " at " + num(cheapest_cpu) + " s CPU"});
      drv.add_figure("wp_transport_dt",
                     "q_{sat} against the time step dt = t_c/N (water, L = 200 d, T = 200 sqrt(d/g)): deviation from N = 100 "
                     "(points) and combined batch-means error (line) against CPU time",
                     "set logscale xy\nset xlabel 'CPU time [s]'\nset ylabel 'relative deviation of q_{sat}'\n"
                     "plot 'wp_transport_dt.dat' u 2:($5 > 0 ? $5 : 1/0):(sprintf('N = %d', $1)) w labels point pt 7 offset 0,1 t "
                     "'|q - q_{N=100}|/q_{N=100}', 'wp_transport_dt.dat' u 2:6 w lp pt 6 t 'combined batch-means error', " +
                         core::format_double(tol_q) + " w l dt 2 lc rgb 'black' t '2 %'");
    }
    cpu_total += cpu_dt;
  }
  drv.add({"CPU time of the work-precision sweep", "s", cpu_total, 0, 0, "", nan, nan, cpu_total,
           std::to_string(runs.size()) + " (L, T) runs + 5 dt runs, tier " + drv.tier()});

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
