// Transport diagnostics from the paper's definitions (defqsatnum, defnumn,
// defnumup): identities on a bed whose grains are given known velocities.
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "coupling/dem_access.hpp"
#include "diagnostics/transport.hpp"
#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
struct MovingLayer {
  dem::System sys{test::quasi2d(20.0), dem::ContactModel::paper()};
  double zs;
  std::size_t moving = 0;
  std::unique_ptr<coupling::CoupledSolver> solver;
  MovingLayer() {
    zs = test::hex_bed(sys, 12, 20);
    coupling::FlowParams flow;
    coupling::LayerSpec l;
    l.height = 20.0;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
    solver->initialise();
    auto& p = sys.mutable_particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (coupling::dem_access::grain(p, i).z > zs - 1.0) {
        coupling::dem_access::set_velocity(p, i, 2.0, 0.0);
        ++moving;
      }
  }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(diagnostics_defs)

BOOST_AUTO_TEST_CASE(grains_moving_together_give_their_number_density_and_speed) {
  MovingLayer m;
  diagnostics::TransportSpec spec;
  spec.duration = 1.0;
  const double phi_b = 0.6;
  diagnostics::TransportDiagnostics d(*m.solver, spec, phi_b);
  for (int k = 0; k < 40; ++k) d.sample(*m.solver);
  const auto r = d.finish(*m.solver);
  const double A = 20.0;
  BOOST_TEST(r.n.value == m.moving / A, tt::tolerance(1e-12));        // defnumn
  BOOST_TEST(r.u_bar.value == 2.0, tt::tolerance(1e-12));             // defnumup
  BOOST_TEST(r.q_sat.value == M_PI / 6.0 * m.moving * 2.0 / (A * phi_b), tt::tolerance(1e-12));  // defqsatnum
  // qsatnup identity: q = (pi/6) n u-bar / phi_b
  BOOST_TEST(r.q_sat.value == M_PI / 6.0 * r.n.value * r.u_bar.value / phi_b, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(flux_density_profile_integrates_to_the_flux) {
  MovingLayer m;
  diagnostics::TransportSpec spec;
  spec.duration = 1.0;
  diagnostics::TransportDiagnostics d(*m.solver, spec, 0.6);
  for (int k = 0; k < 10; ++k) d.sample(*m.solver);
  const auto r = d.finish(*m.solver);
  double q = 0;
  for (std::size_t k = 0; k < r.theta.size(); ++k) q += r.theta[k] * m.solver->feedback().grid().dz;
  BOOST_TEST(q == r.q_sat.value, tt::tolerance(1e-9));
  double vol = 0, expect = 0;
  for (double f : r.phi) vol += f * m.solver->feedback().grid().dz * 20.0;
  const auto& p = m.sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i)  // grains wholly inside the layers
    if (coupling::dem_access::grain(p, i).z - 0.5 > m.solver->feedback().grid().z0) expect += M_PI / 6.0;
  BOOST_TEST(vol >= expect * (1.0 - 1e-9));             // at least the grains wholly inside
  BOOST_TEST(vol <= 240 * M_PI / 6.0 * (1.0 + 1e-9));  // at most all of them
}

BOOST_AUTO_TEST_CASE(static_bed_has_balanced_momentum_and_no_flux) {
  dem::System sys{test::quasi2d(20.0), dem::ContactModel::paper()};
  const double zs = test::hex_bed(sys, 12, 20);
  coupling::LayerSpec l;
  l.height = 20.0;
  coupling::CoupledSolver solver(sys, coupling::FlowParams{}, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
  solver.initialise();
  diagnostics::TransportSpec spec;
  spec.duration = 1.0;
  diagnostics::TransportDiagnostics d(solver, spec, 0.6);
  for (int k = 0; k < 10; ++k) d.sample(solver);
  const auto r = d.finish(solver);
  BOOST_TEST(r.q_sat.value == 0.0);
  BOOST_TEST(r.momentum_residual_max < 5e-3);
}

BOOST_AUTO_TEST_SUITE_END()
