#include "models/fits.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/domain.hpp"
#include "models/gsl_scope.hpp"

namespace sedrans::models {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void bad(const char* where, const std::string& what) {
  throw std::invalid_argument(std::string(where) + ": " + what);
}

void check_same_size(const char* where, const char* a, std::size_t na, const char* b,
                     std::size_t nb) {
  if (na != nb)
    bad(where, std::string(a) + " and " + b + " differ in length (" + std::to_string(na) +
                   " vs " + std::to_string(nb) + ")");
}

void check_min_size(const char* where, const char* a, std::size_t n, std::size_t min) {
  if (n < min)
    bad(where, std::string("need at least ") + std::to_string(min) + " values of " + a + ", got " +
                   std::to_string(n));
}

void check_finite(const char* where, const char* name, std::span<const double> v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      bad(where, std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(v[i]) +
                     " is not finite");
}

void check_strictly_increasing(const char* where, const char* name, std::span<const double> v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      bad(where, std::string(name) + " must be strictly increasing, but " + name + "[" +
                     std::to_string(i) + "] = " + std::to_string(v[i]) + " <= " + name + "[" +
                     std::to_string(i - 1) + "] = " + std::to_string(v[i - 1]));
}

void check_x_spread(const char* where, const char* name, std::span<const double> x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (!(*hi > *lo)) bad(where, std::string("all values of ") + name + " are equal: no slope");
}

}  // namespace

// ---- linear ---------------------------------------------------------------

LinearFit fit_linear(std::span<const double> x, std::span<const double> y) {
  constexpr const char* where = "fit_linear";
  check_same_size(where, "x", x.size(), "y", y.size());
  check_min_size(where, "x", x.size(), 3);
  check_finite(where, "x", x);
  check_finite(where, "y", y);
  check_x_spread(where, "x", x);
  detail::GslErrorsOff guard;
  LinearFit f{};
  double c00, c01, c11, sumsq;
  if (gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &c00, &c01, &c11,
                     &sumsq) != GSL_SUCCESS)
    throw std::runtime_error("fit_linear: gsl_fit_linear failed");
  // gsl_fit_linear estimates the covariance from the residual variance.
  f.intercept_err = std::sqrt(c00);
  f.slope_err = std::sqrt(c11);
  f.cov_intercept_slope = c01;
  f.chi2 = sumsq;
  f.dof = static_cast<int>(x.size()) - 2;
  f.chi2_dof = sumsq / f.dof;
  f.weighted = false;
  return f;
}

LinearFit fit_linear(std::span<const double> x, std::span<const double> y,
                     std::span<const double> sigma_y) {
  constexpr const char* where = "fit_linear";
  check_same_size(where, "x", x.size(), "y", y.size());
  check_same_size(where, "y", y.size(), "sigma_y", sigma_y.size());
  check_min_size(where, "x", x.size(), 3);
  check_finite(where, "x", x);
  check_finite(where, "y", y);
  check_x_spread(where, "x", x);
  std::vector<double> w(sigma_y.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!(sigma_y[i] > 0.0) || !std::isfinite(sigma_y[i]))
      bad(where, "sigma_y[" + std::to_string(i) + "] = " + std::to_string(sigma_y[i]) +
                     " is out of range (0, inf)");
    w[i] = 1.0 / (sigma_y[i] * sigma_y[i]);
  }
  detail::GslErrorsOff guard;
  LinearFit f{};
  double c00, c01, c11, chisq;
  if (gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope,
                      &c00, &c01, &c11, &chisq) != GSL_SUCCESS)
    throw std::runtime_error("fit_linear: gsl_fit_wlinear failed");
  f.intercept_err = std::sqrt(c00);
  f.slope_err = std::sqrt(c11);
  f.cov_intercept_slope = c01;
  f.chi2 = chisq;
  f.dof = static_cast<int>(x.size()) - 2;
  f.chi2_dof = chisq / f.dof;
  f.weighted = true;
  return f;
}

// ---- ExpoDecaynt -----------------------------------------------------------

double expo_decay_nt(double t, double n0, double n_inf, double t_ex) {
  detail::require_positive("expo_decay_nt", "t_ex", t_ex);
  return (n0 - n_inf) * std::exp(-t / t_ex) + n_inf;
}

