// The coupled column over a static bed of DEM grains (paper "Static bed",
// "Mobile bed"): the implicit solve reaches rho_f u_*^2 above the grains, its
// fixed point satisfies tau_f + tau_p = rho_f u_*^2 with the measured grain
// stress, and the validated prescribed-stress solver of src/fluid gives the
// same velocity from that stress.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "fluid/column.hpp"
#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
struct StaticBed {
  dem::System sys{test::quasi2d(20.0), dem::ContactModel::paper()};
  double zs;
  coupling::FlowParams flow;
  std::unique_ptr<coupling::CoupledSolver> solver;
  explicit StaticBed(double s = 2.0, double theta = 0.3) {
    zs = test::hex_bed(sys, 12, 20);
    flow.s = s;
    flow.theta = theta;
    coupling::LayerSpec l;
    l.height = 20.0;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
    solver->initialise();
  }
};
// A saltation-scale column at Theta = 0.02: bed surface at z = 15 d,
// feedback layers of 0.1 d from z = 9 d (`layers` of them), z_top = 1e5 d.
struct TallColumn {
  coupling::ColumnSpec spec;
  coupling::BinGrid grid;
  double zs = 15.0;
  coupling::CoupledColumn col;
  TallColumn(double s, std::size_t layers, double area) {
    coupling::FlowParams flow;
    flow.s = s;
    flow.theta = 0.02;
    spec.z_top = 1e5;
    grid.z0 = 9.0;
    grid.dz = 0.1;
    grid.n = layers;
    grid.area = area;
    col = coupling::CoupledColumn(flow, spec, zs, grid);
  }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(column)

BOOST_AUTO_TEST_CASE(implicit_solve_reaches_the_imposed_stress_above_the_grains) {
  StaticBed b;
  const auto& f = b.solver->fluid();
  BOOST_TEST(f.tau.back() == 1.0, tt::tolerance(1e-8));
  for (std::size_t i = 1; i < f.z.size(); ++i) BOOST_TEST_REQUIRE(f.u[i] >= f.u[i - 1] - 1e-3 * std::fabs(f.u[i]));
}

BOOST_AUTO_TEST_CASE(fixed_point_balances_fluid_and_grain_stress) {
  StaticBed b;
  const auto& f = b.solver->fluid();
  const auto tp = b.solver->column().grain_stress(b.solver->averaged_feedback());
  double worst = 0;
  for (std::size_t i = 0; i < f.z.size(); ++i)
    if (f.z[i] > b.zs - 1.0) worst = std::max(worst, std::fabs(f.tau[i] + tp[i] - 1.0));
  BOOST_TEST_MESSAGE("max |tau_f + tau_p - 1| above z_s - 1 d: " << worst);
  BOOST_TEST(worst < 5e-3);  // same quadrature; midpoint u of the linearisation, O(h^2)
}

BOOST_AUTO_TEST_CASE(prescribed_stress_solver_reproduces_the_velocity) {
  StaticBed b;
  const auto imp = b.solver->fluid();
  const auto pre = b.solver->column().solve(b.solver->averaged_feedback(), coupling::FeedbackMode::prescribed_stress, imp);
  for (double dz : {0.0, 1.0, 3.0, 30.0, 1000.0}) {
    const double z = b.zs + dz;
    BOOST_TEST(fluid::interpolate(pre.z, pre.u, z) == fluid::interpolate(imp.z, imp.u, z), tt::tolerance(0.03));
  }
}

BOOST_AUTO_TEST_CASE(velocity_decays_into_the_bed_on_the_penetration_length) {
  StaticBed b;
  const auto& f = b.solver->fluid();
  // u(z - 1)/u(z - 2) deep in the bed ~ exp(1/lambda_b), lambda_b = sqrt((1-phi)/(18 phi)) ~ 0.2 d
  const double r = fluid::interpolate(f.z, f.u, b.zs - 2.0) / fluid::interpolate(f.z, f.u, b.zs - 3.0);
  const double lam = 1.0 / std::log(r);
  BOOST_TEST_MESSAGE("in-bed decay length " << lam << " d, start lambda " << f.lambda_s);
  BOOST_TEST(lam > 0.15);
  BOOST_TEST(lam < 0.3);
}

BOOST_AUTO_TEST_CASE(log_law_holds_far_above_the_bed) {
  StaticBed b;
  const auto& f = b.solver->fluid();
  const double kappa = 0.4;
  const double z0a = std::exp(std::log(100.0) - kappa * fluid::interpolate(f.z, f.u, b.zs + 100.0));
  const double z0b = std::exp(std::log(1000.0) - kappa * fluid::interpolate(f.z, f.u, b.zs + 1000.0));
  BOOST_TEST(z0a == z0b, tt::tolerance(0.02));
  BOOST_TEST(z0b > 0.01);
  BOOST_TEST(z0b < 0.5);
}

BOOST_AUTO_TEST_CASE(mesh_steps_are_capped_in_the_layers_and_grow_geometrically_above) {
  // The paper's mesh (column.cpp): fine in and near the bed, steps capped at
  // the layer thickness where grains can be, then growing by `growth` per
  // step up to z_top. Air scene proportions: layers 600 d high (6000 capped
  // steps), z_top = 1e5 d. Above the layers the mesh must keep resolving the
  // log region (z0 is fitted there): once the growth ran on under the cap,
  // and the node after the layers was z_top itself.
  const TallColumn t(2000, 6070, 1000.0);  // layers up to z_surface + 600 d
  const auto& spec = t.spec;
  const auto& g = t.grid;
  const double zs = t.zs;
  const auto& col = t.col;
  const auto& m = col.mesh();
  std::size_t above = 0;
  double prev = 0;
  for (std::size_t i = 1; i < m.size(); ++i) {
    const double h = m[i] - m[i - 1];
    BOOST_TEST_REQUIRE(h > 0.0);
    if (m[i - 1] < g.top()) {
      BOOST_TEST_REQUIRE(h <= g.dz * (1 + 1e-12));
    } else if (i + 1 < m.size()) {  // (the last step ends at z_top)
      BOOST_TEST_REQUIRE(h <= spec.growth * prev * (1 + 1e-12), "step " << h << " after " << prev << " at z = " << m[i - 1]);
      ++above;
    }
    prev = h;
  }
  // geometric steps from 0.1 d: ln(1 + (z_top - top)(growth - 1)/0.1)/ln(growth) ~ 348 nodes
  const double expect = std::log(1.0 + (zs + spec.z_top - g.top()) * (spec.growth - 1.0) / g.dz) / std::log(spec.growth);
  BOOST_TEST(static_cast<double>(above) == expect, tt::tolerance(0.02));
  BOOST_TEST(m.back() == zs + spec.z_top, tt::tolerance(1e-12));
}

// The s = 1e4, Theta = 0.02 saltation start-up (validate_extremes s_1e4) in
// reduced form: a static bed (phi_b = 0.6, noisy linearised drag A0 in the
// bed, as measured) under a layer 30-109 d above the surface of kicked grains
// slower than the fluid (A0 = -0.068, A1 = 0.047 per d: they take ~5 rho_f u_*^2
// at u = 0). The grains then carry almost all the stress, the near-bed flow
// is nearly stagnant and laminar (tau_f ~ 0.01 at the surface), the root u_m
// is ~ -5e-5 u_* and tau_top(u_m) is ~1e8 steep: Illinois alone stalls (the
// run stopped with "shooting did not converge"); the bisection fallback must
// find the same root from any seed.
BOOST_AUTO_TEST_CASE(shooting_converges_under_a_thick_slow_saltation_layer) {
  const TallColumn t(1e4, 6100, 40.0);
  const auto& spec = t.spec;
  const double zs = t.zs;
  const auto& col = t.col;
  const auto& m = col.mesh();
  const std::size_t ne = 2 * m.size() - 1;
  coupling::ColumnFeedback cf;
  for (auto* v : {&cf.a0, &cf.a1, &cf.phi, &cf.drag}) v->assign(ne, 0.0);
  std::size_t top = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const double z = e % 2 == 0 ? m[e / 2] : 0.5 * (m[e / 2] + m[e / 2 + 1]);
    const double ph = 0.3 * std::erfc((z - zs) / 0.7);
    const bool salt = z > zs + 30.0 && z < zs + 109.0;
    if (ph < 1e-12 && !salt) continue;
    cf.phi[e] = std::max(ph, 1e-4);
    cf.a1[e] = 10.0 * ph + (salt ? 0.047 : 0.0);
    cf.a0[e] = 0.003 * (ph / 0.6) * std::sin(37.0 * z + 3.0 * std::sin(11.0 * z)) + (salt ? -0.068 : 0.0);
    cf.drag[e] = cf.a0[e];
    top = e;
  }
  cf.top_node = std::min(m.size() - 1, top / 2 + 2);
  cf.ready = true;

