// Transport diagnostics from the paper's definitions (defqsatnum, defnumn,
// defnumup): identities on a bed whose grains are given known velocities.
#include <boost/test/unit_test.hpp>

#include <algorithm>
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

BOOST_AUTO_TEST_CASE(steady_part_starts_after_four_tau_int) {
  // A relaxation from half the final value on the fluctuations' own time
  // (tau = 20, AR(1) noise with tau = 20, sd 0.02) over a run of 250: the
  // first candidate start (0.1 T = 25) can pass the steadiness tests with
  // the transient still at 29 % of its amplitude; the steady part begins at
  // >= 4 tau_int (~80), and the means of the parts so chosen are unbiased
  // against the truth within their error bars over 40 replicas, while
  // those from 0.1 T are low.
  int late = 0;
  double z_guard = 0, z_early = 0, start = 0;
  const int reps = 40;
  for (unsigned seed = 1; seed <= static_cast<unsigned>(reps); ++seed) {
    std::mt19937_64 rng(5000 + seed);
    std::normal_distribution<double> xi(0.0, 1.0);
    const double dt = 0.05, tau = 20.0, rho = std::exp(-dt / tau), kick = std::sqrt(1.0 - rho * rho) * 0.02;
    std::vector<double> t, qa, qb;
    double na = 0.02 * xi(rng), nb = 0.02 * xi(rng);
    for (int k = 1; k <= 5000; ++k) {
      na = rho * na + kick * xi(rng);
      nb = rho * nb + kick * xi(rng);
      t.push_back(dt * k);
      const double m = 1.0 - 0.5 * std::exp(-dt * k / tau);
      qa.push_back(m + na);
      qb.push_back(m + nb);
    }
    const auto d = diagnostics::detect_steady(t, qa, qb, 10, 0.05);
    const auto e = diagnostics::steady_estimate(t, qa, d.from, 10);
    // (the guard's tau_int is measured on the part the tests passed, with a
    // scatter of ~30 %, and moves nothing where the transient left in that
    // part hides the window: 3 true correlation times on average)
    if (d.steady) late += t[d.from] >= 2.0 * tau ? 1 : 0;
    start += t[d.from] / reps;
    z_guard += (e.value - 1.0) / e.error / reps;
    const auto i10 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), 25.0) - t.begin());
    const auto e10 = diagnostics::steady_estimate(t, qa, i10, 10);
    z_early += (e10.value - 1.0) / e10.error / reps;
  }
  BOOST_TEST_MESSAGE("transient on the fluctuations' time: start >= 2 tau in " << late << " of " << reps << ", mean start " << start
                     << "; mean z from the steady start " << z_guard << ", from 0.1 T " << z_early);
  BOOST_TEST(late >= reps / 2);
  BOOST_TEST(start >= 3.0 * 20.0);
  // the mean z of unbiased parts is 0 +- 1/sqrt(40) = 0.16
  BOOST_TEST(std::fabs(z_guard) < 0.5);
  BOOST_TEST(z_early < -0.5);
}

// Stop at the error asked for (transport.target_rel_error): the runner's
// rule (diagnostics::target_reached at the looks of target_check_times)
// applied to the synthetic series above. The error of the mean of AR(1)
// noise (sd 0.02, correlation time 5) over a length T is 0.02 sqrt(2 x 5 / T):
// 0.4 % is reached near T = 250, so most runs stop between min (200) and
// max (1000).
namespace {
struct Stopped {
  double t_stop = 0, value = 0, error = 0;
  bool met = false;
};
// The estimate of finish() (detect_steady, steady_estimate) on [0, T].
Stopped estimate_at(const Series& s, double T) {
  const auto n = static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), T + 1e-9) - s.t.begin());
  const std::vector<double> t(s.t.begin(), s.t.begin() + static_cast<long>(n)), a(s.a.begin(), s.a.begin() + static_cast<long>(n)),
      b(s.b.begin(), s.b.begin() + static_cast<long>(n));
  const auto d = diagnostics::detect_steady(t, a, b, 10, 0.05);
  const auto e = diagnostics::steady_estimate(t, a, d.from, 10);
  return {T, e.value, e.error, false};
}
Stopped adaptive_stop(const Series& s, double target, double t_min, double t_max) {
  const auto looks = diagnostics::target_check_times(t_min, t_max);
  for (std::size_t k = 1; k < looks.size(); ++k)
    if (diagnostics::target_reached(s.t, s.a, s.b, {{"q_sat", &s.a}}, 10, 0.05, target, looks[k] + 1e-9, looks[k - 1] + 1e-9)) {
      auto r = estimate_at(s, looks[k]);
      r.met = true;
      return r;
    }
  return estimate_at(s, t_max);
}
struct Ensemble {
  double bias = 0, se = 0, sd = 0, err = 0, t_stop = 0;
  int covered = 0, met = 0, n = 0;
};
// 200 seeds; truth 1. `fixed_length` > 0: every run that long instead.
Ensemble ensemble(double amplitude, double fixed_length) {
  Ensemble e;
  double sum = 0, sum2 = 0;
  e.n = 200;
  for (int k = 1; k <= e.n; ++k) {
    const double amp = amplitude;
    const auto s = synthetic(1000u + static_cast<unsigned>(k), amp == 0.0 ? [](double) { return 1.0; }
                                                                        : [](double t) { return 1.0 - 0.5 * std::exp(-t / 30.0); });
    const auto r = fixed_length > 0 ? estimate_at(s, fixed_length) : adaptive_stop(s, 0.004, 200.0, 1000.0);
    sum += r.value;
    sum2 += r.value * r.value;
    e.err += r.error;
    e.t_stop += r.t_stop;
    e.met += r.met ? 1 : 0;
    e.covered += std::fabs(r.value - 1.0) <= 2.0 * r.error ? 1 : 0;
  }
  const double mean = sum / e.n;
  e.bias = mean - 1.0;
  e.sd = std::sqrt((sum2 / e.n - mean * mean) * e.n / (e.n - 1.0));
  e.se = e.sd / std::sqrt(static_cast<double>(e.n));
  e.err /= e.n;
  e.t_stop /= e.n;
  return e;
}
}  // namespace

