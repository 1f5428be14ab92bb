#include "core/memory.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sedrans::core {

namespace {
bool read_u64(const char* path, std::uint64_t& out) {
  std::ifstream in(path);
  std::string s;
  if (!(in >> s)) return false;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0') return false;  // ("max": no limit)
  out = v;
  return true;
}
}  // namespace

std::uint64_t available_memory_bytes() {
  if (const char* e = std::getenv("SEDRANS_MEMORY_BYTES")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(e, &end, 10);
    if (end != e && *end == '\0' && v > 0) return v;
  }
  std::uint64_t avail = 0;
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("MemAvailable:", 0) == 0) {
      std::istringstream is(line.substr(13));
      std::uint64_t kb = 0;
      if (is >> kb) avail = kb * 1024;
    }
  std::uint64_t max = 0, cur = 0;
  if (read_u64("/sys/fs/cgroup/memory.max", max) && read_u64("/sys/fs/cgroup/memory.current", cur)) {
    const std::uint64_t left = max > cur ? max - cur : 0;
    if (avail == 0 || left < avail) avail = left;
  }
  return avail;
}

std::string format_bytes(double b) {
  char buf[32];
  if (b >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(buf, sizeof buf, "%.0f MB", b / 1e6);
  else std::snprintf(buf, sizeof buf, "%.0f kB", b / 1e3);
  return buf;
}

}  // namespace sedrans::core
