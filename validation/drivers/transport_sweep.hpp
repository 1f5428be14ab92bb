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
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "core/compare.hpp"
#include "core/output.hpp"
#include "coupling/dem_access.hpp"
#include "coupling/solver.hpp"
#include "driver.hpp"
#include "models/fits.hpp"
#include "scene/job_files.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"
#include "scene/transport_checkpoint.hpp"

namespace sedrans::validation::transport {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A summary scalar as a double (NaN when absent or not a number).
inline double summary_value(const core::Summary& s, const std::string& key) {
  const auto* v = s.find(key);
  if (!v) return kNaN;
  if (const auto* d = std::get_if<double>(v)) return *d;
  if (const auto* i = std::get_if<long long>(v)) return static_cast<double>(*i);
  if (const auto* b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
  return kNaN;
}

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
inline std::vector<double> values(const std::vector<Point>& pts, const std::string& key) {
  std::vector<double> v;
  v.reserve(pts.size());
  for (const auto& p : pts) v.push_back(p.get(key));
  return v;
}
inline std::vector<double> thetas(const std::vector<Point>& pts) {
  std::vector<double> v;
  v.reserve(pts.size());
  for (const auto& p : pts) v.push_back(p.theta);
  return v;
}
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
inline core::Summary read_summary(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  core::Summary s;
  std::string line;
  while (std::getline(in, line)) {
    const auto q1 = line.find('"');
    const auto q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
    const auto colon = q2 == std::string::npos ? q2 : line.find(':', q2);
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(q1 + 1, q2 - q1 - 1);
    std::string v = line.substr(colon + 1);
    while (!v.empty() && (v.back() == ',' || v.back() == ' ' || v.back() == '\r')) v.pop_back();
    while (!v.empty() && v.front() == ' ') v.erase(v.begin());
    if (v == "true" || v == "false") s.set(key, v == "true");
    else if (!v.empty() && v.front() == '"') s.set(key, v.substr(1, v.size() - 2));
    else {
      try {
        s.set(key, std::stod(v));
      } catch (const std::exception&) {
      }
    }
  }
  return s;
}

// Command-line flag --reuse-runs (make validate RESUME=1): take a run whose
// folder holds a complete summary.json instead of running it again, and
// continue one that holds a checkpoint but no complete summary (a driver
// stopped mid-run: the run resumes bit-identically from its last
// checkpoint). For re-plotting and re-fitting, and for tiers longer than one
// sitting; the wall time of a reused run is its stored run_time_s.
inline bool reuse_runs(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--reuse-runs") return true;
  return false;
}

// What --reuse-runs does with the folder of a run: the stored result, a
// resume from the checkpoint, or a fresh run. For a complete run the summary
// read here is handed back through `complete` (when given).
enum class Stored { none, complete, checkpoint };
inline Stored stored_run(const std::filesystem::path& dir, core::Summary* complete = nullptr) {
  if (std::filesystem::exists(dir / "summary.json")) {
    auto s = read_summary(dir / "summary.json");
    const auto* c = s.find("complete");
    const auto* b = c ? std::get_if<bool>(c) : nullptr;
    if (b && *b) {
      if (complete) *complete = std::move(s);
      return Stored::complete;
    }
  }
  return std::filesystem::exists(dir / "checkpoint.bin") && std::filesystem::exists(dir / "scene.resolved.toml")
             ? Stored::checkpoint
             : Stored::none;
}

// The command line of a run for a job list (Driver::listing, make
// validate-jobs): `sedrans run SCENE --out DIR --set ...`, or a resume where
// DIR holds a checkpoint of this very scene (a run stopped mid-way, a Slurm
// task past its time limit), so that listing again continues it.
inline std::string job_command(const std::string& scene_file, const std::filesystem::path& dir,
                               const std::vector<std::string>& sets, const scene::Scene& sc) {
  bool resume = false;
  if (stored_run(dir) == Stored::checkpoint) {
    try {
      resume = scene::scene_hash(scene::load_scene((dir / "scene.resolved.toml").string())) == scene::scene_hash(sc);
    } catch (const std::exception&) {
    }
  }
  return scene::run_command(Driver::sedrans_binary(), scene_file, std::filesystem::absolute(dir), sets, resume);
}

// Run `scene_file` at Shields number `theta` with the overrides; output in
// drv.dir()/<name> (default runs/theta_<theta>). A run that throws is recorded (ok = false,
// error = message) so that the driver can report it as a FAIL row and go on.
inline Point run_point(const Driver& drv, const std::string& scene_file, double theta,
                       const std::vector<std::string>& overrides, bool reuse = false, const std::string& name = "") {
  Point p;
  p.theta = theta;
  p.name = name.empty() ? "runs/theta_" + core::format_double(theta) : name;
  p.dir = drv.dir() / p.name;
  std::vector<std::string> ov = overrides;
  for (const auto& o : drv.scene_overrides()) ov.push_back(o);
  ov.push_back("transport.theta=" + core::format_double(theta));
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const auto sc = scene::load_scene(scene_file, ov);
    core::Summary stored;
    // listing (make validate-jobs) leaves out, and reads, the complete runs as --reuse-runs does
    Stored st = reuse || drv.listing() ? stored_run(p.dir, &stored) : Stored::none;
    // only a run of this very scene (same resolved scene hash: another tier's
    // or an older scene's run is run again)
    if (st != Stored::none &&
        scene::scene_hash(scene::load_scene((p.dir / "scene.resolved.toml").string())) != scene::scene_hash(sc)) {
      std::cout << p.dir.string() << " holds a run of another scene: run again" << std::endl;
      st = Stored::none;
    }
    // a complete run kept without the profiles the drivers read is run
    // again; its exchange table is optional (data/full_tier/ does not keep
    // it: the fit's values are in summary.json)
    if (st == Stored::complete)
      for (const char* f : {"transport_profile.dat", "fluid_profile.dat"})
        if (!std::filesystem::exists(p.dir / f)) {
          std::cout << p.dir.string() << " lacks " << f << ": run again" << std::endl;
          st = Stored::none;
          break;
        }
    if (drv.listing() && st != Stored::complete) {
      drv.list_run(job_command(scene_file, p.dir, ov, sc));
      p.error = "listed for a job file, not run";
      p.wall_s = 0;
      return p;
    }
    if (st == Stored::checkpoint) std::cout << "resuming " << p.dir.string() << " from its checkpoint" << std::endl;
    // (a run not kept replaces what the folder held: force)
    scene::RunOptions ro{p.dir, true, st == Stored::checkpoint};
    ro.force = true;
    p.summary = st == Stored::complete ? std::move(stored) : scene::run_scene(sc, ro);
    // a run kept in data/full_tier/ has no timeseries.dat and no exchange.dat
    // (report/tier_save.sh)
    if (std::filesystem::exists(p.dir / "timeseries.dat")) p.timeseries = core::read_table((p.dir / "timeseries.dat").string());
    p.transport_profile = core::read_table((p.dir / "transport_profile.dat").string());
    p.fluid_profile = core::read_table((p.dir / "fluid_profile.dat").string());
    if (std::filesystem::exists(p.dir / "exchange.dat")) p.exchange = core::read_table((p.dir / "exchange.dat").string());
    p.ok = true;
  } catch (const std::exception& e) {
    p.error = e.what();
    std::cerr << "run at Theta = " << theta << " failed: " << p.error << "\n";
  }
  p.wall_s = Driver::seconds_since(t0);
  if (p.ok && reuse && std::isfinite(p.get("run_time_s"))) p.wall_s = p.get("run_time_s");
  return p;
}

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
inline TierSetup tier_setup(const Driver& drv, double duration, const std::vector<std::string>& extra = {},
                            const std::string& note = "", bool paper_domain = false) {
  TierSetup t;
  const bool big = drv.full() || paper_domain;
  t.overrides = {"transport.duration=" + core::format_double(duration)};
  t.overrides.insert(t.overrides.end(), extra.begin(), extra.end());
  if (big) {
    t.overrides.push_back("grains.length=1000");
    t.overrides.push_back("grains.count=15000");
  }
  t.description = std::string(big ? "L = 1000 d, 15000 grains" : "L = 100 d, 1500 grains") + ", " +
                  core::format_double(duration) + " sqrt(d/g) per run" + note + ", tier " + drv.tier();
  return t;
}

// Linear interpolation of column `yc` against column `xc` at x (x increasing).
inline double at(const std::vector<std::vector<double>>& t, std::size_t xc, std::size_t yc, double x) {
  return core::interp_linear(Point::column(t, xc), Point::column(t, yc), x);
}

// Weighted linear fit whose standard errors are inflated by sqrt(chi2/dof)
// when the scatter exceeds the error bars (chi2/dof > 1): batch-means errors
// of short runs underestimate the run-to-run scatter, and a fit must not
// claim more precision than its residuals show.
inline models::LinearFit fit_linear_honest(std::span<const double> x, std::span<const double> y,
                                           std::span<const double> sy) {
  bool weights_ok = true;
  for (double s : sy) weights_ok = weights_ok && std::isfinite(s) && s > 0;
  models::LinearFit f = weights_ok ? models::fit_linear(x, y, sy) : models::fit_linear(x, y);
  if (f.weighted && f.chi2_dof > 1.0) {
    const double k = std::sqrt(f.chi2_dof);
    f.intercept_err *= k;
    f.slope_err *= k;
    f.cov_intercept_slope *= f.chi2_dof;
  }
  return f;
}

// Same inflation for the threshold fit.
inline models::ThresholdFit fit_threshold_honest(std::span<const double> theta, std::span<const double> q,
                                                 std::span<const double> sq, models::ThresholdFitMethod m) {
  bool weights_ok = true;
  for (double s : sq) weights_ok = weights_ok && std::isfinite(s) && s > 0;
  models::ThresholdFit f = weights_ok ? models::fit_threshold(theta, q, sq, m) : models::fit_threshold(theta, q, m);
  if (f.line.weighted && f.line.chi2_dof > 1.0) f.theta_d_err *= std::sqrt(f.line.chi2_dof);
  return f;
}

// Exponent b of y ~ x^b (least squares on ln y against ln x) and its error.
inline std::pair<double, double> log_slope(std::span<const double> x, std::span<const double> y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] > 0 && y[i] > 0) {
      lx.push_back(std::log(x[i]));
      ly.push_back(std::log(y[i]));
    }
  if (lx.size() < 3) return {kNaN, kNaN};
  const auto f = models::fit_linear(lx, ly);
  return {f.slope, f.slope_err};
}

