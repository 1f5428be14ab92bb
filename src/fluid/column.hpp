#pragma once
// The 1D RANS column integrator shared by every fluid solve (paper section
// "Hydrodynamics"): one grid, one mixing-length closure, one GSL stepper.
//
//   du/dz   = 2 tau / (nu + sqrt(nu^2 + 4 l^2 |tau|))                 (eq:tauf_u)
//   dl/dz   = kappa [1 - exp(-sqrt(u l/(nu R_c)))]  (differential,     eq:l)
//   l       = kappa z [1 - exp(-z/(nu R_vD))]       (van Driest,       eq:l2)
//   dtau/dz = phi/(1-phi) (3/4) C_d(R_u) |u| u      (static bed drag,  eq:dtauf2 + eq:drag)
//
// Units: rho_f = 1 and velocity unit u_* throughout; lengths in nu/u_* (wall
// units, nu = 1) or in d (grain units, nu = 1/Re_*). The bed-drag stress model
// is written in grain units (the drag per unit grain volume is
// (3/4) C_d |u| u / d with d = 1).
//
// The stress tau (per rho_f) is one of
//   ConstantStress    tau = const (smooth wall, grain-free column),
//   PrescribedStress  tau = tau_f(z) = u_*^2 - tau_p(z) given (eq:taufp, eq:taup),
//                     the coupling's mode,
//   BedDrag           tau integrated with the drag on static grains.
// The state is (u [, l if differential] [, tau if BedDrag]).
//
// A solve never returns a silently wrong profile: GSL failures, step-size
// underflow, too many steps, non-finite values, decreasing u where tau > 0
// and negative l all throw NumericalError naming the case, z and stepper.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "fluid/volume_fraction.hpp"
#include "models/drag.hpp"
#include "models/mixing_length.hpp"

