// make validate-jobs (report/report.mk, target jobs): the command lines the
// drivers listed (--list-runs), one per line in LIST, written as the job
// files of scene/job_files.hpp into DIR: commands.txt, run_parallel.sh,
// slurm.sbatch. An empty LIST (every run of the tier complete) leaves an
// empty commands.txt and no launchers.
// usage: job_files LIST DIR DESCRIPTION JOB_NAME
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "scene/job_files.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 5) {
    std::cerr << "usage: job_files LIST DIR DESCRIPTION JOB_NAME\n";
    return 1;
  }
  try {
    sedrans::scene::JobFiles j;
    std::istringstream in(sedrans::core::read_file(argv[1]));
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) j.commands.push_back(line);
    j.dir = argv[2];
    j.description = argv[3];
    j.job_name = argv[4];
    if (j.commands.empty()) {
      sedrans::core::ensure_writable_dir(j.dir);
      sedrans::core::write_file_atomic(j.dir / "commands.txt", "");
      for (const char* f : {"run_parallel.sh", "slurm.sbatch", "parallel.joblog"}) fs::remove(j.dir / f);
      return 0;
    }
    sedrans::scene::write_job_files(j);
  } catch (const std::exception& e) {
    std::cerr << "job_files: " << e.what() << "\n";
    return 4;
  }
  return 0;
}
