// Error against run time for the fluid-column solves (work-precision), over
// every GSL stepper and a sweep of tolerances: a mild smooth-wall case, the
// static bed at the paper's scale and the stiff case (Re* = 1e4, phi_b = 0.64).
// The cheapest setting meeting each accuracy target is reported; a stepper
// that fails must fail with a NumericalError, never return a wrong profile.
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "driver.hpp"
#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/work_precision.hpp"

using namespace sedrans;

int main(int argc, char** argv) {
  validation::Driver drv("work_precision", argc, argv);
  const double nan = std::nan("");
  std::vector<double> tols = drv.full() ? fluid::default_tolerances() : std::vector<double>{1e-3, 1e-5, 1e-7, 1e-9, 1e-11};

  struct Case {
    std::string name, label;
    fluid::ColumnSolve solve;
  };
  fluid::SmoothWallCase sw;
  sw.closure.kind = fluid::ClosureKind::differential;
  sw.z_top = 1e4;
  fluid::StaticBedCase mild;
  mild.re_star = 10.0;
  fluid::StaticBedCase stiff;
  stiff.name = "stiff static bed";
  stiff.re_star = 1e4;
  stiff.phi = fluid::AnalyticVolumeFraction{fluid::PhiShape::erfc, 0.64, 0.5};
  std::vector<Case> cases{
      {"smooth_wall", "smooth wall, differential eq:l, z+ up to 1e4", [sw](const fluid::SolverOptions& o) { return fluid::solve_smooth_wall(sw, o).profile; }},
      {"static_bed_re10", "static bed Re* = 10, phi_b = 0.6", [mild](const fluid::SolverOptions& o) { return fluid::solve_static_bed(mild, o).profile; }},
      {"static_bed_stiff", "static bed Re* = 1e4, phi_b = 0.64 (stiff)", [stiff](const fluid::SolverOptions& o) { return fluid::solve_static_bed(stiff, o).profile; }},
  };
  const double target = 1e-6;  // relative accuracy of u asked of the default setting

  for (const auto& c : cases) {
    const auto study = fluid::work_precision(c.name, c.solve, fluid::all_steppers(), tols);
    core::Table t;
    t.title = "work-precision, " + c.label + "; reference rk8pd tol " + core::format_double(study.reference_tol);
    t.columns = {"stepper_index [-]", "tol [-]", "ok [0/1]", "max_rel_error_u [-]", "wall_s [s]", "n_rhs [-]", "n_jac [-]", "n_steps [-]"};
    std::map<fluid::Stepper, int> index;
    int k = 0;
    for (auto s : fluid::all_steppers()) index[s] = k++;
    std::string cheapest;
    double cheapest_time = std::numeric_limits<double>::infinity();
    std::string failures;
    for (const auto& p : study.points) {
      t.rows.push_back({static_cast<double>(index[p.stepper]), p.tol, p.ok ? 1.0 : 0.0, p.ok ? p.error : 0.0, p.wall_s,
                        static_cast<double>(p.n_rhs), static_cast<double>(p.n_jac), static_cast<double>(p.n_steps)});
      if (p.ok && p.error <= target && p.wall_s < cheapest_time) {
        cheapest_time = p.wall_s;
        cheapest = std::string(fluid::stepper_name(p.stepper)) + " tol " + core::format_double(p.tol);
      }
      if (!p.ok) failures += std::string(fluid::stepper_name(p.stepper)) + "@" + core::format_double(p.tol) + " ";
    }
    drv.write_table("wp_" + c.name + ".dat", t);
    drv.add({c.label + ": cheapest setting with max rel. error of u <= 1e-6", "wall time [s]", cheapest_time, 0, 0, "", nan, nan,
             cheapest_time, cheapest.empty() ? "no setting met the target" : cheapest});
    drv.add({c.label + ": solves that failed with a NumericalError (never a silent wrong profile)", "failures",
             static_cast<double>(std::count(failures.begin(), failures.end(), '@')), 0, 0, "", nan, nan, study.reference_wall_s,
             failures.empty() ? "none" : failures});
    std::string plot = "set logscale xy\nset xlabel 'wall time per solve [s]'\nset ylabel 'max relative error of u'\nset key outside right\n"
                       "set format y '10^{%L}'\nplot ";
    bool first = true;
    for (auto s : fluid::all_steppers()) {
      plot += std::string(first ? "" : ", \\\n  ") + "'wp_" + c.name + ".dat' u ($1==" + std::to_string(index[s]) +
              " && $3==1 ? $5 : 1/0):($4 > 0 ? $4 : 1e-16) w lp pt " + std::to_string(index[s] + 4) + " t '" +
              std::string(fluid::stepper_name(s)) + "'";
      first = false;
    }
    drv.add_figure("wp_" + c.name, "work-precision: " + c.label + " (error of u against a tight rk8pd reference vs CPU time; "
                   "points along a line are tolerances " + core::format_double(tols.front()) + " to " + core::format_double(tols.back()) + ")", plot);
  }
  return drv.finish();
}
