// Regression against the blessed reference curves in data/blessed/ (written
// only by `make bless`). A fresh computation of the reduced CI set must match
// the stored one point by point within each curve's stated tolerance; on a
// failure the worst point is named.
#define BOOST_TEST_MODULE regression
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/compare.hpp"
#include "reference_curves.hpp"

BOOST_AUTO_TEST_SUITE(blessed_curves)

BOOST_AUTO_TEST_CASE(fresh_wall_law_curves_match_blessed_reference) {
  const auto curves = sedrans::validation::compute_reference_curves(true);
  BOOST_TEST_REQUIRE(curves.size() >= 3u);
  for (const auto& c : curves) {
    const std::string file = std::string(SEDRANS_DATA_DIR) + "/blessed/" + c.name + ".ci.dat";
    BOOST_TEST_REQUIRE(std::filesystem::exists(file), "missing blessed file " << file << " (run `make bless`)");
    const auto rows = sedrans::core::read_table(file);
    BOOST_TEST_REQUIRE(rows.size() == c.x.size(), c.name << ": blessed file has " << rows.size() << " points, fresh run "
                                                            << c.x.size());
    std::vector<double> xb, yb;
    for (const auto& r : rows) {
      xb.push_back(r.at(0));
      yb.push_back(r.at(1));
    }
    for (std::size_t i = 0; i < xb.size(); ++i)
      BOOST_TEST_REQUIRE(std::fabs(xb[i] - c.x[i]) <= 1e-12 * std::fabs(c.x[i]), c.name << ": abscissa differs at row " << i);
    const auto cmp = sedrans::core::compare_curves(c.x, c.y, yb, c.rtol, c.atol);
    BOOST_TEST(cmp.pass, cmp.describe(c.name + " vs " + file));
    BOOST_TEST_MESSAGE(cmp.describe(c.name));
  }
}

BOOST_AUTO_TEST_SUITE_END()
