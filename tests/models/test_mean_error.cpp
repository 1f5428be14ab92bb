// The standard error of the mean of a correlated series (models::
// autocorrelation_mean, the transport diagnostics' error bars) on synthetic
// series whose variance of the mean is known in closed form: white noise,
// AR(1) with a known correlation time, two AR(1) components of different
// times, and a slow drift. Each ensemble test also runs the batch-means
// estimator it replaces (10 batches, as the transport runs used) and shows
// that it fails where the runs of the drivers are: a steady part 5-10
// integrated autocorrelation times long.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gsl/gsl_cdf.h>

#include "helpers.hpp"
#include "models/fits.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::names;

namespace {

// AR(1) x_i = rho x_{i-1} + sqrt(1 - rho^2) xi_i with rho = exp(-1/tau),
// unit variance, stationary start.
struct Ar1 {
  double rho;
  double x = 0;
  explicit Ar1(double tau) : rho(tau > 0 ? std::exp(-1.0 / tau) : 0.0) {}
  double next(std::mt19937_64& rng) {
    std::normal_distribution<double> xi(0.0, 1.0);
    x = rho * x + std::sqrt(1.0 - rho * rho) * xi(rng);
    return x;
  }
  void start(std::mt19937_64& rng) {
    std::normal_distribution<double> xi(0.0, 1.0);
    x = xi(rng);
  }
};

// Variance of the mean of N samples of unit-variance AR(1):
// (1/N) [(1 + rho)/(1 - rho) - 2 rho (1 - rho^N) / (N (1 - rho)^2)].
double ar1_var_mean(double tau, std::size_t n) {
  const double r = std::exp(-1.0 / tau), nd = static_cast<double>(n);
  return ((1.0 + r) / (1.0 - r) - 2.0 * r * (1.0 - std::pow(r, nd)) / (nd * (1.0 - r) * (1.0 - r))) / nd;
}
// Its integrated autocorrelation time 1/2 + sum_{t>=1} rho^t.
double ar1_tau_int(double tau) {
  const double r = std::exp(-1.0 / tau);
  return 0.5 * (1.0 + r) / (1.0 - r);
}

std::vector<double> ar1_series(std::mt19937_64& rng, double tau, std::size_t n) {
  Ar1 a(tau);
  a.start(rng);
  std::vector<double> x(n);
  for (auto& v : x) v = a.next(rng);
  return x;
}

struct EnsembleStats {
  double var_ratio_new = 0, var_ratio_old = 0;  // mean reported se^2 / exact variance of the mean
  // fraction with |mean - truth| <= t se: t_{0.975, dof} (autocorrelation),
  // t_{0.975, 9} (10 batch means)
  double cover_new = 0, cover_old = 0;
  double window_found = 0;
};

// Replicas of an AR(1) series of N = n_over_2tau x 2 tau_int samples, truth 0.
EnsembleStats ar1_ensemble(double tau, double n_over_2tau, int replicas, unsigned seed) {
  const auto n = static_cast<std::size_t>(std::round(n_over_2tau * 2.0 * ar1_tau_int(tau)));
  const double exact = ar1_var_mean(tau, n);
  std::mt19937_64 rng(seed);
  EnsembleStats e;
  for (int k = 0; k < replicas; ++k) {
    const auto x = ar1_series(rng, tau, n);
    const auto a = autocorrelation_mean(x);
    const auto b = batch_means(x, 10);
    e.var_ratio_new += a.std_error * a.std_error / exact;
    e.var_ratio_old += b.std_error * b.std_error / exact;
    e.cover_new += std::fabs(a.mean) <= gsl_cdf_tdist_Pinv(0.975, a.dof) * a.std_error ? 1 : 0;
    e.cover_old += std::fabs(b.mean) <= gsl_cdf_tdist_Pinv(0.975, 9.0) * b.std_error ? 1 : 0;
    e.window_found += a.window_found ? 1 : 0;
  }
  for (double* v : {&e.var_ratio_new, &e.var_ratio_old, &e.cover_new, &e.cover_old, &e.window_found}) *v /= replicas;
  return e;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(mean_error)

BOOST_AUTO_TEST_CASE(white_noise_has_tau_int_one_half_and_the_naive_error) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> xi(2.0, 0.5);
  std::vector<double> x(20000);
  for (auto& v : x) v = xi(rng);
  const auto a = autocorrelation_mean(x);
  BOOST_TEST(a.window_found);
  BOOST_TEST(a.tau_int == 0.5, tt::tolerance(0.1));
  BOOST_TEST(a.variance == 0.25, tt::tolerance(0.03));
  BOOST_TEST(a.std_error == 0.5 / std::sqrt(20000.0), tt::tolerance(0.1));
  BOOST_TEST(a.n_eff == 20000.0, tt::tolerance(0.2));
  BOOST_TEST(std::fabs(a.mean - 2.0) <= 3.0 * a.std_error);
}

BOOST_AUTO_TEST_CASE(ar1_tau_int_and_error_of_a_long_series_are_the_closed_forms) {
  // tau = 20 samples, N = 2000 tau: tau_int within its statistical error,
  // sqrt(2 (2M + 1)/N) tau_int (Sokal 1997, eq. 3.19), here ~10 %.
  std::mt19937_64 rng(12);
  const double tau = 20.0;
  const std::size_t n = 40000;
  const auto x = ar1_series(rng, tau, n);
  const auto a = autocorrelation_mean(x);
  const double rel = std::sqrt(2.0 * (2.0 * static_cast<double>(a.window) + 1.0) / static_cast<double>(n));
  BOOST_TEST_MESSAGE("AR(1) tau 20: tau_int " << a.tau_int << " (exact " << ar1_tau_int(tau) << ", +- " << 100 * rel
                                              << " %), window " << a.window << ", se " << a.std_error << " (exact "
                                              << std::sqrt(ar1_var_mean(tau, n)) << ")");
  BOOST_TEST(a.window_found);
  BOOST_TEST(a.tau_int == ar1_tau_int(tau), tt::tolerance(2.0 * rel));
  BOOST_TEST(a.std_error == std::sqrt(ar1_var_mean(tau, n)), tt::tolerance(rel));
  BOOST_TEST(a.window >= 5u * static_cast<std::size_t>(a.tau_int));
}

BOOST_AUTO_TEST_CASE(short_runs_get_an_honest_variance_of_the_mean_where_batch_means_fail) {
  // The drivers' runs: a steady part 5-10 integrated autocorrelation times
  // 2 tau_int long (the quick tier's water runs). 1000 replicas each: the
  // mean reported variance of the mean against the closed form must be at
  // least 0.9 of it (not too small: honest) and at most 1.5 (the estimator
  // is conservative there: the window is a sizeable part of the series).
  // The replica scatter of the ratio gives its standard error, ~0.03. The
  // batch means of 10 batches (batches of 1-2 tau_int) fail the lower bound
  // and the coverage.
  for (double len : {5.0, 10.0}) {
    const auto e = ar1_ensemble(20.0, len, 1000, 100u + static_cast<unsigned>(len));
    BOOST_TEST_CONTEXT("N = " << len << " x 2 tau_int") {
      BOOST_TEST_MESSAGE("N = " << len << " x 2 tau_int: <se^2>/var(mean): autocorrelation " << e.var_ratio_new
                                << ", 10 batch means " << e.var_ratio_old  << "; the 95 % t interval covers " << e.cover_new << " and "
                                << e.cover_old << "; window found " << e.window_found);
      BOOST_TEST(e.var_ratio_new >= 0.9);
      BOOST_TEST(e.var_ratio_new <= 1.5);
      BOOST_TEST(e.var_ratio_old < 0.9);  // the old estimator fails the honesty bound
      // and its 95 % t intervals cover within three binomial sd of 0.95
      // (the conservative variance offsets the heavy tails of few dof);
      // the batch means' do not
      const double band = 3.0 * std::sqrt(0.95 * 0.05 / 1000.0);
      BOOST_TEST(std::fabs(e.cover_new - 0.95) <= band);
      BOOST_TEST(std::fabs(e.cover_old - 0.95) > band);
    }
  }
}

BOOST_AUTO_TEST_CASE(intervals_of_long_runs_cover_at_their_nominal_rate) {
  // N = 100 x 2 tau_int: the 95 % interval mean +- t_{0.975, dof} se
  // (dof ~ 20 here: the error estimate's own scatter) covers the truth in
  // 95 % of 2000 replicas within three binomial standard deviations
  // (sqrt(0.95 x 0.05 / 2000) = 0.5 %). Batch means of 10 batches at 10 x
  // 2 tau_int (batches of 2 tau_int), with their t_{0.975, 9}, fall outside
  // the band.
  const int reps = 2000;
  const double band = 3.0 * std::sqrt(0.95 * 0.05 / reps);
  const auto e = ar1_ensemble(20.0, 100.0, reps, 200u);
  const auto s = ar1_ensemble(20.0, 10.0, reps, 201u);
  BOOST_TEST_MESSAGE("N = 100 x 2 tau_int: covered " << e.cover_new << " (batch means " << e.cover_old
                                                     << "); N = 10 x 2 tau_int, batch means: " << s.cover_old
                                                     << "; band 0.95 +- " << band);
  BOOST_TEST(std::fabs(e.cover_new - 0.95) <= band);
  BOOST_TEST(e.window_found >= 0.99);
  BOOST_TEST(std::fabs(s.cover_old - 0.95) > band);
}

BOOST_AUTO_TEST_CASE(a_slow_component_under_a_fast_one_is_seen) {
  // The flux of a bed-load run: a fast part (grain hops) over a slow one (the
  // relaxation of n): 30 % of the variance with tau = 1 sample, 70 % with
  // tau = 30; N = 6000. Variance of the mean: the sum of the two closed
  // forms. 400 replicas.
  std::mt19937_64 rng(300);
  const std::size_t n = 6000;
  const double exact = 0.3 * ar1_var_mean(1.0, n) + 0.7 * ar1_var_mean(30.0, n);
  double ratio = 0;
  const int reps = 400;
  for (int k = 0; k < reps; ++k) {
    const auto f = ar1_series(rng, 1.0, n), g = ar1_series(rng, 30.0, n);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::sqrt(0.3) * f[i] + std::sqrt(0.7) * g[i];
    const auto a = autocorrelation_mean(x);
    ratio += a.std_error * a.std_error / exact / reps;
  }
  BOOST_TEST_MESSAGE("two components: <se^2>/var(mean) " << ratio);
  BOOST_TEST(ratio == 1.0, tt::tolerance(0.1));
}

BOOST_AUTO_TEST_CASE(a_drift_leaves_no_window_and_a_large_error) {
  // A linear drift of +-2 standard deviations over 100 tau_int under AR(1)
  // noise: the autocorrelation does not decay, the window is not found in
  // most replicas, and the error bar grows beyond the stationary one.
  std::mt19937_64 rng(400);
  const double tau = 20.0;
  const std::size_t n = 4000;
  int found = 0;
  double ratio = 0;
  const int reps = 200;
  for (int k = 0; k < reps; ++k) {
    auto x = ar1_series(rng, tau, n);
    for (std::size_t i = 0; i < n; ++i) x[i] += -2.0 + 4.0 * static_cast<double>(i) / static_cast<double>(n - 1);
    const auto a = autocorrelation_mean(x);
    found += a.window_found ? 1 : 0;
    ratio += a.std_error / std::sqrt(ar1_var_mean(tau, n)) / reps;
  }
  BOOST_TEST_MESSAGE("drift: window found in " << found << " of " << reps << ", se / stationary se " << ratio);
  BOOST_TEST(found <= reps / 4);
  BOOST_TEST(ratio > 2.0);
}

BOOST_AUTO_TEST_CASE(constant_series_and_bad_input) {
  const std::vector<double> flat(50, 3.0);
  const auto a = autocorrelation_mean(flat);
  BOOST_TEST(a.mean == 3.0);
  BOOST_TEST(a.std_error == 0.0);
  BOOST_TEST(a.window_found);
  BOOST_CHECK_EXCEPTION(autocorrelation_mean(std::vector<double>{1, 2, 3}), std::invalid_argument, names("at least 4"));
  BOOST_CHECK_EXCEPTION(autocorrelation_mean(flat, 0.0), std::invalid_argument, names("c = "));
  BOOST_CHECK_EXCEPTION(autocorrelation_mean(std::vector<double>{1, 2, NAN, 4}), std::invalid_argument, names("x"));
}

BOOST_AUTO_TEST_SUITE_END()
