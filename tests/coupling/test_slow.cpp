// A bed-load run (s = 2, Theta = 0.3, Re = 10, 150 sqrt(d/g): shorter runs of so
// small a box fail the steadiness test, the bed surface relaxes on T_ex ~ 70) on a small quasi-2D bed:
// transport starts, reaches a statistically steady state, and the momentum
// balance tau_f + tau_p = rho_f u_*^2 holds above the bed. And the inflow of
// zero flux (inflow.hpp): downstream of it the flux grows from zero and stays
// alive (the first design, a strip of held grains, killed it in the whole box).
#include <boost/test/unit_test.hpp>

#include "coupling/dem_access.hpp"
#include "coupling/inflow.hpp"
#include "dem/bed.hpp"
#include "diagnostics/transport.hpp"

using namespace sedrans;

BOOST_AUTO_TEST_SUITE(transport_water)

BOOST_AUTO_TEST_CASE(bed_load_reaches_a_balanced_steady_state) {
  dem::BedSpec b;
  b.length_x = 50.0;
  b.n_grains = 700;
  auto sys = dem::prepare_bed(b);
  const auto phi0 = dem::measure_phi_profile(sys, 0.1);
  coupling::FlowParams f;
  f.s = 2.0;
  f.theta = 0.3;
  coupling::LayerSpec l;
  l.height = 20.0;
  coupling::CoupledSolver solver(sys, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, phi0.z_surface);
  solver.initialise();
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

BOOST_AUTO_TEST_CASE(flux_grows_from_zero_downstream_of_the_inflow_sink_and_stays_alive) {
  dem::BedSpec b;
  b.length_x = 100.0;
  b.n_grains = 1500;
  auto sys = dem::prepare_bed(b);
  const auto phi0 = dem::measure_phi_profile(sys, 0.1);
  coupling::FlowParams f;
  f.s = 2.0;
  f.theta = 0.5;
  coupling::LayerSpec l;
  l.height = 20.0;
  coupling::CoupledSolver solver(sys, f, coupling::ColumnSpec{}, l, coupling::Schedule{}, phi0.z_surface);
  solver.initialise();
  coupling::InflowStrip strip(solver, coupling::InflowSpec{});  // strip [0, 20), catch zone [95, 100) + [0, 10)
  coupling::BedFeeder feeder(sys, strip, phi0.z_surface, phi0.phi_b);
  const double span = 100.0 - 20.0 - 5.0;
  // flux over [0, 10) and [span/2, span) downstream of the strip, per third of the measurement
  double near[3] = {0, 0, 0}, far[3] = {0, 0, 0};
  long n[3] = {0, 0, 0};
  const double spin = 20.0, meas = 60.0;
  bool measuring = false;
  double t0 = 0;
  auto observe = [&](const coupling::CoupledSolver& cs) {
    strip.apply(sys);
    feeder.apply(sys);
    if (!measuring) return;
    const auto third = std::min(2, static_cast<int>(3.0 * (cs.system().time() - t0) / meas));
    const auto& p = cs.system().particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto g = coupling::dem_access::grain(p, i);
      if (!g.mobile) continue;
      const double x = strip.downstream(g.x), v = M_PI / 6.0 * 8.0 * g.r * g.r * g.r * g.vx / phi0.phi_b;
      if (x < 10.0) near[third] += v / 10.0;
      else if (x >= 0.5 * span && x < span) far[third] += v / (0.5 * span);
    }
    ++n[third];
  };
  solver.run(spin, 1, observe);
  measuring = true;
  t0 = sys.time();
  solver.run(meas, 1, observe);
  double q_near = 0, q_far = 0;
  for (int k = 0; k < 3; ++k) {
    BOOST_REQUIRE(n[k] > 0);
    near[k] /= static_cast<double>(n[k]);
    far[k] /= static_cast<double>(n[k]);
    q_near += near[k] / 3.0;
    q_far += far[k] / 3.0;
  }
  BOOST_TEST_MESSAGE("inflow sink: q 0-10 d " << q_near << ", far " << far[0] << " / " << far[1] << " / " << far[2]
                                               << " (thirds), caught " << strip.stats().caught << ", base lift max "
                                               << feeder.max_lift() << " mean " << feeder.mean_lift());
  BOOST_TEST(q_far > 0.3);                 // transport lives (periodic box at Theta = 0.5: ~2)
  BOOST_TEST(far[2] > 0.5 * far[0]);       // and does not die out
  BOOST_TEST(q_near < 0.5 * q_far);        // the flux starts from far below saturation
  BOOST_TEST(strip.stats().caught > 10);   // the sink took the arriving flux
  BOOST_TEST(feeder.mean_lift() < 3.0);    // the bed was fed, within reason
}

BOOST_AUTO_TEST_SUITE_END()