BOOST_AUTO_TEST_CASE(target_checks_are_geometric_between_min_and_max) {
  const auto c = diagnostics::target_check_times(200.0, 1000.0);
  BOOST_TEST(c.size() == 8u);  // 200 x 1.25^k < 1000: k = 0..7
  BOOST_TEST(c.front() == 200.0);
  for (std::size_t k = 1; k < c.size(); ++k) BOOST_TEST(c[k] / c[k - 1] == 1.25, tt::tolerance(1e-12));
  BOOST_TEST(c.back() < 1000.0);
  BOOST_TEST(diagnostics::target_check_times(100.0, 100.0).empty());
}

BOOST_AUTO_TEST_CASE(precision_is_the_relative_error_of_the_steady_part) {
  const auto s = synthetic(7, [](double) { return 1.0; });
  const auto d = diagnostics::detect_steady(s.t, s.a, s.b, 10, 0.05);
  const auto e = diagnostics::steady_estimate(s.t, s.a, d.from, 10);
  const auto p = diagnostics::steady_precision(s.t, s.a, s.b, {{"q_sat", &s.a}, {"n", &s.b}}, 10, 0.05, 1.0);
  BOOST_TEST(p.steady == d.steady);
  BOOST_TEST(p.t_steady == s.t[d.from]);
  BOOST_TEST(p.worst_rel_error >= e.error / e.value * (1 - 1e-12));
  // the estimate is models::autocorrelation_mean of the steady part, tau_int in time units
  const auto ac = models::autocorrelation_mean(std::span<const double>(s.a.data() + d.from, s.a.size() - d.from));
  BOOST_TEST(e.error == ac.std_error);
  BOOST_TEST(e.tau_int == ac.tau_int * 0.05, tt::tolerance(1e-9));
  // the series' correlation time, within three of its statistical errors
  // sqrt(2 (2M + 1)/N) (Sokal 1997, eq. 3.19; ~30 % here)
  const double rel = std::sqrt(2.0 * (2.0 * static_cast<double>(ac.window) + 1.0) / static_cast<double>(s.a.size() - d.from));
  BOOST_TEST(e.tau_int == 5.0, tt::tolerance(3.0 * rel));
  BOOST_TEST(e.window_found);
  BOOST_TEST(p.met == (d.steady && !p.window_not_found));
  // the expected error of a mean of AR(1) noise: sd sqrt(2 tau / T) (tau << T)
  const double T = s.t.back() - p.t_steady;
  BOOST_TEST(p.worst_rel_error == 0.02 * std::sqrt(2.0 * 5.0 / T), tt::tolerance(0.6));
  // the series up to t_end: as if it ended there
  const auto half = diagnostics::steady_precision(s.t, s.a, s.b, {{"q_sat", &s.a}}, 10, 0.05, 1.0, 500.0);
  const std::vector<double> t(s.t.begin(), s.t.begin() + 10000), a(s.a.begin(), s.a.begin() + 10000),
      b(s.b.begin(), s.b.begin() + 10000);
  const auto cut = diagnostics::steady_precision(t, a, b, {{"q_sat", &a}}, 10, 0.05, 1.0);
  BOOST_TEST(half.worst_rel_error == cut.worst_rel_error);
  BOOST_TEST(half.t_steady == cut.t_steady);
  // a target below the error is not met; a drift is never met
  BOOST_TEST(!diagnostics::steady_precision(s.t, s.a, s.b, {{"q_sat", &s.a}}, 10, 0.05, 0.1 * p.worst_rel_error).met);
  const auto g = synthetic(7, [](double t) { return 1.0 + 0.2 * t / 1000.0; });
  BOOST_TEST(!diagnostics::steady_precision(g.t, g.a, g.b, {{"q_sat", &g.a}}, 10, 0.05, 1.0).met);
}

