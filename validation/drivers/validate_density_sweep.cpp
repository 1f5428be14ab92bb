// Claims (paper, sections "Saturated flux" and "Transport layer", figures
// figUthS and figLS; Conclusions): the density ratio s = rho_p/rho_f controls
// the transition from bed load to saltation.
//  - figUthS: the dynamic threshold Theta_d (extrapolation of q_sat(Theta) to
//    zero) "decreases rapidly with the density ratio" (0.12 at s = 2, 0.004 at
//    s = 2000);
//  - figLS: at Theta = 2 Theta_d the transport-layer thickness lambda is
//    "limited by the grain size" (lambda ~ d) at small s and "scales as
//    rho_p/rho_f d" at large s; lambda follows the hop height <w^2>/g for
//    s >~ 10; the transition happens where <w^2> ~ g d.
// Runs: for each s, three Shields numbers (1.5, 2, 3) x a first guess of
// Theta_d (theta_d_guess: the paper's two end values interpolated as a power
// of s), plus up to three runs at 1.5 x the largest one while fewer than three
// runs keep a resolved flux (the guess can lie below the sedrans threshold:
// the flux of a run below Theta_d dies out, and such runs are left out of
// the fits); each run is a `sedrans run` of the coupled DEM-RANS periodic
// box in its own folder (run_point; scenes transport_water.toml
// for s < 10, transport_air.toml with its initial kick for s >= 10) reduced by
// src/diagnostics/transport (q_sat, lambda, <w^2> with autocorrelation errors).
// Theta_d: models::fit_threshold, q^{2/3} linear in Theta (bed load, s < 10)
// or q linear in Theta (saltation, s >= 10), weighted by the q errors.
// lambda and <w^2> at 2 Theta_d: linear interpolation in Theta between the
// runs (extrapolation from the nearest two outside their range); their error
// bars add, to the runs' errors, the error of the point 2 Theta_d itself
// (twice the threshold's, times the local slope), so that a rerun with
// another threshold fit moves them by about one error bar.
#include <algorithm>
#include <atomic>
#include <exception>
#include <sstream>
#include <thread>
#include <chrono>
#include <iostream>
#include <tuple>
#include <cmath>
#include <string>
#include <vector>

#include <gsl/gsl_cdf.h>

#include "driver.hpp"
#include "models/fits.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;