namespace sedrans::fluid {

// ---- steppers --------------------------------------------------------------
// Explicit adaptive: rkf45, rkck, rk8pd. Implicit (use the analytic Jacobian
// of column_jacobian): rk2imp, rk4imp, bsimp, msbdf.
enum class Stepper { rkf45, rkck, rk8pd, rk2imp, rk4imp, bsimp, msbdf };

std::string_view stepper_name(Stepper s);
// "rk8pd" -> Stepper::rk8pd; InputError listing the allowed names otherwise.
Stepper stepper_from_name(std::string_view name);
bool stepper_is_implicit(Stepper s);
const std::vector<Stepper>& all_steppers();

// The library default is a tight reference setting (the figUwall driver,
// the coupled column's prescribed-stress solve). Scene files default to the
// setting validate_work_precision chooses ([solver] in scene/sections.cpp:
// rkck, rel_tol 1e-8: about half rk8pd's work at the same accuracy target).
struct SolverOptions {
  Stepper stepper = Stepper::rk8pd;
  double rel_tol = 1e-10;
  // Absolute tolerance per component, in units of that component's start
  // value (the in-bed solution is exponentially small, so a plain absolute
  // tolerance would accept any in-bed profile); a component starting at 0
  // uses 1 (u_*, or the column's length unit for l).
  double abs_tol = 1e-10;
  std::size_t max_steps = 2'000'000;  // over the whole column
  double h_min_rel = 1e-13;           // underflow when h < h_min_rel * max(|z|, node spacing)
  // A-posteriori global-error check of the solve_* functions (not of each
  // integrate_column call): the solve is repeated with both tolerances
  // divided by verify_factor (same stepper; 0 switches the check off) and
  // NumericalError is thrown when the max relative difference of u exceeds
  // min(verify_error_factor * rel_tol, verify_max_error). It catches steppers
  // whose global error is far above the local tolerance (msbdf, rk2imp on the
  // exponential in-bed growth) at about twice the cost.
  double verify_factor = 100.0;
  double verify_error_factor = 1e4;
  double verify_max_error = 1e-2;
};

void validate(const SolverOptions& o);  // InputError naming the field

// ---- closure and stress models ---------------------------------------------
enum class ClosureKind { van_driest, differential };
std::string_view closure_name(ClosureKind k);

struct Closure {
  ClosureKind kind = ClosureKind::differential;
  models::DifferentialMixingLength differential{};
  models::VanDriest van_driest{};
  double kappa() const { return kind == ClosureKind::differential ? differential.kappa : van_driest.kappa; }
};

struct ConstantStress {
  double tau = 1.0;
};
struct PrescribedStress {
  std::function<double(double)> tau_f;  // tau_f(z) per rho_f, in u_*^2
};
struct BedDrag {
  VolumeFraction phi = AnalyticVolumeFraction{};
  models::DragLaw drag{};
};
using StressModel = std::variant<ConstantStress, PrescribedStress, BedDrag>;

struct ColumnProblem {
  std::string name = "column";  // named in every error message
  double nu = 1.0;              // kinematic viscosity in column units
  Closure closure{};
  StressModel stress = ConstantStress{};
};

// Start of the integration. l is ignored for van Driest (computed from z);
// tau is ignored unless the stress model is BedDrag.
struct ColumnState {
  double z = 0.0;
  double u = 0.0;
  double l = 0.0;
  double tau = 1.0;
};

struct ColumnStats {
  long n_rhs = 0;           // right-hand-side evaluations
  long n_jac = 0;           // Jacobian evaluations
  long n_steps = 0;         // accepted + rejected steps
  long n_failed_steps = 0;  // rejected steps
  double wall_s = 0.0;      // std::chrono::steady_clock, one thread
  ColumnStats& operator+=(const ColumnStats& o);
};

// Solution on the output grid. tau_visc = nu du/dz, tau_turb = l^2 |du/dz| du/dz.
struct ColumnProfile {
  std::vector<double> z, u, l, tau, dudz, tau_visc, tau_turb, phi;
  ColumnStats stats;
  std::size_t size() const { return z.size(); }
};

// Integrates from start.z = z_out.front() upward and records every node of
// z_out (strictly increasing). Throws InputError for bad arguments and
// NumericalError for any failure of the solve.
ColumnProfile integrate_column(const ColumnProblem& problem, const ColumnState& start,
                               const std::vector<double>& z_out, const SolverOptions& options);

// State layout and the right-hand side / analytic Jacobian, exposed for tests
// and for the coupling. dfdy is row-major dim x dim; dfdz by central
// differences of the explicit z dependence (van Driest l, phi, tau_f).
std::size_t column_dimension(const ColumnProblem& p);
void column_rhs(const ColumnProblem& p, double z, const double* y, double* dydz);
void column_jacobian(const ColumnProblem& p, double z, const double* y, double* dfdy, double* dfdz);

// Max over nodes of |u_a - u_ref| / |u_ref| (u_ref != 0); InputError unless
// the two profiles share their grid.
double profile_error(const ColumnProfile& a, const ColumnProfile& ref);

// The verification step of SolverOptions: options for the tighter solve, and
// the check of its result (throws NumericalError naming `who` and stepper).
bool verification_enabled(const SolverOptions& o);
SolverOptions verification_options(const SolverOptions& o);
double verify_profile(const std::string& who, const ColumnProfile& a, const ColumnProfile& tight,
                      const SolverOptions& o);

// ---- start states ------------------------------------------------------------
// Smooth wall at height z0 (> 0 for the differential closure): viscous
// profile u = tau_w z0/nu and the near-wall asymptote of eq:l.
ColumnState smooth_wall_start(const Closure& c, double nu, double z0, double tau_w = 1.0);
// Deep in a homogeneous bed at z_s, velocity u_s: u = u_s, tau = nu u_s/lambda_b,
// l = kappa^2 lambda_b^2 u_s/(nu R_c) (paper, "Asymptotic ... profile").
ColumnState bed_start(const models::DifferentialMixingLength& c, double phi_b, double nu, double z_s,
                      double u_s);

// ---- mesh ------------------------------------------------------------------
// Paper's mesh: uniform steps dz_lin from z_start to z_lin_end, then
// exponentially growing steps dz_lin * growth^k up to z_top (exact last node).
std::vector<double> make_mesh(double z_start, double z_lin_end, double dz_lin, double z_top,
                              double growth);

enum class Interpolation { linear, log_z };  // log_z: linear in ln z (needs z > 0)
double interpolate(const std::vector<double>& z, const std::vector<double>& v, double zq,
                   Interpolation how = Interpolation::linear);

// Profile table (z, u, l, tau, tau_visc, tau_turb, phi) written atomically
// (tmp + rename) with `comments` as '#' lines.
void write_profile(const std::string& path, const ColumnProfile& p, const std::string& title,
                   const std::vector<std::string>& comments, const std::string& length_unit);

}  // namespace sedrans::fluid
