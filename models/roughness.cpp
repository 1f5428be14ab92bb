#include "models/roughness.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/domain.hpp"
#include "models/fits.hpp"

namespace sedrans::models {
namespace {

void check_samples(const char* where, std::span<const double> u_star, std::span<const double> z0) {
  if (u_star.size() != z0.size())
    throw std::invalid_argument(std::string(where) + ": u_star and z0 differ in length (" +
                                std::to_string(u_star.size()) + " vs " +
                                std::to_string(z0.size()) + ")");
  if (u_star.size() < 3)
    throw std::invalid_argument(std::string(where) + ": need at least 3 (u_star, z0) samples, got " +
                                std::to_string(u_star.size()));
  for (std::size_t i = 0; i < u_star.size(); ++i) {
    detail::require_positive(where, "u_star", u_star[i]);
    detail::require_positive(where, "z0", z0[i]);
  }
}

FocalPointFit from_line(const LinearFit& line, double kappa) {
  FocalPointFit f{};
  f.ln_h_f = line.intercept;
  f.ln_h_f_err = line.intercept_err;
  f.h_f = std::exp(line.intercept);
  f.h_f_err = f.h_f * line.intercept_err;
  f.u_f = -line.slope / kappa;
  f.u_f_err = line.slope_err / kappa;
  // d H_f / d c0 = H_f, d U_f / d c1 = -1/kappa
  f.cov_h_f_u_f = -f.h_f * line.cov_intercept_slope / kappa;
  f.chi2 = line.chi2;
  f.dof = line.dof;
  f.chi2_dof = line.chi2_dof;
  return f;
}

}  // namespace

FocalPointFit fit_focal_point(std::span<const double> u_star, std::span<const double> z0,
                              double kappa) {
  constexpr const char* where = "fit_focal_point";
  detail::require_positive(where, "kappa", kappa);
  check_samples(where, u_star, z0);
  std::vector<double> x(u_star.size()), y(z0.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 1.0 / u_star[i];
    y[i] = std::log(z0[i]);
  }
  return from_line(fit_linear(x, y), kappa);
}

FocalPointFit fit_focal_point(std::span<const double> u_star, std::span<const double> z0,
                              std::span<const double> sigma_z0, double kappa) {
  constexpr const char* where = "fit_focal_point";
  detail::require_positive(where, "kappa", kappa);
  check_samples(where, u_star, z0);
  if (sigma_z0.size() != z0.size())
    throw std::invalid_argument(std::string(where) + ": sigma_z0 and z0 differ in length");
  std::vector<double> x(u_star.size()), y(z0.size()), sy(z0.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    detail::require_positive(where, "sigma_z0", sigma_z0[i]);
    x[i] = 1.0 / u_star[i];
    y[i] = std::log(z0[i]);
    sy[i] = sigma_z0[i] / z0[i];
  }
  return from_line(fit_linear(x, y, sy), kappa);
}

}  // namespace sedrans::models
