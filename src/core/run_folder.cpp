#include "core/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/errors.hpp"
#include "core/output.hpp"

namespace sedrans::core {

namespace fs = std::filesystem;

FolderLock::FolderLock(const fs::path& dir) {
  ensure_writable_dir(dir);
  const fs::path file = dir / lock_file_name;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError("cannot open the lock file '" + file.string() + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {};
    const ssize_t got = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw IoError("cannot lock '" + file.string() + "': " + std::strerror(err));
    std::string pid(buf, got > 0 ? static_cast<std::size_t>(got) : 0);
    pid.erase(std::remove_if(pid.begin(), pid.end(), [](char c) { return c < '0' || c > '9'; }), pid.end());
    throw InputError("output folder '" + dir.string() + "' is in use by another sedrans run (pid " +
                     (pid.empty() ? std::string("unknown") : pid) + ", lock " + file.string() +
                     "); wait for it to end, or choose another folder with --out DIR");
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    throw IoError("cannot write the lock file '" + file.string() + "': " + std::strerror(errno));
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // (releases the lock)
}

const std::vector<std::string>& run_file_names() {
  static const std::vector<std::string> names{
      "scene.resolved.toml", "summary.json",          "checkpoint.bin",   "profile.dat",  "log_intercept.dat",
      "settling.dat",        "timeseries.dat",        "transport_profile.dat", "fluid_profile.dat", "exchange.dat"};
  return names;
}

namespace {
bool is_vtk_snapshot(const std::string& n) {  // grains_NNNNN.vtk
  if (n.size() != 16 || n.rfind("grains_", 0) != 0 || n.substr(12) != ".vtk") return false;
  return std::all_of(n.begin() + 7, n.begin() + 12, [](char c) { return c >= '0' && c <= '9'; });
}
// The file a temporary ".NAME.tmp.PID" stands for ("" where it is none).
std::string temporary_of(const std::string& n) {
  const auto at = n.rfind(".tmp.");
  if (n.size() < 2 || n[0] != '.' || at == std::string::npos || at + 5 >= n.size()) return "";
  if (!std::all_of(n.begin() + static_cast<long>(at) + 5, n.end(), [](char c) { return c >= '0' && c <= '9'; })) return "";
  return n.substr(1, at - 1);
}
bool is_top_run_file(const std::string& n) {
  const auto& names = run_file_names();
  return std::find(names.begin(), names.end(), n) != names.end();
}
}  // namespace

bool is_temporary_name(const std::string& name) { return !temporary_of(name).empty(); }

bool is_run_file(const fs::path& rel) {
  const auto parts = std::distance(rel.begin(), rel.end());
  const std::string n = rel.filename().string();
  if (parts == 1) return is_top_run_file(n) || is_top_run_file(temporary_of(n));
  if (parts == 2 && rel.begin()->string() == "vtk") return is_vtk_snapshot(n) || is_vtk_snapshot(temporary_of(n));
  return false;
}

std::vector<fs::path> run_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::path& sub : {fs::path(), fs::path("vtk")}) {
    if (!fs::is_directory(dir / sub, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir / sub, ec)) {
      const fs::path rel = sub / e.path().filename();
      if (!e.is_directory(ec) && is_run_file(rel)) out.push_back(rel);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t remove_run_files(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& rel : run_files(dir)) {
    std::error_code ec;
    if (fs::remove(dir / rel, ec)) ++n;
    if (ec) throw IoError("cannot remove '" + (dir / rel).string() + "': " + ec.message());
  }
  std::error_code ec;
  if (fs::is_directory(dir / "vtk", ec) && fs::is_empty(dir / "vtk", ec)) fs::remove(dir / "vtk", ec);
  return n;
}

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& rel : run_files(dir)) {
    if (!is_temporary_name(rel.filename().string())) continue;
    std::error_code ec;
    if (fs::remove(dir / rel, ec)) ++n;
  }
  return n;
}

}  // namespace sedrans::core
