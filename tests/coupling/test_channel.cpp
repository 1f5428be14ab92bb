// The coupled column as an open channel (ColumnSpec::channel_depth, issue 35)
// over a static bed of DEM grains held still: the fluid's weight along the
// slope gives tau(z) = (z_fs - z)/h above the grains and tau = 0 at the free
// surface, the fixed point balances tau_f + tau_p (+ the walls' share) with
// that weight, the free-surface damping of the mixing length keeps the log
// law up to the surface (models/channel.hpp), and lateral walls take their
// share of the stress and slow the flow.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "fluid/column.hpp"
#include "helpers.hpp"
#include "models/channel.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

using test::StaticChannel;

BOOST_AUTO_TEST_SUITE(channel)

BOOST_AUTO_TEST_CASE(column_ends_at_the_free_surface_with_zero_stress_and_linear_stress_above_the_grains) {
  StaticChannel c(30.0);
  const auto& f = c.solver->fluid();
  BOOST_TEST(f.z.back() == c.z_fs(), tt::tolerance(1e-12));
  BOOST_TEST(std::fabs(f.tau.back()) < 1e3 * c.spec.shoot_tol);  // the column's acceptance of a shooting
  // above the grains dtau/dz = -1/h exactly (RK4 integrates a constant exactly)
  for (std::size_t i = 0; i < f.z.size(); ++i)
    if (f.z[i] > c.zs + 2.0) BOOST_TEST_REQUIRE(f.tau[i] == (c.z_fs() - f.z[i]) / c.h, tt::tolerance(1e-5));
  // the fluid's weight drives a seepage flow through the bed (u > 0 down to
  // the start, varying with the layers' porosity); u grows above the bed
  for (std::size_t i = 0; i < f.z.size(); ++i) BOOST_TEST_REQUIRE(f.u[i] > 0.0);
  for (std::size_t i = 1; i < f.z.size(); ++i)
    if (f.z[i - 1] > c.zs) BOOST_TEST_REQUIRE(f.u[i] > f.u[i - 1]);
}

BOOST_AUTO_TEST_CASE(channel_fixed_point_balances_fluid_and_grain_stress_with_the_fluid_weight) {
  StaticChannel c(30.0);
  const auto& f = c.solver->fluid();
  const auto tp = c.solver->column().grain_stress(c.solver->averaged_feedback());
  double worst = 0;
  for (std::size_t i = 0; i < f.z.size(); ++i)
    if (f.z[i] > c.zs - 1.0)
      worst = std::max(worst, std::fabs(f.tau[i] + tp[i] - c.solver->column().driving_stress(f.z[i])));
  BOOST_TEST_MESSAGE("max |tau_f + tau_p - (z_fs - z)/h| above z_s - 1 d: " << worst);
  BOOST_TEST(worst < 5e-3);  // as the boundary layer's balance (test_column): O(h^2) of the linearisation
}

BOOST_AUTO_TEST_CASE(free_surface_damping_keeps_the_log_law_up_to_the_surface) {
  // models/channel.hpp: with l = l_0 sqrt(1 - z/h) and tau = 1 - z/h the
  // log law of the bed holds over the depth. eq:l grows l inside the bed,
  // so l_0 ~ kappa (z - z_d) with a displacement z_d: the log law is
  // u = (1/kappa) ln((z - z_d)/z0). z_d and z0 from u at 8 and 28 d above
  // the bed predict u at 15 d and 29.5 d (0.5 d under the surface). Without
  // the damping, du/dz = sqrt(1 - z/h)/(kappa (z - z_d)) would leave u
  // 1.1 u_* (kappa = 0.4) below the log law at 29.5 d.
  StaticChannel c(30.0);
  const auto& f = c.solver->fluid();
  const double kappa = 0.4;
  auto u_at = [&](double dz) { return fluid::interpolate(f.z, f.u, c.zs + dz); };
  // apparent z0(z) = z exp(-kappa u) = z z0/(z - z_d): two heights give z_d, z0
  const double za = 8.0, zb = 28.0;
  const double ra = za * std::exp(-kappa * u_at(za)), rb = zb * std::exp(-kappa * u_at(zb));
  // ra = za z0/(za - z_d), rb = zb z0/(zb - z_d)  =>  z_d = za zb (rb - ra)/(za rb - zb ra)
  const double zd = za * zb * (rb - ra) / (za * rb - zb * ra);
  const double z0 = ra * (za - zd) / za;
  BOOST_TEST_MESSAGE("log law fit: z_d = " << zd << " d, z0 = " << z0 << " d");
  // l of eq:l grows in the seepage flow of the bed: l_0 reaches the surface
  // from below the column's start at most
  BOOST_TEST(zd < 1.0);
  BOOST_TEST(zd > -c.spec.start_depth);
  for (double dz : {15.0, 29.5})
    BOOST_TEST(u_at(dz) == std::log((dz - zd) / z0) / kappa, tt::tolerance(2e-3));
  // depth-averaged velocity over the water above the bed against the mean
  // of that log law (the closed form of models::rough_channel_depth_average
  // with the origin at z_d: (1/(kappa h)) [(h - z_d) ln((h - z_d)/z0) +
  // z_d ln(-z_d/z0) - h], z_d < 0)
  double sum = 0;
  for (std::size_t i = 1; i < f.z.size(); ++i)
    if (f.z[i - 1] >= c.zs) sum += 0.5 * (f.u[i] + f.u[i - 1]) * (f.z[i] - f.z[i - 1]);
  const double U = sum / c.h;
  BOOST_TEST_REQUIRE(zd < 0.0);
  const double closed = ((c.h - zd) * std::log((c.h - zd) / z0) + zd * std::log(-zd / z0) - c.h) / (kappa * c.h);
  BOOST_TEST_MESSAGE("depth-averaged u " << U << " u_*, closed form " << closed);
  // trapezoid rule on the column mesh (steps up to ~1 d near the surface):
  // error h_i^2 u''/12 ~ 1e-3 relative
  BOOST_TEST(U == closed, tt::tolerance(3e-3));
}

