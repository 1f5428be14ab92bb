// sedrans: the command line. Only main() catches; exit codes (docs/runs.md):
//   0 success, 1 usage error, 2 bad input: nothing was run or written (a
//   scene, option or name refused; a scene beyond the available memory; an
//   output folder in use by another run or holding a run without --force;
//   a missing, corrupt or foreign checkpoint), 3 numerical failure (a
//   blow-up keeps the last good checkpoint) or an internal error (a bug),
//   4 file-system failure, 5 stopped by a signal where no checkpoint could
//   be written (bed preparation, the first fluid solve, a kind without
//   checkpoints, or a third signal before the step ended): nothing new to
//   resume from, 130 / 143 stopped by SIGINT / SIGTERM after writing a
//   checkpoint and the outputs so far (128 + signal number, the shell's
//   convention): resumable with `sedrans run --resume DIR`.
// Signals: the handler knows the run's phase (scene::RunPhase). In the
// transport step loop it records the signal, which the loop heeds at the end
// of the step; a second one is folded into the first (`timeout` sends two:
// to the child, then to its group), a third ends the process with status 5.
// While a checkpoint or the outputs are written every signal waits for the
// write. Elsewhere a signal ends the process at once with status 5: only
// async-signal-safe calls (write, _exit) in the handler; the files a run
// writes are renamed into place whole, so none is left half-written (a
// temporary may be, and the next run into the folder removes it).
// Testing options of `run` (kept out of the usage text's main lines):
//   --stop-after T        stop like on a signal once T sqrt(d/g) of the run are
//                         done (exit 0, summary "complete": false)
//   --inject-blowup-at T  make one grain's velocity NaN at T: a provoked blow-up
//   --raise-in-checkpoint raise SIGTERM twice while the first checkpoint is
//                         written (the `timeout` case; exit 143 with it written)
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "app/plot.hpp"
#include "app/sweep.hpp"
#include "core/build_info.hpp"
#include "core/errors.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"

#ifndef SEDRANS_VERSION
#define SEDRANS_VERSION "unknown"
#endif
#ifndef SEDRANS_BUILD_TYPE
#define SEDRANS_BUILD_TYPE ""
#endif