  const auto f = col.solve(cf, coupling::FeedbackMode::implicit_drag, coupling::ColumnSolution{});
  BOOST_TEST_MESSAGE("u_m = " << f.u_s << " u_*, " << f.shoot_solves << " solves, " << f.shoot_bisections
                              << " bisections, tau_top - 1 = " << f.tau_top - 1.0);
  BOOST_TEST(f.shoot_bisections > 0);  // the reduced state does defeat Illinois
  BOOST_TEST(f.tau.back() == 1.0, tt::tolerance(2 * spec.shoot_tol));
  const double tau_surface = fluid::interpolate(f.z, f.u, zs) > 0.0 ? fluid::interpolate(f.z, f.tau, zs) : -1.0;
  BOOST_TEST(tau_surface > 0.0);
  BOOST_TEST(tau_surface < 0.05);  // the slow grains take > 95 % of the stress
  // the same root from a seed at it (Illinois) and from a distant one
  for (double seed : {f.u_s, 0.3}) {
    coupling::ColumnSolution prev;
    prev.ok = true;
    prev.u_s = seed;
    const auto g2 = col.solve(cf, coupling::FeedbackMode::implicit_drag, prev);
    BOOST_TEST(g2.tau.back() == 1.0, tt::tolerance(2 * spec.shoot_tol));
    for (double dz : {0.0, 10.0, 60.0, 200.0})
      BOOST_TEST(fluid::interpolate(g2.z, g2.u, zs + dz) == fluid::interpolate(f.z, f.u, zs + dz), tt::tolerance(1e-5));
  }
}

BOOST_AUTO_TEST_SUITE_END()