BOOST_AUTO_TEST_CASE(lateral_walls_take_their_share_of_the_stress_and_slow_the_flow) {
  StaticChannel open(10.0), flume(10.0, {.wall_width = 1.0});
  const auto& fo = open.solver->fluid();
  const auto& fw = flume.solver->fluid();
  BOOST_TEST(std::fabs(fw.tau.back()) < 1e3 * flume.spec.shoot_tol);
  BOOST_TEST_REQUIRE(fw.tau_wall.size() == fw.z.size());
  BOOST_TEST(fo.tau_wall.empty());
  // at the bed surface the walls carry int S_w dz > 0 and the bed less than the fluid's weight
  const double tw = fluid::interpolate(fw.z, fw.tau_wall, flume.zs), tb = fluid::interpolate(fw.z, fw.tau, flume.zs + 1.0);
  BOOST_TEST(tw > 0.0);
  BOOST_TEST(tb + fluid::interpolate(fw.z, fw.tau_wall, flume.zs + 1.0) ==
                 flume.solver->column().driving_stress(flume.zs + 1.0), tt::tolerance(1e-4));
  BOOST_TEST(fluid::interpolate(fw.z, fw.u, flume.z_fs()) < fluid::interpolate(fo.z, fo.u, open.z_fs()));
}

BOOST_AUTO_TEST_CASE(mesh_without_the_viscous_length_keeps_a_rough_channel_column_at_high_re) {
  // ColumnSpec::viscous_mesh = false: the uniform step is dz_fraction
  // lambda_b instead of dz_fraction min(lambda_b, nu/u_*). At the peer
  // scene's Re (s = 2.5, Re = 1783, Re_* = 1361: nu/u_* = 7e-4 d against
  // lambda_b = 0.19 d) the paper's mesh (dz_fraction 0.5: 3.7e-4 d) and the
  // coarse one (0.02 lambda_b = 3.8e-3 d, 9x fewer nodes) give the same
  // static-bed column to 1e-3 of u above the bed surface: no viscous
  // sublayer forms over the grains there. The step must still resolve the
  // Brinkman length of the turbulent drag in the pores, sqrt(nu d/(C_d |u|))
  // ~ 0.02 d here: at 0.05 lambda_b (9.6e-3 d) this hex bed's shooting
  // fails. At Re = 3 nu/u_* > lambda_b and the two meshes coincide.
  auto make = [](double re, bool viscous, double dz_fraction, std::size_t& nodes) {
    auto sys = std::make_unique<dem::System>(test::quasi2d(20.0), dem::ContactModel::paper());
    const double zs = test::hex_bed(*sys, 12, 20);
    coupling::FlowParams flow;
    flow.s = 2.5;
    flow.re = re;
    flow.slope = 0.05;
    flow.theta = 17.5 * std::sin(flow.slope) / (flow.s - 1.0);
    coupling::ColumnSpec spec;
    spec.channel_depth = 17.5;
    spec.start_depth = 3.0;
    spec.dz_fraction = dz_fraction;
    spec.viscous_mesh = viscous;
    coupling::LayerSpec l;
    l.height = 20.0;
    coupling::CoupledSolver solver(*sys, flow, spec, l, coupling::Schedule{}, zs);
    solver.initialise();
    nodes = solver.column().mesh().size();
    const auto f = solver.fluid();
    std::vector<double> u;
    for (double dz : {0.0, 0.5, 1.0, 3.0, 8.0, 17.0}) u.push_back(fluid::interpolate(f.z, f.u, zs + dz));
    return u;
  };
  std::size_t n_fine = 0, n_coarse = 0;
  const auto fine = make(1783.0, true, 0.5, n_fine), coarse = make(1783.0, false, 0.02, n_coarse);
  BOOST_TEST_MESSAGE("nodes: paper's mesh " << n_fine << ", without the viscous length " << n_coarse);
  BOOST_TEST(n_coarse * 8 < n_fine);
  for (std::size_t k = 0; k < fine.size(); ++k) BOOST_TEST(coarse[k] == fine[k], tt::tolerance(1e-3));
  std::size_t a = 0, b = 0;
  make(3.0, true, 0.05, a);
  make(3.0, false, 0.05, b);
  BOOST_TEST(a == b);
}

BOOST_AUTO_TEST_CASE(slope_tilts_the_buoyancy_with_the_bed_normal) {
  coupling::FlowParams f;
  f.s = 2.5;
  BOOST_TEST(coupling::FluidForceLaw::from(f).arch_z == 1.0 / 2.5);  // horizontal bed: exactly 1/s
  f.slope = 0.1;
  BOOST_TEST(coupling::FluidForceLaw::from(f).arch_z == std::cos(0.1) / 2.5, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_SUITE_END()
