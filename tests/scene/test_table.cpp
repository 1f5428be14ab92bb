// Reading tables back (core/table.hpp): columns found by the names of the
// "# columns: name[unit]" header whatever their order, units kept, comment
// lines kept, and every malformed table refused naming its file and line.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/compare.hpp"
#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/table.hpp"

namespace tt = boost::test_tools;
namespace fs = std::filesystem;
using namespace sedrans;

namespace {
core::NamedTable parse(const std::string& text) {
  std::istringstream in(text);
  return core::parse_named_table(in, "t.dat");
}
// The InputError message of parsing `text` ("" when it parses).
std::string refusal(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

BOOST_AUTO_TEST_SUITE(named_table)

BOOST_AUTO_TEST_CASE(columns_are_found_by_name_with_their_units_and_comments) {
  const auto t = parse("# a title\n\n# columns: u[m/s] z[d] tau_f[rho_f*u_*^2]\n  # in between\n1.5 0.5 -1e-3\n2.5\t1.5 2\n");
  BOOST_TEST(t.file == "t.dat");
  BOOST_TEST(t.rows() == 2u);
  BOOST_TEST(t.column("z") == (std::vector<double>{0.5, 1.5}), tt::per_element());
  BOOST_TEST(t.column("u") == (std::vector<double>{1.5, 2.5}), tt::per_element());
  BOOST_TEST(t.column("tau_f") == (std::vector<double>{-1e-3, 2.0}), tt::per_element());
  BOOST_TEST(t.units == (std::vector<std::string>{"m/s", "d", "rho_f*u_*^2"}), tt::per_element());
  BOOST_TEST(t.comments == (std::vector<std::string>{"a title", "in between"}), tt::per_element());
  BOOST_TEST(t.has("u"));
  BOOST_TEST(!t.has("phi"));
}

BOOST_AUTO_TEST_CASE(a_table_written_by_core_table_reads_back_exactly) {
  core::Table w;
  w.title = "round trip";
  w.comments = {"s = 2, Theta = 0.3"};
  w.columns = {"z[d]", "phi[-]"};
  w.rows = {{0.1, 1.0 / 3.0}, {0.2, 0.6}};
  const auto t = parse(w.to_string());
  BOOST_TEST(t.column("phi")[0] == 1.0 / 3.0);  // (shortest round-trip form: bit for bit)
  BOOST_TEST(t.column("z")[1] == 0.2);
  BOOST_TEST(t.comments.size() == 2u);
}

BOOST_AUTO_TEST_CASE(a_missing_column_names_the_file_and_the_columns_it_has) {
  const auto t = parse("# columns: z[d] phi[-]\n0 0.5\n");
  BOOST_CHECK_EXCEPTION(t.column("u_p"), InputError, [](const InputError& e) {
    const std::string m = e.what();
    return has(m, "t.dat") && has(m, "no column 'u_p'") && has(m, "z, phi");
  });
}

BOOST_AUTO_TEST_CASE(a_bad_number_names_the_file_line_and_token) {
  const auto m = refusal("# columns: z[d] phi[-]\n0 0.5\n1 O.4\n");
  BOOST_TEST(has(m, "t.dat:3:"), m);
  BOOST_TEST(has(m, "not a number: 'O.4'"), m);
}

BOOST_AUTO_TEST_CASE(a_header_token_without_its_unit_is_refused_with_its_line) {
  const auto m = refusal("# title\n# columns: z phi[-]\n0 0.5\n");
  BOOST_TEST(has(m, "t.dat:2:"), m);
  BOOST_TEST(has(m, "column 'z' is not name[unit]"), m);
  BOOST_TEST(has(refusal("# columns: z[] phi[-]\n"), "name[unit]"));  // an empty unit is no unit
}

BOOST_AUTO_TEST_CASE(rows_of_the_wrong_length_data_before_the_header_and_no_header_are_refused) {
  const auto m = refusal("# columns: a[-] b[-]\n1 2\n3\n");
  BOOST_TEST(has(m, "t.dat:3:"), m);
  BOOST_TEST(has(m, "1 values, the header names 2"), m);
  BOOST_TEST(has(refusal("1 2\n# columns: a[-] b[-]\n"), "t.dat:1: data before the '# columns:' line"));
  BOOST_TEST(has(refusal("# only comments\n"), "t.dat: no '# columns:' header line"));
}

BOOST_AUTO_TEST_CASE(another_header_form_is_recognised_by_its_own_rule) {
  // a reader's own header (here "fields: a b"): the first comment it accepts
  const core::ColumnHeader fields = [](const std::string& c, std::vector<std::string>& names, std::vector<std::string>& units) {
    if (c.rfind("fields:", 0) != 0) return false;
    std::istringstream is(c.substr(7));
    for (std::string n; is >> n;) names.push_back(n);
    units.clear();
    return true;
  };
  std::istringstream in("# fields: x y\n3 4\n");
  const auto t = core::parse_named_table(in, "f.dat", fields);
  BOOST_TEST(t.column("y")[0] == 4.0);
  BOOST_TEST(t.units == (std::vector<std::string>{"", ""}), tt::per_element());
}

BOOST_AUTO_TEST_CASE(positional_read_table_shares_the_scanner_and_its_messages) {
  const fs::path p = fs::temp_directory_path() / ("sedrans_test_table_" + std::to_string(::getpid()) + ".dat");
  std::ofstream(p) << "% matlab comment\n# columns: a[-]\n1 2 3\n\n4\n";
  const auto rows = core::read_table(p.string());
  BOOST_TEST(rows.size() == 2u);
  BOOST_TEST(rows[0] == (std::vector<double>{1, 2, 3}), tt::per_element());
  BOOST_TEST(rows[1] == (std::vector<double>{4}), tt::per_element());
  std::ofstream(p) << "1 2\n3 x\n";
  BOOST_CHECK_EXCEPTION(core::read_table(p.string()), IoError, [&](const IoError& e) {
    return has(e.what(), p.string() + ":2: not a number: 'x'");
  });
  fs::remove(p);
  BOOST_CHECK_THROW(core::read_table(p.string()), IoError);
  BOOST_CHECK_THROW(core::read_named_table(p.string()), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
