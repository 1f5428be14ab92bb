#pragma once
// Shared by the scene tests that run, stop and resume scenes: run options
// for a folder, resume, and the comparison of two runs' outputs (every .dat
// file byte for byte, summary.json but its wall-clock keys).
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <sstream>
#include <string>

#include "core/output.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

namespace sedrans::test {

inline bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

inline scene::RunOptions options(const std::filesystem::path& dir) {
  scene::RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  return o;
}

// Resumes the run in `dir` from its checkpoint (its resolved scene).
inline core::Summary resume(const std::filesystem::path& dir) {
  auto o = options(dir);
  o.resume = true;
  return scene::run_scene(scene::load_scene((dir / "scene.resolved.toml").string()), o);
}

inline bool complete(const core::Summary& s) {
  const auto* v = s.find("complete");
  return v && std::get<bool>(*v);
}

// summary.json without the wall-clock keys (not reproducible by nature)
inline std::string summary_without_timing(const std::filesystem::path& p) {
  std::istringstream in(core::read_file(p));
  std::string line, out;
  while (std::getline(in, line))
    if (!has(line, "wall_s") && !has(line, "run_time_s") && !has(line, "fluid_share") && !has(line, "start_time_utc"))
      out += line + "\n";
  return out;
}

// The run in `dir` has the outputs of the run in `ref`: every .dat file (and
// scene.resolved.toml with `with_scene`) byte for byte, and summary.json but
// its wall-clock keys. `what` says how `dir` was made, for the messages.
// Returns the number of files compared.
inline int outputs_match(const std::filesystem::path& ref, const std::filesystem::path& dir, const std::string& what,
                         bool with_scene = false) {
  int compared = 0;
  for (const auto& e : std::filesystem::directory_iterator(ref)) {
    const auto f = e.path().filename();
    if (f.extension() != ".dat" && !(with_scene && f == "scene.resolved.toml")) continue;
    ++compared;
    BOOST_TEST((core::read_file(e.path()) == core::read_file(dir / f)), f << " differs after " << what);
  }
  BOOST_TEST((summary_without_timing(ref / "summary.json") == summary_without_timing(dir / "summary.json")),
             "summary.json differs after " << what);
  return compared;
}

// Runs `sc` in `dir` stopped at t = stop_after (incomplete), resumes it to
// the end, and compares it with the uninterrupted run in `ref` (outputs_match).
inline int stop_resume_matches(const scene::Scene& sc, const std::filesystem::path& ref,
                               const std::filesystem::path& dir, double stop_after, const std::string& what = "stop + resume") {
  auto o = options(dir);
  o.stop_after = stop_after;
  BOOST_TEST(!complete(scene::run_scene(sc, o)));
  BOOST_TEST(complete(resume(dir)));
  return outputs_match(ref, dir, what);
}

}  // namespace sedrans::test
