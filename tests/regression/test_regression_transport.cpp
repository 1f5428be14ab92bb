// Regression of a reduced transport run against its blessed profiles in
// data/blessed/transport_water_*.ci.dat (written only by `make bless`). The
// run is chaotic, so each point has a statistical tolerance stored with it
// (4 sqrt(2) seed-to-seed standard deviations + a zero threshold, see
// validation/drivers/transport_reference.hpp); on a failure the worst point
// is named with its fresh and blessed values and its tolerance.
#define BOOST_TEST_MODULE regression_transport
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <unistd.h>

#include "core/compare.hpp"
#include "transport_reference.hpp"

BOOST_AUTO_TEST_SUITE(blessed_transport)

BOOST_AUTO_TEST_CASE(reduced_water_run_matches_blessed_profiles_within_statistical_tolerance) {
  const auto dir = std::filesystem::temp_directory_path() / ("sedrans_regression_transport_" + std::to_string(::getpid()));
  const auto fresh = sedrans::validation::run_transport_reference(1, dir);
  std::filesystem::remove_all(dir);
  BOOST_TEST_REQUIRE(fresh.size() == 4u);
  for (const auto& c : fresh) {
    const std::string file = std::string(SEDRANS_DATA_DIR) + "/blessed/" + c.name + ".ci.dat";
    BOOST_TEST_REQUIRE(std::filesystem::exists(file), "missing blessed file " << file << " (run `make bless`)");
    const auto rows = sedrans::core::read_table(file);
    BOOST_TEST_REQUIRE(rows.size() == c.x.size(), c.name << ": blessed file has " << rows.size() << " points, fresh run " << c.x.size());
    double worst = -1, max_dev = 0;
    std::size_t iw = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      BOOST_TEST_REQUIRE(std::fabs(rows[i].at(0) - c.x[i]) <= 1e-12 * std::max(1.0, std::fabs(c.x[i])),
                         c.name << ": abscissa differs at row " << i);
      const double r = std::fabs(c.y[i] - rows[i].at(1)) / rows[i].at(2);  // deviation in units of the tolerance
      max_dev = std::max(max_dev, std::fabs(c.y[i] - rows[i].at(1)));
      if (r > worst) {
        worst = r;
        iw = i;
      }
    }
    std::ostringstream d;
    d << c.name << " vs " << file << ": worst point " << c.x_label << " = " << c.x[iw] << ": fresh " << c.y[iw] << ", blessed "
      << rows[iw].at(1) << ", |diff| = " << std::fabs(c.y[iw] - rows[iw].at(1)) << " vs tolerance " << rows[iw].at(2) << " ("
      << worst << " of it); largest |diff| " << max_dev << " over " << rows.size() << " points";
    BOOST_TEST(worst <= 1.0, d.str());
    BOOST_TEST_MESSAGE(d.str());
    // Informative only: on the blessing machine (same target_clones variant)
    // the rerun is bitwise identical; elsewhere the chaotic trajectory differs.
    BOOST_WARN_MESSAGE(max_dev == 0.0, c.name << ": not bitwise identical to the blessed run (expected on a CPU that takes "
                                                 "another target_clones variant; the statistical tolerance above is the test)");
  }
}

BOOST_AUTO_TEST_SUITE_END()
