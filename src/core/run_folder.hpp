#pragma once
// The output folder of a run (issue 30, "Runs that never lie"): at most one
// run at a time writes into a folder, and what a folder holds belongs to one
// run.
//
// - FolderLock: an exclusive flock(2) on DIR/.sedrans.lock, held for the
//   whole run (released by the kernel however the process ends, kill -9
//   included); the file holds the pid of the run that took it, which a
//   refused run names. The file itself is left in place: removing a lock
//   file lets a third process lock a new file while a second still holds
//   the old one.
// - The files of a run: the fixed set of names that a sedrans run writes
//   (run_file_names, vtk/grains_NNNNN.vtk and the temporaries
//   .NAME.tmp.PID of write_file_atomic). A folder holding any of them holds
//   a run; other files are the user's and are never touched.
#include <filesystem>
#include <string>
#include <vector>

namespace sedrans::core {

class FolderLock {
 public:
  // Creates `dir` where needed (IoError when it cannot) and takes the lock;
  // InputError naming the holder's pid when another process holds it.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

inline constexpr const char* lock_file_name = ".sedrans.lock";

// The names of the files a run writes at the top of its folder (besides
// vtk/grains_NNNNN.vtk).
const std::vector<std::string>& run_file_names();
// Whether `rel` (a path relative to a run folder) is a file a sedrans run
// writes there, its temporaries included.
bool is_run_file(const std::filesystem::path& rel);
// Whether `name` is a temporary of write_file_atomic (".NAME.tmp.PID").
bool is_temporary_name(const std::string& name);
// The run files in `dir` (relative paths, sorted; none where dir is missing).
std::vector<std::filesystem::path> run_files(const std::filesystem::path& dir);
// Removes the run files of `dir` (and vtk/ where it is left empty); the
// lock file and the user's files stay. Returns how many were removed.
std::size_t remove_run_files(const std::filesystem::path& dir);
// Removes the temporaries .NAME.tmp.PID of a run file left in `dir` and
// dir/vtk by a run that was killed while writing (call it holding the
// folder's lock: no other run writes there then). Returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace sedrans::core
