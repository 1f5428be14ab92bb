// Open-channel closures (models/channel.hpp): free-surface damping of the
// mixing length, the clear-water channel's log law and depth-averaged
// velocity (rough closed form, smooth quadrature), the lateral wall friction
// law and the Richardson-Zaki hindrance.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

#include "models/channel.hpp"
#include "models/mixing_length.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;

BOOST_AUTO_TEST_SUITE(channel)

BOOST_AUTO_TEST_CASE(free_surface_damping_is_one_at_the_bed_and_zero_at_the_surface) {
  BOOST_TEST(free_surface_damping(0.0, 10.0) == 1.0);
  BOOST_TEST(free_surface_damping(-3.0, 10.0) == 1.0);  // inside the bed: undamped
  BOOST_TEST(free_surface_damping(10.0, 10.0) == 0.0);
  BOOST_TEST(free_surface_damping(12.0, 10.0) == 0.0);
  BOOST_TEST(free_surface_damping(2.5, 10.0) == std::sqrt(0.75), tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(damped_mixing_length_gives_the_log_law_over_the_whole_depth) {
  // l = kappa (z + z0) sqrt(1 - z/h), tau = 1 - z/h: eq:tauf_u in the
  // turbulent limit (nu -> 0) gives du/dz = 1/(kappa (z + z0)) up to the surface.
  const double h = 50.0, z0 = 0.03, kappa = 0.4, nu = 1e-12;
  for (double z : {0.1, 1.0, 10.0, 25.0, 45.0, 49.9}) {
    const double l = kappa * (z + z0) * free_surface_damping(z, h);
    const double s = shear_rate_from_stress(1.0 - z / h, l, nu);
    BOOST_TEST(s == 1.0 / (kappa * (z + z0)), tt::tolerance(1e-6));
  }
}

BOOST_AUTO_TEST_CASE(rough_channel_depth_average_is_the_mean_of_its_profile) {
  const double h = 30.0, z0 = 0.05, kappa = 0.41;
  const int n = 200000;  // midpoint rule on a grid refined near the bed (z = h t^2)
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n, z = h * t * t, dz = 2.0 * h * t / n;
    sum += rough_channel_velocity(z, z0, kappa) * dz;
  }
  BOOST_TEST(sum / h == rough_channel_depth_average(h, z0, kappa), tt::tolerance(1e-8));
  // deep channel: U/u_* -> (1/kappa)(ln(h/z0) - 1)
  BOOST_TEST(rough_channel_depth_average(1e8, 1.0, kappa) == (std::log(1e8) - 1.0) / kappa, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(smooth_channel_follows_the_wall_log_law_near_the_bed) {
  // With the damping, the channel's u+(z+) equals the constant-stress wall
  // layer's ln(z+)/kappa + B in the inner region (z/h <= 0.1) up to the
  // viscous part of eq:tauf_u: with tau = 1 - z/h it is not scaled like the
  // Reynolds stress, and du+/dz+ differs by O(1/(kappa^2 z+^2)), integrated
  // O(1/(kappa^2 z+)).
  const double B = smooth_wall_intercept(0.4, 26.0);
  BOOST_TEST(B > 5.0);  // van Driest's 26 is chosen to give the classical B ~ 5.2
  BOOST_TEST(B < 5.5);
  SmoothChannel c;
  c.h_plus = 1e5;
  const std::vector<double> z = {1e3, 3e3, 1e4};
  const auto u = smooth_channel_velocity(c, z);
  for (std::size_t i = 0; i < z.size(); ++i)
    BOOST_TEST(std::fabs(u[i] - (std::log(z[i]) / 0.4 + B)) < 1.0 / (0.16 * z[i]));
}

BOOST_AUTO_TEST_CASE(smooth_channel_depth_average_converges_to_the_log_law_closed_form) {
  // U+ = (1/kappa)(ln h+ - 1) + B (the mean of the log law over the depth),
  // with an error O(1/h+): the viscous layers at the bed and at the surface.
  const double B = smooth_wall_intercept(0.4, 26.0);
  auto err = [&](double h) {
    SmoothChannel c;
    c.h_plus = h;
    return smooth_channel_depth_average(c) - ((std::log(h) - 1.0) / 0.4 + B);
  };
  const double e4 = err(1e4), e5 = err(1e5);
  BOOST_TEST(std::fabs(e4) / 25.7 < 1e-3);  // relative error of U+ at a flume's h+ = 1e4
  BOOST_TEST(e4 / e5 > 8.0);                // first order in 1/h+
  BOOST_TEST(e4 / e5 < 12.0);
}

BOOST_AUTO_TEST_CASE(wall_friction_factor_solves_its_implicit_law) {
  for (const WallFrictionLaw law : {WallFrictionLaw{}, WallFrictionLaw{2.0 / std::log(10.0), -0.8}})
    for (double re : {1e2, 1e3, 1e4, 1e5, 1e6}) {
      const double f = wall_friction_factor(law, re);
      BOOST_TEST(f > 0.0);
      BOOST_TEST(1.0 / std::sqrt(f) == law.a * std::log(re * std::sqrt(f)) + law.b, tt::tolerance(1e-12));
    }
  BOOST_TEST(wall_friction_factor(WallFrictionLaw{}, 1e4) > wall_friction_factor(WallFrictionLaw{}, 1e5));
  BOOST_TEST(wall_friction_factor(WallFrictionLaw{}, 1.0) == 0.0);  // laminar: no root on the law's branch
  BOOST_TEST(wall_friction_factor(WallFrictionLaw{}, 0.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(prandtl_wall_friction_agrees_with_blasius_in_its_range) {
  // Blasius f = 0.316 Re^(-1/4) (smooth pipes, 4e3 < Re < 1e5) is an
  // independent fit of the same measurements: within ~2 % of Prandtl's law.
  const WallFrictionLaw prandtl{2.0 / std::log(10.0), -0.8};
  for (double re : {1e4, 3e4, 1e5})
    BOOST_TEST(wall_friction_factor(prandtl, re) == 0.316 * std::pow(re, -0.25), tt::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(wall_friction_sink_is_odd_in_u_and_quadratic) {
  const WallFrictionLaw law;
  const double W = 1.1, nu = 1e-4;
  const double s = wall_friction_sink(law, 2.0, W, nu);
  BOOST_TEST(s == wall_friction_factor(law, 2.0 * W / nu) * 4.0 / (4.0 * W), tt::tolerance(1e-14));
  BOOST_TEST(wall_friction_sink(law, -2.0, W, nu) == -s);
  BOOST_TEST(wall_friction_sink(law, 0.0, W, nu) == 0.0);
}

BOOST_AUTO_TEST_CASE(richardson_zaki_hindrance_limits) {
  BOOST_TEST(richardson_zaki_hindrance(0.0, 3.1) == 1.0);
  BOOST_TEST(richardson_zaki_hindrance(0.4, 0.0) == 1.0);
  BOOST_TEST(richardson_zaki_hindrance(0.5, 3.1) == std::pow(2.0, 3.1), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(grain_pressure_is_the_integral_of_phi_above_exact_for_a_linear_profile) {
  // P(z) = cos(alpha) int_z^top phi dz' on a non-uniform mesh, phi at the
  // nodes and midpoints (the column's evaluation points)
  const std::vector<double> mesh = {0.0, 0.3, 0.5, 1.1, 1.6, 2.0, 3.2};
  const double ca = std::cos(0.05), top = mesh.back();
  auto points = [&](auto&& phi) {
    std::vector<double> v;
    for (std::size_t i = 0; i < mesh.size(); ++i) {
      v.push_back(phi(mesh[i]));
      if (i + 1 < mesh.size()) v.push_back(phi(0.5 * (mesh[i] + mesh[i + 1])));
    }
    return v;
  };
  auto z_at = [&](std::size_t e) { return e % 2 == 0 ? mesh[e / 2] : 0.5 * (mesh[e / 2] + mesh[e / 2 + 1]); };
  // linear phi = a + b z: both rules exact, P = cos(alpha) [a (top - z) + b (top^2 - z^2)/2]
  const double a = 0.6, b = -0.15;
  const auto lin = grain_pressure(mesh, points([&](double z) { return a + b * z; }), ca);
  BOOST_REQUIRE_EQUAL(lin.size(), 2 * mesh.size() - 1);
  for (std::size_t e = 0; e < lin.size(); ++e) {
    const double z = z_at(e);
    BOOST_TEST(lin[e] == ca * (a * (top - z) + 0.5 * b * (top * top - z * z)), tt::tolerance(1e-13));
  }
  BOOST_TEST(lin.back() == 0.0);
  // quadratic phi = c z^2: Simpson exact at the nodes; at a midpoint the
  // trapezoid of the half interval h/2 above it over-estimates by
  // (h/2)^3 phi''/12 = c h^3/48
  const double c = 0.2;
  const auto quad = grain_pressure(mesh, points([&](double z) { return c * z * z; }), ca);
  for (std::size_t e = 0; e < quad.size(); ++e) {
    const double z = z_at(e);
    double exact = ca * c * (top * top * top - z * z * z) / 3.0;
    if (e % 2 == 1) {
      const double h = mesh[e / 2 + 1] - mesh[e / 2];
      exact += ca * c * h * h * h / 48.0;
    }
    BOOST_TEST(quad[e] == exact, tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_SUITE_END()