namespace {

constexpr int kExitStoppedNoCheckpoint = 5;

const char* kHeader =
    "sedrans " SEDRANS_VERSION " - DEM-RANS model of turbulent sediment transport\n"
    "(Duran, Andreotti & Claudin 2012, Phys. Fluids 24, 103306)\n";

const char* kExitStatus =
    "exit status: 0 ok, 1 usage, 2 bad input: nothing run or written (scene, names, memory,\n"
    "  a folder in use or holding a run, a corrupt or foreign checkpoint), 3 numerical failure\n"
    "  (the last good checkpoint is kept) or internal error, 4 file-system failure, 5 stopped by\n"
    "  a signal before a checkpoint could be written, 130/143 stopped by SIGINT/SIGTERM after\n"
    "  writing a checkpoint (resume with --resume DIR); see docs/runs.md\n";

const char* kRunHelp =
    "usage: sedrans run SCENE.toml [--out DIR] [--set section.key=value ...] [--force] [--quiet]\n"
    "       sedrans run --resume DIR [--quiet]\n"
    "\n"
    "Runs a scene and writes into DIR (default out/<scene file name without .toml>):\n"
    "DIR/scene.resolved.toml, the profile tables (.dat) and DIR/summary.json; a transport run\n"
    "also writes DIR/checkpoint.bin every transport.checkpoint_interval and on SIGINT/SIGTERM\n"
    "(smooth_wall, static_bed and settling scenes finish in seconds and write none).\n"
    "\n"
    "  --out DIR        the output folder (a non-empty name). A run locks it (DIR/.sedrans.lock):\n"
    "                   a second run into DIR is refused (exit 2) naming the first one's pid\n"
    "  --set s.k=v      override one scene key (TOML literal; each key once)\n"
    "  --force          DIR holds a run: remove its sedrans files first (without --force: exit 2)\n"
    "  --resume DIR     continue the transport run checkpointed in DIR (its scene.resolved.toml and\n"
    "                   checkpoint.bin); bit-identical to an uninterrupted run at the same\n"
    "                   transport.threads. Takes no scene file, --set, --out or --force\n"
    "  --quiet, -q      no progress or messages on stderr except errors\n"
    "  --help, -h       this text\n"
    "signals: SIGINT/SIGTERM in the transport step loop stop the run at the end of the step with a\n"
    "  checkpoint (exit 130/143; a second signal waits, a third ends it: exit 5); elsewhere (bed\n"
    "  preparation, first fluid solve, other kinds) the run ends at once with exit 5\n"
    "testing: --stop-after T (stop at T sqrt(d/g) as a signal would), --inject-blowup-at T,\n"
    "  --raise-in-checkpoint\n"
    "\n";

const char* kCheckHelp =
    "usage: sedrans check SCENE.toml [--set section.key=value ...]\n"
    "\n"
    "Validates a scene with every check `run` makes before it writes (the schema, cross-key\n"
    "checks, the memory estimate) and prints the resolved scene; runs and writes nothing.\n"
    "exit status: 0 ok, 1 usage, 2 bad input\n";

const char* kKeysHelp =
    "usage: sedrans keys\n"
    "\n"
    "Prints the reference of every scene section and key (markdown): type, unit, default, allowed range.\n";

const char* kUsage =
    "usage:\n"
    "  sedrans run SCENE.toml [--out DIR] [--set section.key=value ...] [--force] [--quiet]\n"
    "      run a scene (sedrans run --help for the options and the output folder)\n"
    "  sedrans run --resume DIR [--quiet]\n"
    "      continue the transport run checkpointed in DIR (bit-identical to an uninterrupted run)\n"
    "  sedrans check SCENE.toml [--set section.key=value ...]\n"
    "      validate a scene and print the resolved values; runs and writes nothing\n"
    "  sedrans sweep SCENE.toml --vary section.key=v1,v2,... [--vary ...] --out DIR\n"
    "      write the runs of a parameter sweep as job files for GNU parallel and Slurm (sedrans sweep --help)\n"
    "  sedrans collect DIR\n"
    "      merge the summaries of a sweep's runs into DIR/results.tsv\n"
    "  sedrans plot DIR\n"
    "      draw a run's profiles and time series with gnuplot into DIR/plots/ (PNG + SVG)\n"
    "  sedrans keys\n"
    "      print the reference of every scene section and key (markdown)\n"
    "  sedrans COMMAND --help | sedrans --help | sedrans --version (-V)\n"
    "\n";

std::string version_text() {
  return std::string("sedrans ") + SEDRANS_VERSION + "\ncommit " + sedrans::core::git_commit() + "\ncompiler " +
         sedrans::core::compiler() + "\nbuild " + (std::strlen(SEDRANS_BUILD_TYPE) ? SEDRANS_BUILD_TYPE : "default") + "\n";
}

volatile std::sig_atomic_t g_signal = 0, g_count = 0, g_phase = sedrans::scene::run_phase_other;

void say(const char* s) {
  const ssize_t n = ::write(2, s, std::strlen(s));
  (void)n;
}

extern "C" void on_signal(int sig) {
  using namespace sedrans::scene;
  if (g_signal == 0) g_signal = sig;
  if (g_count < 100) g_count = g_count + 1;
  if (g_phase == run_phase_checkpoint) return;  // (the write ends first; the loop is told by g_signal)
  if (g_phase == run_phase_loop && g_count < 3) return;
  say(g_phase == run_phase_loop ? "\nsedrans: stopped by a third signal before the step ended: no new checkpoint written (exit 5)\n"
                                : "\nsedrans: stopped by a signal where no checkpoint can be written (exit 5); nothing new to resume\n");
  ::_exit(kExitStoppedNoCheckpoint);
}

// A name as a message may show it: printable ASCII and well-formed UTF-8
// kept, other bytes as \xNN, at most 200 bytes (then "... (N bytes)").
std::string shown(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size() && o.size() < 200; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) o += static_cast<char>(c);
    else if (c >= 0x80 && sedrans::scene::utf8_sequence_length(s, i) > 0) {
      const std::size_t n = sedrans::scene::utf8_sequence_length(s, i);
      o += s.substr(i, n);
      i += n - 1;
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      o += b;
    }
  }
  if (o.size() >= 200) o += "... (" + std::to_string(s.size()) + " bytes)";
  return o;
}

