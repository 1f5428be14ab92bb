#include "driver.hpp"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace sedrans::validation {

namespace fs = std::filesystem;

namespace {
std::mutex g_list_mutex;  // list_run: the threads of density_sweep list runs at once
}

Driver::Driver(std::string name, int argc, char** argv, bool lists_runs)
    : name_(std::move(name)), t0_(std::chrono::steady_clock::now()) {
  dir_ = fs::path("build/report") / name_;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) dir_ = argv[++i];
    else if (a == "--tier" && i + 1 < argc) tier_ = argv[++i];
    else if (a == "--list-runs" && i + 1 < argc) list_file_ = argv[++i];
    else if (a == "--jobs" && i + 1 < argc) {
      const std::string v = argv[++i];
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1 || n > 64) {
        std::cerr << name_ << ": --jobs " << v << ": not a whole number in [1, 64]\n";
        std::exit(2);
      }
      jobs_ = static_cast<int>(n);
    }
    else if (a == "--bed-seed" && i + 1 < argc) {
      const std::string v = argv[++i];
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 0 || n > 2147483647L) {
        std::cerr << name_ << ": --bed-seed " << v << ": not a whole number in [0, 2^31)\n";
        std::exit(2);
      }
      scene_overrides_.push_back("grains.seed=" + v);
      bed_seed_ = n;
    }
    else if (a == "--help") {
      std::cout << "usage: " << argv[0] << " [--out DIR] [--tier quick|full] [--reuse-runs] [--jobs N] [--bed-seed N] [--list-runs FILE]\n"
                << "  --jobs N: independent runs at a time in the sweep drivers that can (density_sweep)\n"
                << "  --bed-seed N: grains.seed = N in every transport run (another bed realisation)\n"
                << "  --list-runs FILE: run nothing; write each `sedrans run` the driver would make (and has not\n"
                << "          made yet) to FILE, one command line each (make validate-jobs); exit "
                << kNotListable << " from a\n"
                << "          driver whose runs are not separate `sedrans run`s\n";
      std::exit(0);
    }
  }
  if (tier_ != "quick" && tier_ != "full") {
    std::cerr << name_ << ": --tier " << tier_ << ": unknown tier (allowed quick, full)\n";
    std::exit(1);
  }
  core::ensure_writable_dir(dir_);
  if (listing()) {
    if (!lists_runs) {
      std::cout << name_ << ": its runs are not separate `sedrans run`s: it runs as one job\n";
      std::exit(kNotListable);
    }
    core::write_file_atomic(list_file_, "");
  }
}

std::string Driver::sedrans_binary() {
#ifdef SEDRANS_BINARY
  return SEDRANS_BINARY;
#else
  return "sedrans";
#endif
}

std::vector<std::string> Driver::with_scene_overrides(std::vector<std::string> run) const {
  if (bed_seed_ < 0) return run;
  const std::string key = "grains.seed=";
  bool own = false;
  for (auto& o : run)
    if (o.compare(0, key.size(), key) == 0) {
      own = true;
      o = key + std::to_string(std::stol(o.substr(key.size())) + 1000L * bed_seed_);
    }
  if (!own) run.push_back(key + std::to_string(bed_seed_));
  return run;
}

void Driver::list_run(const std::string& command) const {
  std::lock_guard<std::mutex> lock(g_list_mutex);
  std::ofstream out(list_file_, std::ios::app);
  out << command << '\n';
  out.flush();
  if (!out) throw IoError("cannot append to the run list " + list_file_.string());
  ++listed_;
}

double Driver::seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double Row::rel_error() const {
  if (is_error_metric) return value;
  return std::fabs(value - reference) / std::max(std::fabs(reference), 1e-300);
}
bool Row::informative() const { return std::isnan(tolerance); }
bool Row::inside() const { return std::isfinite(value) && rel_error() <= tolerance; }
bool Row::unresolved() const {
  const double m = margin_se();
  return std::isfinite(m) && std::fabs(m) < kDecisiveMargin;
}
bool Row::pass() const { return informative() || (inside() && !unresolved()); }
const char* Row::verdict() const {
  if (informative()) return "INFO";
  if (unresolved()) return "UNRESOLVED";
  if (inside()) return "PASS";
  return differs() ? "DIFFERS" : "FAIL";
}
double Row::margin_se() const {
  if (informative() || !(error_bar > 0) || !std::isfinite(value)) return std::nan("");
  const double room = is_error_metric ? tolerance - value : tolerance * std::fabs(reference) - std::fabs(value - reference);
  return room / error_bar;
}

bool Driver::add(Row r) {
  if (listing()) return true;  // no verdicts from a driver that ran nothing
  if (r.informative() && !r.is_error_metric && r.error_bar > 0 && r.reference != 0 &&
      2.0 * r.error_bar >= std::fabs(r.reference)) {
    r.note += std::string(r.note.empty() ? "" : "; ") +
              "undetermined: the 2-sigma error bar reaches the reference itself, so no value could fail";
  }
  const bool informative = r.informative();
  const bool failed = r.fails() || r.differs();
  std::cout << r.verdict() << ' ' << name_ << ": " << r.claim << ": " << r.metric
            << " = " << (std::isnan(r.value) ? std::string("no value") : core::format_double(r.value));
  if (r.error_bar > 0) std::cout << " +- " << core::format_double(r.error_bar);
  if (!informative && !r.is_error_metric)
    std::cout << " vs " << core::format_double(r.reference) << " (" << r.reference_source << "), tolerance "
              << core::format_double(r.tolerance);
  if (r.is_error_metric)
    std::cout << " against " << r.reference_source << ", tolerance " << core::format_double(r.tolerance);
  if (const double m = r.margin_se(); std::isfinite(m)) {
    char b[48];
    std::snprintf(b, sizeof b, ", margin %+.2f error bars", m);
    std::cout << b;
  }
  std::cout << ", " << core::format_double(r.run_time_s) << " s\n";
  if (r.differs()) std::cout << "  explained: " << r.explained << "\n";
  if (r.unresolved())
    std::cout << "  unresolved: within " << core::format_double(Row::kDecisiveMargin)
              << " error bar of its bound: needs more statistics\n";
  rows_.push_back(std::move(r));
  return !failed;
}