namespace {

const double kNaN = std::nan("");

struct RunResult {
  double theta = 0, q = 0, q_err = 0, lambda = 0, lambda_err = 0, w2 = 0, w2_err = 0, n = 0, u_bar = 0, n_err = 0, u_bar_err = 0;
  bool steady = false;
  double wall_s = 0;
};

struct SPoint {
  double s = 0;
  std::vector<RunResult> runs, dead;  // transporting runs; runs whose flux died out
  double theta_d = kNaN, theta_d_err = kNaN, lambda2 = kNaN, lambda2_err = kNaN, w2_2 = kNaN, w2_2_err = kNaN;
  // figUU: u-bar extrapolated to Theta = Theta_d (linear in sqrt(Theta/Theta_d)),
  // in sqrt((s-1) g d); figNU: mu_d from the slope of n(Theta) (nbedload).
  double u_th = kNaN, u_th_err = kNaN, mu_d = kNaN, mu_d_err = kNaN;
  std::string method, note;
  double wall_s = 0;
};

double fin(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("density_sweep", argc, argv, true);
  const bool full = drv.full();
  const std::vector<double> s_list = full ? std::vector<double>{2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000}
                                          : std::vector<double>{2, 10, 100};
  const std::vector<double> factors{1.5, 2.0, 3.0};
  const std::string len = full ? "1000" : "100", cnt = full ? "15000" : "1500";

  // Each run is a `sedrans run` of its scene in its own folder
  // runs/s_<s>/theta_<Theta> (tr::run_point: checkpoints, and with
  // --reuse-runs a complete run is taken as it is and an interrupted one
  // resumed, so the full tier can span several sittings).
  const bool reuse = validation::transport::reuse_runs(argc, argv);
  const std::string scenes = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/";
  const auto tb = std::chrono::steady_clock::now();
  double bed_s = 0;  // bed preparation, summed over the runs

  // One density ratio: its runs (planned from the highest Theta down, extra
  // ones where a flux died out) and its fits. The density ratios are
  // independent: --jobs N runs N of them at a time, in threads (each run is
  // one-threaded and touches only its own folder; the DEM and fluid keep no
  // global state). The costliest (largest s) start first.
  auto one_s = [&](double s, double& bed_part) {
    SPoint sp;
    sp.s = s;
    const bool salt = s >= 10.0;
    const double g = validation::theta_d_guess(s);
    // drag time ~ s: longer runs at large s (saltation relaxes over ~ 10^2
    // sqrt(d/g) at s = 100), up to the paper's run length of 1000 sqrt(d/g)
    // (the paper-domain air run, s = 2000, is steady from t = 100 of 1000)
    const double duration = std::min(1000.0, (full ? 400.0 : 100.0) * std::max(1.0, std::sqrt(s / 10.0)));
    const double layer_h = std::max(30.0, 0.3 * s);
    auto run_one = [&](double th) {
      std::vector<std::string> ov = {"transport.s=" + core::format_double(s),
                                     "transport.duration=" + core::format_double(duration),
                                     "grains.length=" + len, "grains.count=" + cnt,
                                     "coupling.layer_height=" + core::format_double(layer_h),
                                     "coupling.z_top=" + std::string(s >= 1000 ? "1e5" : "1e4")};
      if (salt) ov.push_back("transport.initial_kick=" + core::format_double(std::min(20.0, 2.0 * std::sqrt(s))));
      const auto pt = validation::transport::run_point(
          drv, scenes + (salt ? "transport_air.toml" : "transport_water.toml"), th, ov, reuse,
          "runs/s_" + core::format_double(s) + "/theta_" + core::format_double(th));
      RunResult rr;
      rr.theta = th;
      if (pt.ok) {
        rr.q = pt.get("q_sat"); rr.q_err = pt.get("q_sat_err");
        rr.lambda = pt.get("lambda"); rr.lambda_err = pt.get("lambda_err");
        rr.w2 = pt.get("w2"); rr.w2_err = pt.get("w2_err");
        rr.n = pt.get("n"); rr.u_bar = pt.get("u_bar");
        rr.n_err = pt.get("n_err"); rr.u_bar_err = pt.get("u_bar_err");
        rr.steady = pt.get("steady") > 0.5;
        if (std::isfinite(pt.get("bed_wall_s"))) bed_part += pt.get("bed_wall_s");
      } else {
        sp.note += "Theta = " + core::format_double(th) + ": " + pt.error + "; ";
        rr.q = kNaN;
      }
      rr.wall_s = pt.wall_s;
      sp.wall_s += rr.wall_s;
      std::ostringstream line;  // one write per line: the threads' lines do not interleave
      line << "density_sweep: s = " << s << ", Theta = " << th << ": q = " << rr.q << " +- " << rr.q_err
           << ", lambda = " << rr.lambda << ", <w2> = " << rr.w2 << (rr.steady ? "" : " (not steady)") << ", "
           << rr.wall_s << " s\n";
      std::cout << line.str() << std::flush;
      if (std::isfinite(rr.q)) sp.runs.push_back(rr);
    };
    // a run transports if its flux is resolved (> 3 standard errors and > 1e-3 d sqrt(g d));
    // below threshold the flux dies out and the run is left out of the fits. Up to three
    // extra runs at 1.5 x the largest Shields number make three transporting runs.
    auto transporting = [](const RunResult& r) {
      return std::isfinite(r.q) && r.q > 1e-3 && (!std::isfinite(r.q_err) || r.q > 3.0 * r.q_err);
    };
    // Highest Shields number first. The flux grows with Theta, so below a run
    // whose flux died out the lower planned values would die out too: each
    // would cost a full run for a point the fits leave out (the guess
    // undershoots our thresholds at s >= 20, where 1.5 and 2 x the guess died
    // out in the first full sweep); they are skipped, named in the note, and
    // the extra runs above take their place.
    double dead_at = -1;
    for (auto f = factors.rbegin(); f != factors.rend(); ++f) {
      const double th = *f * g;
      if (dead_at > 0 && th < dead_at) {
        sp.note += "Theta = " + core::format_double(th) + " not run (below Theta = " + core::format_double(dead_at) +
                   ", whose flux died out); ";
        continue;
      }
      const std::size_t before = sp.runs.size();
      run_one(th);
      if (sp.runs.size() > before && !transporting(sp.runs.back())) dead_at = th;
    }
    for (int extra = 0; extra < 3; ++extra) {
      const auto nt = std::count_if(sp.runs.begin(), sp.runs.end(), transporting);
      if (nt >= 3 || sp.runs.empty()) break;
      double mx = 0;
      for (const auto& r : sp.runs) mx = std::max(mx, r.theta);
      run_one(1.5 * mx);
    }
    std::vector<RunResult> all = sp.runs;
    std::sort(all.begin(), all.end(), [](const RunResult& a, const RunResult& b) { return a.theta < b.theta; });
    sp.runs.clear();
    for (const auto& r : all) (transporting(r) ? sp.runs : sp.dead).push_back(r);
    // threshold
    std::vector<double> th, q, qe;
    for (const auto& r : sp.runs) {
      th.push_back(r.theta);
      q.push_back(std::max(r.q, 1e-12));
      qe.push_back(std::isfinite(r.q_err) && r.q_err > 0 ? r.q_err : 0.1 * std::max(r.q, 1e-6));
    }
    const auto method = salt ? models::ThresholdFitMethod::linear_q : models::ThresholdFitMethod::q_two_thirds;
    sp.method = salt ? "q linear in Theta" : "q^{2/3} linear in Theta";
    try {
      if (th.size() < 3) throw std::runtime_error("fewer than 3 runs");
      const auto fit = models::fit_threshold(th, q, qe, method);
      sp.theta_d = fit.theta_d;
      sp.theta_d_err = fit.theta_d_err * std::sqrt(std::max(1.0, fit.line.chi2_dof));
    } catch (const std::exception& e) {
      sp.note += std::string("threshold fit: ") + e.what() + "; ";
    }
    // lambda, <w^2> at Theta = 2 Theta_d (the fitted one, with its error; the guess,
    // a fixed point, if the fit failed)
    const bool fitted = std::isfinite(sp.theta_d) && sp.theta_d > 0;
    const double at = 2.0 * (fitted ? sp.theta_d : g);
    const double at_err = fitted ? 2.0 * fin(sp.theta_d_err) : 0.0;
    std::vector<double> lam, lame, w2, w2e;
    for (const auto& r : sp.runs) {
      lam.push_back(r.lambda); lame.push_back(fin(r.lambda_err));
      w2.push_back(r.w2); w2e.push_back(fin(r.w2_err));
    }
    std::tie(sp.lambda2, sp.lambda2_err) = validation::interp_linear(th, lam, lame, at, at_err);
    std::tie(sp.w2_2, sp.w2_2_err) = validation::interp_linear(th, w2, w2e, at, at_err);
    // figUU and figNU at this density ratio (fits with honest errors: the
    // scatter of the runs inflates their error bars)
    if (std::isfinite(sp.theta_d) && sp.theta_d > 0 && sp.runs.size() >= 3) {
      std::vector<double> x, ub, ube, nn, nne;
      for (const auto& r : sp.runs) {
        x.push_back(std::sqrt(r.theta / sp.theta_d));
        ub.push_back(r.u_bar / std::sqrt(s - 1.0));
        ube.push_back(fin(r.u_bar_err) / std::sqrt(s - 1.0));
        nn.push_back(r.n);
        nne.push_back(fin(r.n_err));
      }
      try {
        const auto f = validation::transport::fit_linear_honest(x, ub, ube);
        sp.u_th = f.intercept + f.slope;
        sp.u_th_err = std::sqrt(std::max(0.0, f.intercept_err * f.intercept_err + f.slope_err * f.slope_err +
                                                   2.0 * f.cov_intercept_slope));
        const auto g = validation::transport::fit_linear_honest(th, nn, nne);
        if (g.slope > 0) {
          sp.mu_d = 6.0 / (M_PI * g.slope);
          sp.mu_d_err = sp.mu_d * g.slope_err / g.slope;
        }
      } catch (const std::exception& e) {
        sp.note += std::string("u-bar / n fits: ") + e.what() + "; ";
      }
    }
    return sp;
  };
  std::vector<SPoint> pts(s_list.size());
  std::vector<double> bed_parts(s_list.size(), 0.0);
  std::vector<std::exception_ptr> failed(s_list.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t n; (n = next++) < s_list.size();) {
      const std::size_t k = s_list.size() - 1 - n;  // largest s first
      try {
        pts[k] = one_s(s_list[k], bed_parts[k]);
      } catch (...) {
        failed[k] = std::current_exception();
      }
    }
  };
  {
    std::vector<std::thread> pool;
    for (int j = 1; j < std::min<int>(drv.jobs(), static_cast<int>(s_list.size())); ++j) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
  for (double b : bed_parts) bed_s += b;

  // ---- rows -----------------------------------------------------------------
  for (const auto& p : pts) {
    const double paper = p.s == 2 ? 0.12 : p.s == 2000 ? 0.004 : kNaN;
    std::string runs;
    for (const auto& r : p.runs)
      runs += "Theta " + core::format_double(r.theta) + ": q = " + core::format_double(r.q) + " +- " + core::format_double(fin(r.q_err)) +
              (r.steady ? "" : " (not steady)") + "; ";
    for (const auto& r : p.dead) runs += "Theta " + core::format_double(r.theta) + ": no transport (left out); ";
    drv.add({"dynamic threshold at s = " + core::format_double(p.s) + " (figUthS)", "Theta_d", p.theta_d, fin(p.theta_d_err),
             kNaN, "", paper, kNaN, p.wall_s, p.method + "; " + runs + p.note});
    drv.add({"transport-layer thickness at Theta = 2 Theta_d, s = " + core::format_double(p.s) + " (figLS)", "lambda [d]", p.lambda2,
             fin(p.lambda2_err), kNaN, "", kNaN, kNaN, p.wall_s,
             "interpolated in Theta between the runs; error: the runs' and that of 2 Theta_d"});
    drv.add({"vertical energy at Theta = 2 Theta_d, s = " + core::format_double(p.s) + " (figLS)", "<w^2>/g [d]", p.w2_2,
             fin(p.w2_2_err), kNaN, "", kNaN, kNaN, p.wall_s, "flux-weighted <w^2> (src/diagnostics/transport.hpp)"});
    drv.add({"grain velocity at the threshold, s = " + core::format_double(p.s) + " (figUU: u-bar at Theta = Theta_d)",
             "u-bar(Theta_d) [sqrt((s-1) g d)]", p.u_th, fin(p.u_th_err), kNaN, "", kNaN, kNaN, p.wall_s,
             "u-bar linear in sqrt(Theta/Theta_d) through the runs, extrapolated to 1"});
    drv.add({"effective friction mu_d from n(Theta), s = " + core::format_double(p.s) + " (figNU, nbedload)", "mu_d", p.mu_d,
             fin(p.mu_d_err), kNaN, "", 1.0, kNaN, p.wall_s, "paper: mu_d ~ 1 'in both cases' (bed load and saltation)"});
  }
  // figUU: "the different curves ... cross at Theta ~ Theta_d": the grain
  // velocities at threshold of all density ratios agree with one value. A
  // chi-square test of the extrapolated values against their weighted mean
  // (the 99 % quantile of chi^2 with n - 1 degrees of freedom). Reported,
  // not a verdict: each extrapolation is a line through the 3 runs of its
  // density ratio, so its error bar rests on one degree of freedom and is
  // itself uncertain by about 70 %; a verdict needs replicas (seeds) per s.
  {
    double sw = 0, swx = 0;
    std::vector<std::pair<double, double>> ut;
    for (const auto& p : pts)
      if (std::isfinite(p.u_th) && p.u_th_err > 0) ut.emplace_back(p.u_th, p.u_th_err);
    if (ut.size() >= 2) {
      for (const auto& [v, e] : ut) {
        sw += 1.0 / (e * e);
        swx += v / (e * e);
      }
      const double mean = swx / sw, mean_err = 1.0 / std::sqrt(sw);
      double chi2 = 0;
      for (const auto& [v, e] : ut) chi2 += (v - mean) * (v - mean) / (e * e);
      const double dof = static_cast<double>(ut.size() - 1);
      const double crit = gsl_cdf_chisq_Qinv(0.01, dof) / dof;
      drv.add({"figUU: the u-bar curves of all s cross at Theta_d (one grain velocity at threshold, chi-square test)",
               "chi2/dof of u-bar(Theta_d) about the weighted mean", chi2 / dof, 0, 0, "99 % quantile of chi2/dof", kNaN,
               kNaN, validation::Driver::seconds_since(tb),
               std::string(chi2 / dof > crit ? "one common value rejected" : "consistent with one common value") +
                   " at 99 % (chi2/dof " + core::format_double(chi2 / dof) + " against " + core::format_double(crit) +
                   "), informative: each value's error bar rests on one degree of freedom; " + std::to_string(ut.size()) +
                   " density ratios; weighted mean " + core::format_double(mean) + " +- " + core::format_double(mean_err) +
                   " sqrt((s-1) g d)",
               true});
      drv.add({"figUU: the common grain velocity at threshold (weighted mean over s)", "u-bar(Theta_d) [sqrt((s-1) g d)]", mean,
               mean_err, 1.0, "paper: 'a prefactor slightly smaller than unity, whatever the transport regime'", kNaN, kNaN,
               validation::Driver::seconds_since(tb),
               "informative: the paper gives no number; with its mu_d = 1, mu_s = 6 mu_d, C_d^inf its own (ud, upbedload) "
               "give 2.37 (driver paper_open)"});
    }
  }
  const auto& lo = pts.front();
  const auto& hi = pts.back();
  const double total = validation::Driver::seconds_since(tb);
  if (std::isfinite(lo.theta_d) && std::isfinite(hi.theta_d) && lo.theta_d > 0) {
    const double ratio = hi.theta_d / lo.theta_d;
    const double ratio_err = ratio * std::hypot(fin(lo.theta_d_err) / lo.theta_d, fin(hi.theta_d_err) / hi.theta_d);
    const double paper_ratio = 0.004 / 0.12;
    if (lo.s == 2.0 && hi.s == 2000.0) {
      // The paper gives Theta_d at s = 2 and 2000 only, each "consistent
      // with experimental ones within a factor of 2" (section "Saturated
      // flux"): their ratio is known to a factor 4. The metric is
      // |ln(ratio / 0.033)| / ln 4; a ratio of 1 (no decrease) gives 2.46.
      drv.add({"Theta_d(2000) / Theta_d(2) against the paper's 0.004 / 0.12 (figUthS: 'decreases rapidly')",
               "|ln(ratio / 0.033)| / ln 4", std::fabs(std::log(ratio / paper_ratio)) / std::log(4.0),
               ratio_err / ratio / std::log(4.0), 0, "paper: 0.004/0.12 = 0.033 from s = 2 to 2000", paper_ratio, 1.0,
               total, "ratio = " + core::format_double(ratio) + " +- " + core::format_double(ratio_err) +
               "; tolerance: the paper's factor 2 on each Theta_d", true});
    } else {
      // The paper gives no Theta_d between its two density ratios: the
      // ratio over a shorter sweep has no reference to fail against.
      drv.add({"Theta_d decreases with s (figUthS: 'decreases rapidly with the density ratio')",
               "Theta_d(s = " + core::format_double(hi.s) + ") / Theta_d(s = 2)", ratio, ratio_err, paper_ratio,
               "paper: 0.004/0.12 = 0.033 from s = 2 to 2000", paper_ratio, kNaN, total,
               "informative: the paper gives Theta_d at s = 2 and 2000 only; the full tier compares its ratio", false});
    }
  }
  drv.add({"bed load: lambda ~ d at s = 2 (figLS dashed line; figQZ: d/2 to d)", "|ln(lambda / d)| / ln 2",
           validation::factor2_metric(lo.lambda2, 1.0), lo.lambda2 > 0 ? fin(lo.lambda2_err) / lo.lambda2 / std::log(2.0) : 0.0,
           1.0, "paper: lambda ~ d", kNaN, 1.0, lo.wall_s,
           "lambda = " + core::format_double(lo.lambda2) + " +- " + core::format_double(fin(lo.lambda2_err)) +
               " d (autocorrelation error of the runs and the error of 2 Theta_d; no seed spread); tolerance: factor 2 "
               "(paper: 'from d/2 to d'), so a lambda near the paper's own lower end d/2 sits on the boundary",
           true});
  // large-s slope of lambda(s)
  std::vector<double> ls, ll, lr;  // lr: relative error of lambda (the error of ln lambda)
  for (const auto& p : pts)
    if (p.s >= (full ? 100.0 : 10.0) && p.lambda2 > 0) {
      ls.push_back(std::log(p.s));
      ll.push_back(std::log(p.lambda2));
      lr.push_back(fin(p.lambda2_err) / p.lambda2);
    }
  double slope = kNaN, slope_err = 0;
  if (ls.size() == 2) {
    // two points: the slope's error from the two lambdas' errors
    slope = (ll[1] - ll[0]) / (ls[1] - ls[0]);
    slope_err = std::hypot(lr[0], lr[1]) / std::fabs(ls[1] - ls[0]);
  } else if (ls.size() > 2) {
    const auto f = models::fit_linear(ls, ll);
    slope = f.slope; slope_err = f.slope_err;
  }
  drv.add({"saltation: lambda propto s d at large s (figLS solid line)", "d ln lambda / d ln s", slope, slope_err, 1.0,
           "paper: lambda propto rho_p/rho_f d", 1.0, 0.5, total,
           std::string("slope over s >= ") + (full ? "100" : "10") +
               "; tolerance 0.5 (slope in [0.5, 1.5]): the quick tier has ~1500 grains, so at large s only a few grains saltate"});
  // <w^2> ~ g d criterion: s where <w^2>/g crosses d, and lambda vs <w^2>/g at the largest s
  double s_star = kNaN;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const double a = pts[k].w2_2, b = pts[k + 1].w2_2;
    if (a > 0 && b > 0 && (a - 1.0) * (b - 1.0) <= 0) {
      const double w = std::log(1.0 / a) / std::log(b / a);
      s_star = std::exp(std::log(pts[k].s) + w * (std::log(pts[k + 1].s) - std::log(pts[k].s)));
      break;
    }
  }
  drv.add({"bed load -> saltation: s where <w^2> = g d (criterion of section 'Transport layer')", "s*", s_star, 0, kNaN, "",
           10.0, kNaN, total,
           std::isfinite(s_star) ? "paper: bed-load properties for s <~ 10, saltation well established above a few hundred"
                                 : "<w^2>/g d does not cross 1 within the s range of this tier"});
  // The error of ln(lambda g / <w^2>): the two relative errors in quadrature
  // (both from the same runs; positively correlated errors would make it
  // smaller, so this is the conservative side).
  if (hi.w2_2 > 0 && hi.lambda2 > 0)
    drv.add({"saltation: lambda follows the hop height <w^2>/g at the largest s (figLS)", "|ln(lambda g / <w^2>)| / ln 2",
             validation::factor2_metric(hi.lambda2, hi.w2_2),
             std::hypot(fin(hi.lambda2_err) / hi.lambda2, fin(hi.w2_2_err) / hi.w2_2) / std::log(2.0), 1.0,
             "paper figLS: the two coincide for s >~ 10", kNaN, 1.0, total,
             "s = " + core::format_double(hi.s) + ": lambda = " + core::format_double(hi.lambda2) + " +- " +
                 core::format_double(fin(hi.lambda2_err)) + " d, <w^2>/g = " + core::format_double(hi.w2_2) + " +- " +
                 core::format_double(fin(hi.w2_2_err)) + " d; tolerance: factor 2 (the paper shows the two on a log scale)",
             true});