// Relative tolerance that combines a stated physics tolerance with the
// statistical error of the measured value (2 sigma, relative to the
// reference), in quadrature: a claim must not fail on noise alone; the error
// bar is printed beside the value, so a pass earned by a large error bar
// shows as such. A combined tolerance of 100 % or more cannot fail (any
// value from 0 to twice the reference passes): the measurement then decides
// nothing, and the row gets no verdict (NaN: informative; Driver::add says
// "undetermined" in its note) instead of a PASS.
inline double combined_tolerance(double physics_rel, double value_err, double reference) {
  const double stat = std::isfinite(value_err) ? 2.0 * value_err / std::fabs(reference) : 0.0;
  const double tol = std::sqrt(physics_rel * physics_rel + stat * stat);
  return tol < 1.0 ? tol : kNaN;
}

// The dynamic threshold of a sweep (figQ): fit_threshold_honest by `method`,
// one PASS/FAIL row against the paper's value (tolerance physics_rel + 2
// sigma) and, when the fit gives no positive zero crossing, an INFO row
// saying that the paper's value stands in for the rescaling of the figures.
struct SweepThreshold {
  double theta_d = kNaN, theta_d_err = kNaN;  // the paper's value when not fitted
  double slope = kNaN, slope_err = kNaN;      // of the fitted line
  bool fitted = false;
};
inline SweepThreshold add_threshold_rows(Driver& drv, const std::string& claim, models::ThresholdFitMethod method,
                                         std::span<const double> th, std::span<const double> q,
                                         std::span<const double> qe, double paper, double physics_rel,
                                         double wall_mean, const std::string& setup) {
  SweepThreshold r;
  r.theta_d = paper;
  try {
    const auto f = fit_threshold_honest(th, q, qe, method);
    // A fit without a positive zero crossing keeps the paper's value for
    // the rescaling sqrt(Theta/Theta_d) of the figures (its row still FAILs).
    if (f.theta_d > 0) {
      r.theta_d = f.theta_d;
      r.theta_d_err = f.theta_d_err;
    }
    r.slope = f.line.slope;
    r.slope_err = f.line.slope_err;
    r.fitted = f.theta_d > 0;
    drv.add({claim, "Theta_d", f.theta_d, f.theta_d_err, paper, "paper, section Saturated flux", paper,
             combined_tolerance(physics_rel, f.theta_d_err, paper), wall_mean,
             "weighted fit of " + std::to_string(th.size()) + " runs, chi2/dof = " + fmt(f.line.chi2_dof) + "; " + setup});
  } catch (const std::exception& e) {
    drv.add({claim, "Theta_d", kNaN, 0, paper, "paper", paper, physics_rel, wall_mean,
             std::string("fit failed: ") + e.what() + "; later fits use " + core::format_double(paper)});
  }
  if (!r.fitted)
    drv.add({"Theta_d used to rescale the figures and tau_d (fit gave none)", "Theta_d", r.theta_d, 0, 0, "", paper, kNaN,
             wall_mean, "informative: the paper's value stands in for sqrt(Theta/Theta_d), tau_d and the model curves"});
  return r;
}


