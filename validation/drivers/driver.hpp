#pragma once
// Shape of a validation driver (STYLE.md): setup -> run -> model value ->
// reference -> compare -> write data files, a self-contained gnuplot script,
// a PASS/FAIL line with metric and tolerance, and the run time. The exit code
// is the verdict. Output goes to DIR (one folder per driver) and is picked up
// by report/build_report.sh:
//   DIR/results.tsv   one row per claim (see Row)
//   DIR/figures.tsv   figure stem, caption
//   DIR/*.gp          gnuplot scripts (run in DIR, each writes stem.png + stem.svg)
//   DIR/*.dat         data behind each figure
//   DIR/tables.tsv    table stem, caption (text tables shown in the report)
//   DIR/<stem>.tsv    one text table: header line, then rows (tab-separated)
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/compare.hpp"
#include "core/output.hpp"

namespace sedrans::validation {

// `digits` significant digits, for captions, notes and readings (values in
// tables use core::format_double, the shortest round-trip form).
inline std::string fmt(double v, int digits = 3) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

// a / b with its error bar, the relative errors of two independent
// estimates added in quadrature; NaN (both) where a or b is not finite or b = 0.
struct Ratio {
  double value = std::numeric_limits<double>::quiet_NaN(), err = std::numeric_limits<double>::quiet_NaN();
};
inline Ratio ratio_with_error(double a, double a_err, double b, double b_err) {
  Ratio r;
  if (!(std::isfinite(a) && std::isfinite(b) && b != 0)) return r;
  r.value = a / b;
  r.err = std::fabs(r.value) * std::hypot(a_err / a, b_err / b);
  return r;
}

// The note of a decided row without an error bar: why no statistics apply
// (its value is exact: a deterministic computation, decided by the tolerance
// alone; see Row::kDecisiveMargin).
inline std::string exact_note(const std::string& why) { return "exact, no error bar: " + why; }

// y(at) with its error from the points (x_i, y_i +- e_i), x ascending:
// linear through the two nearest bracketing points (the two nearest ones
// beyond either end), the y errors propagated; for a point itself known to
// +- at_err, the segment's slope times at_err is added in quadrature (the
// two errors independent). NaN (both) for fewer than two points.
inline std::pair<double, double> interp_linear(const std::vector<double>& x, const std::vector<double>& y,
                                               const std::vector<double>& e, double at, double at_err = 0) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() < 2 || y.size() != x.size() || e.size() != x.size()) return {nan, nan};
  std::size_t k = 0;
  while (k + 2 < x.size() && x[k + 1] < at) ++k;
  const double w = (at - x[k]) / (x[k + 1] - x[k]);
  const double v = (1 - w) * y[k] + w * y[k + 1];
  double err = std::hypot((1 - w) * e[k], w * e[k + 1]);
  if (std::isfinite(at_err) && at_err > 0) err = std::hypot(err, (y[k + 1] - y[k]) / (x[k + 1] - x[k]) * at_err);
  return {v, err};
}

struct Row {
  std::string claim;       // "smooth wall, van Driest R_vD=26: log-law intercept B"
  std::string metric;      // "B"
  double value = 0;        // simulated / computed
  double error_bar = 0;    // statistical or numerical uncertainty of value (0: none)
  double reference = 0;    // model or reference value
  std::string reference_source;  // "Lee & Moser 2015 DNS", "paper", "models/", "blessed"
  double paper_value = 0;  // the paper's own number where it gives one (NaN: none)
  double tolerance = 0;    // relative tolerance of the comparison (NaN: informative row)
  double run_time_s = 0;
  std::string note;
  // true: `value` is itself an error measure (e.g. max relative deviation of a
  // curve from its reference) and the claim passes if value <= tolerance.
  bool is_error_metric = false;
  // A disagreement the report explains: one line of why, naming its evidence
  // (a driver section of the report, a models/ derivation and its test). Set
  // only with evidence that stands on its own (a derivation from the paper's
  // equations, a measured sensitivity); a failing row with an explanation is
  // DIFFERS, shown with it and not counted as a failure. A passing row keeps
  // PASS and an unresolved one UNRESOLVED (the explanation is then shown as a
  // note).
  std::string explained = "";
  // The comparison alone: |value - reference| <= tolerance |reference| (error
  // metrics: value <= tolerance); false for a value that is not finite.
  double rel_error() const;
  bool informative() const;
  bool inside() const;
  // The verdict is a statistical statement (validation/README.md, "How to
  // read a verdict"): a row with an error bar is decided only where its value
  // lies at least kDecisiveMargin error bars from its tolerance boundary,
  // PASS inside, FAIL (or DIFFERS) outside; nearer than that it is
  // UNRESOLVED: within one error bar of its bound, it needs more statistics,
  // and a rerun with another seed or compiler could land on either side. A
  // row without an error bar (error_bar = 0) is an exact value (a
  // deterministic computation: an ODE, a closed form, a count, a numerical
  // residual), decided by its tolerance alone; its note says why no
  // statistics apply. With a run-to-run spread of one error bar, a value
  // whose truth sits on the boundary is decided PASS in one run and FAIL in
  // another with probability 2 Phi(-1)^2 = 5 % (without the band: 50 %).
  static constexpr double kDecisiveMargin = 1.0;
  bool unresolved() const;
  bool pass() const;  // PASS or INFO
  bool differs() const { return !informative() && !inside() && !unresolved() && !explained.empty(); }
  bool fails() const { return !informative() && !inside() && !unresolved() && explained.empty(); }
  // "PASS", "FAIL", "DIFFERS", "UNRESOLVED" or "INFO".
  const char* verdict() const;
  // Distance of the value from its tolerance boundary in error bars:
  // (tolerance |reference| - |value - reference|) / error_bar (error
  // metrics: (tolerance - value) / error_bar). Positive inside, negative
  // outside; |margin| < kDecisiveMargin is UNRESOLVED. NaN for informative
  // rows and rows without an error bar (exact values).
  double margin_se() const;
};

