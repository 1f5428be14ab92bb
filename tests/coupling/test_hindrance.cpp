// Richardson-Zaki hindrance of the drag (FlowParams::hindrance_exponent; not
// in the paper; Maurin et al. 2015 eq. 5) in the coupled column and in the
// grains' drag.
//
// Closed form (Darcy-Brinkman seepage in a uniform static bed of volume
// fraction phi): with Stokes drag on grains at rest, the force density on
// the fluid is A1 u, A1 = 18 phi nu H (column units, d = rho_f = 1), H =
// (1 - phi)^(-n). Deep in the bed eq:dtauf2 is linear and viscous,
//   nu u'' = A1 u/(1 - phi) - G,   G = 1/h (open channel) or 0,
// so u = u_D + C exp(z/lambda) with the seepage velocity and the decay length
//   u_D = G (1 - phi)/(18 phi nu H),   lambda = sqrt((1 - phi)/(18 phi H))
// (the paper's penetration length lambda_b at n = 0, shorter by
// (1 - phi)^(n/2) with hindrance: 0.24 at n = 3.1, phi = 0.6).
#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <memory>

#include "fluid/column.hpp"
#include "helpers.hpp"
#include "models/channel.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
constexpr double kPhi = 0.6;

struct UniformBedColumn {
  coupling::FlowParams flow;
  coupling::ColumnSpec spec;
  coupling::BinGrid grid;
  double zs = 8.0, h = 10.0;
  coupling::CoupledColumn col;
  coupling::ColumnFeedback cf;
  coupling::ColumnSolution sol;
  double hind = 1.0;
  UniformBedColumn(double exponent, double dz_fraction) {
    flow.s = 2.5;
    flow.re = 30.0;
    flow.slope = 0.02;
    flow.theta = h * std::sin(flow.slope) / (flow.s - 1.0);
    flow.hindrance_exponent = exponent;
    spec.channel_depth = h;
    spec.dz_fraction = dz_fraction;
    grid.z0 = 0.0;
    grid.dz = 0.1;
    grid.n = 200;
    col = coupling::CoupledColumn(flow, spec, zs, grid);
    // the averaged feedback of a uniform bed of grains at rest in Stokes drag,
    // hindered: phi below the surface, D = A1 u (A0 = 0)
    hind = models::richardson_zaki_hindrance(kPhi, exponent);
    const auto& m = col.mesh();
    const std::size_t ne = 2 * m.size() - 1;
    for (auto* v : {&cf.a0, &cf.a1, &cf.phi, &cf.drag}) v->assign(ne, 0.0);
    std::size_t top = 0;
    for (std::size_t e = 0; e < ne; ++e) {
      const double z = e % 2 == 0 ? m[e / 2] : 0.5 * (m[e / 2] + m[e / 2 + 1]);
      if (z >= zs) continue;
      cf.phi[e] = kPhi;
      cf.a1[e] = 18.0 * kPhi * col.nu() * hind;
      top = e;
    }
    cf.top_node = std::min(m.size() - 1, top / 2 + 2);
    cf.ready = true;
    sol = col.solve(cf, coupling::FeedbackMode::implicit_drag, coupling::ColumnSolution{});
  }
  double u_seepage() const { return (1.0 - kPhi) / (18.0 * kPhi * col.nu() * hind * h); }
  double lambda() const { return std::sqrt((1.0 - kPhi) / (18.0 * kPhi * hind)); }
  // decay length of u - u_D from its logarithm between z_a and z_b
  double decay_length(double z_a, double z_b) const {
    const double ua = fluid::interpolate(sol.z, sol.u, z_a) - u_seepage();
    const double ub = fluid::interpolate(sol.z, sol.u, z_b) - u_seepage();
    return (z_b - z_a) / std::log(ub / ua);
  }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(hindrance)

BOOST_AUTO_TEST_CASE(hindered_uniform_bed_column_has_the_darcy_seepage_velocity_and_decay_length) {
  for (double n : {0.0, 3.1}) {
    UniformBedColumn c(n, 0.05);
    BOOST_TEST_REQUIRE(c.sol.ok);
    BOOST_TEST(std::fabs(c.sol.tau.back()) < 1e3 * c.spec.shoot_tol);
    // deep in the bed: the seepage velocity of the closed form (the flow of
    // the surface decays to e^(-20) of u there at n = 0)
    BOOST_TEST(fluid::interpolate(c.sol.z, c.sol.u, c.col.z_start() + 1.0) == c.u_seepage(), tt::tolerance(1e-6));
    // the decay length over 6 to 10 lambda under the surface, where the flow
    // in the pores is still viscous (l^2 |u'| << nu): the closed form to the
    // RK4 error of the mesh (h/lambda = 0.05: ~1e-7) and the interpolation
    // between nodes (second order: (h/lambda)^2/8 ~ 3e-4 of u - u_D)
    const double lam = c.lambda();
    const double measured = c.decay_length(c.zs - 10.0 * lam, c.zs - 6.0 * lam);
    BOOST_TEST_MESSAGE("n = " << n << ": lambda " << measured << " d, closed form " << lam << " d, u_D "
                              << c.u_seepage() << " u*, shooting trials " << c.sol.shoot_solves);
    BOOST_TEST(measured == lam, tt::tolerance(1e-3));
  }
}

BOOST_AUTO_TEST_CASE(hindered_column_converges_on_the_coarse_peer_mesh) {
  // the peer scene's dz_fraction = 0.5: the step is half the hindered
  // penetration length, and the shooting from the matching height (moved up
  // with lambda) still converges; the decay length to the RK4 error at
  // h/lambda = 0.5 ((h/lambda)^4/120 ~ 5e-4 per step) and the interpolation
  UniformBedColumn c(3.1, 0.5);
  BOOST_TEST_REQUIRE(c.sol.ok);
  BOOST_TEST(std::fabs(c.sol.tau.back()) < 1e3 * c.spec.shoot_tol);
  const double lam = c.lambda();
  BOOST_TEST(c.decay_length(c.zs - 8.0 * lam, c.zs - 4.0 * lam) == lam, tt::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(hindrance_shortens_the_penetration_length_by_the_closed_form_ratio) {
  UniformBedColumn free(0.0, 0.05), hindered(3.1, 0.05);
  const double ratio = hindered.decay_length(hindered.zs - 8.0 * hindered.lambda(), hindered.zs - 4.0 * hindered.lambda()) /
                       free.decay_length(free.zs - 8.0 * free.lambda(), free.zs - 4.0 * free.lambda());
  BOOST_TEST(ratio == std::pow(1.0 - kPhi, 0.5 * 3.1), tt::tolerance(2e-3));
}

BOOST_AUTO_TEST_CASE(hindrance_multiplies_drag_and_sensitivity_not_buoyancy) {
  coupling::FlowParams f;
  f.s = 2.5;
  f.hindrance_exponent = 3.1;
  const auto law = coupling::FluidForceLaw::from(f);
  BOOST_TEST(law.hindered);
  const double H = models::richardson_zaki_hindrance(0.45, 3.1);
  const auto a = coupling::fluid_force(law, 1.0, 0.1, 0.02, -0.03, 0.9, 0.2);
  const auto b = coupling::fluid_force(law, 1.0, 0.1, 0.02, -0.03, 0.9, 0.2, H);
  BOOST_TEST(b.drag_x == H * a.drag_x, tt::tolerance(1e-14));
  BOOST_TEST(b.drag_z == H * a.drag_z, tt::tolerance(1e-14));
  BOOST_TEST(b.ddrag_x_du == H * a.ddrag_x_du, tt::tolerance(1e-14));
  BOOST_TEST(b.arch_x == a.arch_x);
  BOOST_TEST(b.arch_z == a.arch_z);
  // the batch form reads the factor and equals the scalar one
  coupling::FluidForceBatch batch;
  batch.d[0] = 1.0; batch.wx[0] = 0.8; batch.wy[0] = -0.02; batch.wz[0] = 0.03; batch.gr[0] = 0.2; batch.h[0] = H;
  coupling::fluid_force_batch(law, batch, 1);
  BOOST_TEST(batch.dx[0] == b.drag_x, tt::tolerance(1e-14));
  BOOST_TEST(batch.dfdu[0] == b.ddrag_x_du, tt::tolerance(1e-14));
  BOOST_TEST(batch.fz[0] == b.drag_z + b.arch_z, tt::tolerance(1e-14));
  // unhindered law: the factor is not read
  const auto plain = coupling::FluidForceLaw::from(coupling::FlowParams{});
  BOOST_TEST(!plain.hindered);
  batch.h[0] = 1e6;
  coupling::fluid_force_batch(plain, batch, 1);
  const auto p = coupling::fluid_force(plain, 1.0, 0.1, 0.02, -0.03, 0.9, 0.2);
  BOOST_TEST(batch.dx[0] == p.drag_x);
}

BOOST_AUTO_TEST_CASE(hindered_grains_of_a_static_channel_bed_balance_the_fluid_weight_and_slow_the_seepage) {
  // A static bed of DEM grains in an open channel: the grains' hindered drag
  // enters the feedback the column sees, and the fixed point still balances
  // tau_f + tau_p with the fluid's weight (test_channel's tolerance). The
  // seepage deep in the bed is slower: the hex packing's layers (phi ~ 0.7
  // at the grains' centres, ~0.3-0.5 in the gaps between layers, where the
  // seepage flows) give a factor between the hindrance of the gaps (~3-6)
  // and of the layers (~40): more than 2 is claimed.
  auto run = [](double n) {
    test::StaticChannel c(30.0, {.hindrance_exponent = n});
    auto& solver = *c.solver;
    const double zs = c.zs;
    // Hindered, the static fixed point converges linearly (~0.75 per pass
    // here, against quadratically without): the column linearises the drag
    // at each height while a grain's drag depends on u at its centre, and the
    // hindered penetration length (~0.05 d) is much shorter than a grain.
    int passes = 0;
    for (double us = 0.0, prev = -1.0; passes < 400 && std::fabs(us - prev) > 1e-10 * std::fabs(us); ++passes) {
      prev = us;
      us = solver.static_pass(coupling::FeedbackMode::implicit_drag).front();
    }
    BOOST_TEST_MESSAGE("n = " << n << ": " << passes << " more static passes");
    const auto& f = solver.fluid();
    const auto tp = solver.column().grain_stress(solver.averaged_feedback());
    double worst = 0;
    for (std::size_t i = 0; i < f.z.size(); ++i)
      if (f.z[i] > zs - 1.0) worst = std::max(worst, std::fabs(f.tau[i] + tp[i] - solver.column().driving_stress(f.z[i])));
    // mean phi and u over the lowest 1.5 d of the column
    const auto& cf = solver.averaged_feedback();
    double su = 0, sp = 0;
    int k = 0;
    for (std::size_t i = 0; i < f.z.size() && f.z[i] < f.z.front() + 1.5; ++i, ++k) {
      su += f.u[i];
      sp += cf.phi[2 * i];
    }
    return std::array<double, 3>{worst, su / k, sp / k};
  };
  const auto free = run(0.0), hind = run(3.1);
  BOOST_TEST_MESSAGE("balance " << free[0] << " / " << hind[0] << "; deep u " << free[1] << " / " << hind[1]
                                << " u*, phi " << hind[2]);
  BOOST_TEST(hind[0] < 5e-3);
  BOOST_TEST(free[0] < 5e-3);
  BOOST_TEST(free[1] / hind[1] > 2.0);
  BOOST_TEST(free[1] / hind[1] < models::richardson_zaki_hindrance(0.75, 3.1));
}

BOOST_AUTO_TEST_SUITE_END()