// A Theta sweep: one run_point per Theta; a failed run becomes a FAIL row
// naming its error. Returns every point, the completed ones, and the wall
// times (sum over all runs, longest run, mean per completed run).
struct Sweep {
  std::vector<Point> all, ok;
  double wall_total = 0, wall_max = 0, wall_mean = 0;
};

// continuation: each point after the first starts from the final state of
// the one before it (transport.start_from, its end checkpoint), in the order
// of `thetas`, instead of from a bed at rest; the steady-state detector
// decides where its averaging begins. A point whose predecessor left no
// checkpoint (it failed, or was kept without one) starts from rest. (Job
// listings, make validate-jobs, list every point from rest: the runs of a
// continuation depend on each other.)
inline Sweep run_sweep(validation::Driver& drv, const std::string& scene_file, const std::vector<double>& thetas,
                       const std::vector<std::string>& overrides, bool reuse, bool continuation = false) {
  Sweep sw;
  double wall_ok = 0;
  continuation = continuation && !drv.listing();
  for (double th : thetas) {
    std::vector<std::string> ov = overrides;
    if (continuation) {
      ov.push_back("transport.end_checkpoint=true");
      if (!sw.all.empty() && std::filesystem::exists(sw.all.back().dir / "checkpoint.bin"))
        ov.push_back("transport.start_from=" + std::filesystem::absolute(sw.all.back().dir / "checkpoint.bin").string());
    }
    sw.all.push_back(run_point(drv, scene_file, th, ov, reuse));
    const auto& p = sw.all.back();
    if (!p.ok)
      drv.add({"run at Theta = " + core::format_double(th) + " completes", "run", 0, 0, 1, "sedrans run", kNaN, 0, p.wall_s, p.error});
    sw.wall_total += p.wall_s;
    sw.wall_max = std::max(sw.wall_max, p.wall_s);
    if (p.ok) {
      sw.ok.push_back(p);
      wall_ok += p.wall_s;
    }
  }
  // A run whose transport died out (q_sat below 1e-3 of the sweep's largest)
  // sat below the threshold of this box: q = 0 is not a point of the steady
  // flux law, so it is reported and left out of the fits.
  double q_max = 0;
  for (const auto& p : sw.ok) q_max = std::max(q_max, p.get("q_sat"));
  std::vector<Point> alive;
  for (auto& p : sw.ok) {
    if (p.get("q_sat") < 1e-3 * q_max) {
      drv.add({"run at Theta = " + core::format_double(p.theta) + ": transport died out, left out of the fits", "q_sat",
               p.get("q_sat"), 0, 0, "", kNaN, kNaN, p.wall_s, "below the threshold of this box"});
      wall_ok -= p.wall_s;
    } else {
      alive.push_back(std::move(p));
    }
  }
  sw.ok = std::move(alive);
  sw.wall_mean = sw.ok.empty() ? 0 : wall_ok / static_cast<double>(sw.ok.size());
  return sw;
}