class Driver {
 public:
  // lists_runs: the driver's runs are each one `sedrans run` (run_point,
  // cli::run), so that --list-runs FILE (make validate-jobs) can write them
  // as command lines instead of running them. A driver without it exits
  // with kNotListable under --list-runs: it runs as one job.
  Driver(std::string name, int argc, char** argv, bool lists_runs = false);
  static constexpr int kNotListable = 3;
  const std::filesystem::path& dir() const { return dir_; }
  const std::string& tier() const { return tier_; }
  bool full() const { return tier_ == "full"; }
  // --jobs N: how many independent runs a sweep driver may run at a time (default 1)
  int jobs() const { return jobs_; }
  // --bed-seed N: the scene overrides every transport run of the driver adds
  // ("grains.seed=N"; empty without the option): another bed realisation of
  // the same claims, for make validate-stability.
  std::vector<std::string> scene_overrides() const { return scene_overrides_; }
  // A run's overrides with the driver's: with --bed-seed N, grains.seed = N
  // is added, except where the run names its own grains.seed = k (a
  // driver's seed ensemble): that becomes k + 1000 N, another realisation of
  // each member, disjoint from the default ensemble (seeds below 1000).
  std::vector<std::string> with_scene_overrides(std::vector<std::string> run) const;

  // --list-runs FILE (make validate-jobs): the driver runs nothing; each run
  // it would make is appended to FILE as one shell command line (list_run)
  // writing into the folder the driver reads, a run already complete in its
  // folder is left out, and the driver writes no results, tables or figures.
  // After the runs are done (GNU parallel, Slurm), the driver with
  // --reuse-runs (make validate RESUME=1) takes them as they are.
  bool listing() const { return !list_file_.empty(); }
  void list_run(const std::string& command) const;  // thread-safe
  // The `sedrans` executable of this build (absolute), for the listed command lines.
  static std::string sedrans_binary();

  // Record one claim; returns false if it fails (FAIL or DIFFERS), true for
  // PASS, UNRESOLVED and INFO.
  bool add(Row row);
  // Write a table (gnuplot-ready) into DIR.
  void write_table(const std::string& file, const core::Table& t) const;
  // A figure: `body` holds gnuplot commands after the terminal is set
  // ("set xlabel ...; plot 'a.dat' u 1:2 w l"). Written as stem.gp.
  void add_figure(const std::string& stem, const std::string& caption, const std::string& body);
  // A text table shown as an HTML table in the driver's report section
  // (cells may hold words: outcomes, error messages). Written as stem.tsv.
  void add_text_table(const std::string& stem, const std::string& caption, const std::vector<std::string>& header,
                      const std::vector<std::vector<std::string>>& rows);
  // Write results.tsv and figures.tsv, print the verdict lines; return the exit code.
  int finish();

  static double seconds_since(std::chrono::steady_clock::time_point t0);

 private:
  std::string name_, tier_ = "quick";
  int jobs_ = 1;
  std::vector<std::string> scene_overrides_;
  long bed_seed_ = -1;  // --bed-seed (-1: none)
  std::filesystem::path dir_, list_file_;
  mutable long listed_ = 0;
  std::vector<Row> rows_;
  std::vector<std::pair<std::string, std::string>> figures_, tables_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace sedrans::validation
