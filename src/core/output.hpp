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

// A gnuplot-ready table: '#' comment lines (title, then provenance and
// parameters), then one line naming the columns, then whitespace-separated
// rows of numbers:
//
//   # <title>
//   # <comment> ...
//   # columns: z[d] u[u_*] u_dem[sqrt(g*d)] ...
//
// Header convention (docs/output.md): each column is one token name[unit];
// the name is an identifier ([A-Za-z_][A-Za-z0-9_]*), unique in the table,
// so that a program can address it (pandas, python/sedrans); the unit is the
// quantity's unit with no blanks: products as '*', "-" for a pure number
// (d, sqrt(d/g), d*sqrt(g*d), rho_f*u_*^2, 1/d^2, nu/u_*, s, 0/1).
struct Table {
  std::string title;                  // first comment line
  std::vector<std::string> comments;  // further '#' lines (provenance, parameters)
  std::vector<std::string> columns;   // "z_plus[-]", "u_plus[-]", ... (column_token)
  std::vector<std::vector<double>> rows;
  // Throws NumericalError on a NaN/Inf value and std::invalid_argument on a
  // column that breaks the header convention (a program error, not input).
  std::string to_string() const;
};

// Whether `token` is a valid column header name[unit]; on success the name
// and unit are stored in *name and *unit when given.
bool parse_column_token(const std::string& token, std::string* name = nullptr, std::string* unit = nullptr);

// Scalar results of a run, written as a flat JSON object in insertion order,
// one "key": value per line (line-oriented readers rely on it).
class Summary {
 public:
  using Value = std::variant<double, long long, bool, std::string>;
  void set(const std::string& key, Value v);
  const Value* find(const std::string& key) const;
  std::vector<std::string> keys() const;  // in insertion order
  // The unit of a key's value (same notation as the table headers,
  // docs/output.md); written as one last entry "units": {"key": "unit", ...}
  // on a single line, for the keys present, in their order.
  void set_unit(const std::string& key, std::string unit);
  const std::string* unit(const std::string& key) const;
  // Non-finite numbers are written as null and their keys listed in an
  // entry "undetermined" (space-separated); a NaN never reaches the file.
  std::string to_json() const;
 private:
  std::vector<std::pair<std::string, Value>> items_;
  std::map<std::string, std::string> units_;
};

std::string json_escape(const std::string& s);
std::string format_double(double v);  // shortest round-trip representation

}  // namespace sedrans::core
