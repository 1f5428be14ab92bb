// q(x) downstream of a zero-flux inflow and its L_sat fit
// (diagnostics/inflow.hpp): the flux equation dq/dx = (q_sat - q)/L_sat of
// the paper's section "Saturation length and time", whose solution from
// q(0) = 0 is q_sat (1 - exp(-x/L_sat)), fitted back from synthetic batch
// profiles with known L_sat.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "diagnostics/inflow.hpp"

using namespace sedrans;
namespace tt = boost::test_tools;

namespace {

// `batches` profiles of q_sat (1 - exp(-(x - x_a)/L)) for x > x_a (0 before),
// at bin centres, each with a deterministic +-noise pattern that differs
// between batches and averages to zero over them.
std::vector<std::vector<double>> synthetic(double q_sat, double l, double x_a, double bin, std::size_t nbins,
                                           int batches, double noise) {
  std::vector<std::vector<double>> qb(static_cast<std::size_t>(batches), std::vector<double>(nbins));
  for (int b = 0; b < batches; ++b)
    for (std::size_t k = 0; k < nbins; ++k) {
      const double x = (static_cast<double>(k) + 0.5) * bin;
      const double clean = x > x_a ? q_sat * (1.0 - std::exp(-(x - x_a) / l)) : 0.0;
      const double sign = ((b + static_cast<int>(k)) % 2 == 0 ? 1.0 : -1.0);
      qb[static_cast<std::size_t>(b)][k] = clean + sign * noise * q_sat * std::sin(1.0 + 0.7 * b + 0.3 * static_cast<double>(k));
    }
  return qb;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(inflow_profile)

BOOST_AUTO_TEST_CASE(profile_is_the_batch_mean_with_its_standard_error) {
  const auto p = diagnostics::make_inflow_profile({{1.0, 2.0}, {3.0, 2.0}, {5.0, 2.0}, {7.0, 2.0}}, 2.0);
  BOOST_TEST(p.x == (std::vector<double>{1.0, 3.0}), tt::per_element());
  BOOST_TEST(p.q[0] == 4.0, tt::tolerance(1e-15));
  // values 1, 3, 5, 7: sample sd sqrt(20/3), standard error sqrt(20/3)/2
  BOOST_TEST(p.q_err[0] == std::sqrt(20.0 / 3.0) / 2.0, tt::tolerance(1e-14));
  BOOST_TEST(p.q_err[1] == 0.0);
}

BOOST_AUTO_TEST_CASE(fit_recovers_the_saturation_length_of_a_relaxation_from_zero_flux) {
  const double l = 12.0, q_sat = 0.6, bin = 2.0;
  const auto p = diagnostics::make_inflow_profile(synthetic(q_sat, l, 0.0, bin, 90, 8, 0.02), bin);
  const auto f = diagnostics::fit_lsat_profile(p, false);
  BOOST_REQUIRE(f.ok);
  BOOST_TEST(f.l_err > 0.0);
  BOOST_TEST(std::fabs(f.l_sat - l) < 3.0 * f.l_err + 1e-9);
  BOOST_TEST(f.l_sat == l, tt::tolerance(0.03));
  BOOST_TEST(f.q_sat == q_sat, tt::tolerance(0.02));
  BOOST_TEST(std::fabs(f.q0) < 0.05 * q_sat);
  BOOST_TEST(f.q_far == q_sat, tt::tolerance(0.02));
  BOOST_TEST(f.x_max == 180.0, tt::tolerance(1e-12));
  // entry lengths of q_sat (1 - exp(-x/L)): x_10 = L ln(10/9) = 0.105 L,
  // x_50 = L ln 2 = 0.69 L, to within a bin (the first bin centre above)
  BOOST_TEST(f.x10 >= l * std::log(10.0 / 9.0));
  BOOST_TEST(f.x10 < l * std::log(10.0 / 9.0) + bin);
  BOOST_TEST(f.x50 >= l * std::log(2.0));
  BOOST_TEST(f.x50 < l * std::log(2.0) + bin);
  BOOST_TEST(f.fit_x0 == 0.0);
  BOOST_TEST(f.loo_rejected == 0);
  BOOST_TEST((f.l_err_source == models::ErrorSource::jackknife));
}

BOOST_AUTO_TEST_CASE(l_sat_error_falls_back_to_the_fits_own_visibly_when_the_jackknife_has_too_few_fits) {
  // two batches: one a relaxation with L = 12 d, the other a flux growing
  // linearly over the whole range (no saturation within it). Their mean
  // relaxes and is fitted; left out of the jackknife is the ramp's own fit,
  // whose length runs beyond the range: one leave-one-out fit is kept, too
  // few for a jackknife, so l_err is the fit's own error, and says so.
  const double l = 12.0, q_sat = 0.6, bin = 2.0;
  auto qb = synthetic(q_sat, l, 0.0, bin, 60, 2, 0.0);
  for (std::size_t k = 0; k < qb[1].size(); ++k) qb[1][k] = 1e-3 * (static_cast<double>(k) + 0.5) * bin;
  const auto f = diagnostics::fit_lsat_profile(diagnostics::make_inflow_profile(qb, bin), false);
  BOOST_REQUIRE(f.ok);
  BOOST_TEST(f.loo_rejected == 1);
  BOOST_TEST((f.l_err_source == models::ErrorSource::fit));
  BOOST_TEST(std::isfinite(f.l_err));
  BOOST_TEST(f.l_err > 0.0);
}

BOOST_AUTO_TEST_CASE(batches_shorter_than_two_autocorrelation_times_are_flagged_as_correlated) {
  // AR(1) samples x_i = rho x_{i-1} + sqrt(1 - rho^2) xi_i, rho = exp(-dt/T):
  // tau_int = dt (1 + rho)/(2 (1 - rho)) (1.0 sqrt(d/g) for T = 1, dt = 0.05)
  const double dt = 0.05, T = 1.0, rho = std::exp(-dt / T);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> xi(0.0, 1.0);
  std::vector<double> t, x;
  double v = xi(rng);
  for (int i = 0; i < 200000; ++i) {
    v = rho * v + std::sqrt(1.0 - rho * rho) * xi(rng);
    t.push_back(dt * i);
    x.push_back(v);
  }
  const double tau = dt * 0.5 * (1.0 + rho) / (1.0 - rho);
  // the estimate's relative sd is sqrt(2 (2M + 1)/N) = 4.5 % at the window
  // M ~ 5 tau_int/dt = 100 samples (Sokal 1997, eq. 3.19): 15 % is 3.3 sd
  const auto c = diagnostics::batch_correlation(t, x, 10.0 * tau);
  BOOST_TEST(c.window_found);
  BOOST_TEST(c.tau_int == tau, tt::tolerance(0.15));
  BOOST_TEST(!c.correlated);
  BOOST_TEST(c.batch_length == 10.0 * tau);
  BOOST_TEST(diagnostics::batch_correlation(t, x, 1.5 * tau).correlated);
  // a drift (a series far shorter than its correlation) has no window: it
  // is flagged whatever the batch
  const std::vector<double> ts(t.begin(), t.begin() + 200);
  std::vector<double> xs;
  for (double ti : ts) xs.push_back(ti);
  const auto s = diagnostics::batch_correlation(ts, xs, 100.0);
  BOOST_TEST(!s.window_found);
  BOOST_TEST(s.correlated);
  BOOST_TEST(diagnostics::batch_correlation({0.0, 1.0}, {1.0, 2.0}, 1.0).correlated);
}

BOOST_AUTO_TEST_CASE(fit_from_x50_measures_the_approach_to_saturation_after_a_delayed_start) {
  // a flux that starts only at x_a (the splash avalanche's delay, idealised):
  // the whole-profile fit is biased, the fit from x_50 on measures L
  const double l = 40.0, q_sat = 0.02, x_a = 60.0, bin = 2.0;
  const auto p = diagnostics::make_inflow_profile(synthetic(q_sat, l, x_a, bin, 300, 8, 0.01), bin);
  const auto tail = diagnostics::fit_lsat_profile(p, true);
  BOOST_REQUIRE(tail.ok);
  BOOST_TEST(tail.fit_x0 == tail.x50);
  BOOST_TEST(tail.x50 > x_a + l * std::log(2.0) - 1e-9);
  BOOST_TEST(tail.l_sat == l, tt::tolerance(0.05));
  const auto whole = diagnostics::fit_lsat_profile(p, false);
  BOOST_TEST(whole.fit_x0 == 0.0);
  BOOST_TEST(std::fabs(whole.l_sat - l) > std::fabs(tail.l_sat - l));
}

BOOST_AUTO_TEST_CASE(far_field_quarters_show_a_flux_that_died_out) {
  auto qb = synthetic(0.5, 5.0, 0.0, 2.0, 50, 8, 0.0);
  for (int b = 4; b < 8; ++b)
    for (auto& q : qb[static_cast<std::size_t>(b)]) q *= 0.1;
  const auto f = diagnostics::fit_lsat_profile(diagnostics::make_inflow_profile(qb, 2.0), false);
  // the mean over the downstream half (bins 25 to 49) of 0.5 (1 - exp(-x/5))
  double far = 0;
  for (int k = 25; k < 50; ++k) far += 0.5 * (1.0 - std::exp(-(k + 0.5) * 2.0 / 5.0)) / 25.0;
  BOOST_TEST(f.far_first == far, tt::tolerance(1e-12));
  BOOST_TEST(f.far_last == 0.1 * far, tt::tolerance(1e-12));
  BOOST_TEST(f.q_far_err > 0.0);
}

BOOST_AUTO_TEST_CASE(scour_is_the_deepest_drop_near_the_strip) {
  const std::vector<double> x = {2.5, 7.5, 12.5, 17.5, 22.5, 27.5, 32.5, 37.5};
  const std::vector<double> before(8, 10.0);
  std::vector<double> after = before;
  after[1] = 9.2;   // within 3 L_sat = 30 d
  after[6] = 8.0;   // beyond: not the scour, part of the far field
  const auto s = diagnostics::bed_scour(x, before, after, 10.0);
  BOOST_TEST(s.scour == 0.8, tt::tolerance(1e-12));
  BOOST_TEST(s.far_change == -0.5, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()
