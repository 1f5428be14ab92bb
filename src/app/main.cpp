// sedrans: the command line. Only main() catches; exit codes:
//   0 success, 1 usage error, 2 bad input (nothing run or written; also a
//   missing, corrupt or foreign checkpoint), 3 numerical failure (a blow-up
//   keeps the last good checkpoint), 4 file-system failure,
//   130 / 143 stopped by SIGINT / SIGTERM after writing a checkpoint and the
//   outputs so far (128 + signal number, the shell's convention): resumable
//   with `sedrans run --resume DIR`.
// Signals: the handler only records the signal; the run loop sees it between
// two DEM steps. A second SIGINT/SIGTERM ends the process at once (default
// action), for a run stuck before its loop (bed preparation).
// Testing options of `run` (kept out of the usage text's main lines):
//   --stop-after T        stop like on a signal once T sqrt(d/g) of the run are
//                         done (exit 0, summary "complete": false)
//   --inject-blowup-at T  make one grain's velocity NaN at T: a provoked blow-up
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/plot.hpp"
#include "app/sweep.hpp"
#include "core/errors.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

#ifndef SEDRANS_VERSION
#define SEDRANS_VERSION "unknown"
#endif

namespace {

const char* kUsage =
    "sedrans " SEDRANS_VERSION " - DEM-RANS model of turbulent sediment transport\n"
    "(Duran, Andreotti & Claudin 2012, Phys. Fluids 24, 103306)\n"
    "\n"
    "usage:\n"
    "  sedrans run SCENE.toml [--out DIR] [--set section.key=value ...] [--quiet]\n"
    "      run a scene; writes DIR/scene.resolved.toml, profile tables and DIR/summary.json\n"
    "      (default DIR: out/<scene name>); a transport run also writes DIR/checkpoint.bin\n"
    "      every transport.checkpoint_interval and on SIGINT/SIGTERM (smooth_wall, static_bed\n"
    "      and settling scenes finish in seconds and write none)\n"
    "  sedrans run --resume DIR [--quiet]\n"
    "      continue the transport run checkpointed in DIR (reads DIR/scene.resolved.toml and\n"
    "      DIR/checkpoint.bin); the result is bit-identical to an uninterrupted run\n"
    "      (testing: --stop-after T stops at T sqrt(d/g) as a signal would)\n"
    "  sedrans check SCENE.toml [--set section.key=value ...]\n"
    "      validate a scene and print the resolved values; runs and writes nothing\n"
    "  sedrans sweep SCENE.toml --vary section.key=v1,v2,... [--vary ...] --out DIR\n"
    "      write the runs of a parameter sweep as job files for GNU parallel and Slurm (sedrans sweep --help)\n"
    "  sedrans collect DIR\n"
    "      merge the summaries of a sweep's runs into DIR/results.tsv\n"
    "  sedrans keys\n"
    "      print the reference of every scene section and key (markdown)\n"
    "  sedrans --help | --version\n"
    "\n"
    "exit status: 0 ok, 1 usage, 2 bad input (also a corrupt or foreign checkpoint),\n"
    "  3 numerical failure (the last good checkpoint is kept), 4 file-system failure,\n"
    "  130/143 stopped by SIGINT/SIGTERM after writing a checkpoint (resume with --resume DIR)\n";

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {  // second signal: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
}

bool parse_time(const std::string& v, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(v, &used);
    return used == v.size() && out >= 0.0;
  } catch (const std::exception&) {
    return false;
  }
}

