// Claim: hydrodynamic roughness of a static granular bed (paper section
// "Static bed", figure fig_z0). For d u*/nu small the bed is hydrodynamically
// smooth, z0 ~ 0.1 nu/u*; for d >> nu/u* it is rough and z0/d "seems to
// converge to around d/5". Also the static-bed profiles (u, l, tau split).
// eq:l has no dependence on phi, so at large Re* the mixing length grows
// inside the bed and z0 does not settle; the optional closure with its growth
// damped by the local volume fraction (models::differential_length_rate_damped,
// not the paper's) is shown beside it, with the experimental rough-wall
// values of data/external/rough_wall_z0.tsv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "driver.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/volume_fraction.hpp"

using namespace sedrans;

int main(int argc, char** argv) {
  validation::Driver drv("fig_z0", argc, argv);
  const double nan = std::nan("");
  fluid::SolverOptions opt;

  std::vector<double> re_star;
  const int per_decade = drv.full() ? 6 : 3;
  for (int k = -1 * per_decade; k <= 4 * per_decade; ++k) re_star.push_back(std::pow(10.0, static_cast<double>(k) / per_decade));

  // Profiles: the analytic erfc profile always; the measured DEM packing when
  // data/bed_profile_quasi2d.dat exists.
  struct Profile {
    std::string name, label;
    fluid::VolumeFraction phi;
    bool damped = false;  // the phi-damped closure instead of eq:l
  };
  std::vector<Profile> profiles{{"erfc", "analytic phi = (phi_b/2) erfc(z/0.5d), phi_b = 0.6", fluid::AnalyticVolumeFraction{}},
                                {"erfc_damped", "analytic phi, mixing-length growth damped by (1 - phi/phi_b) (not the paper's closure)",
                                 fluid::AnalyticVolumeFraction{}, true}};
  const std::string dem_file = std::string(SEDRANS_DATA_DIR) + "/bed_profile_quasi2d.dat";
  if (std::filesystem::exists(dem_file)) {
    // The DEM table reaches down to the rough base and is noisy (layering) in
    // the bulk; the column starts on the homogeneous-bed asymptote, so the
    // bulk (-9 d <= z < -1.5 d: 6 d above the base up to the surface layer)
    // is replaced by its mean phi_b and the measured surface layer is kept.
    auto tab = fluid::read_volume_fraction_table(dem_file);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < tab.z.size(); ++i)
      if (tab.z[i] >= -9.0 && tab.z[i] < -1.5) {
        sum += tab.phi[i];
        ++n;
      }
    const double phi_b = sum / n;
    fluid::TabulatedVolumeFraction bulk;
    bulk.source = tab.source + " (bulk averaged)";
    for (double z : {-20.0, -2.0}) {
      bulk.z.push_back(z);
      bulk.phi.push_back(phi_b);
    }
    for (std::size_t i = 0; i < tab.z.size(); ++i)
      if (tab.z[i] >= -1.5) {
        bulk.z.push_back(tab.z[i]);
        bulk.phi.push_back(tab.phi[i]);
      }
    profiles.push_back({"dem", "measured phi(z) of a quasi-2D DEM packing (data/bed_profile_quasi2d.dat, phi_b = " +
                                   core::format_double(bulk.phi.front()) + ")",
                        bulk});
  }

  std::string plot = "set logscale xy\nset format y '10^{%L}'\nset xlabel 'Re_* = d u_*/{/Symbol n}'\nset ylabel 'z_0/d'\nset key bottom left\n"
                     "set xrange [0.05:2e4]\nplot 0.1/x w l lw 2 lc rgb 'black' t 'smooth wall z_0 = 0.1 {/Symbol n}/u_*'";
  int color = 0;
  const char* colors[] = {"red", "dark-orange", "blue"};
  for (const auto& prof : profiles) {
    fluid::StaticBedCase base;
    base.phi = prof.phi;
    base.closure.damp_by_volume_fraction = prof.damped;
    const auto t0 = std::chrono::steady_clock::now();
    const auto pts = fluid::sweep_z0(base, re_star, opt);
    const double t_sweep = validation::Driver::seconds_since(t0);
    core::Table t;
    t.title = "z0/d against Re* for a static bed, " + prof.label;
    t.columns = {"Re_star[-]",   "z0_over_d[-]",          "z0_plus[-]", "z0_over_d_at_top_over_10[-]", "converged[0/1]",
                 "smooth_line_z0_over_d[-]", "wall_s[s]", "z_start[d]"};
    t.comments = {"smooth_line_z0_over_d: the smooth-wall z0 = 0.1 nu/u_* in d, 0.1/Re*"};
    int n_conv = 0;
    for (const auto& p : pts) {
      t.rows.push_back({p.re_star, p.z0_over_d, p.z0_plus, p.z0_low_over_d, p.converged ? 1.0 : 0.0, p.smooth_line_over_d, p.wall_s, p.z_s});
      n_conv += p.converged;
    }
    drv.write_table("z0_" + prof.name + ".dat", t);
    const auto& lo = pts.front();
    const auto& hi = pts.back();
    drv.add({prof.name + " bed, smooth limit Re* = " + core::format_double(lo.re_star) + ": z0 u*/nu", "z0+", lo.z0_plus, 0, 0.1,
             "paper (smooth wall z0 = 0.1 nu/u*)", 0.1, 0.3, lo.wall_s,
             "a bed is not a wall: fluid penetrates lambda_b; converged: " + std::string(lo.converged ? "yes" : "no") + "; " +
                 validation::exact_note("the fluid column's ODE on a fixed bed profile (erfc, or the stored profile of one seeded DEM packing), no time average")});
    drv.add({prof.name + " bed, rough limit Re* = " + core::format_double(hi.re_star) + ": z0/d", "z0/d", hi.z0_over_d,
             std::fabs(hi.z0_over_d - hi.z0_low_over_d), 0.2, "paper (z0 -> ~d/5)", 0.2, nan, hi.wall_s,
             "informative: the paper's 'seeming to converge to around d/5'; converged in z: " + std::string(hi.converged ? "yes" : "no")});
    // Plateau: relative change of z0/d over the last decade of Re*.
    double z0_dec = nan;
    for (const auto& p : pts)
      if (std::fabs(std::log10(p.re_star) - (std::log10(hi.re_star) - 1.0)) < 1e-9) z0_dec = p.z0_over_d;
    drv.add({prof.name + " bed: change of z0/d over the last decade of Re* (plateau test)", "|dz0/z0| per decade",
             std::fabs(hi.z0_over_d / z0_dec - 1.0), 0, 0, "", nan, nan, t_sweep,
             "small = plateau; " + std::to_string(n_conv) + "/" + std::to_string(pts.size()) + " points converged in z"});
    plot += ", \\\n  'z0_" + prof.name + ".dat' u 1:2 w lp pt 7 lc rgb '" + colors[color++ % 3] + "' t '" +
            (prof.damped ? std::string("erfc bed, {/Symbol f}-damped closure'") : prof.name + " bed'");
  }
  plot += ", \\\n  0.2 w l dt 2 lc rgb 'gray' t 'd/5 (paper)'";
  // Experimental rough-wall values (data/external/rough_wall_z0.tsv).
  {
    std::ifstream in(std::string(SEDRANS_DATA_DIR) + "/external/rough_wall_z0.tsv");
    std::vector<std::pair<std::string, double>> exp_z0;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::string src, val;
      std::getline(ls, src, '\t');
      std::getline(ls, val, '\t');
      exp_z0.emplace_back(src, std::stod(val));
    }
    int k = 0;
    for (const auto& [src, v] : exp_z0) {
      if (src.rfind("paper B41", 0) == 0) continue;  // the same d/30 as Nikuradse's
      plot += ", \\\n  " + core::format_double(v) + " w l dt " + std::to_string(3 + k++) + " lc rgb 'dark-green' t '" + src + ": z_0 = d/" +
              validation::fmt(1.0 / v, 3) + "'";
    }
    drv.add_text_table("rough_wall_z0", "experimental z0/d of fully rough grain beds (data/external/rough_wall_z0.tsv)",
                       {"source", "z0/d"}, [&] {
                         std::vector<std::vector<std::string>> rows;
                         for (const auto& [src, v] : exp_z0) rows.push_back({src, core::format_double(v)});
                         return rows;
                       }());
  }
  drv.add_figure("fig_z0",
                 "hydrodynamic roughness z0/d of a static bed against Re* = d u*/nu with the paper's closure eq:l and, as "
                 "an option that is not the paper's, eq:l with its growth damped by (1 - phi/phi_b); smooth-wall line "
                 "0.1 nu/u*; green: experimental rough-wall values (Nikuradse k_s/30, the paper's d/24 and d/10)",
                 plot);

  // Profiles at the paper's Re* scale (Re = 10, Theta ~ 0.1 gives Re* ~ 3; show 10).
  {
    fluid::StaticBedCase c;
    c.re_star = 10.0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = fluid::solve_static_bed(c, opt);
    const double dt = validation::Driver::seconds_since(t0);
    core::Table t;
    t.title = "static bed profiles at Re* = 10 (erfc phi, phi_b = 0.6), grain units";
    t.columns = {"z[d]", "u[u_*]", "l[d]", "tau_f[rho_f*u_*^2]", "tau_visc[rho_f*u_*^2]", "tau_turb[rho_f*u_*^2]", "phi_over_phi_b[-]"};
    for (std::size_t i = 0; i < r.profile.size(); ++i)
      if (r.profile.z[i] <= 10.0)
        t.rows.push_back({r.profile.z[i], r.profile.u[i], r.profile.l[i], r.profile.tau[i], r.profile.tau_visc[i], r.profile.tau_turb[i],
                          r.profile.phi[i] / r.phi_b});
    drv.write_table("static_bed_re10.dat", t);
    // Inside the bed u decays like exp(z/lambda_b): measure the slope of ln u over [z_s+0.5, z_s+2].
    const double za = r.z_s + 0.5, zb = r.z_s + 2.0;
    const double ua = fluid::interpolate(r.profile.z, r.profile.u, za), ub = fluid::interpolate(r.profile.z, r.profile.u, zb);
    const double lambda_measured = (zb - za) / std::log(ub / ua);
    drv.add({"static bed Re*=10: penetration length of u inside the bed", "lambda/d", lambda_measured, 0, r.lambda_b,
             "lambda_b = sqrt((1-phi_b)/(18 phi_b))", nan, 0.02, dt,
             "fit of ln u on [z_s+0.5, z_s+2] d; " + validation::exact_note("the fluid column's ODE on a fixed bed, no sampling")});
    drv.add({"static bed Re*=10: fluid stress far above the bed", "tau_f(top)", r.tau_top, 0, 1.0, "rho_f u*^2", nan, nan, dt,
             "informative: the shooting enforces this value as its boundary condition, so it is a convergence "
             "record of the solver, not a result"});
    drv.add_figure("fig_static_bed_profiles",
                   "static bed at Re* = 10: phi/phi_b, u/u*, l/d, total, viscous and turbulent fluid stress (z = 0 where phi = phi_b/2)",
                   "set xlabel 'profile'\nset ylabel 'z/d'\nset yrange [-3:5]\nset xrange [0:3]\nset key bottom right\n"
                   "plot 'static_bed_re10.dat' u 7:1 w l lw 2 lc rgb 'black' t '{/Symbol f}/{/Symbol f}_b', \\\n"
                   "  '' u ($2/5):1 w l lw 2 lc rgb 'red' t 'u/(5u_*)', '' u 3:1 w l lw 2 lc rgb 'blue' t 'l/d', \\\n"
                   "  '' u 4:1 w l lw 2 lc rgb 'dark-green' t '{/Symbol t}^f', '' u 5:1 w l dt 2 lc rgb 'dark-green' t '{/Symbol t}^f_{/Symbol n}', \\\n"
                   "  '' u 6:1 w l dt 3 lc rgb 'dark-green' t '{/Symbol t}^f_t'");
  }
  return drv.finish();
}
