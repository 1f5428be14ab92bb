#pragma once
// Output helpers shared by the runner and the validation drivers.
// Every file is written to a temporary name in the same folder and renamed
// into place, so a failed or interrupted run never destroys a good result.
#include <filesystem>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace sedrans::core {

// Write `content` to `path` atomically (tmp + fsync + rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// The whole file as bytes; throws IoError naming the file when it cannot be
// opened or read.
std::string read_file(const std::filesystem::path& path);

// Make sure `dir` exists and is writable; throws IoError naming the folder.
void ensure_writable_dir(const std::filesystem::path& dir);

// A gnuplot-ready table: commented header naming columns and units.
struct Table {
  std::string title;                  // first comment line
  std::vector<std::string> comments;  // further '#' lines (provenance, parameters)
  std::vector<std::string> columns;   // "z_plus [-]", "u_plus [-]", ...
  std::vector<std::vector<double>> rows;
  std::string to_string() const;      // throws NumericalError on a NaN/Inf value
};

// Scalar results of a run, written as a flat JSON object in insertion order.
class Summary {
 public:
  using Value = std::variant<double, long long, bool, std::string>;
  void set(const std::string& key, Value v);
  const Value* find(const std::string& key) const;
  // Non-finite numbers are written as null and their keys listed in a last
  // entry "undetermined" (space-separated); a NaN never reaches the file.
  std::string to_json() const;
 private:
  std::vector<std::pair<std::string, Value>> items_;
};

std::string json_escape(const std::string& s);
std::string format_double(double v);  // shortest round-trip representation

}  // namespace sedrans::core
