#pragma once
// The one helper of the coupled-transport validation drivers:
// - validate_transport_water / _air (and the drivers that run `sedrans`
//   itself, cli_run.hpp): one point of a Theta sweep run through the scene
//   layer (the same code as `sedrans run`), its summary scalars and the
//   tables it wrote, plus the reductions they share (value at a height,
//   log-log slope, weighted fits with honest error bars);
// - validate_saturation / validate_density_sweep, which drive the coupled
//   solver step by step: the scene files loaded through the scene layer, the
//   bulk moments of the grains with the definitions of
//   src/diagnostics/transport.hpp (defqsatnum, defnumn, defnumup,
//   flux-weighted <w^2>), and small statistics;
// - number formatting for captions and notes (fmt, num3).
// Declarations; the definitions are in transport_sweep.cpp, compiled once
// into sedrans_validation_transport.
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/output.hpp"
#include "coupling/solver.hpp"
#include "driver.hpp"
#include "models/fits.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"

namespace sedrans::validation::transport {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A summary scalar as a double (NaN when absent or not a number).
double summary_value(const core::Summary& s, const std::string& key);

struct Point {
  double theta = 0;
  std::string name;                // subfolder of the driver folder, e.g. "runs/theta_0.3"
  std::filesystem::path dir;
  bool ok = false;
  std::string error;               // the run's error message when !ok
  double wall_s = 0;               // wall time of this run (bed preparation included)
  core::Summary summary;
  std::vector<std::vector<double>> timeseries, transport_profile, fluid_profile, exchange;

