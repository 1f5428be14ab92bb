#include "core/output.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>
#include <fcntl.h>
#include <stdexcept>

#include "core/errors.hpp"

namespace sedrans::core {

namespace fs = std::filesystem;

void write_file_atomic(const fs::path& path, const std::string& content) {
  fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  fs::path tmp = dir / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError("cannot write '" + tmp.string() + "': " + std::generic_category().message(errno));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw IoError("write to '" + tmp.string() + "' failed: " + std::generic_category().message(err));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    ::unlink(tmp.c_str());
    throw IoError("cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message());
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open (missing or unreadable)");
  std::stringstream b;
  b << in.rdbuf();
  if (in.bad()) throw IoError(path.string() + ": read error");
  return b.str();
}

void ensure_writable_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw IoError("output folder '" + dir.string() + "' cannot be created: " +
                  (ec ? ec.message() : std::string("a file of that name exists")) +
                  "; choose another folder with --out DIR");
  if (::access(dir.c_str(), W_OK) != 0)
    throw IoError("output folder '" + dir.string() + "' is not writable; choose another with --out DIR");
}

std::string format_double(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool parse_column_token(const std::string& token, std::string* name, std::string* unit) {
  const auto open = token.find('[');
  if (open == std::string::npos || open == 0 || token.size() < open + 3 || token.back() != ']') return false;
  const std::string n = token.substr(0, open), u = token.substr(open + 1, token.size() - open - 2);
  auto ident_char = [](char c, bool first) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || (!first && c >= '0' && c <= '9');
  };
  for (std::size_t i = 0; i < n.size(); ++i)
    if (!ident_char(n[i], i == 0)) return false;
  for (char c : u)
    if (c == '[' || c == ']' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '#') return false;
  if (name) *name = n;
  if (unit) *unit = u;
  return true;
}

std::string Table::to_string() const {
  std::ostringstream os;
  os << "# " << title << "\n";
  for (const auto& c : comments) os << "# " << c << "\n";
  os << "# columns:";
  std::vector<std::string> names;
  for (const auto& c : columns) {
    std::string n;
    if (!parse_column_token(c, &n))
      throw std::invalid_argument("table '" + title + "': column '" + c +
                                  "' is not of the form name[unit] (identifier name, unit without blanks)");
    for (const auto& m : names)
      if (m == n) throw std::invalid_argument("table '" + title + "': two columns named '" + n + "'");
    names.push_back(n);
    os << ' ' << c;
  }
  os << "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row.size() != columns.size())
      throw std::invalid_argument("table '" + title + "': row " + std::to_string(r) + " has " + std::to_string(row.size()) +
                                  " values for " + std::to_string(columns.size()) + " columns");
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (!std::isfinite(row[i]))
        throw NumericalError("table '" + title + "': non-finite value in row " + std::to_string(r) +
                             ", column '" + (i < columns.size() ? columns[i] : std::to_string(i)) +
                             "'; refusing to write a NaN to an output file");
      if (i) os << ' ';
      os << format_double(row[i]);
    }
    os << "\n";
  }
  return os.str();
}

void Summary::set(const std::string& key, Value v) {
  for (auto& kv : items_)
    if (kv.first == key) { kv.second = std::move(v); return; }
  items_.emplace_back(key, std::move(v));
}

const Summary::Value* Summary::find(const std::string& key) const {
  for (const auto& kv : items_)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

std::vector<std::string> Summary::keys() const {
  std::vector<std::string> k;
  for (const auto& kv : items_) k.push_back(kv.first);
  return k;
}

void Summary::set_unit(const std::string& key, std::string unit) { units_[key] = std::move(unit); }

const std::string* Summary::unit(const std::string& key) const {
  const auto it = units_.find(key);
  return it == units_.end() ? nullptr : &it->second;
}

namespace {
// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629), 0 where none.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  std::size_t len = 0;
  unsigned char lo = 0x80, hi = 0xbf;
  if (c < 0x80) return 1;
  if (c >= 0xc2 && c <= 0xdf) len = 2;
  else if (c >= 0xe0 && c <= 0xef) { len = 3; if (c == 0xe0) lo = 0xa0; if (c == 0xed) hi = 0x9f; }
  else if (c >= 0xf0 && c <= 0xf4) { len = 4; if (c == 0xf0) lo = 0x90; if (c == 0xf4) hi = 0x8f; }
  if (len == 0 || i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    const unsigned char b = static_cast<unsigned char>(s[i + k]);
    if (k == 1 ? (b < lo || b > hi) : (b >> 6) != 0x2) return 0;
  }
  return len;
}
}  // namespace

std::string json_escape(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (static_cast<unsigned char>(c) >= 0x80) {  // JSON is UTF-8: a byte outside a sequence becomes U+FFFD
      const std::size_t n = utf8_length(s, i);
      if (n == 0) {
        o += "\\ufffd";
      } else {
        o.append(s, i, n);
        i += n - 1;
      }
      continue;
    }
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o;
}

std::string Summary::to_json() const {
  std::ostringstream os;
  os << "{\n";
  std::string undetermined;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const auto& [k, v] = items_[i];
    os << "  \"" << json_escape(k) << "\": ";
    if (auto d = std::get_if<double>(&v)) {
      // A quantity a run could not determine (e.g. z0 with no column points
      // in its log window) is written as null and listed under
      // "undetermined": a NaN never reaches the file, and the rest of a long
      // run's summary is not lost for it.
      if (!std::isfinite(*d)) {
        os << "null";
        undetermined += (undetermined.empty() ? "" : " ") + k;
      } else {
        os << format_double(*d);
      }
    } else if (auto n = std::get_if<long long>(&v)) {
      os << *n;
    } else if (auto b = std::get_if<bool>(&v)) {
      os << (*b ? "true" : "false");
    } else {
      os << '"' << json_escape(std::get<std::string>(v)) << '"';
    }
    os << (i + 1 < items_.size() ? ",\n" : "");
  }
  // The units on one line: a line-oriented reader of the flat summary
  // (validation/drivers/transport_sweep.hpp, developed_window.sh) sees one
  // entry "units" that is not a number and skips it.
  std::string units;
  for (const auto& [k, v] : items_) {
    const auto u = units_.find(k);
    if (u == units_.end()) continue;
    units += (units.empty() ? "" : ", ") + ("\"" + json_escape(k) + "\": \"" + json_escape(u->second) + "\"");
  }
  if (!undetermined.empty()) os << (items_.empty() ? "" : ",\n") << "  \"undetermined\": \"" << json_escape(undetermined) << "\"";
  if (!units.empty()) os << (items_.empty() && undetermined.empty() ? "" : ",\n") << "  \"units\": {" << units << "}";
  os << (items_.empty() ? "" : "\n") << "}\n";
  return os.str();
}

}  // namespace sedrans::core
