// Closure formulas of models/mixing_length.hpp (eq:tauf_u, eq:l, eq:l2).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "models/mixing_length.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;

BOOST_AUTO_TEST_SUITE(mixing_length)

BOOST_AUTO_TEST_CASE(shear_rate_solves_the_stress_closure) {
  for (double nu : {1.0, 1e-4, 10.0})
    for (double l : {0.0, 1e-8, 1e-2, 1.0, 1e3})
      for (double tau : {1.0, 1e-12, 0.3, -0.7}) {
        const double s = shear_rate_from_stress(tau, l, nu);
        const double back = viscous_stress(s, nu) + turbulent_stress(s, l);
        BOOST_TEST(back == tau, tt::tolerance(1e-12));
      }
}

BOOST_AUTO_TEST_CASE(shear_rate_has_viscous_and_turbulent_limits) {
  BOOST_TEST(shear_rate_from_stress(0.5, 0.0, 2.0) == 0.25, tt::tolerance(1e-15));
  // l^2 s^2 = tau when viscosity is negligible.
  BOOST_TEST(shear_rate_from_stress(4.0, 1e3, 1e-8) == 2e-3, tt::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(van_driest_length_is_damped_near_the_wall_and_linear_far) {
  const VanDriest vd{};
  const double z = 1e-3;  // l = kappa z^2 / R_vD for z+ << R_vD
  BOOST_TEST(van_driest_length(vd, z, 1.0) == vd.kappa * z * z / vd.r_vd, tt::tolerance(1e-4));
  BOOST_TEST(van_driest_length(vd, 1e4, 1.0) == vd.kappa * 1e4, tt::tolerance(1e-12));
  const double h = 1e-6, zz = 30.0;
  const double fd = (van_driest_length(vd, zz + h, 1.0) - van_driest_length(vd, zz - h, 1.0)) / (2 * h);
  BOOST_TEST(van_driest_length_dz(vd, zz, 1.0) == fd, tt::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(near_wall_asymptote_solves_the_differential_closure) {
  // With u = z (wall units), l = kappa^2 z^3/(9 R_c) satisfies dl/dz = kappa sqrt(u l/R_c)
  // and so eq:l up to O(sqrt(u l/R_c)).
  const DifferentialMixingLength p{};
  const double z = 1e-3, h = 1e-7;
  const double dl = (differential_length_near_wall(p, z + h, 1.0) - differential_length_near_wall(p, z - h, 1.0)) / (2 * h);
  const double rhs = differential_length_rate(p, z, differential_length_near_wall(p, z, 1.0), 1.0);
  BOOST_TEST(dl == rhs, tt::tolerance(1e-5));
  // The same in grain units (nu = 0.1, tau_w = 1): l = kappa^2 z^3/(9 R_c nu^2).
  const double nu = 0.1, zg = 1e-4;
  const double dlg = (differential_length_near_wall(p, zg + 1e-9, nu) - differential_length_near_wall(p, zg - 1e-9, nu)) / 2e-9;
  BOOST_TEST(dlg == differential_length_rate(p, zg / nu, differential_length_near_wall(p, zg, nu), nu),
             tt::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(bed_asymptote_is_proportional_to_velocity) {
  // l = A u with u ~ exp(z/lambda): A u/lambda = kappa sqrt(A u^2/(nu R_c)).
  const DifferentialMixingLength p{};
  const double lambda = 0.19, nu = 0.01, u = 1e-12;
  const double l = differential_length_in_bed(p, lambda, u, nu);
  BOOST_TEST(l / lambda == differential_length_rate(p, u, l, nu), tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(differential_rate_saturates_at_kappa) {
  const DifferentialMixingLength p{};
  BOOST_TEST(differential_length_rate(p, 1e3, 1e3, 1.0) == p.kappa, tt::tolerance(1e-12));
  BOOST_TEST(differential_length_rate(p, 0.0, 1.0, 1.0) == 0.0);
  BOOST_TEST(differential_length_rate(p, 1.0, -1e-20, 1.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(volume_fraction_damping_of_eq_l) {
  const sedrans::models::DifferentialMixingLength p;
  const double free = sedrans::models::differential_length_rate(p, 2.0, 0.3, 0.01);
  // Above the grains eq:l unchanged; in the packed bed no growth; linear in between.
  BOOST_TEST(sedrans::models::differential_length_rate_damped(p, 2.0, 0.3, 0.01, 0.0, 0.6) == free);
  BOOST_TEST(sedrans::models::differential_length_rate_damped(p, 2.0, 0.3, 0.01, 0.6, 0.6) == 0.0);
  BOOST_TEST(sedrans::models::differential_length_rate_damped(p, 2.0, 0.3, 0.01, 0.7, 0.6) == 0.0);
  BOOST_TEST(sedrans::models::differential_length_rate_damped(p, 2.0, 0.3, 0.01, 0.3, 0.6) == 0.5 * free,
             boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_SUITE_END()