namespace {

struct ExpoData {
  std::span<const double> t;
  std::span<const double> y;
};

int expo_f(const gsl_vector* p, void* data, gsl_vector* f) {
  const auto* d = static_cast<const ExpoData*>(data);
  const double n0 = gsl_vector_get(p, 0), ninf = gsl_vector_get(p, 1), tex = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < d->t.size(); ++i)
    gsl_vector_set(f, i, (n0 - ninf) * std::exp(-d->t[i] / tex) + ninf - d->y[i]);
  return GSL_SUCCESS;
}

int expo_df(const gsl_vector* p, void* data, gsl_matrix* j) {
  const auto* d = static_cast<const ExpoData*>(data);
  const double n0 = gsl_vector_get(p, 0), ninf = gsl_vector_get(p, 1), tex = gsl_vector_get(p, 2);
  for (std::size_t i = 0; i < d->t.size(); ++i) {
    const double e = std::exp(-d->t[i] / tex);
    gsl_matrix_set(j, i, 0, e);
    gsl_matrix_set(j, i, 1, 1.0 - e);
    gsl_matrix_set(j, i, 2, (n0 - ninf) * e * d->t[i] / (tex * tex));
  }
  return GSL_SUCCESS;
}

ExpoDecayGuess guess_from_data(std::span<const double> t, std::span<const double> y) {
  const std::size_t n = t.size();
  const std::size_t tail = std::max<std::size_t>(1, n / 10);
  const double ninf = std::accumulate(y.end() - static_cast<std::ptrdiff_t>(tail), y.end(), 0.0) /
                      static_cast<double>(tail);
  const double target = ninf + (y[0] - ninf) / std::exp(1.0);
  double tex = 0.5 * (t[n - 1] - t[0]);
  for (std::size_t i = 1; i < n; ++i) {
    if ((y[i] - target) * (y[0] - target) <= 0.0) {
      if (t[i] > t[0]) tex = t[i] - t[0];
      break;
    }
  }
  // value of the model at t = 0 given the value y[0] at t[0]
  const double n0 = ninf + (y[0] - ninf) * std::exp(t[0] / tex);
  return {n0, ninf, tex};
}

}  // namespace

ExpoDecayFit fit_expo_decay_nt(std::span<const double> t, std::span<const double> n_t,
                               std::optional<ExpoDecayGuess> guess) {
  constexpr const char* where = "fit_expo_decay_nt";
  check_same_size(where, "t", t.size(), "n_t", n_t.size());
  check_min_size(where, "t", t.size(), 4);
  check_finite(where, "t", t);
  check_finite(where, "n_t", n_t);
  check_strictly_increasing(where, "t", t);
  const ExpoDecayGuess g = guess ? *guess : guess_from_data(t, n_t);
  detail::require_positive(where, "guess.t_ex", g.t_ex);
  detail::require_finite(where, "guess.n0", g.n0);
  detail::require_finite(where, "guess.n_inf", g.n_inf);

  detail::GslErrorsOff guard;
  const std::size_t n = t.size(), np = 3;
  ExpoData data{t, n_t};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = &expo_f;
  fdf.df = &expo_df;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = gsl_multifit_nlinear_trs_lm;
  std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)> ws(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, np),
      &gsl_multifit_nlinear_free);
  if (!ws) throw std::runtime_error("fit_expo_decay_nt: cannot allocate GSL workspace");
  double x0[3] = {g.n0, g.n_inf, g.t_ex};
  gsl_vector_view xv = gsl_vector_view_array(x0, np);
  if (gsl_multifit_nlinear_init(&xv.vector, &fdf, ws.get()) != GSL_SUCCESS)
    throw std::runtime_error("fit_expo_decay_nt: solver initialisation failed");
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 0.0, nullptr, nullptr, &info,
                                                 ws.get());
  if (status != GSL_SUCCESS)
    throw std::runtime_error(std::string("fit_expo_decay_nt: trust-region solver failed: ") +
                             gsl_strerror(status));
  const gsl_vector* x = gsl_multifit_nlinear_position(ws.get());
  const gsl_vector* r = gsl_multifit_nlinear_residual(ws.get());
  const gsl_matrix* jac = gsl_multifit_nlinear_jac(ws.get());
  // (J^T J)^-1 from a column-pivoted QR of J (J P = Q R, so J^T J = P R^T R
  // P^T): no normal equations formed, whose condition number would be that
  // of J squared.
  using RowMajorX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajorX, 0, Eigen::OuterStride<>> J(jac->data, static_cast<Eigen::Index>(jac->size1),
                                                               static_cast<Eigen::Index>(jac->size2),
                                                               Eigen::OuterStride<>(static_cast<Eigen::Index>(jac->tda)));
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  if (qr.rank() < static_cast<Eigen::Index>(np))
    throw std::runtime_error("fit_expo_decay_nt: covariance (J^T J)^-1 failed: the Jacobian has rank " +
                             std::to_string(qr.rank()) + " < 3");
  const Eigen::Matrix3d r_qr = qr.matrixR().topLeftCorner<3, 3>().triangularView<Eigen::Upper>();
  const Eigen::Matrix3d r_inv = r_qr.triangularView<Eigen::Upper>().solve(Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d cov = qr.colsPermutation() * (r_inv * r_inv.transpose()) * qr.colsPermutation().transpose();
  double chi2 = 0.0;
  gsl_blas_ddot(r, r, &chi2);

  ExpoDecayFit f{};
  f.n0 = gsl_vector_get(x, 0);
  f.n_inf = gsl_vector_get(x, 1);
  f.t_ex = gsl_vector_get(x, 2);
  if (!(f.t_ex > 0.0) || !std::isfinite(f.t_ex))
    throw std::runtime_error("fit_expo_decay_nt: fitted T_ex = " + std::to_string(f.t_ex) +
                             " is not positive");
  f.chi2 = chi2;
  f.dof = static_cast<int>(n) - 3;
  f.chi2_dof = chi2 / f.dof;
  f.covariance = cov * f.chi2_dof;
  f.n0_err = std::sqrt(f.covariance(0, 0));
  f.n_inf_err = std::sqrt(f.covariance(1, 1));
  f.t_ex_err = std::sqrt(f.covariance(2, 2));
  f.iterations = gsl_multifit_nlinear_niter(ws.get());
  return f;
}

