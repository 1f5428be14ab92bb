#pragma once
// Fits and estimators used to reduce simulation output to the paper's
// quantities. Every fit returns parameter values with standard errors and a
// goodness-of-fit number. Implementations (GSL) in fits.cpp.
//
//   fit_linear             y = intercept + slope x  (gsl_fit_linear / wlinear)
//   fit_expo_decay_nt      n_t(t) = (n0 - n_inf) exp(-t/T_ex) + n_inf
//                          (ExpoDecaynt, section "Exchange time vs saturation
//                          time"), GSL nonlinear least squares, trust region
//   fit_threshold          Theta_d from extrapolating q_sat(Theta) to zero
//                          (section "Saturated flux"): linear in q, or in
//                          q^{2/3} (bed load, q ~ Theta^{3/2})
//   transport_layer        q_sat = int theta dz, z-bar = (1/q) int z theta dz,
//                          lambda = ((1/q) int (z - z-bar)^2 theta dz)^{1/2}
//                          (section "Transport layer", eq. after figQZ)
//   batch_means            mean and standard error of a correlated series
//   autocorrelation_mean   the same from the integrated autocorrelation time
//                          (Sokal's automatic window, the bias of the
//                          subtracted mean corrected): the transport
//                          diagnostics' error bars
//
// Source: Duran, Andreotti & Claudin (2012), Phys. Fluids 24, 103306.
// Units: whatever the inputs carry (paper: t in sqrt(d/g), z in d, q in
// d sqrt(g d), n in 1/d^2).
// Errors: std::invalid_argument for bad input (names the argument),
// std::runtime_error when a fit fails (singular or not converged).
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sedrans::models {

struct LinearFit {
  double intercept;
  double slope;
  double intercept_err;  // standard errors
  double slope_err;
  double cov_intercept_slope;
  double chi2;      // sum of squared residuals (weighted: sum ((y - f)/sigma)^2)
  int dof;          // points - 2
  double chi2_dof;  // chi2 / dof; unweighted: the residual variance
  bool weighted;
};

// Unweighted: covariance scaled by the residual variance chi2/dof.
// Throws std::invalid_argument for < 3 points, unequal sizes, non-finite
// values, or all x equal.
LinearFit fit_linear(std::span<const double> x, std::span<const double> y);

// Weighted by 1/sigma_y^2: covariance from the weights alone (not rescaled);
// chi2_dof ~ 1 means the sigmas are consistent with the scatter.
// Throws std::invalid_argument also for sigma_y <= 0.
LinearFit fit_linear(std::span<const double> x, std::span<const double> y,
                     std::span<const double> sigma_y);

// ---- ExpoDecaynt ---------------------------------------------------------

struct ExpoDecayGuess {
  double n0;
  double n_inf;
  double t_ex;
};

struct ExpoDecayFit {
  double n0, n0_err;
  double n_inf, n_inf_err;
  double t_ex, t_ex_err;
  Eigen::Matrix3d covariance;  // order (n0, n_inf, t_ex), scaled
  double chi2;       // sum of squared residuals
  int dof;           // points - 3
  double chi2_dof;   // residual variance
  std::size_t iterations;
};

// Least squares fit of ExpoDecaynt (trust region, Levenberg-Marquardt, with
// the analytic Jacobian). Standard errors: sqrt of the diagonal of
// (J^T J)^{-1} * chi2/dof. Without a guess one is taken from the data
// (first value, mean of the last tenth, 1/e crossing).
// Throws std::invalid_argument for < 4 points, unequal sizes, non-finite
// values, t not strictly increasing, or guess.t_ex <= 0;
// std::runtime_error if the solver fails or T_ex comes out <= 0.
ExpoDecayFit fit_expo_decay_nt(std::span<const double> t, std::span<const double> n_t,
                               std::optional<ExpoDecayGuess> guess = std::nullopt);

// Model function of ExpoDecaynt, for plotting and tests.
double expo_decay_nt(double t, double n0, double n_inf, double t_ex);

// ---- dynamic threshold ---------------------------------------------------

enum class ThresholdFitMethod {
  linear_q,      // q = b (Theta - Theta_d): saltation, q ~ Theta (qsatsaltation)
  q_two_thirds,  // q^{2/3} = b (Theta - Theta_d): bed load, q ~ Theta^{3/2}
};

struct ThresholdFit {
  double theta_d;      // zero crossing -intercept/slope of the fitted line
  double theta_d_err;  // by first-order error propagation, incl. covariance
  LinearFit line;      // fit of y (= q or q^{2/3}) against Theta
  ThresholdFitMethod method;
};

// Throws std::invalid_argument as fit_linear; also for q < 0 with
// q_two_thirds, and for a non-positive fitted slope (no zero crossing from
// below) -> std::runtime_error.
ThresholdFit fit_threshold(std::span<const double> theta, std::span<const double> q,
                           ThresholdFitMethod method);

// Weighted by the standard errors of q (propagated to q^{2/3} as
// (2/3) q^{-1/3} sigma_q, which needs q > 0).
ThresholdFit fit_threshold(std::span<const double> theta, std::span<const double> q,
                           std::span<const double> sigma_q, ThresholdFitMethod method);

// ---- transport layer -----------------------------------------------------

struct TransportLayer {
  double q_sat;    // int_{z_min}^{z_max} theta dz (normalises the moments)
  double q_total;  // int over the whole grid (includes z < z_min)
  double z_bar;    // transport-layer centre
  double lambda;   // transport-layer thickness
  // Standard errors by first-order propagation of independent errors
  // sigma_theta of the nodes; NaN when no sigma_theta is given.
  double q_sat_err;
  double z_bar_err;
  double lambda_err;
};

// Trapezoid rule on the given grid, integrals from z_min (paper: z = 0,
// where phi = phi_b/2) to the top of the grid; theta is interpolated
// linearly at z_min if z_min falls between nodes. The moments are
// normalised by the same integral, so lambda is a true standard deviation.
// Throws std::invalid_argument for < 2 points, unequal sizes, non-finite
// values, z not strictly increasing, z_min outside [z.front, z.back), or
// q_sat <= 0 above z_min.
TransportLayer transport_layer(std::span<const double> z, std::span<const double> theta,
                               double z_min = 0.0);

// Same, with independent standard errors sigma_theta (>= 0) of the nodes
// propagated to q_sat, z_bar and lambda (linearised).
TransportLayer transport_layer(std::span<const double> z, std::span<const double> theta,
                               std::span<const double> sigma_theta, double z_min = 0.0);

// ---- batch means ---------------------------------------------------------

struct BatchMeans {
  double mean;          // mean of the samples used
  double std_error;     // sd of the batch means / sqrt(n_batches)
  std::size_t n_batches;
  std::size_t batch_size;
  std::size_t n_used;   // n_batches * batch_size; the earliest samples are dropped
  // Lag-1 autocorrelation of the batch means, sum_k (m_k - m)(m_k+1 - m) /
  // sum_k (m_k - m)^2 (0 when they are all equal): near 0 when the batches
  // are longer than the correlation time, so that the standard error holds;
  // its sd is about 1/sqrt(n_batches) for independent batches.
  double lag1 = 0;
};

// Batch-means estimator of the mean and its standard error for a stationary,
// correlated series (batches must be longer than the correlation time). The
// first (size mod n_batches) samples are discarded: the start of a series is
// the side nearer any transient.
// Throws std::invalid_argument for n_batches < 2, series shorter than
// n_batches, or non-finite samples.
BatchMeans batch_means(std::span<const double> x, std::size_t n_batches = 20);

// ---- independent values ---------------------------------------------------

struct MeanErr {
  double mean = 0, err = 0;
};
// Mean and standard error sqrt(sum (x - m)^2 / ((n - 1) n)) of independent
// values (err NaN below 2 values; both 0 for none).
MeanErr mean_err(std::span<const double> v);
// Jackknife standard error sqrt((n - 1)/n sum (x_j - mean)^2) of an estimator
// from its n leave-one-out values (NaN below 2).
double jackknife_err(std::span<const double> loo);

// ---- jackknife of a refitted estimator --------------------------------------

// Where a reported standard error comes from.
enum class ErrorSource {
  jackknife,  // the jackknife over the leave-one-out refits that were kept
  fit,        // the fit's own standard error: fewer than 2 refits were kept
};
const char* error_source_name(ErrorSource s);  // "jackknife", "fit"

struct LeaveOneOutError {
  double err = std::numeric_limits<double>::quiet_NaN();
  ErrorSource source = ErrorSource::fit;
  std::size_t kept = 0;  // refits whose value entered the jackknife
  int rejected = 0;      // refits that failed (threw) or that `accept` refused
};
// The jackknife error of an estimator fitted to n members (time batches,
// cycles) from its n leave-one-out refits: refit(j) is the estimate without
// member j, and throws when that fit fails; accept(v), when given, refuses a
// value that ran away. The refused and failed ones are left out and counted,
// and the jackknife is taken over those kept (jackknife_err). One rule for
// every such error bar: with at least 2 kept, the jackknife; with fewer, the
// fit's own error fit_err, said by `source`.
LeaveOneOutError leave_one_out_error(std::size_t n, const std::function<double(std::size_t)>& refit, double fit_err,
                                     const std::function<bool(double)>& accept = {});

// ---- a transient repeated in cycles ----------------------------------------

// ExpoDecaynt fitted to the mean over the cycles of a repeated transient
// x_c(tau) (each cycle sampled at the same tau since its start), with the
// error of T from leave_one_out_error over the leave-one-cycle-out fits
// (their failures left out and counted; fewer than 2 left: the fit's own
// error, t_err_source = fit). ok = false (note: why) when the fit of the
// mean fails.
struct CycleRelaxationFit {
  double t = std::numeric_limits<double>::quiet_NaN(), t_err = std::numeric_limits<double>::quiet_NaN();
  double x0 = std::numeric_limits<double>::quiet_NaN(), x_inf = std::numeric_limits<double>::quiet_NaN();
  double chi2_dof = std::numeric_limits<double>::quiet_NaN();
  ErrorSource t_err_source = ErrorSource::fit;
  int loo_rejected = 0;      // leave-one-cycle-out fits that failed
  std::vector<double> mean;  // the mean over the cycles at each tau
  bool ok = false;
  std::string note;
};
CycleRelaxationFit fit_cycle_relaxation(std::span<const double> tau, const std::vector<std::vector<double>>& cycles);

// ---- integrated autocorrelation time ---------------------------------------

struct AutocorrelationMean {
  double mean = 0;       // of all the samples
  double std_error = 0;  // sqrt(var of the mean) = sqrt(2 tau_int variance / N)
  double variance = 0;   // of one sample, corrected for the subtracted mean
  double tau_int = 0;    // integrated autocorrelation time [samples], 1/2 + sum_t rho(t)
  double n_eff = 0;      // effective independent samples, N / (2 tau_int)
  // Degrees of freedom of the error estimate, N / (2M + 1): the relative
  // variance of tau_int (and of std_error^2) is 2 (2M + 1)/N (Sokal 1997,
  // eq. 3.19), that of a chi^2 of nu degrees of freedom over nu is 2/nu; a
  // 95 % interval is mean +- t_{0.975, dof} std_error.
  double dof = 0;
  std::size_t window = 0;     // the lags summed, M
  bool window_found = false;  // M >= c tau_int was reached below the largest window N/2;
                              // false: the series is too short for its own error bar
                              // (the one given, at M = N/2, is then most likely too small)
};

// Mean and standard error of a stationary correlated series x_1 .. x_N from
// its autocovariance (Sokal 1997, "Monte Carlo methods in statistical
// mechanics", sec. 3; Madras & Sokal 1988): with the sample autocovariances
// g(t) = (1/N) sum_i (x_i - m)(x_{i+t} - m) and the window M,
//   var(m) = [g(0) + 2 sum_{t=1..M} g(t)] / (N - K_M),
//   K_M = (2M + 1) - M (M + 1)/N,
// where K_M corrects the bias of the sample mean m: E g(t) = (1 - t/N)
// (C(t) - var(m)) for the true autocovariance C, so the plain sum (divided
// by N) falls short by var(m) K_M / N, a large part when M is not small
// against N (a run a few tens of correlation times long). The window is the
// smallest M with M >= c tau_int(M), tau_int = N var(m) / (2 var(x)) (the
// automatic window; c = 5 for a nearly exponential autocorrelation: the
// truncated tail e^-5 of it). The autocovariance comes from an FFT.
// Throws std::invalid_argument for fewer than 4 samples, c <= 0 or
// non-finite samples.
AutocorrelationMean autocorrelation_mean(std::span<const double> x, double c = 5.0);

}  // namespace sedrans::models
