// The fluid's turbulent fluctuations seen by the grains ([fluctuations],
// models/turbulent_fluctuations.hpp; not the paper's model, issue 34 item 2):
//  (b) their effect on q_sat and Theta_d in water (s = 2) and air
//      (s = 2000): the same runs with and without them (the runs without are
//      the paper's model); a table of q_sat with error bars and, in the full
//      tier, Theta_d fitted to a sweep of each (INFO rows: no reference);
//  (c) suspension (validation/scenes/suspension_water.toml: s = 2, Re = 5,
//      Theta = 1, w_s/u* = 0.21): the volume fraction above the bed-load
//      layer against the Rouse profile c ~ z^-P of the constant-stress layer
//      (models/rouse.hpp), P = w_s/(kappa u*) with w_s from models/settling;
//      the exponent fitted between z_a and z_b against P, and the same
//      profile without the fluctuations for contrast.
// The tracer statistics of the model (variances, Reynolds stress,
// Lagrangian time) are a unit test: tests/coupling/test_fluctuations.cpp.
#include <atomic>
#include <cmath>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "driver.hpp"
#include "models/fits.hpp"
#include "models/rouse.hpp"
#include "models/settling.hpp"
#include "transport_sweep.hpp"

using namespace sedrans;
namespace tr = sedrans::validation::transport;
using validation::fmt;
using tr::kNaN;

