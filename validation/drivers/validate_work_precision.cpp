// Error against run time for the fluid-column solves (work-precision), over
// every GSL stepper and a sweep of tolerances: a mild smooth-wall case, the
// static bed at the paper's scale and the stiff case (Re* = 1e4, phi_b = 0.64).
// The cheapest setting meeting each accuracy target is reported; a stepper
// that fails must fail with a NumericalError, never return a wrong profile.
// The scene default of [solver] is the study's choice: at the default
// tolerances (rel_tol, abs_tol of the scene schema) the stepper of least work
// (right-hand-side + Jacobian evaluations over the three cases, which wall
// time only measures with noise) that meets the accuracy target in every
// case (fluid::choose_stepper); a claim fails when the default is another.
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "driver.hpp"
#include "fluid/smooth_wall.hpp"
#include "fluid/static_bed.hpp"
#include "fluid/work_precision.hpp"
#include "scene/schema.hpp"

using namespace sedrans;

int main(int argc, char** argv) {
  validation::Driver drv("work_precision", argc, argv);
  const double nan = std::nan("");
  std::vector<double> tols = drv.full() ? fluid::default_tolerances() : std::vector<double>{1e-3, 1e-5, 1e-7, 1e-8, 1e-9, 1e-11};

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
  // the scene's default [solver] setting (sections.cpp)
  const auto* solver = scene::find_section("solver");
  auto def_of = [&](const char* key) { return solver->find(key)->default_value; };
  std::string def_stepper = def_of("stepper");
  def_stepper = def_stepper.substr(1, def_stepper.size() - 2);  // a TOML string literal
  const double def_rel = std::stod(def_of("rel_tol")), def_abs = std::stod(def_of("abs_tol"));
  std::vector<fluid::WorkPrecisionStudy> studies, at_default;

  for (const auto& c : cases) {
    const auto study = fluid::work_precision(c.name, c.solve, fluid::all_steppers(), tols);
    core::Table t;
    t.title = "work-precision, " + c.label + "; reference rk8pd tol " + core::format_double(study.reference_tol);
    t.columns = {"stepper_index[-]", "tol[-]", "ok[0/1]", "max_rel_error_u[-]", "wall_s[s]", "n_rhs[-]", "n_jac[-]", "n_steps[-]"};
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
    at_default.push_back(fluid::work_precision(c.name, c.solve, fluid::all_steppers(), {def_rel}, study.reference_tol,
                                               2'000'000, def_abs, &study));  // (the same reference, not solved again)
    studies.push_back(study);
    drv.add_figure("wp_" + c.name, "work-precision: " + c.label + " (error of u against a tight rk8pd reference vs CPU time; "
                   "points along a line are tolerances " + core::format_double(tols.front()) + " to " + core::format_double(tols.back()) + ")", plot);
  }
  // ---- the scene default: the stepper of least work at the default tolerances
  const auto choice = fluid::choose_stepper(at_default, def_rel, target);
  std::ostringstream tab;
  for (const auto& w : choice.table)
    tab << fluid::stepper_name(w.stepper) << " " << w.work << (w.feasible ? "" : " (misses the target or fails)") << "; ";
  const std::string where = "rel_tol " + core::format_double(def_rel) + ", abs_tol " + core::format_double(def_abs);
  const auto* chosen = choice.found ? choice.find(choice.stepper) : nullptr;
  drv.add({"ODE stepper of least work meeting max rel. error of u <= 1e-6 in all three cases at the scene's default " + where,
           "rhs + Jacobian evaluations", chosen ? static_cast<double>(chosen->work) : 0.0, 0, 0, "fluid::choose_stepper",
           nan, nan, 0,
           (choice.found ? std::string(fluid::stepper_name(choice.stepper)) + ", largest error " +
                               core::format_double(chosen->max_error) : std::string("none met the target")) +
               "; work per stepper: " + tab.str() + "within 1 % the smaller error wins"});
  // What the tolerance costs the chosen stepper: its work over the swept
  // tolerances (rel_tol = abs_tol = tol), summed over the cases.
  std::string tol_note = "no stepper chosen";
  if (chosen) {
    std::ostringstream o;
    long wmin = std::numeric_limits<long>::max(), wmax = 0;
    for (double tol : tols) {
      long w = 0;
      bool all_ok = true;
      for (const auto& st : studies)
        for (const auto& p : st.points)
          if (p.stepper == choice.stepper && p.tol == tol) { w += p.n_rhs + p.n_jac; all_ok = all_ok && p.ok; }
      if (!all_ok) continue;
      wmin = std::min(wmin, w);
      wmax = std::max(wmax, w);
      o << core::format_double(tol) << ": " << w << "; ";
    }
    tol_note = std::string(fluid::stepper_name(choice.stepper)) + " work over the swept tolerances (" + o.str() +
               "max/min - 1 = " + core::format_double(100.0 * (static_cast<double>(wmax) / wmin - 1.0)) +
               " %): the default rel_tol is kept for the a-posteriori check (SolverOptions::verify_factor)";
  }
  const auto* dflt = choice.find(fluid::stepper_from_name(def_stepper));
  const double ratio = chosen && dflt && dflt->feasible ? static_cast<double>(dflt->work) / static_cast<double>(chosen->work) : 0.0;
  drv.add({"scene default [solver] stepper = " + def_stepper + " is the study's choice (its work within 1 % of the least)",
           "work(default) / work(choice)", ratio, 0, 1.0, "fluid::choose_stepper", nan, 0.01, 0,
           (dflt && !dflt->feasible ? "the default misses the target (value 0)" : tol_note) + "; " +
               validation::exact_note("counts of right-hand-side evaluations of a deterministic solve")});
  return drv.finish();
}
