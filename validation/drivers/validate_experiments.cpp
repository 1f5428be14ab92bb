// sedrans against published experiments (issue 29, item 10): the bed-load
// grain velocity against u_* (the form u_p = a (u_* - u_*c) of the flume
// experiments and eq:upbedload) and the aeolian saltation layer (the
// exponential decay of the concentration and flux profiles with a height
// independent of u_*, and a grain velocity nearly independent of u_*:
// Creyssels et al. 2009, Ho et al. 2011, Martin & Kok 2017).
//
// Runs no simulation: it reads what validate_transport_water and
// validate_transport_air wrote in the same report folder (R/transport_water/,
// R/transport_air/, sweep.dat and runs/*/transport_profile.dat), so
// report/report.mk runs it after them. Run alone without those folders it
// says which input is missing and exits 2 (the drivers' "crashed" code: the
// report lists it with its log, make validate RESUME=1 runs it again).
//
// Experimental claims and their provenance: data/external/transport_experiments/.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "driver.hpp"
#include "experiments.hpp"

using namespace sedrans;
namespace ex = sedrans::validation::experiments;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  validation::Driver drv("experiments", argc, argv);
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path report = fs::absolute(drv.dir()).parent_path();
  const fs::path water_dir = report / "transport_water", air_dir = report / "transport_air";

  ex::Inputs in;
  std::string error;
  {
    const std::string file = std::string(SEDRANS_DATA_DIR) + "/external/transport_experiments/claims.tsv";
    std::ifstream cf(file);
    if (!cf) {
      std::cerr << "experiments: " << file << " not found\n";
      return 2;
    }
    in.claims = ex::parse_claims(cf, error);
    if (!error.empty()) {
      std::cerr << "experiments: " << file << ": " << error << "\n";
      return 2;
    }
  }
  std::vector<std::string> missing;
  auto read_sweep = [&](const fs::path& dir) -> std::optional<ex::NamedTable> {
    const auto t = ex::read_named_table(dir / "sweep.dat");
    if (!t.error.empty()) {
      missing.push_back((dir / "sweep.dat").string() + " (" + t.error + ")");
      return std::nullopt;
    }
    for (const char* c : {"Theta", "u_bar", "u_bar_err", "u*"})
      if (!t.has(c)) {
        missing.push_back((dir / "sweep.dat").string() + " (no column " + c + ")");
        return std::nullopt;
      }
    return t;
  };
  in.water = read_sweep(water_dir);
  in.air = read_sweep(air_dir);
  if (in.air) {
    const auto& th = in.air->col("Theta");
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(air_dir / "runs", ec)) {
      const auto prof = ex::read_named_table(e.path() / "transport_profile.dat");
      if (!prof.error.empty() || !prof.has("z") || !prof.has("phi") || !prof.has("theta") || !prof.has("u_p")) continue;
      const double theta = ex::profile_theta(prof);
      if (std::none_of(th.begin(), th.end(), [&](double t) { return std::abs(t - theta) <= 1e-9 * theta; })) continue;
      in.air_profiles.push_back(ex::analyse_air_profile(prof, theta));
    }
    std::sort(in.air_profiles.begin(), in.air_profiles.end(), [](const auto& a, const auto& b) { return a.theta < b.theta; });
    if (in.air_profiles.size() < 3) missing.push_back((air_dir / "runs/*/transport_profile.dat").string() + " (fewer than 3 runs of the sweep)");
  }
  if (!in.water && !in.air) {
    for (const auto& m : missing) std::cerr << "experiments: missing input " << m << "\n";
    std::cerr << "experiments: skipped: run validate_transport_water and validate_transport_air into " << report.string()
              << " first (make validate runs them before this driver)\n";
    return 2;
  }

  for (auto r : ex::experiment_rows(in)) {
    r.run_time_s = validation::Driver::seconds_since(t0);
    drv.add(r);
  }
  // Conditions of the comparison, one row each.
  for (const auto& key : {"saltation_flux_height", "bedload_grain_velocity"}) {
    const auto c = ex::find_claim(in.claims, key);
    if (!c || !std::isfinite(ex::experiment_reynolds(*c))) continue;  // grains not confirmed: no conditions to show
    const bool air = c->rho_p / c->rho_f > 100;
    drv.add({std::string("conditions: grain Reynolds number of ") + c->source, "Re", ex::experiment_reynolds(*c), 0, in.re,
             "these runs' Re", std::nan(""), std::nan(""), validation::Driver::seconds_since(t0),
             std::string("s = ") + validation::fmt(c->rho_p / c->rho_f, 4) + " (runs: " + validation::fmt(air ? in.s_air : in.s_water, 4) +
                 "); Re from d, rho_p, rho_f, nu of claims.tsv (models::reynolds_from_nu_si)"});
  }

  // ---- figures -------------------------------------------------------------
  if (in.water) {
    const auto& w = *in.water;
    const auto v = ex::fit_velocity_slope(w, in.s_water);
    core::Table t;
    t.title = "water sweep (s = 2): mean grain velocity against sqrt(Theta), from transport_water/sweep.dat";
    t.comments = {"fit: u_bar/sqrt((s-1)gd) = a (sqrt(Theta) - sqrt(Theta_0)), a = " + validation::fmt(v.a) + " +- " + validation::fmt(v.a_err, 2) +
                  ", Theta_0 = " + validation::fmt(v.theta_zero) + " +- " + validation::fmt(v.theta_zero_err, 2)};
    t.columns = {"sqrt_Theta[-]", "u_bar_scaled[sqrt((s-1)gd)]", "u_bar_scaled_err[sqrt((s-1)gd)]", "fit[sqrt((s-1)gd)]"};
    const auto& th = w.col("Theta");
    const double sc = std::sqrt(in.s_water - 1.0);
    const double r0 = std::sqrt(std::max(0.0, v.theta_zero));
    for (std::size_t i = 0; i < th.size(); ++i)
      t.rows.push_back({std::sqrt(th[i]), w.col("u_bar")[i] / sc, w.col("u_bar_err")[i] / sc, v.a * (std::sqrt(th[i]) - r0)});
    drv.write_table("experiments_water_velocity.dat", t);
    drv.add_figure("experiments_water_velocity",
                   "bed-load grain velocity u_bar/sqrt((s-1)gd) against sqrt(Theta) = u_*/sqrt((s-1)gd) (water, s = 2, Re = 10) "
                   "and the line u_p = a (u_* - u_*c) fitted to it; the form of the flume experiments (Lajeunesse et al. 2010)",
                   "set xlabel '{/Symbol Q}^{1/2} = u_*/((s-1)gd)^{1/2}'\nset ylabel 'u_{mean}/((s-1)gd)^{1/2} (u_{mean} = q/n)'\nset key top left\n"
                   "plot 'experiments_water_velocity.dat' u 1:2:3 w yerrorbars pt 7 lc rgb 'blue' t 'sedrans', \\\n"
                   "  '' u 1:4 w l lw 2 lc rgb 'black' t sprintf('a = %.2f', " + validation::fmt(v.a, 4) + ")");
  }
  if (in.air && !in.air_profiles.empty()) {
    const auto& a = *in.air;
    const auto& th = a.col("Theta");
    const auto& us = a.col("u*");
    const auto cq = ex::find_claim(in.claims, "saltation_flux_height");
    const double zq = cq ? cq->value : std::nan("");
    core::Table h;
    h.title = "air sweep (s = 2000): decay heights of the concentration (l_c) and flux density (l_q) over z >= 10 d, lambda";
    h.comments = {"experiment: z_q = " + validation::fmt(zq) + " d (Creyssels et al. 2009 as compiled by Martin & Kok 2017)"};
    h.columns = {"u_star[sqrt(gd)]", "l_c[d]", "l_c_err[d]", "l_q[d]", "l_q_err[d]", "lambda[d]", "lambda_err[d]", "u_bar[sqrt(gd)]",
                 "u_bar_err[sqrt(gd)]", "u_p_bed[sqrt(gd)]"};
    for (const auto& p : in.air_profiles) {
      std::size_t i = 0;
      while (i < th.size() && std::abs(th[i] - p.theta) > 1e-9 * p.theta) ++i;
      if (i == th.size() || !p.concentration.ok || !p.flux.ok) continue;
      h.rows.push_back({us[i], p.concentration.length, p.concentration.length_err, p.flux.length, p.flux.length_err,
                        a.has("lambda") ? a.col("lambda")[i] : std::nan(""), a.has("lambda_err") ? a.col("lambda_err")[i] : std::nan(""),
                        a.col("u_bar")[i], a.col("u_bar_err")[i], p.u_p_bed});
    }
    drv.write_table("experiments_air.dat", h);
    const std::string zq_line = std::isfinite(zq) ? ", \\\n  " + validation::fmt(zq) + " w l lw 2 dt 2 lc rgb 'black' t 'z_q, Creyssels et al. 2009 (Re = " +
                                                        validation::fmt(ex::experiment_reynolds(*cq), 2) + ")'"
                                                  : std::string();
    drv.add_figure("experiments_air_heights",
                   "saltation (s = 2000, Re = 10): decay heights of the concentration and of the flux density (exponential fits over "
                   "z >= 10 d) and the layer thickness lambda against u_*, with the wind-tunnel z_q/d of Creyssels et al. (2009)",
                   "set xlabel 'u_* [(gd)^{1/2}]'\nset ylabel 'height [d]'\nset key bottom right\nset yrange [0:*]\n"
                   "set offsets graph 0.03, graph 0.03, graph 0.15, 0\n"
                   "plot 'experiments_air.dat' u 1:2:3 w yerrorbars pt 7 lc rgb 'red' t 'l_c (concentration)', \\\n"
                   "  '' u 1:4:5 w yerrorbars pt 5 lc rgb 'blue' t 'l_q (flux density)', \\\n"
                   "  '' u 1:6:7 w yerrorbars pt 9 lc rgb 'gray40' t '{/Symbol l} (flux-weighted sd)'" + zq_line);
    // the classical alternative u_p ~ u_*, normalised at the first run
    const double u0 = h.rows.empty() ? 1.0 : h.rows.front()[7], x0 = h.rows.empty() ? 1.0 : h.rows.front()[0];
    drv.add_figure("experiments_air_velocity",
                   "saltation: mean grain velocity u_bar = q/n and the near-bed grain velocity (0 <= z <= 2 d) against u_*; "
                   "dashed: u_p ~ u_* (the classical scaling the wind-tunnel experiments of Ho et al. 2011 contradict)",
                   "set xlabel 'u_* [(gd)^{1/2}]'\nset ylabel 'grain velocity [(gd)^{1/2}]'\nset key top left\nset logscale xy\n"
                   "plot 'experiments_air.dat' u 1:8:9 w yerrorbars pt 7 lc rgb 'blue' t 'u_{mean} = q/n (sedrans)', \\\n"
                   "  '' u 1:10 w lp pt 5 lc rgb 'red' t 'u_p, 0 <= z <= 2 d (sedrans)', \\\n"
                   "  '' u 1:(" + validation::fmt(u0, 6) + "*$1/" + validation::fmt(x0, 6) + ") w l dt 2 lc rgb 'black' t 'u_p proportional to u_*'");
    // flux profiles normalised at z = 10 d, with exp(-(z - 10)/z_q)
    std::string plot = "plot ";
    int k = 0;
    std::vector<std::pair<double, ex::NamedTable>> profiles;  // in order of Theta
    for (const auto& e : fs::directory_iterator(air_dir / "runs")) {
      auto prof = ex::read_named_table(e.path() / "transport_profile.dat");
      if (!prof.error.empty() || !prof.has("theta")) continue;
      const double theta = ex::profile_theta(prof);
      if (std::none_of(th.begin(), th.end(), [&](double t) { return std::abs(t - theta) <= 1e-9 * theta; })) continue;
      profiles.emplace_back(theta, std::move(prof));
    }
    std::sort(profiles.begin(), profiles.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [theta, prof] : profiles) {
      const auto& z = prof.col("z");
      const auto& q = prof.col("theta");
      double q10 = std::nan("");
      for (std::size_t i = 0; i < z.size(); ++i)
        if (z[i] >= ex::kSaltationZLo) {
          q10 = q[i];
          break;
        }
      core::Table pt;
      pt.title = "air, Theta = " + validation::fmt(theta) + ": flux density over its value at z = 10 d";
      pt.columns = {"z[d]", "vartheta_over_vartheta_10d[-]"};
      for (std::size_t i = 0; i < z.size(); ++i)
        if (z[i] >= 0 && z[i] <= 200.0 && q[i] > 0) pt.rows.push_back({z[i], q[i] / q10});  // the figure's range
      const std::string file = "experiments_air_profile_" + validation::fmt(theta, 4) + ".dat";
      drv.write_table(file, pt);
      plot += std::string(k++ ? ", \\\n  " : "") + "'" + file + "' u 1:2 w l lw 1.5 t '{/Symbol Q} = " + validation::fmt(theta, 4) + "'";
    }
    if (std::isfinite(zq)) plot += ", \\\n  exp(-(x - 10)/" + validation::fmt(zq) + ") w l lw 2 dt 2 lc rgb 'black' t 'exp(-z/z_q), z_q = " + validation::fmt(zq) + " d'";
    if (k > 0)
      drv.add_figure("experiments_air_profiles",
                     "saltation flux-density profiles vartheta(z)/vartheta(10 d) of the air sweep and the exponential decay with the "
                     "wind-tunnel height z_q/d of Creyssels et al. (2009) (as compiled by Martin & Kok 2017)",
                     "set xlabel 'z [d]'\nset ylabel '{/Symbol J}(z)/{/Symbol J}(10 d)'\nset logscale y\nset xrange [0:200]\n"
                     "set yrange [1e-3:20]\nset key top right\n" + plot);
  }

  const int rc = drv.finish();
  if (!missing.empty()) {
    for (const auto& m : missing) std::cerr << "experiments: missing input " << m << "\n";
    std::cerr << "experiments: incomplete: the rows of the missing input are not written\n";
    return std::max(rc, 2);
  }
  return rc;
}
