#include "core/table.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/output.hpp"

namespace sedrans::core {

bool NamedTable::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& NamedTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  std::string have;
  for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
  throw InputError(file + ": no column '" + name + "' (it has: " + have + ")");
}

void scan_table(std::istream& in, const std::string& file, const std::string& comment_chars,
                const std::function<void(std::size_t line, const std::string& comment)>& on_comment,
                const std::function<void(std::size_t line, std::vector<double>& values)>& on_row) {
  std::string line;
  std::size_t lineno = 0;
  std::vector<double> row;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (comment_chars.find(line[first]) != std::string::npos) {
      std::string c = line.substr(first + 1);
      if (!c.empty() && c[0] == ' ') c.erase(0, 1);
      on_comment(lineno, c);
      continue;
    }
    std::istringstream is(line);
    row.clear();
    std::string tok;
    while (is >> tok) {
      try {
        row.push_back(std::stod(tok));
      } catch (const std::exception&) {
        throw InputError(file + ":" + std::to_string(lineno) + ": not a number: '" + tok + "'");
      }
    }
    on_row(lineno, row);
  }
}

bool columns_header(const std::string& comment, std::vector<std::string>& names, std::vector<std::string>& units) {
  if (comment.rfind("columns:", 0) != 0) return false;
  std::istringstream is(comment.substr(8));
  std::string tok;
  names.clear();
  units.clear();
  while (is >> tok) {
    std::string name, unit;
    if (!parse_column_token(tok, &name, &unit)) throw std::invalid_argument("column '" + tok + "' is not name[unit]");
    names.push_back(name);
    units.push_back(unit);
  }
  return true;
}

NamedTable parse_named_table(std::istream& in, const std::string& file, const ColumnHeader& header) {
  NamedTable t;
  t.file = file;
  bool have_header = false;
  auto where = [&](std::size_t line) { return file + ":" + std::to_string(line) + ": "; };
  scan_table(
      in, file, "#",
      [&](std::size_t line, const std::string& c) {
        if (!have_header) {
          std::vector<std::string> names, units;
          bool is_header = false;
          try {
            is_header = header(c, names, units);
          } catch (const std::invalid_argument& e) {
            throw InputError(where(line) + e.what());
          }
          if (is_header) {
            t.names = std::move(names);
            t.units = std::move(units);
            t.units.resize(t.names.size());
            t.columns.assign(t.names.size(), {});
            have_header = true;
            return;
          }
        }
        t.comments.push_back(c);
      },
      [&](std::size_t line, std::vector<double>& row) {
        if (!have_header) throw InputError(where(line) + "data before the '# columns:' line");
        if (row.size() != t.names.size())
          throw InputError(where(line) + std::to_string(row.size()) + " values, the header names " +
                           std::to_string(t.names.size()));
        for (std::size_t i = 0; i < row.size(); ++i) t.columns[i].push_back(row[i]);
      });
  if (!have_header) throw InputError(file + ": no '# columns:' header line");
  return t;
}

NamedTable read_named_table(const std::string& path, const ColumnHeader& header) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "'");
  return parse_named_table(in, path, header);
}

}  // namespace sedrans::core
