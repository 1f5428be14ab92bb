// Transport diagnostics from the paper's definitions (defqsatnum, defnumn,
// defnumup): identities on a bed whose grains are given known velocities.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "coupling/dem_access.hpp"
#include "diagnostics/transport.hpp"
#include "models/fits.hpp"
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

// Steady-state detection (detect_steady) on synthetic series of the length
// and sampling of a paper run (T = 1000, every 0.05): AR(1) noise with a
// correlation time of 5 (shorter than a batch, 50), amplitude 2 %.
namespace {
struct Series {
  std::vector<double> t, a, b;
};
Series synthetic(unsigned seed, double (*mean)(double)) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> xi(0.0, 1.0);
  const double dt = 0.05, rho = std::exp(-dt / 5.0), kick = std::sqrt(1.0 - rho * rho) * 0.02;
  Series s;
  double na = 0, nb = 0;
  for (int k = 1; k <= 20000; ++k) {
    na = rho * na + kick * xi(rng);
    nb = rho * nb + kick * xi(rng);
    const double t = dt * k;
    s.t.push_back(t);
    s.a.push_back(mean(t) + na);
    s.b.push_back(mean(t) + nb);
  }
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(steady_detection_accepts_stationary_series) {
  int steady = 0, early = 0;
  for (unsigned seed = 1; seed <= 100; ++seed) {
    const auto s = synthetic(seed, [](double) { return 1.0; });
    const auto d = diagnostics::detect_steady(s.t, s.a, s.b, 10, 0.05);
    steady += d.steady ? 1 : 0;
    early += d.steady && s.t[d.from] < 150.0 ? 1 : 0;
  }
  BOOST_TEST_MESSAGE("stationary series called steady: " << steady << " of 100 (from 0.1 T: " << early << ")");
  BOOST_TEST(steady >= 90);  // false-alarm probability 5 % by construction
  BOOST_TEST(early >= 80);
}

BOOST_AUTO_TEST_CASE(steady_part_after_a_transient_is_unbiased_and_a_drift_is_refused) {
  // After a relaxation from half the final value (time 30: the flux of the
  // paper-size water run rises on ~25 sqrt(d/g); time 60: a slow one), the
  // part called steady must have a mean within 3 batch-means errors of the
  // final value (the transient left in it does not bias q_sat beyond its
  // error bar); a drift of 20 % over the run is not steady.
  for (double tau : {30.0, 60.0}) {
    int unbiased = 0, steady = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const auto r = synthetic(seed, tau == 30.0 ? [](double t) { return 1.0 - 0.5 * std::exp(-t / 30.0); }
                                                 : [](double t) { return 1.0 - 0.5 * std::exp(-t / 60.0); });
      const auto d = diagnostics::detect_steady(r.t, r.a, r.b, 10, 0.05);
      steady += d.steady ? 1 : 0;
      const std::span<const double> part(r.a.data() + d.from, r.a.size() - d.from);
      const auto bm = models::batch_means(part, 10);
      unbiased += std::fabs(bm.mean - 1.0) <= 3.0 * bm.std_error ? 1 : 0;
    }
    BOOST_TEST_CONTEXT("relaxation time " << tau) {
      BOOST_TEST_MESSAGE("relaxation time " << tau << ": steady " << steady << " of 20, unbiased " << unbiased);
      BOOST_TEST(steady >= 18);
      BOOST_TEST(unbiased >= 18);
    }
  }
  int drift_steady = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto g = synthetic(seed, [](double t) { return 1.0 + 0.2 * t / 1000.0; });
    drift_steady += diagnostics::detect_steady(g.t, g.a, g.b, 10, 0.05).steady ? 1 : 0;
  }
  BOOST_TEST(drift_steady <= 1);
}

BOOST_AUTO_TEST_SUITE_END()