// ---- threshold -------------------------------------------------------------

namespace {

ThresholdFit threshold_from_line(const LinearFit& line, ThresholdFitMethod method) {
  if (!(line.slope > 0.0))
    throw std::runtime_error("fit_threshold: fitted slope " + std::to_string(line.slope) +
                             " is not positive, so q does not rise from a threshold");
  ThresholdFit f{};
  f.line = line;
  f.method = method;
  const double a = line.intercept, b = line.slope;
  f.theta_d = -a / b;
  // theta_d = -a/b: d/da = -1/b, d/db = a/b^2
  const double var = line.intercept_err * line.intercept_err / (b * b) +
                     a * a * line.slope_err * line.slope_err / (b * b * b * b) -
                     2.0 * a * line.cov_intercept_slope / (b * b * b);
  f.theta_d_err = std::sqrt(std::max(var, 0.0));
  return f;
}

std::vector<double> transform_q(std::span<const double> q, ThresholdFitMethod method) {
  std::vector<double> y(q.begin(), q.end());
  if (method == ThresholdFitMethod::q_two_thirds) {
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (!(q[i] >= 0.0))
        bad("fit_threshold", "q[" + std::to_string(i) + "] = " + std::to_string(q[i]) +
                                 " is out of range [0, inf) for method q_two_thirds");
      y[i] = std::cbrt(q[i] * q[i]);
    }
  }
  return y;
}

}  // namespace

ThresholdFit fit_threshold(std::span<const double> theta, std::span<const double> q,
                           ThresholdFitMethod method) {
  check_same_size("fit_threshold", "theta", theta.size(), "q", q.size());
  check_finite("fit_threshold", "q", q);
  const std::vector<double> y = transform_q(q, method);
  return threshold_from_line(fit_linear(theta, y), method);
}

ThresholdFit fit_threshold(std::span<const double> theta, std::span<const double> q,
                           std::span<const double> sigma_q, ThresholdFitMethod method) {
  check_same_size("fit_threshold", "theta", theta.size(), "q", q.size());
  check_same_size("fit_threshold", "q", q.size(), "sigma_q", sigma_q.size());
  check_finite("fit_threshold", "q", q);
  const std::vector<double> y = transform_q(q, method);
  std::vector<double> sy(sigma_q.begin(), sigma_q.end());
  if (method == ThresholdFitMethod::q_two_thirds) {
    for (std::size_t i = 0; i < sy.size(); ++i) {
      if (!(q[i] > 0.0))
        bad("fit_threshold", "q[" + std::to_string(i) + "] = " + std::to_string(q[i]) +
                                 " is out of range (0, inf) for a weighted q_two_thirds fit");
      sy[i] = 2.0 / 3.0 / std::cbrt(q[i]) * sigma_q[i];
    }
  }
  return threshold_from_line(fit_linear(theta, y, sy), method);
}

