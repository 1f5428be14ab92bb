#pragma once
// Independent runs handed to a scheduler instead of run one after the other:
// a list of shell command lines (one per run, each writing into its own
// folder) and the two launchers written beside it,
//   commands.txt      one command per line: the GNU parallel job file
//                     (parallel < commands.txt) and the Slurm array's input
//   run_parallel.sh   GNU parallel on the machine it runs on, a job per core; rerun it
//                     to continue (--joblog + --resume-failed)
//   slurm.sbatch      a Slurm array job, task i runs line i of commands.txt
//                     (sbatch slurm.sbatch); logs in slurm/
// Used by `sedrans sweep` (src/app/sweep.cpp) and by make validate-jobs
// (validation/drivers/validation_jobs.cpp).
#include <filesystem>
#include <string>
#include <vector>

namespace sedrans::scene {

struct JobFiles {
  std::filesystem::path dir;          // folder of the three files (made absolute)
  std::vector<std::string> commands;  // shell command lines, absolute paths
  std::string job_name = "sedrans";   // the Slurm job name
  int cpus_per_task = 1;              // largest transport.threads of the runs
  std::string description;            // what the runs are: a comment line in each file
};

// Writes commands.txt, run_parallel.sh, slurm.sbatch and the folder slurm/
// (atomically, each file); throws IoError naming a folder that cannot be
// written, InputError for an empty list.
void write_job_files(const JobFiles& jobs);

// 'text' quoted for a POSIX shell.
std::string shell_quote(const std::string& text);

// The command line of one run: BINARY run SCENE --out DIR --quiet --set K=V ...
// (or BINARY run --resume DIR --quiet when resume), every path quoted.
std::string run_command(const std::string& binary, const std::string& scene, const std::filesystem::path& out,
                        const std::vector<std::string>& sets, bool resume = false);

// The path of the running executable (/proc/self/exe; argv0 made absolute
// where that is not available).
std::string self_executable(const char* argv0);

}  // namespace sedrans::scene