  // ---- tables and figures -----------------------------------------------------
  core::Table t;
  t.title = "density sweep: Theta_d and, at Theta = 2 Theta_d, lambda and <w^2>/g against s (figUthS, figLS)";
  t.comments = {"L = " + len + " d, " + cnt + " grains, quasi-2D, Re = 10; bed preparation " + core::format_double(bed_s) + " s in all (each run prepares the same seeded bed)",
                "error bars: threshold-fit standard error (scaled by sqrt(chi2/dof) when > 1); lambda, <w^2>: propagated run errors and the error of 2 Theta_d"};
  t.columns = {"s[-]", "Theta_d[-]", "Theta_d_err[-]", "lambda[d]", "lambda_err[d]", "w2_over_g[d]", "w2_err[d]"};
  for (const auto& p : pts)
    t.rows.push_back({p.s, fin(p.theta_d), fin(p.theta_d_err), fin(p.lambda2), fin(p.lambda2_err), fin(p.w2_2), fin(p.w2_2_err)});
  drv.write_table("density_sweep.dat", t);
  core::Table r;
  r.title = "all runs of the density sweep";
  r.columns = {"s[-]",      "Theta[-]",         "q_sat[d*sqrt(g*d)]", "q_err[d*sqrt(g*d)]", "lambda[d]", "lambda_err[d]",
               "w2[g*d]",   "n[1/d^2]",         "u_bar[sqrt(g*d)]",   "steady[0/1]",        "wall[s]"};
  for (const auto& p : pts)
    for (const auto* v : {&p.runs, &p.dead})
      for (const auto& x : *v)
      r.rows.push_back({p.s, x.theta, x.q, fin(x.q_err), x.lambda, fin(x.lambda_err), x.w2, x.n, x.u_bar, x.steady ? 1.0 : 0.0, x.wall_s});
  drv.write_table("density_runs.dat", r);
  core::Table pp;
  pp.title = "the paper's thresholds (section 'Saturated flux')";
  pp.columns = {"s[-]", "Theta_d[-]"};
  pp.rows = {{2, 0.12}, {2000, 0.004}};
  drv.write_table("paper_threshold.dat", pp);

