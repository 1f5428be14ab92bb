// Run guards: blow-up detection names the grain and the cause; VTK snapshots
// hold every grain.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "diagnostics/health.hpp"
#include "diagnostics/vtk.hpp"

using namespace sedrans;

namespace {
dem::System pair_system(double gap) {
  dem::Domain dom;
  dom.layout = dem::Layout::quasi_2d;
  dom.length_x = 20.0;
  dom.gravity = {0, 0, 0};
  dem::System sys(dom, dem::ContactModel::paper());
  sys.add({5.0, 0.0, 5.0}, 1.0);
  sys.add({6.0 + gap, 0.0, 5.0}, 1.0);
  sys.prepare();
  return sys;
}

std::string error_of(const dem::System& sys, const diagnostics::HealthLimits& lim) {
  try {
    diagnostics::check_health(sys, lim);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

BOOST_AUTO_TEST_SUITE(run_guards)

BOOST_AUTO_TEST_CASE(healthy_pair_passes_the_check) {
  BOOST_TEST(error_of(pair_system(0.01), {}).empty());
  BOOST_TEST(error_of(pair_system(-0.4), {}).empty());  // a hard saltation impact is not a blow-up
}

BOOST_AUTO_TEST_CASE(deep_overlap_is_detected_with_both_grains_named) {
  const std::string m = error_of(pair_system(-0.95), {});
  BOOST_TEST(m.find("overlaps grain 1 by 0.95") != std::string::npos, m);
  BOOST_TEST(m.find("grain 0") != std::string::npos, m);
  BOOST_TEST(m.find("likely cause") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(non_finite_velocity_is_detected) {
  auto sys = pair_system(0.5);
  sys.mutable_particles().mot[1].vx = std::numeric_limits<double>::quiet_NaN();
  const std::string m = error_of(sys, {});
  BOOST_TEST(m.find("grain 1 has a non-finite") != std::string::npos, m);
}

BOOST_AUTO_TEST_CASE(grain_leaving_the_column_is_detected) {
  diagnostics::HealthLimits lim;
  lim.z_max = 4.0;
  const std::string m = error_of(pair_system(0.5), lim);
  BOOST_TEST(m.find("left the top of the fluid column") != std::string::npos, m);
  lim.z_max = 1e9;
  lim.z_min = 6.0;
  BOOST_TEST(error_of(pair_system(0.5), lim).find("fell below the base") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(vtk_snapshot_lists_every_grain) {
  const auto sys = pair_system(0.5);
  const auto f = std::filesystem::temp_directory_path() / "sedrans_test_snapshot.vtk";
  diagnostics::write_vtk_snapshot(f, sys);
  std::ifstream in(f);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(text.rfind("# vtk DataFile Version 3.0", 0) == 0u);
  BOOST_TEST(text.find("POINTS 2 double") != std::string::npos);
  BOOST_TEST(text.find("POINT_DATA 2") != std::string::npos);
  BOOST_TEST(text.find("VECTORS velocity double") != std::string::npos);
  std::filesystem::remove(f);
}

BOOST_AUTO_TEST_SUITE_END()
