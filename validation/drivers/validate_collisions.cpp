// DEM contact law against its closed form (paper section "Contact forces",
// tab:units): a binary head-on collision of the linear spring-dashpot model
// has restitution e = exp(-eta t_c) and duration t_c = pi / sqrt(k/m_eff - eta^2),
// eta = gamma / (2 m_eff). Work-precision in the time step dt = t_c / N: error of
// (e, t_c) against CPU time, and the cheapest N meeting 0.5 %. Extreme
// contacts (e = 0.1, e = 0.99, k = 1e6 m g/d) with the matching dt. Also the
// single-grain settling scenes (terminal velocity against models/).
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "dem/collision_experiment.hpp"
#include "driver.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

using namespace sedrans;

namespace {
struct Measured {
  double err_e, err_tc, e, tc, cpu_s;
};

Measured measure(const dem::ContactModel& m, bool wall, int n, int repeats) {
  const double meff = wall ? 1.0 : 0.5;
  const double e_exact = m.normal.restitution(meff), tc_exact = m.normal.contact_time(meff);
  dem::Collision c{};
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) c = dem::collide(m, 1.0, wall ? 0.0 : 1.0, false, 1.0, 0.0, n);
  const double cpu = validation::Driver::seconds_since(t0) / repeats;
  return {std::fabs(c.restitution - e_exact) / e_exact, std::fabs(c.contact_time - tc_exact) / tc_exact, c.restitution,
          c.contact_time, cpu};
}
}  // namespace