// ---- transport layer -------------------------------------------------------

namespace {

TransportLayer transport_layer_impl(std::span<const double> z, std::span<const double> theta,
                                    const double* sigma, double z_min) {
  constexpr const char* where = "transport_layer";
  check_same_size(where, "z", z.size(), "theta", theta.size());
  check_min_size(where, "z", z.size(), 2);
  check_finite(where, "z", z);
  check_finite(where, "theta", theta);
  check_strictly_increasing(where, "z", z);
  if (!(z_min >= z.front() && z_min < z.back()))
    bad(where, "z_min = " + std::to_string(z_min) + " is out of range [" +
                   std::to_string(z.front()) + ", " + std::to_string(z.back()) +
                   ") (the grid must reach above z_min)");
  const std::size_t n = z.size();

  TransportLayer out{};
  out.q_total = 0.0;
  for (std::size_t i = 1; i < n; ++i)
    out.q_total += 0.5 * (theta[i] + theta[i - 1]) * (z[i] - z[i - 1]);

  // Nodes of the integration from z_min: an interpolated node at z_min (a
  // linear combination of two grid values), then the grid nodes above it.
  struct Node {
    double z;
    double th;
    std::size_t i0, i1;  // grid indices the value depends on
    double c0, c1;       // and their coefficients
  };
  std::vector<Node> nodes;
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(z.begin(), z.end(), z_min) - z.begin());  // first z > z_min, k >= 1
  if (z[k - 1] == z_min) {
    nodes.push_back({z_min, theta[k - 1], k - 1, k - 1, 1.0, 0.0});
  } else {
    const double a = (z_min - z[k - 1]) / (z[k] - z[k - 1]);
    nodes.push_back({z_min, (1.0 - a) * theta[k - 1] + a * theta[k], k - 1, k, 1.0 - a, a});
  }
  for (std::size_t i = k; i < n; ++i) nodes.push_back({z[i], theta[i], i, i, 1.0, 0.0});
  // trapezoid weights
  std::vector<double> w(nodes.size(), 0.0);
  for (std::size_t j = 1; j < nodes.size(); ++j) {
    const double h = nodes[j].z - nodes[j - 1].z;
    w[j - 1] += 0.5 * h;
    w[j] += 0.5 * h;
  }
  double q = 0.0, m1 = 0.0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    q += w[j] * nodes[j].th;
    m1 += w[j] * nodes[j].z * nodes[j].th;
  }
  if (!(q > 0.0))
    bad(where, "integral of theta above z_min is " + std::to_string(q) +
                   ", must be > 0 to define z_bar and lambda");
  const double zb = m1 / q;
  double m2 = 0.0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double dz = nodes[j].z - zb;
    m2 += w[j] * dz * dz * nodes[j].th;
  }
  const double l2 = m2 / q;
  if (!(l2 >= 0.0))
    bad(where, "second moment of theta about z_bar is negative (" + std::to_string(l2) +
                   "): theta must be >= 0");
  out.q_sat = q;
  out.z_bar = zb;
  out.lambda = std::sqrt(l2);
  out.q_sat_err = out.z_bar_err = out.lambda_err = kNaN;
  if (sigma != nullptr) {
    // Linear sensitivities to each grid value theta_i. With the same weights
    // for all moments, sum_j w_j (z_j - z_bar) th_j = 0, so d(lambda^2)
    // has no z_bar term.
    std::vector<double> dq(n, 0.0), dz(n, 0.0), dl2(n, 0.0);
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      const double e = nodes[j].z - zb;
      const std::size_t idx[2] = {nodes[j].i0, nodes[j].i1};
      const double c[2] = {nodes[j].c0, nodes[j].c1};
      for (int m = 0; m < 2; ++m) {
        dq[idx[m]] += w[j] * c[m];
        dz[idx[m]] += w[j] * c[m] * e / q;
        dl2[idx[m]] += w[j] * c[m] * (e * e - l2) / q;
      }
    }
    double vq = 0.0, vz = 0.0, vl2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s2 = sigma[i] * sigma[i];
      vq += dq[i] * dq[i] * s2;
      vz += dz[i] * dz[i] * s2;
      vl2 += dl2[i] * dl2[i] * s2;
    }
    out.q_sat_err = std::sqrt(vq);
    out.z_bar_err = std::sqrt(vz);
    out.lambda_err = out.lambda > 0.0 ? std::sqrt(vl2) / (2.0 * out.lambda) : kNaN;
  }
  return out;
}

}  // namespace

