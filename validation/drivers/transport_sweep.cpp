#include "transport_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "core/compare.hpp"
#include "coupling/dem_access.hpp"
#include "scene/job_files.hpp"
#include "scene/runner.hpp"
#include "scene/transport_checkpoint.hpp"

namespace sedrans::validation::transport {
double summary_value(const core::Summary& s, const std::string& key) {
  const auto* v = s.find(key);
  if (!v) return kNaN;
  if (const auto* d = std::get_if<double>(v)) return *d;
  if (const auto* i = std::get_if<long long>(v)) return static_cast<double>(*i);
  if (const auto* b = std::get_if<bool>(v)) return *b ? 1.0 : 0.0;
  return kNaN;
}

std::vector<double> values(const std::vector<Point>& pts, const std::string& key) {
  std::vector<double> v;
  v.reserve(pts.size());
  for (const auto& p : pts) v.push_back(p.get(key));
  return v;
}

std::vector<double> thetas(const std::vector<Point>& pts) {
  std::vector<double> v;
  v.reserve(pts.size());
  for (const auto& p : pts) v.push_back(p.theta);
  return v;
}

core::Summary read_summary(const std::filesystem::path& file) {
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

bool reuse_runs(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--reuse-runs") return true;
  return false;
}

Stored stored_run(const std::filesystem::path& dir, core::Summary* complete) {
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

std::string job_command(const std::string& scene_file, const std::filesystem::path& dir,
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

Point run_point(const Driver& drv, const std::string& scene_file, double theta,
                       const std::vector<std::string>& overrides, bool reuse, const std::string& name) {
  Point p;
  p.theta = theta;
  p.name = name.empty() ? "runs/theta_" + core::format_double(theta) : name;
  p.dir = drv.dir() / p.name;
  std::vector<std::string> ov = drv.with_scene_overrides(overrides);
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

TierSetup tier_setup(const Driver& drv, double duration, const std::vector<std::string>& extra,
                            const std::string& note, bool paper_domain) {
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

double at(const std::vector<std::vector<double>>& t, std::size_t xc, std::size_t yc, double x) {
  return core::interp_linear(Point::column(t, xc), Point::column(t, yc), x);
}

models::LinearFit fit_linear_honest(std::span<const double> x, std::span<const double> y,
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

models::ThresholdFit fit_threshold_honest(std::span<const double> theta, std::span<const double> q,
                                                 std::span<const double> sq, models::ThresholdFitMethod m) {
  bool weights_ok = true;
  for (double s : sq) weights_ok = weights_ok && std::isfinite(s) && s > 0;
  models::ThresholdFit f = weights_ok ? models::fit_threshold(theta, q, sq, m) : models::fit_threshold(theta, q, m);
  if (f.line.weighted && f.line.chi2_dof > 1.0) f.theta_d_err *= std::sqrt(f.line.chi2_dof);
  return f;
}

std::pair<double, double> log_slope(std::span<const double> x, std::span<const double> y) {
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

double claim_tolerance(double physics_rel) { return physics_rel < 1.0 ? physics_rel : kNaN; }

SweepThreshold add_threshold_rows(Driver& drv, const std::string& claim, models::ThresholdFitMethod method,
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
             claim_tolerance(physics_rel), wall_mean,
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

std::vector<std::size_t> sweep_order(const std::vector<double>& thetas, bool continuation) {
  std::vector<std::size_t> order(thetas.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (continuation)
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return thetas[a] > thetas[b]; });
  return order;
}

namespace {
// Whether `dir` holds a complete run of the scene with these overrides at
// `theta` (composed as run_point composes them), with the profiles a driver reads.
bool holds_complete_run(const Driver& drv, const std::string& scene_file, double theta,
                        const std::vector<std::string>& overrides, const std::filesystem::path& dir) {
  if (stored_run(dir) != Stored::complete) return false;
  for (const char* f : {"transport_profile.dat", "fluid_profile.dat"})
    if (!std::filesystem::exists(dir / f)) return false;
  std::vector<std::string> ov = drv.with_scene_overrides(overrides);
  ov.push_back("transport.theta=" + core::format_double(theta));
  try {
    return scene::scene_hash(scene::load_scene((dir / "scene.resolved.toml").string())) ==
           scene::scene_hash(scene::load_scene(scene_file, ov));
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

Sweep run_sweep(validation::Driver& drv, const std::string& scene_file, const std::vector<double>& thetas,
                       const std::vector<std::string>& overrides, bool reuse, bool continuation) {
  Sweep sw;
  double wall_ok = 0;
  continuation = continuation && !drv.listing();
  sw.all.resize(thetas.size());
  const Point* before = nullptr;  // the point run last (continuation: the one to start from)
  for (const std::size_t i : sweep_order(thetas, continuation)) {
    const double th = thetas[i];
    std::vector<std::string> ov = overrides;
    const auto dir = drv.dir() / ("runs/theta_" + core::format_double(th));
    // --reuse-runs: a point run from rest (as make validate-jobs lists every
    // point of a continuation) is a measurement of the same point: taken as it is
    if (continuation && !(reuse && holds_complete_run(drv, scene_file, th, overrides, dir))) {
      ov.push_back("transport.end_checkpoint=true");
      if (before && before->ok && std::filesystem::exists(before->dir / "checkpoint.bin"))
        ov.push_back("transport.start_from=" + std::filesystem::absolute(before->dir / "checkpoint.bin").string());
    }
    sw.all[i] = run_point(drv, scene_file, th, ov, reuse);
    before = &sw.all[i];
    const auto& p = sw.all[i];
    if (!p.ok)
      drv.add({"run at Theta = " + core::format_double(th) + " completes", "run", 0, 0, 1, "sedrans run", kNaN, 0, p.wall_s, p.error});
    sw.wall_total += p.wall_s;
    sw.wall_max = std::max(sw.wall_max, p.wall_s);
  }
  for (const auto& p : sw.all)
    if (p.ok) {
      sw.ok.push_back(p);
      wall_ok += p.wall_s;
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

void add_momentum_balance(validation::Driver& drv, const std::vector<Point>& ok, double run_time_s) {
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
namespace sedrans::validation {
scene::TransportCase load_transport(const std::string& scene_name, const std::vector<std::string>& overrides) {
  const std::string path = std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + scene_name;
  return scene::transport_case(scene::load_scene(path, overrides));
}

Moments bulk_moments(const coupling::CoupledSolver& s, double phi_b) {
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

double theta_d_guess(double s) {
  const double a = std::log(0.004 / 0.12) / std::log(2000.0 / 2.0);
  return 0.12 * std::pow(s / 2.0, a);
}


double factor2_metric(double a, double b) { return std::fabs(std::log(a / b)) / std::log(2.0); }

}  // namespace sedrans::validation