// Claim: tau_f + tau_p = rho_f u*^2 in the transport layer, worst over the
// completed runs. Tolerance 0.05 rho_f u*^2: tau_p is the time-averaged grain
// stress of the same samples as tau_f, so the balance holds up to the
// statistical error of the averages and the lag of the feedback's moving average.
inline void add_momentum_balance(validation::Driver& drv, const std::vector<Point>& ok, double run_time_s) {
  double worst = 0, worst_th = 0, rms = 0;
  for (const auto& p : ok) {
    const double m = p.get("momentum_residual_max");
    if (m > worst) {
      worst = m;
      worst_th = p.theta;
    }
    rms = std::max(rms, p.get("momentum_residual_rms"));
  }
  // tau_p here is the integral of the same binned drag that the column
  // solves with (eq:taup), so the residual measures the coupling's
  // discretisation and time averaging (block means of a nonlinear column),
  // not the grains' own momentum balance: a check of the solver.
  drv.add({"coupling consistency: tau_f + tau_p = rho_f u*^2 with tau_p from the column's own feedback (all runs, worst)",
           "max |tau_f + tau_p - 1| [rho_f u*^2]", worst, 0, 0, "exact balance (eq:taup)", kNaN, 0.05, run_time_s,
           "a check of the solver's averaging, not an independent momentum balance (tau_p is the integral of the drag "
           "the column itself solves with); worst at Theta = " + core::format_double(worst_th) + "; largest rms " +
           core::format_double(rms), true});
}

}  // namespace sedrans::validation::transport

