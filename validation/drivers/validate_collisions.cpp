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
// why the collision rows have no error bar
const std::string kDeterministic = "one deterministic collision integrated with velocity Verlet, its error the integration error itself";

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
  const double tol = 0.005;  // 0.5 %: the accuracy asked of the contact law

  // e and t_c of the paper's parameters (closed form), for the record.
  drv.add({"paper's k = 5000, gamma = 4.7: restitution of a pair of mean grains (closed form)", "e", paper.normal.restitution(0.5), 0,
           0.9, "paper (e = 0.9)", 0.9, nan, 0, "grain against a fixed grain or the floor: e = " +
           core::format_double(paper.normal.restitution(1.0)) + "; the paper's 0.9 matches the wall value"});
  drv.add({"paper's k = 5000, gamma = 4.7: contact time of a pair", "t_c [sqrt(d/g)]", paper.normal.contact_time(0.5), 0,
           M_PI / std::sqrt(2 * 5000.0 - 4.7 * 4.7), "paper's t_c = pi/sqrt(2k/m - (gamma/m)^2)", nan, nan, 0,
           "informative: the closed form restated (the law's contact_time is this formula); the simulated "
           "collisions below test the law against it"});

  const std::vector<int> ns = drv.full() ? std::vector<int>{5, 7, 10, 14, 20, 30, 50, 70, 100, 200, 500, 1000}
                                         : std::vector<int>{5, 10, 20, 50, 100, 200, 500};
  for (bool wall : {false, true}) {
    const std::string who = wall ? "grain-floor" : "grain-grain";
    core::Table t;
    t.title = "head-on " + who + " collision, paper contact law, work-precision in dt = t_c/N";
    t.columns = {"N[-]", "rel_err_e[-]", "rel_err_tc[-]", "cpu_s_per_collision[s]", "e[-]", "t_c[sqrt(d/g)]"};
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
             "linear spring-dashpot closed form", nan, tol, at50.cpu_s, validation::exact_note(kDeterministic), true});
    drv.add({who + " head-on, default dt = t_c/50: error of the contact duration", "rel. error of t_c", at50.err_tc, 0, 0,
             "linear spring-dashpot closed form", nan, tol, at50.cpu_s, validation::exact_note(kDeterministic), true});
    drv.add({who + ": cheapest N = t_c/dt with both errors <= 0.5 %", "N", static_cast<double>(cheapest), 0, 0, "", nan, nan, 0,
             "pairs of mean grains only; the polydisperse study below sets the transport scene default"});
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

  // Polydisperse beds (transport scenes: diameters uniform in [0.8, 1.2] d)
  // at one dt = t_c(mean pair)/N: the small pairs have a shorter t_c (fewer
  // steps per contact) and a stronger damping rate. The error of one
  // collision also depends on where in a step the contact starts (an O(dt)
  // error of the first and last step), so each pair is collided at 16 onset
  // phases (impact speeds 1 .. 1.56: the same e and t_c, other phases). The
  // mean over pairs and phases is what a bed's many collisions average to;
  // the maximum is one unlucky collision. The transport default
  // contact.steps_per_contact is the cheapest N whose mean errors of e and
  // t_c are within 0.5 %.
  {
    struct Pair {
      double d0, d1;
      bool fixed;
    };
    const std::vector<Pair> pairs{{1.0, 1.0, false}, {0.8, 0.8, false}, {0.8, 1.2, false}, {0.8, 1.2, true},
                                  {0.8, 0.0, false}, {1.0, 0.0, false}, {1.2, 1.2, false}};
    const double tc_mean = paper.normal.contact_time(0.5);
    core::Table t;
    t.title = "polydisperse pairs (d = 0.8 .. 1.2, fixed base grain, floor) at dt = t_c(mean pair)/N, 16 onset phases each";
    t.columns = {"N[-]", "mean_rel_err_e[-]", "max_rel_err_e[-]", "mean_rel_err_tc[-]", "max_rel_err_tc[-]",
                 "cpu_s_per_collision[s]"};
    int cheapest = -1;
    const auto t0 = std::chrono::steady_clock::now();
    for (int n : {10, 15, 20, 25, 30, 40, 50, 100}) {
      double se = 0, st = 0, me = 0, mt = 0, cpu = 0;
      int count = 0;
      for (const auto& q : pairs) {
        const double meff = dem::collision_reduced_mass(q.d0, q.d1, q.fixed);
        const double tc = paper.normal.contact_time(meff), e = paper.normal.restitution(meff);
        const int steps = static_cast<int>(std::lround(tc / (tc_mean / n)));  // steps of this pair's contact
        for (int ph = 0; ph < 16; ++ph) {
          const auto c0 = std::chrono::steady_clock::now();
          const auto c = dem::collide(paper, q.d0, q.d1, q.fixed, 1.0 + 0.0371 * ph, 0.0, steps);
          cpu += validation::Driver::seconds_since(c0);
          const double ee = std::fabs(c.restitution / e - 1.0), et = std::fabs(c.contact_time / tc - 1.0);
          se += ee; st += et; me = std::max(me, ee); mt = std::max(mt, et);
          ++count;
        }
      }
      se /= count;
      st /= count;
      t.rows.push_back({static_cast<double>(n), se, me, st, mt, cpu / count});
      if (cheapest < 0 && std::max(se, st) <= tol) cheapest = n;
      drv.add({"polydisperse pairs, dt = t_c(mean pair)/" + std::to_string(n) + ": mean error of e over pairs and onset phases",
               "mean rel. error of e", se, 0, 0, "closed form per pair", nan, nan, cpu / count,
               "max " + core::format_double(me) + "; t_c: mean " + core::format_double(st) + ", max " + core::format_double(mt), true});
    }
    drv.write_table("wp_polydisperse.dat", t);
    drv.add_figure("wp_polydisperse",
                   "contact law in a 20 % polydisperse bed: relative error of e and t_c against the closed form of each pair "
                   "(0.8-0.8, 0.8-1.2, 1-1, 1.2-1.2, 0.8 on a fixed 1.2, 0.8 and 1 on the floor; 16 contact onset phases each), "
                   "mean (lines) and maximum (points) over pairs and phases, at dt = t_c(mean pair)/N; dashed: 0.5 %",
                   "set logscale xy\nset format y '10^{%L}'\nset xlabel 'N = t_c(mean pair)/dt'\nset ylabel 'relative error'\n"
                   "set key top right\n"
                   "plot 'wp_polydisperse.dat' u 1:2 w lp pt 7 lc rgb 'red' t 'e, mean', '' u 1:3 w p pt 6 lc rgb 'red' t 'e, max', \\\n"
                   "  '' u 1:4 w lp pt 5 lc rgb 'blue' t 't_c, mean', '' u 1:5 w p pt 4 lc rgb 'blue' t 't_c, max', \\\n"
                   "  0.005 w l dt 3 lc rgb 'black' t '0.5 %'");
    const int transport_default = std::stoi(scene::find_section("contact")->find("steps_per_contact")->default_value);
    drv.add({"polydisperse pairs: cheapest N with mean errors of e and t_c <= 0.5 % (the transport default "
             "contact.steps_per_contact)",
             "N", static_cast<double>(cheapest), 0, static_cast<double>(transport_default),
             "scene default contact.steps_per_contact", nan, 1e-12, validation::Driver::seconds_since(t0),
             "the scene default is " + std::to_string(transport_default) + "; the engine default (peer scene, tests) stays " +
                 std::to_string(dem::default_steps_per_contact) + "; " + validation::exact_note(kDeterministic)});
  }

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
               "measured e = " + core::format_double(m.e) + ", t_c error " + core::format_double(m.err_tc) +
                   (n == 2000 ? "; " + validation::exact_note(kDeterministic) : std::string()),
               true});
    }

  // Single grain settling in still fluid (no contacts), through the scene runner.
  for (const std::string sc : {"settling_water", "settling_air"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto scene = scene::load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + sc + ".toml");
    scene::RunOptions ro{drv.dir() / sc, true};
    ro.force = true;  // (the driver's own folder: an earlier run is replaced)
    const auto sum = scene::run_scene(scene, ro);
    const double w = std::get<double>(*sum.find("w_terminal")), wm = std::get<double>(*sum.find("w_model"));
    drv.add({sc + ": terminal velocity of a grain in still fluid", "w [sqrt(g d)]", w, 0, wm,
             "models/settling.hpp (CdofR + eq:drag vs buoyant weight)", nan, 0.01, validation::Driver::seconds_since(t0),
             "s = " + core::format_double(scene.real("settling", "s")) + "; " +
                 validation::exact_note("one grain's deterministic trajectory, its terminal velocity read at steady state")});
  }
  return drv.finish();
}
