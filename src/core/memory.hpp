#pragma once
// The memory a run may use, for the estimate a scene is checked against
// before anything is allocated (scene::check_memory).
#include <cstdint>
#include <string>

namespace sedrans::core {

// Bytes this process can allocate without swapping: MemAvailable of
// /proc/meminfo, lowered to the cgroup v2 limit (memory.max less
// memory.current) where one is set. The environment variable
// SEDRANS_MEMORY_BYTES, where set to a positive integer, replaces it (a
// share of a machine that others use too; the tests). 0 where unknown.
std::uint64_t available_memory_bytes();
// "1.5 GB", "830 MB", "12 kB" (decimal units).
std::string format_bytes(double bytes);

}  // namespace sedrans::core