// ---- step-by-step drivers (validate_saturation, validate_density_sweep) ----
namespace sedrans::validation {

inline scene::TransportCase load_transport(const std::string& scene_name, const std::vector<std::string>& overrides) {
  const std::string path = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + scene_name;
  return scene::transport_case(scene::load_scene(path, overrides));
}

struct Moments {
  double q = 0, n = 0, u_bar = 0, w2 = 0;
};

// q = (pi/6) sum v u/(A phi_b), n = (sum v u)^2/(A sum v u^2),
// u_bar = sum v u^2/sum v u, <w^2> = sum v u w^2/sum v u (v = (d_p/d)^3).
inline Moments bulk_moments(const coupling::CoupledSolver& s, double phi_b) {
  const auto& p = s.system().particles();
  double su = 0, su2 = 0, sw2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    if (!g.mobile) continue;
    const double v = 8.0 * g.r * g.r * g.r;
    su += v * g.vx;
    su2 += v * g.vx * g.vx;
    sw2 += v * g.vx * g.vz * g.vz;
  }
  Moments m;
  const double a = s.area();
  m.q = M_PI / 6.0 * su / (a * phi_b);
  m.n = su2 > 0 ? su * su / (a * su2) : 0.0;
  m.u_bar = su != 0 ? su2 / su : 0.0;
  m.w2 = su != 0 ? sw2 / su : 0.0;
  return m;
}

struct MeanErr {
  double mean = 0, err = 0;
};
// Mean and standard error of independent values (err NaN below 2 values).
inline MeanErr mean_err(const std::vector<double>& v) {
  MeanErr r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() < 2) { r.err = std::nan(""); return r; }
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.err = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return r;
}
// Jackknife standard error of an estimator from its leave-one-out values.
inline double jackknife_err(const std::vector<double>& loo) {
  const double n = static_cast<double>(loo.size());
  if (loo.size() < 2) return std::nan("");
  double m = 0;
  for (double x : loo) m += x;
  m /= n;
  double ss = 0;
  for (double x : loo) ss += (x - m) * (x - m);
  return std::sqrt((n - 1.0) / n * ss);
}

// The paper's dynamic threshold at the two ends of its sweep (figUthS,
// "Saturated flux": 0.12 at s = 2, 0.004 at s = 2000), interpolated as a
// power of s: only a first guess to place the Shields numbers of a run.
inline double theta_d_guess(double s) {
  const double a = std::log(0.004 / 0.12) / std::log(2000.0 / 2.0);
  return 0.12 * std::pow(s / 2.0, a);
}

// Three significant digits, for captions and notes.
inline std::string num3(double v) { return validation::fmt(v, 3); }

// |ln(a/b)|/ln 2: <= 1 means a and b agree within a factor 2.
inline double factor2_metric(double a, double b) { return std::fabs(std::log(a / b)) / std::log(2.0); }

}  // namespace sedrans::validation
