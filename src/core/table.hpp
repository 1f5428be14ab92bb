#pragma once
// Reading whitespace tables back: one value a column, one row a line,
// comment lines starting with '#', and the columns named by the
// "# columns: name[unit] ..." header line that core::Table writes
// (docs/output.md). Every table sedrans reads back (run outputs, stored
// reference data, the peer's profiles) goes through scan_table: errors name
// the file and the line.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace sedrans::core {

// A table's columns by name, with their units.
struct NamedTable {
  std::string file;
  std::vector<std::string> names;            // "z", "phi", ... (the unit stripped)
  std::vector<std::string> units;            // "d", "-", ... (empty where the header gives none)
  std::vector<std::vector<double>> columns;  // columns[i][row]
  std::vector<std::string> comments;         // the comment lines but the header, without '#' and one blank after it
  bool has(const std::string& name) const;
  // The column `name`; InputError naming the file, the column and the names it has.
  const std::vector<double>& column(const std::string& name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// Recognises the header among the comment lines: true when `comment` (the
// text after '#' and one blank) names the columns, which it then puts into
// names and units (one unit a name). A malformed header: std::invalid_argument
// with what is wrong (the reader adds the file and line).
using ColumnHeader =
    std::function<bool(const std::string& comment, std::vector<std::string>& names, std::vector<std::string>& units)>;

// core::Table's header, "columns: name[unit] ..." (core::parse_column_token).
bool columns_header(const std::string& comment, std::vector<std::string>& names, std::vector<std::string>& units);

// The table in `in` (`file` names it in errors). InputError naming file and
// line: a value that is not a number, data before the header, a row whose
// number of values is not the header's; InputError naming the file when no
// comment line is a header.
NamedTable parse_named_table(std::istream& in, const std::string& file, const ColumnHeader& header = columns_header);
// The same from a file; InputError when it cannot be read.
NamedTable read_named_table(const std::string& path, const ColumnHeader& header = columns_header);

// The lower level both readers share: every non-blank line of `in`, in
// order, to on_comment (lines whose first non-blank character is one of
// comment_chars; the text after it and one blank) or to on_row (the values of
// a data line, any number of them). A token that is not a number: InputError
// "file:line: not a number: 'token'".
void scan_table(std::istream& in, const std::string& file, const std::string& comment_chars,
                const std::function<void(std::size_t line, const std::string& comment)>& on_comment,
                const std::function<void(std::size_t line, std::vector<double>& values)>& on_row);

}  // namespace sedrans::core