  // Summary scalar as a double (NaN when absent or not a number).
  double get(const std::string& key) const { return summary_value(summary, key); }
  // Column `c` (0-based) of a table.
  static std::vector<double> column(const std::vector<std::vector<double>>& t, std::size_t c) {
    std::vector<double> v;
    v.reserve(t.size());
    for (const auto& r : t) v.push_back(c < r.size() ? r[c] : kNaN);
    return v;
  }
};

// Summary scalar `key` of every point, in order (NaN where absent), and the
// points' Shields numbers: the columns a sweep driver fits.
std::vector<double> values(const std::vector<Point>& pts, const std::string& key);
std::vector<double> thetas(const std::vector<Point>& pts);
// The columns both transport sweeps fit, one entry per run.
struct SweepColumns {
  std::vector<double> th, q, qe, n, ne, ub, ube, lam, lame, ustar, phib, z0, z0e;
  explicit SweepColumns(const std::vector<Point>& p)
      : th(thetas(p)), q(values(p, "q_sat")), qe(values(p, "q_sat_err")), n(values(p, "n")), ne(values(p, "n_err")),
        ub(values(p, "u_bar")), ube(values(p, "u_bar_err")), lam(values(p, "lambda")), lame(values(p, "lambda_err")),
        ustar(values(p, "u_star")), phib(values(p, "phi_b")), z0(values(p, "z0")), z0e(values(p, "z0_err")) {}
};

// Flat summary.json (one "key": value per line, as core::Summary writes it)
// back into a Summary; for --reuse-runs.
core::Summary read_summary(const std::filesystem::path& file);

// Command-line flag --reuse-runs (make validate RESUME=1): take a run whose
// folder holds a complete summary.json instead of running it again, and
// continue one that holds a checkpoint but no complete summary (a driver
// stopped mid-run: the run resumes bit-identically from its last
// checkpoint). For re-plotting and re-fitting, and for tiers longer than one
// sitting; the wall time of a reused run is its stored run_time_s.
bool reuse_runs(int argc, char** argv);

// What --reuse-runs does with the folder of a run: the stored result, a
// resume from the checkpoint, or a fresh run. For a complete run the summary
// read here is handed back through `complete` (when given).
enum class Stored { none, complete, checkpoint };
Stored stored_run(const std::filesystem::path& dir, core::Summary* complete = nullptr);

// The command line of a run for a job list (Driver::listing, make
// validate-jobs): `sedrans run SCENE --out DIR --set ...`, or a resume where
// DIR holds a checkpoint of this very scene (a run stopped mid-way, a Slurm
// task past its time limit), so that listing again continues it.
std::string job_command(const std::string& scene_file, const std::filesystem::path& dir,
                               const std::vector<std::string>& sets, const scene::Scene& sc);

// Run `scene_file` at Shields number `theta` with the overrides; output in
// drv.dir()/<name> (default runs/theta_<theta>). A run that throws is recorded (ok = false,
// error = message) so that the driver can report it as a FAIL row and go on.
Point run_point(const Driver& drv, const std::string& scene_file, double theta,
                       const std::vector<std::string>& overrides, bool reuse = false, const std::string& name = "");

// Overrides and setup line of a Theta sweep in the driver's tier: quick runs
// the scenes' own box (L = 100 d, 1500 grains), full the paper's L = 1000 d,
// 15000 grains; `duration` per run, then `extra` overrides; `note` goes into
// the setup line before the tier.
struct TierSetup {
  std::vector<std::string> overrides;
  std::string description;
};
// paper_domain: the paper's L = 1000 d, 15000 grains also outside the full
// tier (transport_air's quick tier).
TierSetup tier_setup(const Driver& drv, double duration, const std::vector<std::string>& extra = {},
                            const std::string& note = "", bool paper_domain = false);

// Linear interpolation of column `yc` against column `xc` at x (x increasing).
double at(const std::vector<std::vector<double>>& t, std::size_t xc, std::size_t yc, double x);

// Weighted linear fit whose standard errors are inflated by sqrt(chi2/dof)
// when the scatter exceeds the error bars (chi2/dof > 1): autocorrelation errors
// of short runs underestimate the run-to-run scatter, and a fit must not
// claim more precision than its residuals show.
models::LinearFit fit_linear_honest(std::span<const double> x, std::span<const double> y,
                                           std::span<const double> sy);

// Same inflation for the threshold fit.
models::ThresholdFit fit_threshold_honest(std::span<const double> theta, std::span<const double> q,
                                                 std::span<const double> sq, models::ThresholdFitMethod m);

// Exponent b of y ~ x^b (least squares on ln y against ln x) and its error.
std::pair<double, double> log_slope(std::span<const double> x, std::span<const double> y);

// Relative tolerance of a claim: the physics tolerance the paper's statement
// allows (its number of figures, its "about"). The measured value's error
// bar is not added to it: the verdict's band does that once (Row::
// kDecisiveMargin: PASS at least one error bar inside the tolerance, FAIL at
// least one outside, UNRESOLVED between), so noise alone neither fails a
// claim nor passes it. A tolerance of 100 % or more cannot fail (any value
// from 0 to twice the reference passes): the row gets no verdict (NaN:
// informative; Driver::add says "undetermined" in its note).
double claim_tolerance(double physics_rel);

// The dynamic threshold of a sweep (figQ): fit_threshold_honest by `method`,
// one PASS/FAIL row against the paper's value (tolerance physics_rel + 2
// sigma) and, when the fit gives no positive zero crossing, an INFO row
// saying that the paper's value stands in for the rescaling of the figures.
struct SweepThreshold {
  double theta_d = kNaN, theta_d_err = kNaN;  // the paper's value when not fitted
  double slope = kNaN, slope_err = kNaN;      // of the fitted line
  bool fitted = false;
};
SweepThreshold add_threshold_rows(Driver& drv, const std::string& claim, models::ThresholdFitMethod method,
                                         std::span<const double> th, std::span<const double> q,
                                         std::span<const double> qe, double paper, double physics_rel,
                                         double wall_mean, const std::string& setup);


// A Theta sweep: one run_point per Theta; a failed run becomes a FAIL row
// naming its error. Returns every point, the completed ones, and the wall
// times (sum over all runs, longest run, mean per completed run).
struct Sweep {
  std::vector<Point> all, ok;
  double wall_total = 0, wall_max = 0, wall_mean = 0;
};

// continuation: each point after the first starts from the final state of
// the one run before it (transport.start_from, its end checkpoint), in the
// order of sweep_order, instead of from a bed at rest; the steady-state
// detector decides where its averaging begins. A point whose predecessor
// left no checkpoint (it failed, or was kept without one) starts from rest.
// The points come back in the order of `thetas` whatever the order they ran
// in. (Job listings, make validate-jobs, list every point from rest: the
// runs of a continuation depend on each other; with --reuse-runs a complete
// run from rest in a point's folder is taken as it is, and the next point
// starts from its checkpoint where it left one.)
Sweep run_sweep(validation::Driver& drv, const std::string& scene_file, const std::vector<double>& thetas,
                       const std::vector<std::string>& overrides, bool reuse, bool continuation = false);

// The order run_sweep runs the points in (indices into `thetas`): as given
// without continuation; with it, from the highest Theta down, each point
// from its neighbour just above. The first run, the only one from a bed at
// rest (kicked), is at the strongest wind, where saltation cannot die out
// during the spin-up; every later one relaxes from a larger flux to its own
// (grains settle back onto the bed, on the time of n), so that none
// depends on a bed of this box starting transport near its threshold.
std::vector<std::size_t> sweep_order(const std::vector<double>& thetas, bool continuation);

// Claim: tau_f + tau_p = rho_f u*^2 in the transport layer, worst over the
// completed runs. Tolerance 0.05 rho_f u*^2: tau_p is the time-averaged grain
// stress of the same samples as tau_f, so the balance holds up to the
// statistical error of the averages and the lag of the feedback's moving average.
void add_momentum_balance(validation::Driver& drv, const std::vector<Point>& ok, double run_time_s);

}  // namespace sedrans::validation::transport

// ---- step-by-step drivers (validate_saturation, validate_density_sweep) ----
namespace sedrans::validation {

scene::TransportCase load_transport(const std::string& scene_name, const std::vector<std::string>& overrides);

struct Moments {
  double q = 0, n = 0, u_bar = 0, w2 = 0;
};

// q = (pi/6) sum v u/(A phi_b), n = (sum v u)^2/(A sum v u^2),
// u_bar = sum v u^2/sum v u, <w^2> = sum v u w^2/sum v u (v = (d_p/d)^3).
Moments bulk_moments(const coupling::CoupledSolver& s, double phi_b);

// Mean and standard error of independent values, jackknife error from
// leave-one-out values: models/fits.hpp (shared with src/diagnostics).
using models::MeanErr;
using models::mean_err;
using models::jackknife_err;

// The paper's dynamic threshold at the two ends of its sweep (figUthS,
// "Saturated flux": 0.12 at s = 2, 0.004 at s = 2000), interpolated as a
// power of s: only a first guess to place the Shields numbers of a run.
double theta_d_guess(double s);

// Three significant digits, for captions and notes.
inline std::string num3(double v) { return validation::fmt(v, 3); }

// |ln(a/b)|/ln 2: <= 1 means a and b agree within a factor 2.
double factor2_metric(double a, double b);

}  // namespace sedrans::validation
