#pragma once
// What a run records about the program and the machine that made it
// (summary.json): git commit, compiler, CPU, and the start time (the
// version: program_version(), core/checkpoint.hpp).
#include <string>

namespace sedrans::core {

std::string git_commit();       // short commit of the built tree, "-dirty" if modified, or "unknown"
std::string compiler();         // e.g. "clang 14.0.6"
// The CPU's model name (/proc/cpuinfo "model name"), "unknown" where unreadable.
std::string cpu_model();
// Now, UTC, ISO 8601 to the second: YYYY-MM-DDThh:mm:ssZ.
std::string utc_now_iso8601();

}  // namespace sedrans::core
