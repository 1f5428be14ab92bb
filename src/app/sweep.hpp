#pragma once
// `sedrans sweep` and `sedrans collect`: a parameter sweep of one scene
// handed to a scheduler (GNU parallel on one machine, a Slurm array on a
// cluster) instead of run by sedrans, and its results merged back.
//
//   sedrans sweep SCENE.toml --vary section.key=v1,v2,... [--vary ...]
//                 [--set section.key=value ...] --out DIR [--sedrans PATH]
//     checks every run of the cartesian product of the --vary lists (as
//     `sedrans check` would: nothing is written when one is refused) and
//     writes DIR/commands.txt (one `sedrans run` per line, run from the folder
//     sweep ran in, each into its own folder DIR/runs/NNN_key_value...), DIR/run_parallel.sh, DIR/slurm.sbatch
//     (scene/job_files.hpp) and DIR/runs.tsv (run, folder, the varied values).
//   sedrans collect DIR [--out FILE]
//     one tab-separated table (default DIR/results.tsv): a row per run of
//     DIR/runs.tsv with its varied values, its status (complete, incomplete,
//     missing, unreadable) and every scalar of its summary.json.
//
// Exit status as `sedrans run`: 0 ok, 1 usage, 2 bad input, 4 file system.
#include <string>
#include <vector>

namespace sedrans::app {

// `args`: the words after the command name; `argv0` locates the executable
// the command lines call (default of --sedrans).
int sweep_command(const std::vector<std::string>& args, const char* argv0);
int collect_command(const std::vector<std::string>& args);

}  // namespace sedrans::app
