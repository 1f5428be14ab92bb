#pragma once
// One scene run through the `sedrans` executable itself (a child process), so
// that a driver records exactly what a user gets: the exit status, the
// message the program printed, the files it wrote and the CPU time it took.
// Used where the outcome of interest is the program's behaviour (refusals,
// numerical-failure stops, NaN never written), not only its numbers.
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/output.hpp"
#include "driver.hpp"
#include "scene/schema.hpp"
#include "scene/transport_checkpoint.hpp"
#include "transport_sweep.hpp"

namespace sedrans::validation::cli {

struct Result {
  int exit_status = -1;       // the program's exit status (128 + signal when killed)
  std::string output;         // stdout + stderr
  double cpu_s = 0, wall_s = 0;
  std::filesystem::path dir;  // --out folder
  bool has_summary = false;
  core::Summary summary;
  double get(const std::string& key) const {
    transport::Point p;
    p.summary = summary;
    return p.get(key);
  }
  // The message a user reads: the last non-empty line of the output (the
  // error line of main), with the `sedrans:` prefix kept.
  std::string message() const {
    std::istringstream in(output);
    std::string line, last;
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    return last;
  }
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline double children_cpu_s() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// A complete run of the same resolved scene (scene hash) already in `dir`
// (make validate RESUME=1): its summary, and the CPU time recorded beside it
// (file cpu_s; the stored wall time where that is missing).
inline bool stored(const std::string& scene, const std::filesystem::path& dir, const std::vector<std::string>& sets,
                   Result& r) {
  core::Summary s;
  if (transport::stored_run(dir, &s) != transport::Stored::complete || !std::filesystem::exists(dir / "scene.resolved.toml"))
    return false;
  try {
    if (scene::scene_hash(scene::load_scene((dir / "scene.resolved.toml").string())) !=
        scene::scene_hash(scene::load_scene(scene, sets)))
      return false;
  } catch (const std::exception&) {
    return false;
  }
  r.dir = dir;
  r.exit_status = 0;
  r.has_summary = true;
  r.summary = std::move(s);
  r.output = "reused the complete run in " + dir.string();
  r.wall_s = r.get("run_time_s");
  r.cpu_s = r.wall_s;
  try {
    r.cpu_s = std::stod(core::read_file(dir / "cpu_s"));
  } catch (const std::exception&) {
  }
  return true;
}

// `sedrans run SCENE --out DIR --quiet --set ...`; DIR is emptied first.
// reuse: take a complete run of the same scene in DIR instead (stored()).
// drv listing (make validate-jobs): a complete run is taken as with reuse;
// any other is appended to the driver's run list instead of run (exit
// status -1, output "listed").
inline Result run(const std::string& scene, const std::filesystem::path& dir, const std::vector<std::string>& sets,
                  bool reuse = false, const Driver* drv = nullptr) {
  Result r;
  const bool listing = drv && drv->listing();
  if ((reuse || listing) && stored(scene, dir, sets, r)) return r;
  if (listing) {
    drv->list_run(transport::job_command(scene, dir, sets, scene::load_scene(scene, sets)));
    r.dir = dir;
    r.output = "listed for a job file, not run";
    return r;
  }
  r.dir = dir;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir.parent_path(), ec);
  std::string cmd = shell_quote(SEDRANS_BINARY) + " run " + shell_quote(scene) + " --out " + shell_quote(dir.string()) + " --quiet";
  for (const auto& s : sets) cmd += " --set " + shell_quote(s);
  cmd += " 2>&1";
  const double cpu0 = children_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int st = pclose(p);
    r.exit_status = WIFEXITED(st) ? WEXITSTATUS(st) : (WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1);
  } else {
    r.output = "popen failed";
  }
  r.wall_s = Driver::seconds_since(t0);
  r.cpu_s = children_cpu_s() - cpu0;
  if (std::filesystem::exists(dir, ec)) core::write_file_atomic(dir / "cpu_s", core::format_double(r.cpu_s) + "\n");
  if (std::filesystem::exists(dir / "summary.json")) {
    r.has_summary = true;
    r.summary = transport::read_summary(dir / "summary.json");
  }
  return r;
}

// Non-finite numbers written to any output file of `dir` (recursively):
// every whitespace/punctuation-separated token that parses completely as a
// number and is NaN or infinite ("nan", "-nan", "inf", "Infinity", ...).
// Comment text after '#' is skipped (words like "NaN = none" in a header are
// prose, not values); words such as "cd_inf" do not parse as numbers.
struct NonFinite {
  long long tokens = 0, files = 0;
  std::string first;  // "file:line: token" of the first one found
};
inline NonFinite scan_non_finite(const std::filesystem::path& dir) {
  NonFinite nf;
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return nf;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    ++nf.files;
    std::ifstream in(e.path());
    std::string line;
    long long ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
      for (char& c : line)
        if (c == ',' || c == ':' || c == '"' || c == '=' || c == '[' || c == ']' || c == '{' || c == '}' || c == '\t') c = ' ';
      std::istringstream ts(line);
      std::string tok;
      while (ts >> tok) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end && *end == '\0' && end != tok.c_str() && !std::isfinite(v)) {
          if (nf.tokens == 0) nf.first = e.path().filename().string() + ":" + std::to_string(ln) + ": " + tok;
          ++nf.tokens;
        }
      }
    }
  }
  return nf;
}

}  // namespace sedrans::validation::cli
