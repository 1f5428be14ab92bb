#include "scene/job_files.hpp"

#include <sys/stat.h>

#include <sstream>
#include <system_error>

#include "core/errors.hpp"
#include "core/output.hpp"

namespace sedrans::scene {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string run_command(const std::string& binary, const std::string& scene, const fs::path& out,
                        const std::vector<std::string>& sets, bool resume) {
  std::string c = shell_quote(binary) + " run ";
  if (resume) return c + "--resume " + shell_quote(out.string()) + " --quiet";
  c += shell_quote(scene) + " --out " + shell_quote(out.string()) + " --quiet";
  for (const auto& s : sets) c += " --set " + shell_quote(s);
  return c;
}

std::string self_executable(const char* argv0) {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !p.empty()) return p.string();
  return fs::absolute(argv0 ? argv0 : "sedrans", ec).string();
}

namespace {
void write_executable(const fs::path& file, const std::string& text) {
  core::write_file_atomic(file, text);
  ::chmod(file.c_str(), 0755);
}
}  // namespace

void write_job_files(const JobFiles& j) {
  if (j.commands.empty()) throw InputError("no runs to write into " + j.dir.string());
  std::error_code ec;
  const fs::path dir = fs::absolute(j.dir, ec).lexically_normal();
  core::ensure_writable_dir(dir);
  core::ensure_writable_dir(dir / "slurm");  // Slurm does not create the folder of --output
  const std::string n = std::to_string(j.commands.size());

  std::string list;
  for (const auto& c : j.commands) list += c + "\n";
  // parallel.joblog numbers the lines of commands.txt: a new list starts a new log
  if (fs::exists(dir / "commands.txt") && core::read_file(dir / "commands.txt") != list) fs::remove(dir / "parallel.joblog", ec);
  core::write_file_atomic(dir / "commands.txt", list);

  std::ostringstream par;
  par << "#!/bin/sh\n"
      << "# " << j.description << "\n"
      << "# GNU parallel runs the " << n << " lines of commands.txt, one job per core (give -j N for N at a time,\n"
      << "# other parallel options too: ./run_parallel.sh -j 4). Run it again to continue after a stop:\n"
      << "# --resume-failed skips the lines parallel.joblog records as done and reruns the failed ones.\n"
      << "cd \"$(dirname \"$0\")\" || exit 1\n"
      << "exec parallel --joblog parallel.joblog --resume-failed \"$@\" < commands.txt\n";
  write_executable(dir / "run_parallel.sh", par.str());

  std::ostringstream sb;
  sb << "#!/bin/bash\n"
     << "# " << j.description << "\n"
     << "# A Slurm array of " << n << " tasks: task i runs line i of commands.txt. Submit with\n"
     << "#   sbatch " << (dir / "slurm.sbatch").string() << "\n"
     << "# and set the time, memory and partition your cluster wants (the ##SBATCH lines: remove one #).\n"
     << "# Each run writes into its own folder (the --out of its line); this task's log is in slurm/.\n"
     << "#SBATCH --job-name=" << j.job_name << "\n"
     << "#SBATCH --array=1-" << n << "\n"
     << "#SBATCH --ntasks=1\n"
     << "#SBATCH --cpus-per-task=" << j.cpus_per_task << "\n"
     << "#SBATCH --output=" << (dir / "slurm").string() << "/%A_%a.out\n"
     << "##SBATCH --time=24:00:00\n"
     << "##SBATCH --mem=2G\n"
     << "##SBATCH --partition=PARTITION\n"
     << "set -eu\n"
     << "i=${SLURM_ARRAY_TASK_ID:?not set: submit this script with sbatch, it runs one line per array task}\n"
     << "cmd=$(sed -n \"${i}p\" " << shell_quote((dir / "commands.txt").string()) << ")\n"
     << "[ -n \"$cmd\" ] || { echo \"slurm.sbatch: commands.txt has no line $i\" >&2; exit 1; }\n"
     << "echo \"task $i on $(hostname): $cmd\"\n"
     << "eval \"$cmd\"\n";
  write_executable(dir / "slurm.sbatch", sb.str());
}

}  // namespace sedrans::scene