int usage_error(const std::string& msg) {
  std::cerr << "sedrans: " << msg << "\n\n" << kUsage;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage_error("no command given");
  const std::string cmd = args[0];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "sedrans " SEDRANS_VERSION "\n";
    return 0;
  }
  if (cmd == "plot") return sedrans::app::plot_command(args);  // app/plot.cpp
  if (cmd == "keys") {
    std::cout << sedrans::scene::reference_markdown();
    return 0;
  }
  if (cmd == "sweep") return sedrans::app::sweep_command({args.begin() + 1, args.end()}, argv[0]);
  if (cmd == "collect") return sedrans::app::collect_command({args.begin() + 1, args.end()});
  if (cmd != "run" && cmd != "check") return usage_error("unknown command '" + cmd + "'");

  std::string scene_path, out_dir, resume_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  double stop_after = -1.0, blowup_at = -1.0;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (cmd == "run" && (a == "--resume" || a == "--stop-after" || a == "--inject-blowup-at")) {
      if (i + 1 >= args.size()) return usage_error(a + " needs a value");
      const std::string& v = args[++i];
      if (a == "--resume") resume_dir = v;
      else if (!parse_time(v, a == "--stop-after" ? stop_after : blowup_at))
        return usage_error(a + " needs a time >= 0 in sqrt(d/g), got '" + v + "'");
    } else if (a == "--out" || a == "--set") {
      if (i + 1 >= args.size()) return usage_error(a + " needs a value");
      (a == "--out" ? out_dir : sets.emplace_back()) = args[++i];
    } else if (a.rfind("--set=", 0) == 0) {
      sets.push_back(a.substr(6));
    } else if (a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option '" + a + "'");
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      return usage_error("more than one scene file given");
    }
  }
  if (!resume_dir.empty()) {
    if (!scene_path.empty() || !sets.empty() || !out_dir.empty())
      return usage_error("--resume DIR takes the scene from DIR/scene.resolved.toml: give no scene file, --set or --out");
    scene_path = (std::filesystem::path(resume_dir) / "scene.resolved.toml").string();
    out_dir = resume_dir;
  }
  if (scene_path.empty()) return usage_error(cmd + " needs a scene file");

  try {
    if (!resume_dir.empty()) {
      namespace fs = std::filesystem;
      if (!fs::is_directory(resume_dir))
        throw sedrans::InputError("--resume " + resume_dir + ": no such folder (give the output folder of the run to continue)");
      if (!fs::exists(scene_path))
        throw sedrans::InputError("--resume " + resume_dir + ": " + scene_path +
                                  " is missing (not the output folder of a sedrans run)");
      if (!fs::exists(fs::path(resume_dir) / "checkpoint.bin"))
        throw sedrans::InputError("--resume " + resume_dir + ": " + (fs::path(resume_dir) / "checkpoint.bin").string() +
                                  " is missing (the run wrote no checkpoint: transport.checkpoint_interval = 0, or it "
                                  "stopped before the first one)");
    }
    const auto scene = sedrans::scene::load_scene(scene_path, sets);
    if (cmd == "check") {
      sedrans::scene::check_scene(scene);
      std::cout << scene.to_toml();
      std::cerr << scene_path << ": ok (" << scene.kind() << ")\n";
      return 0;
    }
    sedrans::scene::RunOptions opt;
    opt.out_dir = out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(scene_path).stem()
                                  : std::filesystem::path(out_dir);
    opt.quiet = quiet;
    opt.resume = !resume_dir.empty();
    opt.interrupt = &g_signal;
    opt.stop_after = stop_after;
    opt.inject_blowup_at = blowup_at;
    if (scene.kind() == "transport") {  // the only kind that checkpoints; the others stop at once
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
    }
    const auto summary = sedrans::scene::run_scene(scene, opt);
    if (!quiet) std::cerr << "sedrans: wrote " << (opt.out_dir / "summary.json").string() << "\n";
    const auto* complete = summary.find("complete");
    const bool stopped = complete && std::holds_alternative<bool>(*complete) && !std::get<bool>(*complete);
    if (stopped) {
      std::cerr << "sedrans: stopped early; continue with: sedrans run --resume " << opt.out_dir.string() << "\n";
      if (g_signal != 0) return 128 + static_cast<int>(g_signal);
    }
    return 0;
  } catch (const sedrans::InputError& e) {
    std::cerr << "sedrans: error: " << e.what() << "\n";
    return 2;
  } catch (const sedrans::NumericalError& e) {
    std::cerr << "sedrans: numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const sedrans::IoError& e) {
    std::cerr << "sedrans: file-system failure: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "sedrans: internal error: " << e.what() << "\n";
    return 3;
  }
}