// A file or folder name that ends up in the outputs (summary.json,
// scene.resolved.toml) and in messages: UTF-8 text without control
// characters. "" when it is one, else what is wrong.
std::string bad_name(const std::string& s) {
  if (s.empty()) return "is empty";
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) return "holds a control character (byte " + std::to_string(c) + ")";
    const std::size_t n = sedrans::scene::utf8_sequence_length(s, i);
    if (n == 0) return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
    i += n;
  }
  return "";
}

int usage_error(const std::string& cmd, const std::string& msg) {
  std::cerr << "sedrans: " << msg << "\n"
            << "see: sedrans " << (cmd.empty() ? "" : cmd + " ") << "--help\n";
  return 1;
}

bool parse_time(const std::string& v, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(v, &used);
    return used == v.size() && out >= 0.0 && std::isfinite(out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kHeader << "\n" << kUsage;
    return 1;
  }
  const std::string cmd = args[0];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    if (cmd == "help" && args.size() > 1) {
      const std::string& what = args[1];
      if (what == "run") std::cout << kRunHelp << kExitStatus;
      else if (what == "check") std::cout << kCheckHelp;
      else if (what == "keys") std::cout << kKeysHelp;
      else return usage_error("", "no help on '" + shown(what) + "' (commands: run, check, keys)");
      return 0;
    }
    std::cout << kHeader << "\n" << kUsage << kExitStatus;
    return 0;
  }
  if (cmd == "--version" || cmd == "-V") {
    std::cout << version_text();
    return 0;
  }
  // Commands with their own argument handling (app/plot.cpp, app/sweep.cpp).
  if (cmd == "plot") return sedrans::app::plot_command(args);
  if (cmd == "sweep") return sedrans::app::sweep_command({args.begin() + 1, args.end()}, argv[0]);
  if (cmd == "collect") return sedrans::app::collect_command({args.begin() + 1, args.end()});
  if (cmd != "run" && cmd != "check" && cmd != "keys")
    return usage_error("", "unknown command '" + shown(cmd) + "' (commands: run, check, keys, plot, sweep, collect)");
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << (cmd == "run" ? kRunHelp : cmd == "check" ? kCheckHelp : kKeysHelp);
      if (cmd == "run") std::cout << kExitStatus;
      return 0;
    }
  if (cmd == "keys") {
    if (args.size() > 1) return usage_error(cmd, "keys takes no arguments, got '" + shown(args[1]) + "'");
    std::cout << sedrans::scene::reference_markdown();
    return 0;
  }

  std::string scene_path, out_dir, resume_dir;
  bool out_given = false, resume_given = false, force = false, raise_in_ckpt = false;
  std::vector<std::string> sets;
  bool quiet = false;
  double stop_after = -1.0, blowup_at = -1.0;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (cmd == "run" && (a == "--resume" || a == "--stop-after" || a == "--inject-blowup-at")) {
      if (i + 1 >= args.size()) return usage_error(cmd, a + " needs a value");
      const std::string& v = args[++i];
      if (a == "--resume") {
        resume_dir = v;
        resume_given = true;
      } else if (!parse_time(v, a == "--stop-after" ? stop_after : blowup_at)) {
        return usage_error(cmd, a + " needs a time >= 0 in sqrt(d/g), got '" + shown(v) + "'");
      }
    } else if (a == "--out" || a == "--set") {
      if (i + 1 >= args.size()) return usage_error(cmd, a + " needs a value");
      if (a == "--out" && cmd != "run") return usage_error(cmd, "check writes nothing: it takes no --out");
      if (a == "--out") {
        out_dir = args[++i];
        out_given = true;
      } else {
        sets.push_back(args[++i]);
      }
    } else if (a.rfind("--set=", 0) == 0) {
      sets.push_back(a.substr(6));
    } else if (cmd == "run" && a.rfind("--out=", 0) == 0) {
      out_dir = a.substr(6);
      out_given = true;
    } else if (cmd == "run" && a == "--force") {
      force = true;
    } else if (cmd == "run" && a == "--raise-in-checkpoint") {
      raise_in_ckpt = true;
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage_error(cmd, "unknown option '" + shown(a) + "'");
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      return usage_error(cmd, "more than one scene file given ('" + shown(scene_path) + "', '" + shown(a) + "')");
    }
  }
  if (resume_given) {
    if (!scene_path.empty() || !sets.empty() || out_given || force)
      return usage_error(cmd, "--resume DIR takes the scene from DIR/scene.resolved.toml: give no scene file, --set, --out or --force");
    if (resume_dir.empty()) return usage_error(cmd, "--resume needs a folder, got ''");
    scene_path = (std::filesystem::path(resume_dir) / "scene.resolved.toml").string();
    out_dir = resume_dir;
  }
  if (scene_path.empty()) return usage_error(cmd, cmd + " needs a scene file");
  if (out_given && out_dir.empty()) return usage_error(cmd, "--out needs a folder, got '' (the default is out/<scene name>)");

  try {
    // Names that end up in the outputs and messages: refused before anything runs.
    if (const auto why = bad_name(scene_path); !why.empty())
      throw sedrans::InputError("the scene file name '" + shown(scene_path) + "' " + why +
                                ": it is written into summary.json and scene.resolved.toml; rename the file");
    if (!out_dir.empty())
      if (const auto why = bad_name(out_dir); !why.empty())
        throw sedrans::InputError("the output folder name '" + shown(out_dir) + "' " + why + "; choose another --out DIR");
    if (resume_given) {
      namespace fs = std::filesystem;
      if (!fs::is_directory(resume_dir))
        throw sedrans::InputError("--resume " + shown(resume_dir) + ": no such folder (give the output folder of the run to continue)");
      if (!fs::exists(scene_path))
        throw sedrans::InputError("--resume " + shown(resume_dir) + ": " + shown(scene_path) +
                                  " is missing (not the output folder of a sedrans run)");
    }
    if (cmd == "run") {  // (from here on a signal ends the process with status 5: g_phase other)
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
    }
    const auto scene = sedrans::scene::load_scene(scene_path, sets);
    if (cmd == "check") {
      sedrans::scene::check_scene(scene);
      std::cout << scene.to_toml();
      std::cerr << shown(scene_path) << ": ok (" << scene.kind() << ")\n";
      return 0;
    }
    sedrans::scene::RunOptions opt;
    opt.out_dir = out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(scene_path).stem()
                                  : std::filesystem::path(out_dir);
    opt.quiet = quiet;
    opt.resume = resume_given;
    opt.force = force;
    opt.interrupt = &g_signal;
    opt.phase = &g_phase;
    opt.stop_after = stop_after;
    opt.inject_blowup_at = blowup_at;
    opt.raise_in_checkpoint = raise_in_ckpt ? SIGTERM : 0;
    const auto summary = sedrans::scene::run_scene(scene, opt);
    g_phase = sedrans::scene::run_phase_checkpoint;  // (done: a signal now only waits for the exit)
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
  } catch (const std::bad_alloc&) {
    std::cerr << "sedrans: internal error: out of memory beyond the estimate of the scene (a bug: please report it "
                 "with the scene)\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sedrans: internal error (a bug: please report it with the scene): " << e.what() << "\n";
    return 3;
  }
}
