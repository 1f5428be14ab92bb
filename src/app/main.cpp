// sedrans: the command line. Only main() catches; exit codes:
//   0 success, 1 usage error, 2 bad input (nothing run or written),
//   3 numerical failure, 4 file-system failure.
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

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
    "      (default DIR: out/<scene name>)\n"
    "  sedrans check SCENE.toml [--set section.key=value ...]\n"
    "      validate a scene and print the resolved values; runs and writes nothing\n"
    "  sedrans keys\n"
    "      print the reference of every scene section and key (markdown)\n"
    "  sedrans --help | --version\n"
    "\n"
    "exit status: 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 file-system failure\n";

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
  if (cmd == "keys") {
    std::cout << sedrans::scene::reference_markdown();
    return 0;
  }
  if (cmd != "run" && cmd != "check") return usage_error("unknown command '" + cmd + "'");

  std::string scene_path, out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out" || a == "--set") {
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
  if (scene_path.empty()) return usage_error(cmd + " needs a scene file");

  try {
    const auto scene = sedrans::scene::load_scene(scene_path, sets);
    if (cmd == "check") {
      std::cout << scene.to_toml();
      std::cerr << scene_path << ": ok (" << scene.kind() << ")\n";
      return 0;
    }
    sedrans::scene::RunOptions opt;
    opt.out_dir = out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(scene_path).stem()
                                  : std::filesystem::path(out_dir);
    opt.quiet = quiet;
    const auto summary = sedrans::scene::run_scene(scene, opt);
    if (!quiet) std::cerr << "sedrans: wrote " << (opt.out_dir / "summary.json").string() << "\n";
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
