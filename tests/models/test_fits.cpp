// Fits and estimators (models/fits.hpp), checked on synthetic data with
// seeded Gaussian noise: each fit recovers the truth within 3 sigma, and
// its reported sigma agrees with the Monte-Carlo scatter within 1.5x.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "models/fits.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::linspace;
using sedrans::models::test::mean;
using sedrans::models::test::names;
using sedrans::models::test::scatter;

namespace {

constexpr int kReplicas = 300;

// Truth within 3 standard errors of the replica mean, and mean reported
// sigma / scatter within [1/1.5, 1.5].
void check_estimator(const std::vector<double>& values, const std::vector<double>& sigmas,
                     double truth, const char* what) {
  BOOST_TEST_CONTEXT(what) {
    const auto sc = scatter(values);
    BOOST_TEST(std::fabs(sc.mean - truth) < 3.0 * sc.sd / std::sqrt(double(values.size())));
    const double ratio = mean(sigmas) / sc.sd;
    BOOST_TEST_MESSAGE(what << ": replica mean " << sc.mean << " (truth " << truth << "), scatter "
                            << sc.sd << ", mean reported sigma / scatter " << ratio);
    BOOST_TEST(ratio > 1.0 / 1.5);
    BOOST_TEST(ratio < 1.5);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fits)

BOOST_AUTO_TEST_CASE(linear_fit_recovers_slope_and_intercept_within_errors) {
  const double a = 1.5, b = 0.7, sigma = 0.2;
  const std::vector<double> x = linspace(0.0, 5.0, 20);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> y(x.size()), sy(x.size(), sigma);
  std::vector<double> av, ae, bv, be, chi2u, chi2w;
  for (int rep = 0; rep < kReplicas; ++rep) {
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = a + b * x[i] + noise(rng);
    const LinearFit f = fit_linear(x, y);
    if (rep == 0) {
      BOOST_TEST(std::fabs(f.intercept - a) < 3.0 * f.intercept_err);
      BOOST_TEST(std::fabs(f.slope - b) < 3.0 * f.slope_err);
    }
    av.push_back(f.intercept);
    ae.push_back(f.intercept_err);
    bv.push_back(f.slope);
    be.push_back(f.slope_err);
    chi2u.push_back(f.chi2_dof);
    const LinearFit w = fit_linear(x, y, sy);
    BOOST_TEST(w.slope == f.slope, tt::tolerance(1e-10));  // equal weights: same line
    chi2w.push_back(w.chi2_dof);
  }
  check_estimator(av, ae, a, "intercept");
  check_estimator(bv, be, b, "slope");
  BOOST_TEST(mean(chi2u) == sigma * sigma, tt::tolerance(0.1));  // residual variance
  BOOST_TEST(mean(chi2w) == 1.0, tt::tolerance(0.1));
}

BOOST_AUTO_TEST_CASE(exchange_time_fit_recovers_n0_ninf_and_tex_within_errors) {
  // Paper, Fig. figExt: T_ex ~ 70 sqrt(d/g); n_inf/n0 small.
  const double n0 = 1.0, ninf = 0.25, tex = 70.0, sigma = 0.02;
  const std::vector<double> t = linspace(0.0, 300.0, 101);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> y(t.size());
  std::vector<double> n0v, n0e, niv, nie, tv, te, chi2;
  for (int rep = 0; rep < kReplicas; ++rep) {
    for (std::size_t i = 0; i < t.size(); ++i) y[i] = expo_decay_nt(t[i], n0, ninf, tex) + noise(rng);
    const ExpoDecayFit f = fit_expo_decay_nt(t, y);
    if (rep == 0) {
      BOOST_TEST(std::fabs(f.t_ex - tex) < 3.0 * f.t_ex_err);
      BOOST_TEST(std::fabs(f.n0 - n0) < 3.0 * f.n0_err);
      BOOST_TEST(std::fabs(f.n_inf - ninf) < 3.0 * f.n_inf_err);
      BOOST_TEST(f.dof == 98);
    }
    n0v.push_back(f.n0);
    n0e.push_back(f.n0_err);
    niv.push_back(f.n_inf);
    nie.push_back(f.n_inf_err);
    tv.push_back(f.t_ex);
    te.push_back(f.t_ex_err);
    chi2.push_back(f.chi2_dof);
  }
  check_estimator(n0v, n0e, n0, "n0");
  check_estimator(niv, nie, ninf, "n_inf");
  check_estimator(tv, te, tex, "T_ex");
  BOOST_TEST(mean(chi2) == sigma * sigma, tt::tolerance(0.1));
}

BOOST_AUTO_TEST_CASE(exchange_time_fit_accepts_explicit_guess_and_shifted_time_origin) {
  const std::vector<double> t = linspace(10.0, 200.0, 40);
  std::vector<double> y;
  for (double ti : t) y.push_back(expo_decay_nt(ti, 3.0, 1.0, 25.0));
  const ExpoDecayFit f = fit_expo_decay_nt(t, y, ExpoDecayGuess{2.0, 0.5, 10.0});
  BOOST_TEST(f.t_ex == 25.0, tt::tolerance(1e-8));
  BOOST_TEST(f.n0 == 3.0, tt::tolerance(1e-8));
  const ExpoDecayFit g = fit_expo_decay_nt(t, y);
  BOOST_TEST(g.n_inf == 1.0, tt::tolerance(1e-8));
}

BOOST_AUTO_TEST_CASE(threshold_fit_linear_q_recovers_theta_d_within_error) {
  // saltation-like q = K (Theta - Theta_d), Theta_d = 0.004 (paper, air)
  const double theta_d = 0.004, k = 5.0, sigma = 0.002;
  const std::vector<double> theta = linspace(0.006, 0.03, 12);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> q(theta.size()), sq(theta.size(), sigma);
  std::vector<double> tv, te, twv, twe;
  for (int rep = 0; rep < kReplicas; ++rep) {
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = k * (theta[i] - theta_d) + noise(rng);
    const ThresholdFit f = fit_threshold(theta, q, ThresholdFitMethod::linear_q);
    if (rep == 0) BOOST_TEST(std::fabs(f.theta_d - theta_d) < 3.0 * f.theta_d_err);
    tv.push_back(f.theta_d);
    te.push_back(f.theta_d_err);
    const ThresholdFit w = fit_threshold(theta, q, sq, ThresholdFitMethod::linear_q);
    twv.push_back(w.theta_d);
    twe.push_back(w.theta_d_err);
  }
  check_estimator(tv, te, theta_d, "theta_d (unweighted)");
  check_estimator(twv, twe, theta_d, "theta_d (weighted)");
}

BOOST_AUTO_TEST_CASE(threshold_fit_q_two_thirds_recovers_theta_d_for_three_halves_law) {
  // bed-load-like q = A (Theta - Theta_d)^{3/2}, Theta_d = 0.12 (paper, water),
  // 2% noise on q.
  const double theta_d = 0.12, a = 8.0;
  const std::vector<double> theta = linspace(0.2, 0.8, 12);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> q(theta.size()), sq(theta.size());
  std::vector<double> tv, te;
  for (int rep = 0; rep < kReplicas; ++rep) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double qt = a * std::pow(theta[i] - theta_d, 1.5);
      sq[i] = 0.02 * qt;
      q[i] = qt + sq[i] * noise(rng);
    }
    const ThresholdFit f = fit_threshold(theta, q, sq, ThresholdFitMethod::q_two_thirds);
    if (rep == 0) {
      BOOST_TEST(std::fabs(f.theta_d - theta_d) < 3.0 * f.theta_d_err);
      BOOST_TEST(f.line.slope == std::cbrt(a * a), tt::tolerance(0.05));
    }
    tv.push_back(f.theta_d);
    te.push_back(f.theta_d_err);
  }
  check_estimator(tv, te, theta_d, "theta_d (q^2/3)");
  // the linear-in-q extrapolation of the same convex curve overshoots the
  // threshold: the choice of method matters
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = a * std::pow(theta[i] - theta_d, 1.5);
  BOOST_TEST(fit_threshold(theta, q, ThresholdFitMethod::linear_q).theta_d > theta_d + 0.05);
  BOOST_TEST(fit_threshold(theta, q, ThresholdFitMethod::q_two_thirds).theta_d == theta_d,
             tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(transport_layer_of_exponential_profile_has_centre_and_thickness_equal_decay_length) {
  // theta = exp(-z/L) on z >= 0: q = L, z-bar = L, lambda = L (paper: "if
  // the flux profile decreases exponentially, lambda is the characteristic
  // distance").
  const double l = 2.0;
  const std::vector<double> z = linspace(0.0, 40.0 * l, 8001);
  std::vector<double> th;
  for (double zi : z) th.push_back(std::exp(-zi / l));
  const TransportLayer t = transport_layer(z, th);
  BOOST_TEST(t.q_sat == l, tt::tolerance(1e-4));
  BOOST_TEST(t.z_bar == l, tt::tolerance(1e-4));
  BOOST_TEST(t.lambda == l, tt::tolerance(1e-4));
  BOOST_TEST(std::isnan(t.lambda_err));  // no sigma given
}

BOOST_AUTO_TEST_CASE(transport_layer_of_gaussian_profile_has_its_mean_and_sd) {
  const double mu = 1.0, sd = 0.3;
  const std::vector<double> z = linspace(-2.0, 5.0, 3501);
  std::vector<double> th;
  for (double zi : z) th.push_back(std::exp(-0.5 * (zi - mu) * (zi - mu) / (sd * sd)));
  // integrate from z_min = -2 (whole profile): exact moments of the Gaussian
  const TransportLayer t = transport_layer(z, th, -2.0);
  BOOST_TEST(t.z_bar == mu, tt::tolerance(1e-6));
  BOOST_TEST(t.lambda == sd, tt::tolerance(1e-5));
  BOOST_TEST(t.q_sat == sd * std::sqrt(2.0 * M_PI), tt::tolerance(1e-6));
  BOOST_TEST(t.q_total == t.q_sat, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(transport_layer_integrates_from_zero_between_grid_nodes) {
  // grid does not contain z = 0; profile also below 0 (transport inside the
  // bed), which q_total includes and q_sat (from 0) does not.
  const double l = 1.0;
  const std::vector<double> z = linspace(-1.05, 39.95, 4101);  // step 0.01, 0 not a node
  std::vector<double> th;
  for (double zi : z) th.push_back(std::exp(-zi / l));
  const TransportLayer t = transport_layer(z, th);
  BOOST_TEST(t.q_sat == l, tt::tolerance(1e-4));
  BOOST_TEST(t.z_bar == l, tt::tolerance(1e-4));
  BOOST_TEST(t.lambda == l, tt::tolerance(1e-4));
  BOOST_TEST(t.q_total == l * std::exp(1.05), tt::tolerance(1e-4));
}

BOOST_AUTO_TEST_CASE(transport_layer_errors_match_scatter_of_noisy_profiles) {
  // 3% relative noise per node (a binned DEM profile has errors roughly
  // proportional to the local flux density) plus a small floor
  const double l = 1.5;
  const std::vector<double> z = linspace(0.0, 20.0, 101);
  std::vector<double> truth, sg;
  for (double zi : z) {
    truth.push_back(std::exp(-zi / l));
    sg.push_back(0.03 * truth.back() + 1e-5);
  }
  const TransportLayer t0 = transport_layer(z, truth);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> th(z.size());
  std::vector<double> qv, qe, zv, ze, lv, le;
  for (int rep = 0; rep < kReplicas; ++rep) {
    for (std::size_t i = 0; i < z.size(); ++i) th[i] = truth[i] + sg[i] * noise(rng);
    const TransportLayer t = transport_layer(z, th, sg);
    qv.push_back(t.q_sat);
    qe.push_back(t.q_sat_err);
    zv.push_back(t.z_bar);
    ze.push_back(t.z_bar_err);
    lv.push_back(t.lambda);
    le.push_back(t.lambda_err);
  }
  check_estimator(qv, qe, t0.q_sat, "q_sat");
  check_estimator(zv, ze, t0.z_bar, "z_bar");
  check_estimator(lv, le, t0.lambda, "lambda");
}

BOOST_AUTO_TEST_CASE(batch_means_error_matches_scatter_for_correlated_series) {
  // AR(1): x_t = mu + phi (x_{t-1} - mu) + eps; correlation time ~ 1/(1-phi)
  // = 10 samples, batches of 1000. The naive error sd/sqrt(N) is too small by
  // sqrt((1+phi)/(1-phi)) ~ 4.4; batch means must not be.
  const double mu = 3.0, phi = 0.9, s_eps = 0.5;
  const std::size_t n = 20000;
  std::mt19937_64 rng(6);
  std::normal_distribution<double> noise(0.0, s_eps);
  const double s_x = s_eps / std::sqrt(1.0 - phi * phi);
  const double se_exact = s_x * std::sqrt((1.0 + phi) / (1.0 - phi) / double(n));
  std::vector<double> x(n), mv, me;
  for (int rep = 0; rep < kReplicas; ++rep) {
    double v = mu + s_x * noise(rng) / s_eps;  // stationary start
    for (std::size_t i = 0; i < n; ++i) {
      v = mu + phi * (v - mu) + noise(rng);
      x[i] = v;
    }
    const BatchMeans b = batch_means(x, 20);
    if (rep == 0) {
      BOOST_TEST(std::fabs(b.mean - mu) < 3.0 * b.std_error);
      BOOST_TEST(b.batch_size == 1000u);
      BOOST_TEST(b.std_error > 2.0 * s_x / std::sqrt(double(n)));
    }
    mv.push_back(b.mean);
    me.push_back(b.std_error);
  }
  check_estimator(mv, me, mu, "mean");
  BOOST_TEST(mean(me) == se_exact, tt::tolerance(0.15));
}

BOOST_AUTO_TEST_CASE(batch_means_drops_earliest_samples_of_uneven_series) {
  std::vector<double> x = {100.0, 1.0, 2.0, 3.0, 4.0};  // 5 samples, 2 batches of 2
  const BatchMeans b = batch_means(x, 2);
  BOOST_TEST(b.n_used == 4u);
  BOOST_TEST(b.mean == 2.5, tt::tolerance(1e-14));
  BOOST_TEST(b.std_error == 1.0, tt::tolerance(1e-14));  // batch means 1.5, 3.5
}

BOOST_AUTO_TEST_CASE(rejects_bad_inputs_naming_them) {
  const std::vector<double> a = {1, 2, 3}, b = {1, 2}, flat = {2, 2, 2}, dec = {3, 2, 1, 0};
  BOOST_CHECK_EXCEPTION(fit_linear(a, b), std::invalid_argument, names("x and y"));
  BOOST_CHECK_EXCEPTION(fit_linear(flat, a), std::invalid_argument, names("x are equal"));
  BOOST_CHECK_EXCEPTION(fit_linear(a, a, std::vector<double>{1, -1, 1}), std::invalid_argument,
                        names("sigma_y[1]"));
  BOOST_CHECK_EXCEPTION(fit_expo_decay_nt(dec, dec), std::invalid_argument,
                        names("strictly increasing"));
  BOOST_CHECK_EXCEPTION(batch_means(a, 1), std::invalid_argument, names("n_batches"));
  BOOST_CHECK_EXCEPTION(transport_layer(a, a, 5.0), std::invalid_argument, names("z_min"));
  BOOST_CHECK_EXCEPTION(transport_layer(std::vector<double>{0, 1, 2}, std::vector<double>{0, 0, 0}),
                        std::invalid_argument,
                        names("integral of theta"));
  BOOST_CHECK_EXCEPTION(
      fit_threshold(a, std::vector<double>{-1, 1, 2}, ThresholdFitMethod::q_two_thirds),
      std::invalid_argument, names("q[0]"));
  BOOST_CHECK_EXCEPTION(fit_threshold(a, std::vector<double>{3, 2, 1}, ThresholdFitMethod::linear_q),
                        std::runtime_error, names("slope"));
}

BOOST_AUTO_TEST_CASE(mean_err_and_jackknife_of_known_values) {
  const std::vector<double> v = {1.0, 3.0, 5.0, 7.0};
  const auto m = mean_err(v);
  BOOST_TEST(m.mean == 4.0, tt::tolerance(1e-15));
  BOOST_TEST(m.err == std::sqrt(20.0 / 3.0 / 4.0), tt::tolerance(1e-14));
  BOOST_TEST(std::isnan(mean_err(std::vector<double>{2.0}).err));
  // leave-one-out means of v: their jackknife error is the standard error of the mean
  std::vector<double> loo;
  for (std::size_t j = 0; j < v.size(); ++j) loo.push_back((16.0 - v[j]) / 3.0);
  BOOST_TEST(jackknife_err(loo) == m.err, tt::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(leave_one_out_error_is_the_jackknife_of_the_refits_kept_else_the_fits_own) {
  // the estimator the mean: its leave-one-out jackknife is the standard error of the mean
  const std::vector<double> v = {1.0, 3.0, 5.0, 7.0, 4.0};
  double sum = 0;
  for (double x : v) sum += x;
  auto mean_without = [&](std::size_t j) { return (sum - v[j]) / static_cast<double>(v.size() - 1); };
  const auto all = leave_one_out_error(v.size(), mean_without, -1.0);
  BOOST_TEST(all.err == mean_err(v).err, tt::tolerance(1e-13));
  BOOST_TEST((all.source == ErrorSource::jackknife));
  BOOST_TEST(all.kept == v.size());
  BOOST_TEST(all.rejected == 0);
  // refused values and failed refits are left out and counted; the
  // jackknife of the rest is that of their values
  auto refit = [&](std::size_t j) {
    if (j == 1) throw std::runtime_error("refit failed");
    return mean_without(j);
  };
  const auto some = leave_one_out_error(v.size(), refit, -1.0, [](double m) { return m < 4.5; });
  std::vector<double> kept;
  for (std::size_t j = 0; j < v.size(); ++j)
    if (j != 1 && mean_without(j) < 4.5) kept.push_back(mean_without(j));
  BOOST_REQUIRE_EQUAL(kept.size(), 3u);  // (without 7 the mean is 3.25; without 1, 4.75: refused)
  BOOST_TEST(some.kept == 3u);
  BOOST_TEST(some.rejected == 2);
  BOOST_TEST(some.err == jackknife_err(kept), tt::tolerance(1e-14));
  BOOST_TEST((some.source == ErrorSource::jackknife));
  // fewer than 2 kept: the fit's own error, and the source says so
  const auto one = leave_one_out_error(v.size(), refit, 0.25, [](double m) { return m < 3.5; });
  BOOST_TEST(one.kept == 1u);
  BOOST_TEST(one.rejected == 4);
  BOOST_TEST(one.err == 0.25);
  BOOST_TEST((one.source == ErrorSource::fit));
  BOOST_TEST(std::string(error_source_name(one.source)) == "fit");
  BOOST_TEST(std::string(error_source_name(all.source)) == "jackknife");
}

BOOST_AUTO_TEST_CASE(cycle_relaxation_recovers_the_time_of_a_repeated_transient) {
  // x_c(tau) = 1 + 2 exp(-tau/T) with a different offset pattern per cycle
  const double T = 7.5;
  std::vector<double> tau;
  for (int i = 1; i <= 400; ++i) tau.push_back(0.1 * i);
  std::vector<std::vector<double>> cycles;
  for (int c = 0; c < 6; ++c) {
    std::vector<double> x;
    for (std::size_t i = 0; i < tau.size(); ++i)
      x.push_back(1.0 + 2.0 * std::exp(-tau[i] / T) + 0.02 * std::sin(0.37 * static_cast<double>(i) + 1.3 * c));
    cycles.push_back(x);
  }
  const auto f = fit_cycle_relaxation(tau, cycles);
  BOOST_REQUIRE(f.ok);
  BOOST_TEST(f.t == T, tt::tolerance(0.01));
  BOOST_TEST(f.x0 == 3.0, tt::tolerance(0.01));
  BOOST_TEST(f.x_inf == 1.0, tt::tolerance(0.01));
  BOOST_TEST(f.t_err > 0.0);
  BOOST_TEST(std::fabs(f.t - T) < 3.0 * f.t_err + 0.01 * T);
  BOOST_TEST(f.mean.size() == tau.size());
  BOOST_TEST((f.t_err_source == ErrorSource::jackknife));
  BOOST_TEST(f.loo_rejected == 0);
  BOOST_TEST(!fit_cycle_relaxation(tau, {}).ok);
}

BOOST_AUTO_TEST_SUITE_END()