int main(int argc, char** argv) {
  validation::Driver drv("collisions", argc, argv);
  const double nan = std::nan("");
  const auto paper = dem::ContactModel::paper();
  const double tol = 0.005;  // 0.5 %: the accuracy asked of the contact law (issue 3)

  // e and t_c of the paper's parameters (closed form), for the record.
  drv.add({"paper's k = 5000, gamma = 4.7: restitution of a pair of mean grains (closed form)", "e", paper.normal.restitution(0.5), 0,
           0.9, "paper (e = 0.9)", 0.9, nan, 0, "grain against a fixed grain or the floor: e = " +
           core::format_double(paper.normal.restitution(1.0)) + "; the paper's 0.9 matches the wall value"});
  drv.add({"paper's k = 5000, gamma = 4.7: contact time of a pair", "t_c [sqrt(d/g)]", paper.normal.contact_time(0.5), 0,
           M_PI / std::sqrt(2 * 5000.0 - 4.7 * 4.7), "paper's t_c = pi/sqrt(2k/m - (gamma/m)^2)", nan, 1e-12, 0, ""});

  const std::vector<int> ns = drv.full() ? std::vector<int>{5, 7, 10, 14, 20, 30, 50, 70, 100, 200, 500, 1000}
                                         : std::vector<int>{5, 10, 20, 50, 100, 200, 500};
  for (bool wall : {false, true}) {
    const std::string who = wall ? "grain-floor" : "grain-grain";
    core::Table t;
    t.title = "head-on " + who + " collision, paper contact law, work-precision in dt = t_c/N";
    t.columns = {"N [-]", "rel_err_e [-]", "rel_err_tc [-]", "cpu_s_per_collision [s]", "e [-]", "t_c [sqrt(d/g)]"};
    int cheapest = -1;
    Measured at50{};
    measure(paper, wall, 50, 200);  // warm-up: the first timings would include cold caches
    for (int n : ns) {
      const auto m = measure(paper, wall, n, 200);
      t.rows.push_back({static_cast<double>(n), std::max(m.err_e, 1e-16), std::max(m.err_tc, 1e-16), m.cpu_s, m.e, m.tc});
      if (cheapest < 0 && std::max(m.err_e, m.err_tc) <= tol) cheapest = n;
      if (n == 50) at50 = m;
    }
    drv.write_table("wp_" + who + ".dat", t);
    drv.add({who + " head-on, default dt = t_c/50: error of e against exp(-eta t_c)", "rel. error of e", at50.err_e, 0, 0,
             "linear spring-dashpot closed form", nan, tol, at50.cpu_s, "", true});
    drv.add({who + " head-on, default dt = t_c/50: error of the contact duration", "rel. error of t_c", at50.err_tc, 0, 0,
             "linear spring-dashpot closed form", nan, tol, at50.cpu_s, "", true});
    drv.add({who + ": cheapest N = t_c/dt with both errors <= 0.5 %", "N", static_cast<double>(cheapest), 0, 0, "", nan, nan, 0,
             "the default N = 50 leaves a margin for polydisperse pairs (smaller m_eff, shorter t_c)"});
  }
  drv.add_figure("wp_collisions",
                 "work-precision of the contact law: relative error of the restitution e and the contact duration t_c of a head-on "
                 "collision against the closed form, versus CPU time per collision, for dt = t_c/N (N labelled); the dashed line is 0.5 %",
                 "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\nset xlabel 'CPU time per collision [s]'\nset ylabel 'relative error'\n"
                 "set key bottom left\n"
                 "plot 'wp_grain-grain.dat' u 4:2 w lp pt 7 lc rgb 'red' t 'e, grain-grain', \\\n"
                 "  '' u 4:2:(sprintf('%d', $1)) w labels offset 1.5,0.6 font ',9' notitle, \\\n"
                 "  '' u 4:3 w lp pt 5 lc rgb 'blue' t 't_c, grain-grain', \\\n"
                 "  'wp_grain-floor.dat' u 4:2 w lp pt 6 dt 2 lc rgb 'red' t 'e, grain-floor', \\\n"
                 "  '' u 4:3 w lp pt 4 dt 2 lc rgb 'blue' t 't_c, grain-floor', \\\n"
                 "  0.005 w l dt 3 lc rgb 'black' t '0.5 %'");

  // Extreme contacts, with the matching time step (dt = t_c/50 of that law).
  struct Extreme {
    std::string name;
    dem::ContactModel m;
  };
  const double tc_paper = paper.normal.contact_time(0.5);
  std::vector<Extreme> ex{{"e = 0.1 (strongly damped)", dem::ContactModel::from_targets(tc_paper, 0.1, 0.5)},
                          {"e = 0.99 (nearly elastic)", dem::ContactModel::from_targets(tc_paper, 0.99, 0.5)},
                          {"k = 1e6 m g/d (stiff, e = 0.9)", dem::ContactModel::from_targets(M_PI / std::sqrt(2e6), 0.9, 0.5)}};
  for (const auto& x : ex)
    for (int n : {50, 200, 1000, 2000}) {
      // Informative at N = 50, 200, 1000; the verdict asks the finest step to
      // meet 0.5 %: the law converges to its closed form, and the rows tell
      // which N a given e needs. With strong damping the error falls like 1/N
      // (the dashpot sees the half-step velocity of velocity Verlet, as in
      // LAMMPS), so e = 0.1 needs N ~ 1300 where e = 0.86 needs N = 20.
      const auto m = measure(x.m, false, n, 20);
      drv.add({"extreme contact " + x.name + ", dt = t_c/" + std::to_string(n) + ": error of e", "rel. error of e", m.err_e, 0, 0,
               "closed form", nan, n == 2000 ? tol : nan, m.cpu_s,
               "measured e = " + core::format_double(m.e) + ", t_c error " + core::format_double(m.err_tc), true});
    }

  // Single grain settling in still fluid (no contacts), through the scene runner.
  for (const std::string sc : {"settling_water", "settling_air"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto scene = scene::load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + sc + ".toml");
    const auto sum = scene::run_scene(scene, {drv.dir() / sc, true});
    const double w = std::get<double>(*sum.find("w_terminal")), wm = std::get<double>(*sum.find("w_model"));
    drv.add({sc + ": terminal velocity of a grain in still fluid", "w [sqrt(g d)]", w, 0, wm,
             "models/settling.hpp (CdofR + eq:drag vs buoyant weight)", nan, 0.01, validation::Driver::seconds_since(t0),
             "s = " + core::format_double(scene.real("settling", "s"))});
  }
  return drv.finish();
}
