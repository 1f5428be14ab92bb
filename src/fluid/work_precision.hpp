#pragma once
// Work-precision study of the GSL steppers on a column solve: for each stepper
// and tolerance (rel_tol = abs_tol = tol), the error against a tight rk8pd
// reference, the wall time (std::chrono::steady_clock) and the number of
// right-hand-side / Jacobian evaluations. A solve that throws NumericalError
// is recorded as failed with its message. The studied solves run without
// the verification of SolverOptions (verify_factor = 0), to show raw errors; (that is the expected outcome for an
// explicit stepper on a stiff case, never a silently wrong profile).
#include <functional>
#include <string>
#include <vector>

#include "fluid/column.hpp"

namespace sedrans::fluid {

// A case: given solver options, return the profile (stats = total work).
using ColumnSolve = std::function<ColumnProfile(const SolverOptions&)>;

struct WorkPrecisionPoint {
  Stepper stepper = Stepper::rk8pd;
  double tol = 0.0;
  bool ok = false;
  double error = 0.0;  // max over nodes of |u - u_ref| / |u_ref| (u_ref != 0)
  double wall_s = 0.0;
  long n_rhs = 0, n_jac = 0, n_steps = 0;
  std::string failure;  // NumericalError message when !ok
};

struct WorkPrecisionStudy {
  std::string case_name;
  double reference_tol = 0.0;
  double reference_wall_s = 0.0;
  ColumnProfile reference;  // the rk8pd reference profile (for a further study of the same case)
  std::vector<WorkPrecisionPoint> points;
};

std::vector<double> default_tolerances();  // 1e-3, 1e-4, ..., 1e-12

// abs_tol > 0: every point uses that absolute tolerance (a scene's own
// pair rel_tol, abs_tol); 0: abs_tol = tol. reference: the reference of an
// earlier study of the same case (its reference_tol must equal
// reference_tol; InputError otherwise), instead of solving it again.
WorkPrecisionStudy work_precision(const std::string& case_name, const ColumnSolve& solve,
                                  const std::vector<Stepper>& steppers = all_steppers(),
                                  const std::vector<double>& tolerances = default_tolerances(),
                                  double reference_tol = 1e-13, std::size_t max_steps = 2'000'000,
                                  double abs_tol = 0.0, const WorkPrecisionStudy* reference = nullptr);

// The default a work-precision study picks among steppers at one tolerance:
// of the steppers whose every case solved (ok) within `target` (max relative
// error of u), the one of least work, work = right-hand-side plus Jacobian
// evaluations summed over the cases (deterministic, unlike wall time; the
// Jacobian is analytic, about one right-hand side). Steppers within
// `tie` (relative) of the least work count as equally cheap; of those, the
// one with the smaller largest error wins. Each study must hold points at
// `tol`; InputError otherwise.
struct StepperWork {
  Stepper stepper = Stepper::rk8pd;
  bool feasible = false;      // ok and within target in every case
  long work = 0;              // rhs + Jacobian evaluations over the cases
  double max_error = 0.0;     // over the cases (ok ones)
};
struct StepperChoice {
  Stepper stepper = Stepper::rk8pd;
  bool found = false;               // some stepper was feasible
  std::vector<StepperWork> table;   // every stepper of the studies, in their order
  const StepperWork* find(Stepper s) const;
};
StepperChoice choose_stepper(const std::vector<WorkPrecisionStudy>& studies, double tol, double target,
                             double tie = 0.01);

}  // namespace sedrans::fluid