void Driver::write_table(const std::string& file, const core::Table& t) const {
  if (listing()) return;
  core::write_file_atomic(dir_ / file, t.to_string());
}

void Driver::add_figure(const std::string& stem, const std::string& caption, const std::string& body) {
  if (listing()) return;
  std::ostringstream gp;
  gp << "# " << caption << "\n# run in this folder: gnuplot " << stem << ".gp\n"
     << "set terminal pngcairo size 900,620 enhanced font 'DejaVu Sans,11'\n"
     << "set output '" << stem << ".png'\n"
     << "set key box opaque\nset grid\n"
     << body << "\n"
     << "set terminal svg size 900,620 enhanced font 'DejaVu Sans,11'\n"
     << "set output '" << stem << ".svg'\nreplot\nunset output\n";
  core::write_file_atomic(dir_ / (stem + ".gp"), gp.str());
  figures_.emplace_back(stem, caption);
}

namespace {
std::string clean(std::string s);
}

void Driver::add_text_table(const std::string& stem, const std::string& caption, const std::vector<std::string>& header,
                            const std::vector<std::vector<std::string>>& rows) {
  if (listing()) return;
  std::ostringstream t;
  for (std::size_t i = 0; i < header.size(); ++i) t << (i ? "\t" : "") << clean(header[i]);
  t << '\n';
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) t << (i ? "\t" : "") << clean(r[i]);
    t << '\n';
  }
  core::write_file_atomic(dir_ / (stem + ".tsv"), t.str());
  tables_.emplace_back(stem, caption);
}

namespace {
std::string cell(double v) { return std::isnan(v) ? std::string("") : core::format_double(v); }
std::string clean(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n') c = ' ';
  return s;
}
}  // namespace

int Driver::finish() {
  if (listing()) {
    std::cout << name_ << ": " << listed_ << " runs listed into " << list_file_.string() << " (tier " << tier_ << ")\n";
    return 0;
  }
  std::ostringstream res;
  res << "driver\tclaim\tmetric\tvalue\terror_bar\treference\treference_source\tpaper_value\trel_error\ttolerance\tverdict\trun_time_s\tnote\tmargin_se\texplanation\n";
  int failures = 0, differs = 0, unresolved = 0;
  for (const auto& r : rows_) {
    const bool informative = r.informative();
    const double rel = r.rel_error();
    if (r.differs()) ++differs;
    else if (r.unresolved()) ++unresolved;
    else if (r.fails()) ++failures;
    res << name_ << '\t' << clean(r.claim) << '\t' << clean(r.metric) << '\t' << cell(r.value) << '\t' << cell(r.error_bar)
        << '\t' << ((informative && r.reference == 0) || r.is_error_metric ? std::string("") : cell(r.reference)) << '\t' << clean(r.reference_source)
        << '\t' << cell(r.paper_value) << '\t' << (informative ? std::string("") : cell(rel)) << '\t' << cell(r.tolerance)
        << '\t' << r.verdict() << '\t' << cell(r.run_time_s) << '\t' << clean(r.note) << '\t' << cell(r.margin_se())
        << '\t' << clean(r.explained) << '\n';
  }
  core::write_file_atomic(dir_ / "results.tsv", res.str());
  std::ostringstream figs;
  for (const auto& [stem, cap] : figures_) figs << stem << '\t' << clean(cap) << '\n';
  core::write_file_atomic(dir_ / "figures.tsv", figs.str());
  if (!tables_.empty()) {
    std::ostringstream tabs;
    for (const auto& [stem, cap] : tables_) tabs << stem << '\t' << clean(cap) << '\n';
    core::write_file_atomic(dir_ / "tables.tsv", tabs.str());
  }
  // CPU time of the driver and the runs it waited for (user + system,
  // getrusage): the cost of its claims, independent of what else the
  // machine ran at the time (report/build_report.sh lists it beside wall_s).
  double cpu = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    if (getrusage(who, &u) == 0)
      cpu += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  char cpu_text[32];
  std::snprintf(cpu_text, sizeof cpu_text, "%.2f\n", cpu);
  core::write_file_atomic(dir_ / "cpu_s", cpu_text);
  std::cout << name_ << ": " << rows_.size() - failures - differs - unresolved << " passed or informative, " << differs
            << " differ (explained), " << unresolved << " unresolved (within one error bar of the bound), " << failures
            << " failed, "
            << core::format_double(seconds_since(t0_)) << " s wall, " << core::format_double(std::round(cpu * 100) / 100)
            << " s CPU\n";
  return failures ? 1 : 0;
}

}  // namespace sedrans::validation