BOOST_AUTO_TEST_CASE(batch_means_lag1_is_near_zero_for_long_batches_and_large_for_short) {
  // AR(1) with a correlation time of 100 samples: batches of 2000 samples
  // are nearly independent; batches of 20 samples are not.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> xi(0.0, 1.0);
  const double rho = std::exp(-1.0 / 100.0);
  std::vector<double> x(20000);
  double a = 0;
  for (auto& v : x) v = a = rho * a + std::sqrt(1 - rho * rho) * xi(rng);
  const auto longb = models::batch_means(x, 10), shortb = models::batch_means(x, 1000);
  BOOST_TEST_MESSAGE("lag-1 of the batch means: 10 batches " << longb.lag1 << ", 1000 batches " << shortb.lag1);
  BOOST_TEST(std::fabs(longb.lag1) < 0.7);  // sd ~ 1/sqrt(10)
  BOOST_TEST(shortb.lag1 > 0.5);           // ~ rho^20 smoothed over the batch: ~0.8
  const std::vector<double> flat(20, 1.0);
  BOOST_TEST(models::batch_means(flat, 10).lag1 == 0.0);
}

BOOST_AUTO_TEST_CASE(adaptive_stop_selects_no_lucky_batches_on_a_stationary_series) {
  // No transient: any bias or loss of coverage is the stopping rule's own.
  // The ensemble mean lies within 3 standard errors of the truth and well
  // inside one run's error bar; |estimate - 1| <= 2 error bars in >= 85 %
  // of the runs (t with 9 degrees of freedom: 92.4 % nominal; fixed runs of
  // the same length reach ~90 %: batches of 4-5 correlation times make the
  // batch-means error a little small), and the spread is within 1.5 times
  // the mean error bar.
  const auto a = ensemble(0.0, 0.0);
  const auto f = ensemble(0.0, std::round(a.t_stop));
  BOOST_TEST_MESSAGE("stationary, target 0.4 %: met " << a.met << " of " << a.n << ", mean stop " << a.t_stop
                     << "; bias " << a.bias << " +- " << a.se << ", error bar " << a.err << ", sd " << a.sd << ", covered "
                     << a.covered << "; fixed runs of that length: bias " << f.bias << ", error bar " << f.err << ", sd "
                     << f.sd << ", covered " << f.covered);
  BOOST_TEST(a.met >= a.n * 9 / 10);
  BOOST_TEST(a.t_stop < 500.0);  // the target saves most of the maximum length
  BOOST_TEST(std::fabs(a.bias) <= 3.0 * a.se);
  BOOST_TEST(std::fabs(a.bias) <= 0.25 * a.err);
  BOOST_TEST(a.covered >= a.n * 85 / 100);
  BOOST_TEST(a.sd / a.err < 1.5);
}

BOOST_AUTO_TEST_CASE(adaptive_stop_after_a_transient_is_no_more_biased_than_a_fixed_run_of_its_length) {
  // Relaxation from half the final value on time 30: detect_steady on a run
  // of a few hundred leaves part of the transient in the average (its tests
  // resolve a deviation of the first fifth only at a few of its error bars),
  // the same at fixed length. The adaptive run, which stops only once the
  // steady state is detected at two looks, is no more biased than fixed
  // runs of its mean length, and long fixed runs (T = 1000) are nearly
  // unbiased.
  const auto a = ensemble(0.5, 0.0);
  const auto f = ensemble(0.5, std::round(a.t_stop));
  const auto l = ensemble(0.5, 1000.0);
  BOOST_TEST_MESSAGE("transient, target 0.4 %: mean stop " << a.t_stop << ", bias " << a.bias << " +- " << a.se
                     << " (error bar " << a.err << ", covered " << a.covered << "); fixed runs of that length: bias "
                     << f.bias << " +- " << f.se << " (covered " << f.covered << "); T = 1000: bias " << l.bias << " +- "
                     << l.se);
  BOOST_TEST(std::fabs(a.bias) <= std::fabs(f.bias) + 2.0 * std::hypot(a.se, f.se));
  BOOST_TEST(std::fabs(l.bias) <= 0.25 * l.err);
}

BOOST_AUTO_TEST_SUITE_END()
