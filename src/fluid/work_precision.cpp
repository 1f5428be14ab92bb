#include "fluid/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace sedrans::fluid {

std::vector<double> default_tolerances() {
  std::vector<double> t;
  for (int k = 3; k <= 12; ++k) t.push_back(std::pow(10.0, -k));
  return t;
}

WorkPrecisionStudy work_precision(const std::string& case_name, const ColumnSolve& solve,
                                  const std::vector<Stepper>& steppers,
                                  const std::vector<double>& tolerances, double reference_tol,
                                  std::size_t max_steps) {
  WorkPrecisionStudy s;
  s.case_name = case_name;
  s.reference_tol = reference_tol;
  SolverOptions ro;
  ro.stepper = Stepper::rk8pd;
  ro.rel_tol = ro.abs_tol = reference_tol;
  ro.verify_factor = 0.0;
  ro.max_steps = std::max<std::size_t>(max_steps, 20'000'000);
  const ColumnProfile ref = solve(ro);  // a failing reference is an error of the study
  s.reference_wall_s = ref.stats.wall_s;
  for (Stepper st : steppers)
    for (double tol : tolerances) {
      WorkPrecisionPoint p;
      p.stepper = st;
      p.tol = tol;
      SolverOptions o;
      o.stepper = st;
      o.rel_tol = o.abs_tol = tol;
      o.max_steps = max_steps;
      o.verify_factor = 0.0;
      try {
        const ColumnProfile prof = solve(o);
        p.ok = true;
        p.error = profile_error(prof, ref);
        p.wall_s = prof.stats.wall_s;
        p.n_rhs = prof.stats.n_rhs;
        p.n_jac = prof.stats.n_jac;
        p.n_steps = prof.stats.n_steps;
      } catch (const NumericalError& e) {
        // Recorded, not swallowed: the study's purpose is to show who fails.
        p.ok = false;
        p.failure = e.what();
      }
      s.points.push_back(p);
    }
  return s;
}

}  // namespace sedrans::fluid
