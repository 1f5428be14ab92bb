// Friction on a flat frictional base: rolling transition and incline threshold.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::dem;

namespace {

// One grain resting on the floor (static overlap m g cos(angle)/k), gravity tilted by `angle`.
System grain_on_floor(double angle, Vec3 v0, double mu = 0.5) {
  Domain dom;
  dom.layout = Layout::quasi_2d;
  dom.length_x = 50.0;
  dom.floor_z = 0.0;
  dom.gravity = {std::sin(angle), 0.0, -std::cos(angle)};
  ContactModel m;
  m.tangential.mu = mu;
  System sys(dom, m);
  sys.add({10.0, 0.0, 0.5 - std::cos(angle) / m.normal.k}, 1.0, v0);
  return sys;
}

double mean_vx(System& sys, double duration) {
  const long n = std::lround(duration / sys.dt());
  double s = 0;
  for (long k = 0; k < n; ++k) { sys.step(); s += sys.particles().mot[0].vx; }
  return s / n;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(dem_friction)

BOOST_AUTO_TEST_CASE(sliding_sphere_reaches_rolling_at_five_sevenths_of_initial_speed) {
  // Coulomb friction mu m g decelerates v and spins up w until v = r w:
  // v_final = 5/7 v0, reached at t = 2 v0/(7 mu g). The tangential spring then
  // oscillates undamped about zero; averaging over many periods removes it.
  const double v0 = 2.0;
  System sys = grain_on_floor(0.0, {v0, 0, 0});
  sys.run(std::lround(2.0 * 2 * v0 / (7 * 0.5) / sys.dt()));
  const double v = mean_vx(sys, 2.0);
  BOOST_TEST(v / v0 == 5.0 / 7.0, tt::tolerance(2e-3));
  const auto& p = sys.particles();
  BOOST_TEST(p.omega(0).y * 0.5 / v == 1.0, tt::tolerance(2e-2));  // rolling: v = r w (instantaneous)
}

BOOST_AUTO_TEST_CASE(block_on_incline_sticks_below_and_slides_above_tan_angle_equal_mu) {
  // rotation frozen: a free sphere would roll (see next test); the block
  // tests the Coulomb threshold tan(angle) = mu of the tangential law.
  const double mu = 0.5;
  for (double ratio : {0.8, 0.95, 1.05, 1.3}) {
    const double angle = std::atan(ratio * mu);
    System sys = grain_on_floor(angle, {}, mu);
    sys.mutable_particles().freeze_rotation(0);
    sys.run(std::lround(0.5 / sys.dt()));
    const double x1 = sys.particles().pos[0].x, v1 = mean_vx(sys, 0.25);
    const double T = 2.0;
    const double v2 = mean_vx(sys, T);  // mean over [t1 + 0.25, t1 + 2.25]
    const double x2 = sys.particles().pos[0].x;
    BOOST_TEST_CONTEXT("tan(angle)/mu = " << ratio) {
      if (ratio < 1.0) {
        BOOST_TEST(std::abs(x2 - x1) < 1e-3);  // elastic creep only (spring ~ 1e-4 d)
      } else {
        const double a = std::sin(angle) - mu * std::cos(angle);
        BOOST_TEST((v2 - v1) / (0.125 + T / 2) == a, tt::tolerance(1e-2));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(free_sphere_rolls_down_incline_with_five_sevenths_g_sin_angle) {
  // rolling without slipping needs tan(angle) < 7/2 mu; a = 5/7 g sin(angle)
  const double angle = std::atan(0.8);
  System sys = grain_on_floor(angle, {});
  const double v1 = mean_vx(sys, 0.5), v2 = mean_vx(sys, 0.5);
  BOOST_TEST((v2 - v1) / 0.5 == 5.0 / 7.0 * std::sin(angle), tt::tolerance(1e-2));
}

BOOST_AUTO_TEST_SUITE_END()
