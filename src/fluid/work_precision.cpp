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
                                  std::size_t max_steps, double abs_tol, const WorkPrecisionStudy* reference) {
  WorkPrecisionStudy s;
  s.case_name = case_name;
  s.reference_tol = reference_tol;
  if (reference) {
    if (reference->reference_tol != reference_tol || reference->reference.size() == 0) {
      std::ostringstream e;
      e << "work_precision('" << case_name << "'): the given reference was solved at tol " << reference->reference_tol
        << " with " << reference->reference.size() << " nodes; this study asks for tol " << reference_tol;
      throw InputError(e.str());
    }
    s.reference = reference->reference;
    s.reference_wall_s = reference->reference_wall_s;
  } else {
    SolverOptions ro;
    ro.stepper = Stepper::rk8pd;
    ro.rel_tol = ro.abs_tol = reference_tol;
    ro.verify_factor = 0.0;
    ro.max_steps = std::max<std::size_t>(max_steps, 20'000'000);
    s.reference = solve(ro);  // a failing reference is an error of the study
    s.reference_wall_s = s.reference.stats.wall_s;
  }
  const ColumnProfile& ref = s.reference;
  for (Stepper st : steppers)
    for (double tol : tolerances) {
      WorkPrecisionPoint p;
      p.stepper = st;
      p.tol = tol;
      SolverOptions o;
      o.stepper = st;
      o.rel_tol = tol;
      o.abs_tol = abs_tol > 0.0 ? abs_tol : tol;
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

const StepperWork* StepperChoice::find(Stepper s) const {
  for (const auto& w : table)
    if (w.stepper == s) return &w;
  return nullptr;
}

StepperChoice choose_stepper(const std::vector<WorkPrecisionStudy>& studies, double tol, double target, double tie) {
  if (studies.empty() || !(target > 0.0) || !(tie >= 0.0))
    throw InputError("choose_stepper: at least one study, target > 0 and tie >= 0 are required");
  StepperChoice c;
  for (const auto& p : studies.front().points)
    if (p.tol == tol) c.table.push_back({p.stepper, true, 0, 0.0});
  if (c.table.empty()) {
    std::ostringstream e;
    e << "choose_stepper: study '" << studies.front().case_name << "' has no point at tol " << tol;
    throw InputError(e.str());
  }
  for (auto& w : c.table)
    for (const auto& s : studies) {
      const auto it = std::find_if(s.points.begin(), s.points.end(),
                                   [&](const WorkPrecisionPoint& p) { return p.stepper == w.stepper && p.tol == tol; });
      if (it == s.points.end()) {
        std::ostringstream e;
        e << "choose_stepper: study '" << s.case_name << "' has no point for stepper " << stepper_name(w.stepper)
          << " at tol " << tol;
        throw InputError(e.str());
      }
      w.work += it->n_rhs + it->n_jac;
      if (it->ok) w.max_error = std::max(w.max_error, it->error);
      w.feasible = w.feasible && it->ok && it->error <= target;
    }
  long least = -1;
  for (const auto& w : c.table)
    if (w.feasible && (least < 0 || w.work < least)) least = w.work;
  if (least < 0) return c;
  const StepperWork* best = nullptr;
  for (const auto& w : c.table)
    if (w.feasible && static_cast<double>(w.work) <= (1.0 + tie) * static_cast<double>(least) &&
        (!best || w.max_error < best->max_error))
      best = &w;
  c.stepper = best->stepper;
  c.found = true;
  return c;
}

}  // namespace sedrans::fluid