namespace {

const std::string kOn = "fluctuations.model=langevin";

struct Job {
  std::string medium, scene, name;
  double theta = 0;
  bool on = false;
  std::vector<std::string> overrides;
  tr::Point result;
};

// Volume fraction of the transport profile (columns z, phi) averaged in
// log-spaced bins between z_a and z_b: the layers of a bin are neighbours
// and correlated, the bins much less so, so the fit's residual scatter is a
// fairer error bar than the one of the 0.1 d layers.
struct Binned {
  std::vector<double> lz, lphi, z, phi;
};
Binned log_bins(const tr::Point& p, double z_a, double z_b, int nbins) {
  Binned b;
  const auto z = tr::Point::column(p.transport_profile, 0), phi = tr::Point::column(p.transport_profile, 1);
  for (int k = 0; k < nbins; ++k) {
    const double lo = z_a * std::pow(z_b / z_a, static_cast<double>(k) / nbins);
    const double hi = z_a * std::pow(z_b / z_a, static_cast<double>(k + 1) / nbins);
    double s = 0, sz = 0;
    int n = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
      if (z[i] >= lo && z[i] < hi && std::isfinite(phi[i])) {
        s += phi[i];
        sz += z[i];
        ++n;
      }
    if (n == 0 || !(s > 0.0)) continue;
    b.z.push_back(sz / n);
    b.phi.push_back(s / n);
    b.lz.push_back(std::log(sz / n));
    b.lphi.push_back(std::log(s / n));
  }
  return b;
}

// Highest height (of the 0.1 d layers above z_a) below which phi stays above
// `floor`: where the grains of a run this short stop sampling the profile.
double top_of_profile(const tr::Point& p, double z_a, double floor) {
  const auto z = tr::Point::column(p.transport_profile, 0), phi = tr::Point::column(p.transport_profile, 1);
  double top = z_a;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] < z_a) continue;
    if (!(phi[i] > floor)) break;
    top = z[i];
  }
  return top;
}

}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("fluctuations", argc, argv, true);
  const bool full = drv.full();
  const bool reuse = tr::reuse_runs(argc, argv);
  const std::string dir = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/";
  const std::string water = dir + "transport_water.toml", air = dir + "transport_air.toml",
                    susp = dir + "suspension_water.toml";

  // ---- the runs -------------------------------------------------------------
  // quick: one Shields number per medium in small boxes (a few CPU-s each);
  // full: the sweeps that give Theta_d, in the scenes' boxes.
  const std::vector<double> th_water = full ? std::vector<double>{0.16, 0.2, 0.3, 0.5} : std::vector<double>{0.3};
  const std::vector<double> th_air = full ? std::vector<double>{0.01, 0.015, 0.02, 0.03} : std::vector<double>{0.02};
  const std::vector<std::string> ov_water =
      full ? std::vector<std::string>{}
           : std::vector<std::string>{"grains.length=20", "grains.count=300", "transport.duration=60",
                                      "grains.relax_time=100", "coupling.layer_height=15"};
  const std::vector<std::string> ov_air =
      full ? std::vector<std::string>{}
           : std::vector<std::string>{"grains.length=40", "grains.count=600", "transport.duration=60",
                                      "grains.relax_time=100", "coupling.layer_height=300"};
  const std::vector<std::string> ov_susp =
      full ? std::vector<std::string>{"transport.duration=1000"}
               : std::vector<std::string>{"grains.length=20", "grains.count=600", "transport.duration=60",
                                      "grains.relax_time=100", "coupling.layer_height=40"};
  std::vector<Job> jobs;
  for (bool on : {false, true}) {
    const std::string tag = on ? "on" : "off";
    for (double th : th_water) jobs.push_back({"water", water, "runs/water_" + tag + "/theta_" + core::format_double(th), th, on, ov_water, {}});
    for (double th : th_air) jobs.push_back({"air", air, "runs/air_" + tag + "/theta_" + core::format_double(th), th, on, ov_air, {}});
    // the suspension scene names the model: off is model = none
    std::vector<std::string> o = ov_susp;
    if (!on) o.push_back("fluctuations.model=none");
    jobs.push_back({"suspension", susp, "runs/suspension_" + tag, 1.0, on, o, {}});
  }
  std::atomic<std::size_t> next{0};
  std::mutex out;
  auto worker = [&] {
    for (std::size_t j; (j = next++) < jobs.size();) {
      auto& job = jobs[j];
      std::vector<std::string> ov = job.overrides;
      if (job.on && job.medium != "suspension") ov.push_back(kOn);
      job.result = tr::run_point(drv, job.scene, job.theta, ov, reuse, job.name);
      std::lock_guard<std::mutex> lock(out);
      std::cout << "fluctuations: " << job.name << ": q_sat = " << job.result.get("q_sat") << ", "
                << job.result.wall_s << " s" << (job.result.ok ? "" : " (" + job.result.error + ")") << std::endl;
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < drv.jobs(); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  const double total = validation::Driver::seconds_since(t0);
  if (drv.listing()) return drv.finish();
  int failed = 0;
  for (const auto& j : jobs)
    if (!j.result.ok) {
      ++failed;
      drv.add({"run " + j.name + " completes", "run", 0, 0, 1, "sedrans run", kNaN, 0, j.result.wall_s, j.result.error});
    }
  auto find = [&](const std::string& medium, double th, bool on) -> const tr::Point* {
    for (const auto& j : jobs)
      if (j.medium == medium && j.theta == th && j.on == on && j.result.ok) return &j.result;
    return nullptr;
  };

  // ---- (b) q_sat and Theta_d with and without ------------------------------
  std::vector<std::vector<std::string>> rows;
  for (const auto& [medium, ths] : {std::pair{std::string("water"), th_water}, {std::string("air"), th_air}}) {
    std::vector<double> th_off, q_off, qe_off, th_on, q_on, qe_on;
    double wall = 0;
    for (double th : ths) {
      const auto* a = find(medium, th, false);
      const auto* b = find(medium, th, true);
      if (!a || !b) continue;
      wall += a->wall_s + b->wall_s;
      const double qa = a->get("q_sat"), qae = a->get("q_sat_err"), qb = b->get("q_sat"), qbe = b->get("q_sat_err");
      th_off.push_back(th); q_off.push_back(qa); qe_off.push_back(qae);
      th_on.push_back(th); q_on.push_back(qb); qe_on.push_back(qbe);
      const validation::Ratio r = validation::ratio_with_error(qb, qbe, qa, qae);
      const bool sig = std::fabs(r.value - 1.0) > 2.0 * r.err;
      drv.add({medium + ", Theta = " + core::format_double(th) + ": q_sat with fluctuations / without", "ratio", r.value, r.err,
               0, "", kNaN, kNaN, a->wall_s + b->wall_s,
               std::string(sig ? "differs from 1 by more than two error bars" : "within two error bars of 1") +
                   " (autocorrelation errors of the two runs; one bed seed)"});
      rows.push_back({medium, core::format_double(th), fmt(qa, 4) + " +- " + fmt(qae, 2), fmt(qb, 4) + " +- " + fmt(qbe, 2),
                      fmt(r.value, 4) + " +- " + fmt(r.err, 2), fmt(a->get("lambda"), 3), fmt(b->get("lambda"), 3),
                      fmt(a->get("u_bar"), 3), fmt(b->get("u_bar"), 3)});
    }
    // Theta_d: the threshold fit of the sweep (bed load: q^{2/3} linear in Theta; saltation: q linear)
    if (th_off.size() >= 3) {
      const auto method = medium == "water" ? models::ThresholdFitMethod::q_two_thirds : models::ThresholdFitMethod::linear_q;
      try {
        const auto fa = models::fit_threshold(th_off, q_off, qe_off, method);
        const auto fb = models::fit_threshold(th_on, q_on, qe_on, method);
        const double d = fb.theta_d - fa.theta_d, de = std::hypot(fa.theta_d_err, fb.theta_d_err);
        drv.add({medium + ": Theta_d without fluctuations (threshold fit of the sweep)", "Theta_d", fa.theta_d, fa.theta_d_err, 0,
                 "", kNaN, kNaN, wall, "the paper's model in this box"});
        drv.add({medium + ": Theta_d with fluctuations (threshold fit of the sweep)", "Theta_d", fb.theta_d, fb.theta_d_err, 0, "",
                 kNaN, kNaN, wall,
                 "change " + fmt(d, 3) + " +- " + fmt(de, 2) +
                     (std::fabs(d) > 2.0 * de ? " (more than two error bars)" : " (within two error bars)")});
        rows.push_back({medium, "Theta_d", fmt(fa.theta_d, 4) + " +- " + fmt(fa.theta_d_err, 2),
                        fmt(fb.theta_d, 4) + " +- " + fmt(fb.theta_d_err, 2), "", "", "", "", ""});
      } catch (const std::exception& e) {
        drv.add({medium + ": Theta_d fits", "fit", 0, 0, 1, "", kNaN, 0, wall, std::string("fit failed: ") + e.what()});
      }
    }
  }
  drv.add_text_table("fluct_qsat",
                     "q_sat [d sqrt(g d)] with and without the fluid fluctuations (autocorrelation error bars; Theta_d: "
                     "threshold fit of the sweep, full tier), lambda [d] and u-bar [sqrt(g d)]" +
                         std::string(full ? "" : "; quick tier: small boxes, one Shields number per medium"),
                     {"medium", "Theta", "q_sat without", "q_sat with", "with / without", "lambda without", "lambda with",
                      "u-bar without", "u-bar with"},
                     rows);

  // ---- (c) suspension against Rouse ------------------------------------------
  const auto* s_on = find("suspension", 1.0, true);
  const auto* s_off = find("suspension", 1.0, false);
  if (s_on) {
    const double s = s_on->get("s"), u_star = s_on->get("u_star");
    const auto sc = scene::load_scene(susp, ov_susp);
    const double re = sc.real("transport", "Re"), kappa = sc.real("coupling", "kappa");
    models::DragLaw law;
    law.cd_inf = sc.real("coupling", "cd_inf");
    law.r_c = sc.real("coupling", "R_u_c");
    const double w_s = models::settling_velocity(s, re, law).w;  // [sqrt(g d)]
    const double P = models::rouse_number(w_s, kappa, u_star);
    // z_a: above the bed-load layer, taken as twice the top of the profile
    // the paper's model gives for the same scene (the run without
    // fluctuations: phi above 1e-4 phi_b), and at least 4 d; z_b: where the
    // profile with fluctuations is still sampled (phi above 1e-4 phi_b, a few
    // grain passages per layer), at most 2/3 of the feedback layers' height.
    const double height = sc.real("coupling", "layer_height");
    const double top_off = s_off ? top_of_profile(*s_off, 0.0, 1e-4 * s_off->get("phi_b")) : 1.0;
    const double z_a = std::max(4.0, 2.0 * top_off);
    const double z_b = std::min(2.0 / 3.0 * height, top_of_profile(*s_on, z_a, 1e-4 * s_on->get("phi_b")));
    const double wall = s_on->wall_s;
    const std::string setup = "s = " + fmt(s) + ", Re = " + fmt(re) + ", Theta = " + fmt(s_on->theta) + ", u* = " + fmt(u_star, 3) + ", w_s = " +
                              fmt(w_s, 3) + " sqrt(g d), w_s/u* = " + fmt(w_s / u_star, 3) + ", P = " + fmt(P, 3);
    drv.add({"suspension: Rouse number w_s/(kappa u*) of the scene", "P", P, 0, 0, "models/rouse.hpp, models/settling.hpp",
             kNaN, kNaN, 0, setup});
    if (z_b > 1.5 * z_a) {
      const Binned b = log_bins(*s_on, z_a, z_b, 10);
      try {
        const auto f = models::fit_linear(b.lz, b.lphi);
        const double p_fit = -f.slope, p_err = f.slope_err;
        validation::Row row{"suspension with fluctuations: exponent of phi ~ z^-P between z_a = " + fmt(z_a, 3) + " d and z_b = " +
                                fmt(z_b, 3) + " d against the Rouse number",
                            "P", p_fit, p_err, P, "Rouse (1937), models/rouse.hpp", kNaN, kNaN, wall,
                            setup + "; error bar: residual scatter of 10 log-spaced bins (one run)"};
        // Full tier: a verdict. The tolerance is the spread of the measured
        // sediment diffusivities about the eddy viscosity in suspension
        // experiments (van Rijn 1984: beta = K/nu_t from 1 to ~1.5, i.e. a
        // Rouse number known to a factor ~1.3): the model's Schmidt number is
        // 1 by construction (c_t = 1/c_w^2), so a grain population that
        // followed its fluid would sit at P; inertia, the missing
        // well-mixed drift correction in the bed-load layer and the
        // feedback are the departures this row measures. Quick tier: a run
        // too short to be at equilibrium, shown, not judged.
        if (full) row.tolerance = 0.3;
        else row.note += "; quick tier: 60 sqrt(d/g), far from equilibrium (the profile fills from below over ~z/w_s ~ 100 sqrt(d/g)): informative";
        drv.add(row);
        // where it departs: the lowest and highest bins outside a factor 1.5 of the fitted-at-z_a Rouse curve
        std::string above;
        for (std::size_t k = 0; k < b.z.size(); ++k) {
          const double rouse = b.phi.front() * models::rouse_boundary_layer(b.z[k], b.z.front(), P);
          if (std::fabs(std::log(b.phi[k] / rouse)) > std::log(1.5) && above.empty()) above = fmt(b.z[k], 3);
        }
        drv.add({"suspension with fluctuations: first height above z_a where phi leaves a factor 1.5 of the Rouse curve "
                 "through the lowest bin",
                 "z [d] (NaN: nowhere up to z_b)", above.empty() ? kNaN : std::stod(above), 0, 0, "", kNaN, kNaN, wall, setup});
        core::Table t;
        t.title = "suspension: binned volume fraction with fluctuations and the Rouse profile through the lowest bin";
        t.columns = {"z[d]", "phi[-]", "rouse[-]", "fit[-]"};
        for (std::size_t k = 0; k < b.z.size(); ++k)
          t.rows.push_back({b.z[k], b.phi[k], b.phi.front() * models::rouse_boundary_layer(b.z[k], b.z.front(), P),
                            std::exp(f.intercept + f.slope * b.lz[k])});
        drv.write_table("suspension_fit.dat", t);
      } catch (const std::exception& e) {
        drv.add({"suspension: fit of the profile", "fit", 0, 0, 1, "", kNaN, 0, wall, std::string("fit failed: ") + e.what()});
      }
    } else {
      drv.add({"suspension: profile above the bed-load layer", "z_b / z_a", z_b / z_a, 0, 1.5, "", kNaN, kNaN, wall,
               "no suspension region: the profile ends at z_b = " + fmt(z_b, 3) + " d, z_a = " + fmt(z_a, 3) + " d"});
    }
    if (s_off)
      drv.add({"suspension without fluctuations (the paper's model): top of the sampled profile", "z [d]", top_off, 0, 0, "",
               kNaN, kNaN, s_off->wall_s,
               "phi above 1e-4 phi_b up to here; with fluctuations up to " + fmt(z_b, 3) + " d (the RANS column has no "
               "vertical velocity: without fluctuations no grain is suspended)"});
    const std::string p_txt = fmt(P, 3);
    drv.add_figure("suspension_profile",
                   "Suspension (" + setup + "): volume fraction phi(z) with and without the fluid fluctuations, and the "
                   "Rouse profile (z/z_a)^-P through the lowest bin above the bed-load layer (z_a = " + fmt(z_a, 3) + " d)",
                   "set logscale xy\nset xlabel 'z/d'\nset ylabel '{/Symbol f}'\nset xrange [0.5:*]\nset yrange [1e-5:*]\nset key bottom left\n"
                   "plot '" + s_on->name + "/transport_profile.dat' u 1:($2 > 0 ? $2 : 1/0) w l lw 2 lc rgb 'black' t 'with fluctuations', \\\n"
                   "  " + (s_off ? "'" + s_off->name + "/transport_profile.dat' u 1:($2 > 0 ? $2 : 1/0) w l lw 2 dt 2 lc rgb 'gray50' t 'without', \\\n  " : std::string()) +
                   "'suspension_fit.dat' u 1:2 w p pt 7 ps 1.2 lc rgb 'blue' t 'binned', \\\n"
                   "  'suspension_fit.dat' u 1:3 w l lw 2 lc rgb 'red' t 'Rouse, P = " + p_txt + "', \\\n"
                   "  'suspension_fit.dat' u 1:4 w l lw 1 dt 3 lc rgb 'blue' t 'power-law fit'");
  }
  drv.add({"fluctuation runs completed", "failed runs", static_cast<double>(failed), 0, 0, "", kNaN, kNaN, total,
           std::to_string(jobs.size()) + " runs"});
  return drv.finish();
}
