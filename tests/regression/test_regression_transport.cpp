// Regression of a reduced transport run against its blessed profiles in
// data/blessed/transport_water_*.ci.dat (written only by `make bless`). The
// run is chaotic, so the test compares the mean of an ensemble of bed seeds
// (other seeds than the blessed ones: independent samples) with the blessed
// ensemble mean, within the statistical tolerance stored with each point
// (validation/drivers/transport_reference.hpp); on a failure the worst point
// is named with its fresh and blessed values and its tolerance. The test
// also shows that the comparison can fail: a flux 10 % off is caught.
#define BOOST_TEST_MODULE regression_transport
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <unistd.h>

#include "core/compare.hpp"
#include "transport_reference.hpp"

namespace v = sedrans::validation;

namespace {
std::vector<std::vector<double>> blessed(const std::string& name) {
  const std::string file = std::string(SEDRANS_DATA_DIR) + "/blessed/" + name + ".ci.dat";
  BOOST_TEST_REQUIRE(std::filesystem::exists(file), "missing blessed file " << file << " (run `make bless`)");
  return sedrans::core::read_table(file);
}
}  // namespace

BOOST_AUTO_TEST_SUITE(blessed_transport)

BOOST_AUTO_TEST_CASE(reduced_water_ensemble_matches_blessed_profiles_within_statistical_tolerance) {
  const auto dir = std::filesystem::temp_directory_path() / ("sedrans_regression_transport_" + std::to_string(::getpid()));
  const auto fresh = v::ensemble_transport_reference(v::kTestFirstSeed, v::kTestSeeds, dir);
  std::filesystem::remove_all(dir);
  BOOST_TEST_REQUIRE(fresh.size() == 4u);
  for (const auto& c : fresh) {
    const auto rows = blessed(c.name);
    BOOST_TEST_REQUIRE(rows.size() == c.x.size(), c.name << ": blessed file has " << rows.size() << " points, fresh run " << c.x.size());
    BOOST_TEST_REQUIRE(rows.front().size() == 4u, c.name << ": blessed file has no sd column (run `make bless`)");
    double worst = -1;
    std::size_t iw = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      BOOST_TEST_REQUIRE(std::fabs(rows[i].at(0) - c.x[i]) <= 1e-12 * std::max(1.0, std::fabs(c.x[i])),
                         c.name << ": abscissa differs at row " << i);
      const double r = std::fabs(c.y[i] - rows[i].at(1)) / rows[i].at(2);  // deviation in units of the tolerance
      if (r > worst) {
        worst = r;
        iw = i;
      }
    }
    std::ostringstream d;
    d << c.name << " (mean of " << c.samples << " seeds from " << v::kTestFirstSeed << "): worst point " << c.x_label << " = "
      << c.x[iw] << ": fresh " << c.y[iw] << ", blessed " << rows[iw].at(1) << ", |diff| = " << std::fabs(c.y[iw] - rows[iw].at(1))
      << " vs tolerance " << rows[iw].at(2) << " (" << worst << " of it) over " << rows.size() << " points";
    BOOST_TEST(worst <= 1.0, d.str());
    BOOST_TEST_MESSAGE(d.str());
  }
}

BOOST_AUTO_TEST_CASE(a_flux_ten_percent_off_is_caught) {
  // Row 1 of the scalars is q_sat. A flux law changed by 10 % shifts the
  // test ensemble's mean by 0.1 q; the comparison above then fails with
  // probability Phi((0.1 q - tol) / se), se the standard error of the
  // difference of the two ensemble means. Required: at least 95 % (the
  // conventional power), i.e. 0.1 q - tol >= 1.645 se. And the blessed mean
  // moved by 10 % fails the comparison outright.
  const auto rows = blessed("transport_water_scalars");
  BOOST_TEST_REQUIRE(rows.size() == 5u);
  const double q = rows[0].at(1), tol = rows[0].at(2), sd = rows[0].at(3);
  const double se_diff = sd * std::sqrt(1.0 / v::kTestSeeds + 1.0 / v::kBlessSeeds);
  BOOST_TEST_MESSAGE("q_sat " << q << ", tolerance " << tol / q * 100 << " %, standard error of the difference " << se_diff / q * 100
                              << " %");
  const double power = 0.5 * std::erfc(-(0.10 * q - tol) / se_diff / std::sqrt(2.0));
  BOOST_TEST_MESSAGE("probability that a 10 % change of q_sat fails the test: " << power);
  BOOST_TEST(0.10 * q - tol >= 1.645 * se_diff);
  BOOST_TEST(std::fabs(1.10 * q - q) > tol);
  BOOST_TEST(std::fabs(0.90 * q - q) > tol);
}

BOOST_AUTO_TEST_SUITE_END()
