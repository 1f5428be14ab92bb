// A bed-load run (s = 2, Theta = 0.3, Re = 10, 150 sqrt(d/g): shorter runs of so
// small a box fail the steadiness test, the bed surface relaxes on T_ex ~ 70) on a small quasi-2D bed:
// transport starts, reaches a statistically steady state, and the momentum
// balance tau_f + tau_p = rho_f u_*^2 holds above the bed.
#include <boost/test/unit_test.hpp>

#include "dem/bed.hpp"
#include "diagnostics/transport.hpp"
#include "helpers.hpp"

using namespace sedrans;

BOOST_AUTO_TEST_SUITE(transport_water)

BOOST_AUTO_TEST_CASE(bed_load_reaches_a_balanced_steady_state) {
  test::WaterRun w(50.0, 700, 0.3);
  auto& sys = w.sys;
  auto& solver = *w.solver;
  const auto& phi0 = w.phi0;
  diagnostics::TransportSpec spec;
  spec.duration = 150.0;
  diagnostics::TransportDiagnostics d(solver, spec, phi0.phi_b);
  solver.run(spec.duration, std::lround(spec.sample_interval / sys.dt()),
             [&d](const coupling::CoupledSolver& s) { d.sample(s); });
  const auto r = d.finish(solver);
  BOOST_TEST_MESSAGE("q_sat " << r.q_sat.value << " +- " << r.q_sat.error << ", n " << r.n.value << ", u_bar "
                              << r.u_bar.value << ", lambda " << r.lambda.value << ", momentum residual "
                              << r.momentum_residual_max);
  BOOST_TEST(r.steady);
  BOOST_TEST(r.q_sat.value > 0.1);
  BOOST_TEST(r.n.value > 0.1);
  BOOST_TEST(r.n.value < 0.8);     // nbedload with mu_d ~ 1, Theta_d ~ 0.12: ~0.34
  BOOST_TEST(r.lambda.value > 0.3);  // paper: d/2 .. d for water
  BOOST_TEST(r.lambda.value < 1.5);
  BOOST_TEST(r.momentum_residual_max < 0.02);
}

BOOST_AUTO_TEST_SUITE_END()
