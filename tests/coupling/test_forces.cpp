// The hydrodynamic force on one grain in DEM units (eq:drag, CdofR, eq:arch):
// unit conversions checked against the dimensional formula of models/drag.hpp.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "coupling/fluid_force.hpp"
#include "models/drag.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;
using coupling::FlowParams;
using coupling::FluidForceLaw;

BOOST_AUTO_TEST_SUITE(fluid_force)

BOOST_AUTO_TEST_CASE(drag_in_dem_units_equals_dimensional_eq_drag) {
  // SI grain: d = 2e-4 m, rho_p = 2650, rho_f = 1000 (s = 2.65), g = 9.81,
  // nu from Re = 10; slip (0.03, -0.01) m/s. f/(m g) must equal the DEM form.
  const double d = 2e-4, rho_p = 2650, rho_f = 1000, g = 9.81, s = rho_p / rho_f, re = 10.0;
  const double nu = d / re * std::sqrt((s - 1) * g * d);
  const double wx = 0.03, wz = -0.01, wa = std::hypot(wx, wz);
  const models::DragLaw law;
  const double fx_si = models::drag_force_component(law, rho_f, d, nu, wa, wx);
  const double m = M_PI / 6.0 * rho_p * d * d * d;
  FlowParams f;
  f.s = s;
  f.re = re;
  const double v = std::sqrt(g * d);
  const auto k = coupling::fluid_force(FluidForceLaw::from(f), 1.0, -wx / v, 0.0, -wz / v, 0.0, 0.0);
  BOOST_TEST(k.drag_x == fx_si / (m * g), tt::tolerance(1e-12));
  BOOST_TEST(k.drag_z == models::drag_force_component(law, rho_f, d, nu, wa, wz) / (m * g), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(archimedes_is_buoyancy_plus_shear_gradient_term) {
  FlowParams f;
  f.s = 2.0;
  f.theta = 0.25;
  const auto k = coupling::fluid_force(FluidForceLaw::from(f), 1.2, 0.0, 0.0, 0.0, 0.0, -0.7);
  // (pi/6) d^3 rho_f g / (m g) = d^3/s; x: (pi/6) d^3 dtau_f/dz, tau_f = Theta tau_col in (rho_p - rho_f) g d
  BOOST_TEST(k.arch_z == std::pow(1.2, 3) / 2.0, tt::tolerance(1e-14));
  BOOST_TEST(k.arch_x == std::pow(1.2, 3) * 0.5 * 0.25 * -0.7, tt::tolerance(1e-14));
  BOOST_TEST(k.drag_x == 0.0);
}

BOOST_AUTO_TEST_CASE(drag_is_antiparallel_to_grain_velocity_in_still_fluid) {
  FlowParams f;
  const auto k = coupling::fluid_force(FluidForceLaw::from(f), 1.0, 0.3, 0.0, -0.4, 0.0, 0.0);
  BOOST_TEST(k.drag_x < 0.0);
  BOOST_TEST(k.drag_z > 0.0);
  BOOST_TEST(k.drag_x / k.drag_z == -0.3 / 0.4, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(drag_sensitivity_matches_finite_difference) {
  FlowParams f;
  f.s = 5.0;
  const auto law = FluidForceLaw::from(f);
  for (double u : {1e-4, 0.05, 0.7, 3.0, 20.0}) {
    const double h = 1e-6 * std::max(u, 1e-3);
    const auto a = coupling::fluid_force(law, 0.9, 0.1, 0.0, 0.2, u + h, 0.0);
    const auto b = coupling::fluid_force(law, 0.9, 0.1, 0.0, 0.2, u - h, 0.0);
    const auto c = coupling::fluid_force(law, 0.9, 0.1, 0.0, 0.2, u, 0.0);
    BOOST_TEST(c.ddrag_x_du == (a.drag_x - b.drag_x) / (2 * h), tt::tolerance(1e-6));
  }
}

BOOST_AUTO_TEST_CASE(zero_slip_gives_zero_drag_and_the_stokes_sensitivity) {
  FlowParams f;
  f.s = 2.0;
  f.re = 10.0;
  const auto k = coupling::fluid_force(FluidForceLaw::from(f), 1.0, 0.5, 0.0, 0.0, 0.5, 0.0);
  BOOST_TEST(k.drag_x == 0.0);
  // Stokes: f = 3 pi rho_f nu d w -> in m g: (3/(4 s)) 24 nu w = 18 nu w/s
  BOOST_TEST(k.ddrag_x_du == 18.0 * f.nu() / f.s, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(flow_units_follow_the_paper_table) {
  FlowParams f;
  f.s = 2000.0;
  f.theta = 0.01;
  f.re = 10.0;
  BOOST_TEST(f.u_star() == std::sqrt(0.01 * 1999.0), tt::tolerance(1e-14));  // u_* in sqrt(g d)
  BOOST_TEST(f.nu() == std::sqrt(1999.0) / 10.0, tt::tolerance(1e-14));       // nu in d sqrt(g d)
  BOOST_TEST(f.nu_col() == f.nu() / f.u_star(), tt::tolerance(1e-14));         // 1/Re_*
}

BOOST_AUTO_TEST_CASE(bad_flow_parameters_name_the_key) {
  FlowParams f;
  f.s = 0.5;
  try {
    f.validate();
    BOOST_FAIL("s = 0.5 accepted");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()).find("s = 0.5") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(batch_kernel_equals_the_scalar_law) {
  // fluid_force_batch (vectorised, used by the coupled run) against
  // fluid_force() over slips from rest (the a = 0 Stokes limit) to
  // saltation speeds, polydisperse diameters, s = 2 and 2000.
  for (double s : {2.0, 2000.0}) {
    FlowParams f;
    f.s = s;
    f.theta = s > 10 ? 0.02 : 0.3;
    const FluidForceLaw law = FluidForceLaw::from(f);
    coupling::FluidForceBatch b;
    const int n = 200;
    for (int q = 0; q < n; ++q) {
      b.d[q] = 0.8 + 0.4 * ((q * 37) % 101) / 100.0;
      const double a = q < 3 ? 0.0 : 1e-8 * std::pow(1.12, q);  // 0, then 1e-8 .. ~1e2
      b.wx[q] = a * std::cos(0.3 * q);
      b.wy[q] = q % 5 == 0 ? 0.0 : 0.1 * a * std::sin(0.7 * q);
      b.wz[q] = a * std::sin(0.3 * q);
      b.gr[q] = -0.5 + 0.01 * q;
    }
    coupling::fluid_force_batch(law, b, n);
    for (int q = 0; q < n; ++q) {
      // fluid_force takes u and the grain velocity: u = 0, v = -w
      const auto r = coupling::fluid_force(law, b.d[q], -b.wx[q], -b.wy[q], -b.wz[q], 0.0, b.gr[q]);
      const double scale = std::abs(r.drag_x) + std::abs(r.drag_z) + std::abs(r.arch_x) + std::abs(r.arch_z) + 1e-300;
      BOOST_TEST(std::abs(b.fx[q] - (r.drag_x + r.arch_x)) <= 1e-15 * scale);
      BOOST_TEST(std::abs(b.fy[q] - r.drag_y) <= 1e-15 * scale);
      BOOST_TEST(std::abs(b.fz[q] - (r.drag_z + r.arch_z)) <= 1e-15 * scale);
      BOOST_TEST(std::abs(b.dx[q] - r.drag_x) <= 1e-15 * scale);
      BOOST_TEST(std::abs(b.dfdu[q] - r.ddrag_x_du) <= 1e-15 * std::abs(r.ddrag_x_du));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