  drv.add_figure("figUthS", "figUthS: dynamic threshold Shields number Theta_d against the density ratio s (sedrans runs, "
                            "threshold fit with its standard error; paper values at s = 2 and 2000)",
                 "set logscale xy\nset xlabel 's = {/Symbol r}_p/{/Symbol r}_f'\nset ylabel '{/Symbol Q}_d'\nset xrange [1:3000]\n"
                 "plot 'density_sweep.dat' u 1:($2 > 0 ? $2 : 1/0):3 w yerr pt 7 ps 1 lc rgb 'black' t 'sedrans', \\\n"
                 "  'paper_threshold.dat' u 1:2 w p pt 6 ps 2 lc rgb 'red' t 'paper (text)'");
  drv.add_figure("figLS", "figLS: transport-layer thickness lambda (filled) and vertical energy <w^2>/g (open) at Theta = 2 Theta_d "
                          "against s; dashed: lambda = d; solid: lambda = 0.025 s d (the paper's lambda ~ 50 d at s = 2000)",
                 "set logscale xy\nset xlabel 's = {/Symbol r}_p/{/Symbol r}_f'\nset ylabel '{/Symbol l}/d,  <w^2>/(gd)'\nset xrange [1:3000]\n"
                 "set key top left\n"
                 "plot 'density_sweep.dat' u 1:($4 > 0 ? $4 : 1/0):5 w yerr pt 7 ps 1 lc rgb 'black' t '{/Symbol l}', \\\n"
                 "  '' u 1:($6 > 0 ? $6 : 1/0):7 w yerr pt 6 ps 1.2 lc rgb 'blue' t '<w^2>/g', \\\n"
                 "  1 w l dt 2 lc rgb 'gray40' t '{/Symbol l} = d', 0.025*x w l lc rgb 'gray20' t '{/Symbol l} = 0.025 s d'");
  drv.add_figure("density_flux", "Saturated flux q_sat against Theta for each s of the sweep: the runs behind the threshold fits (Theta = 1.5, 2, 3 x the first guess of Theta_d)",
                 "set logscale x\nset xlabel '{/Symbol Q}'\nset ylabel 'q_{sat} [d (gd)^{1/2}]'\nset logscale y\nset format y '%g'\nset key top left\n"
                 "plot for [s in '" + [&] {
                   std::string v;
                   for (double s : s_list) v += core::format_double(s) + " ";
                   return v;
                 }() + "'] 'density_runs.dat' u ($1 == s+0 ? $2 : 1/0):3:4 w yerr pt 7 t 's = '.s");
  return drv.finish();
}