TransportLayer transport_layer(std::span<const double> z, std::span<const double> theta,
                               double z_min) {
  return transport_layer_impl(z, theta, nullptr, z_min);
}

TransportLayer transport_layer(std::span<const double> z, std::span<const double> theta,
                               std::span<const double> sigma_theta, double z_min) {
  check_same_size("transport_layer", "theta", theta.size(), "sigma_theta", sigma_theta.size());
  for (std::size_t i = 0; i < sigma_theta.size(); ++i)
    if (!(sigma_theta[i] >= 0.0) || !std::isfinite(sigma_theta[i]))
      bad("transport_layer", "sigma_theta[" + std::to_string(i) + "] = " +
                                 std::to_string(sigma_theta[i]) + " is out of range [0, inf)");
  return transport_layer_impl(z, theta, sigma_theta.data(), z_min);
}

// ---- batch means -----------------------------------------------------------

BatchMeans batch_means(std::span<const double> x, std::size_t n_batches) {
  constexpr const char* where = "batch_means";
  if (n_batches < 2)
    bad(where, "n_batches = " + std::to_string(n_batches) + " is out of range [2, size of x]");
  if (x.size() < n_batches)
    bad(where, "series of " + std::to_string(x.size()) + " samples is shorter than n_batches = " +
                   std::to_string(n_batches));
  check_finite(where, "x", x);
  BatchMeans b{};
  b.n_batches = n_batches;
  b.batch_size = x.size() / n_batches;
  b.n_used = b.batch_size * n_batches;
  const std::size_t skip = x.size() - b.n_used;
  std::vector<double> means(n_batches, 0.0);
  for (std::size_t k = 0; k < n_batches; ++k) {
    const auto first = x.begin() + static_cast<std::ptrdiff_t>(skip + k * b.batch_size);
    means[k] = std::accumulate(first, first + static_cast<std::ptrdiff_t>(b.batch_size), 0.0) /
               static_cast<double>(b.batch_size);
  }
  b.mean = std::accumulate(means.begin(), means.end(), 0.0) / static_cast<double>(n_batches);
  double ss = 0.0;
  for (double m : means) ss += (m - b.mean) * (m - b.mean);
  b.std_error = std::sqrt(ss / static_cast<double>(n_batches - 1) / static_cast<double>(n_batches));
  double c1 = 0.0;
  for (std::size_t k = 0; k + 1 < n_batches; ++k) c1 += (means[k] - b.mean) * (means[k + 1] - b.mean);
  b.lag1 = ss > 0.0 ? c1 / ss : 0.0;
  return b;
}

MeanErr mean_err(std::span<const double> v) {
  MeanErr r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  if (v.size() < 2) {
    r.err = kNaN;
    return r;
  }
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.err = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return r;
}

double jackknife_err(std::span<const double> loo) {
  const double n = static_cast<double>(loo.size());
  if (loo.size() < 2) return kNaN;
  double m = 0;
  for (double x : loo) m += x;
  m /= n;
  double ss = 0;
  for (double x : loo) ss += (x - m) * (x - m);
  return std::sqrt((n - 1.0) / n * ss);
}

const char* error_source_name(ErrorSource s) { return s == ErrorSource::jackknife ? "jackknife" : "fit"; }

LeaveOneOutError leave_one_out_error(std::size_t n, const std::function<double(std::size_t)>& refit, double fit_err,
                                     const std::function<bool(double)>& accept) {
  LeaveOneOutError r;
  std::vector<double> loo;
  for (std::size_t j = 0; j < n; ++j) {
    try {
      const double v = refit(j);
      if (!accept || accept(v)) loo.push_back(v);
      else ++r.rejected;
    } catch (const std::exception&) {
      ++r.rejected;
    }
  }
  r.kept = loo.size();
  if (loo.size() >= 2) {
    r.err = jackknife_err(loo);
    r.source = ErrorSource::jackknife;
  } else {
    r.err = fit_err;
  }
  return r;
}

namespace {
// The mean over the cycles, leaving out cycle `skip` (none: skip = size).
std::vector<double> cycle_mean(const std::vector<std::vector<double>>& c, std::size_t skip) {
  std::vector<double> m(c.front().size(), 0.0);
  double k = 0;
  for (std::size_t j = 0; j < c.size(); ++j) {
    if (j == skip) continue;
    for (std::size_t i = 0; i < m.size(); ++i) m[i] += c[j][i];
    k += 1;
  }
  for (auto& x : m) x /= k;
  return m;
}
}  // namespace

CycleRelaxationFit fit_cycle_relaxation(std::span<const double> tau, const std::vector<std::vector<double>>& cycles) {
  CycleRelaxationFit r;
  if (cycles.empty()) {
    r.note = "no cycles";
    return r;
  }
  r.mean = cycle_mean(cycles, cycles.size());
  try {
    const auto f = fit_expo_decay_nt(tau, r.mean);
    r.t = f.t_ex;
    r.x0 = f.n0;
    r.x_inf = f.n_inf;
    r.chi2_dof = f.chi2_dof;
    const auto e = leave_one_out_error(
        cycles.size(),
        [&](std::size_t j) {
          return fit_expo_decay_nt(tau, cycle_mean(cycles, j), ExpoDecayGuess{f.n0, f.n_inf, f.t_ex}).t_ex;
        },
        f.t_ex_err);
    r.t_err = e.err;
    r.t_err_source = e.source;
    r.loo_rejected = e.rejected;
    r.ok = true;
  } catch (const std::exception& e) {
    r.note = e.what();
  }
  return r;
}

// ---- integrated autocorrelation time --------------------------------------

AutocorrelationMean autocorrelation_mean(std::span<const double> x, double c) {
  constexpr const char* where = "autocorrelation_mean";
  if (x.size() < 4) bad(where, "series of " + std::to_string(x.size()) + " samples: at least 4 are needed");
  if (!(c > 0.0) || !std::isfinite(c)) bad(where, "c = " + std::to_string(c) + " is out of range (0, inf)");
  check_finite(where, "x", x);
  const std::size_t n = x.size();
  const double nd = static_cast<double>(n);
  AutocorrelationMean r;
  r.mean = std::accumulate(x.begin(), x.end(), 0.0) / nd;
  // autocovariance by FFT, zero-padded to a power of two >= 2N (no wrap-around)
  std::size_t m = 1;
  while (m < 2 * n) m <<= 1;
  std::vector<double> y(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] - r.mean;
  gsl_fft_real_radix2_transform(y.data(), 1, m);
  // half-complex order: y[0] = Re_0, y[k] = Re_k, y[m-k] = Im_k, y[m/2] = Re_{m/2}
  y[0] *= y[0];
  y[m / 2] *= y[m / 2];
  for (std::size_t k = 1; k < m / 2; ++k) {
    y[k] = y[k] * y[k] + y[m - k] * y[m - k];
    y[m - k] = 0.0;
  }
  gsl_fft_halfcomplex_radix2_inverse(y.data(), 1, m);  // y[t] = sum_i d_i d_{i+t}
  const double g0 = y[0] / nd;
  if (!(g0 > 0.0)) {  // a constant series
    r.variance = 0.0;
    r.tau_int = 0.5;
    r.n_eff = nd;
    r.dof = nd;
    r.window_found = true;
    return r;
  }
  const std::size_t m_max = n / 2;
  double s = g0, var_mean = g0 / nd, tau = 0.5;
  std::size_t w = 0;
  for (std::size_t lag = 1; lag <= m_max; ++lag) {
    s += 2.0 * y[lag] / nd;
    const double ld = static_cast<double>(lag);
    const double k_m = (2.0 * ld + 1.0) - ld * (ld + 1.0) / nd;
    var_mean = std::max(s, 0.0) / (nd - k_m);
    tau = nd * var_mean / (2.0 * (g0 + var_mean));
    w = lag;
    if (ld >= c * tau) {
      r.window_found = true;
      break;
    }
  }
  r.window = w;
  r.dof = nd / (2.0 * static_cast<double>(w) + 1.0);
  r.variance = g0 + var_mean;
  r.tau_int = tau;
  r.std_error = std::sqrt(var_mean);
  r.n_eff = tau > 0.0 ? nd / (2.0 * tau) : nd;
  return r;
}

}  // namespace sedrans::models
