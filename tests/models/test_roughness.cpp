// Focal-point roughness z0focalpoint and its inverse fit (models/roughness.hpp).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "helpers.hpp"
#include "models/roughness.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::models;
using sedrans::models::test::linspace;
using sedrans::models::test::names;
using sedrans::models::test::scatter;

BOOST_AUTO_TEST_SUITE(roughness)

BOOST_AUTO_TEST_CASE(log_profiles_through_focal_point_for_every_shear_velocity) {
  // u(z) = (u_*/kappa) ln(z/z0) with z0 from z0focalpoint passes through
  // (H_f, U_f) for any u_*: the definition of the focal point.
  const double h_f = 8.0, u_f = 3.0;
  for (double u_star : {0.2, 0.5, 1.0, 3.0}) {
    const double z0 = z0focalpoint(h_f, u_f, u_star);
    BOOST_TEST(u_star / kVonKarman * std::log(h_f / z0) == u_f, tt::tolerance(1e-13));
  }
  BOOST_TEST(z0focalpoint(h_f, u_f, 1e12) == h_f, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(fit_recovers_focal_point_from_noisy_roughness_within_errors) {
  const double h_f = 10.0, u_f = 2.5, sigma_ln = 0.1;
  const std::vector<double> u_star = linspace(0.3, 1.5, 15);
  std::mt19937_64 rng(20121030);
  std::normal_distribution<double> noise(0.0, sigma_ln);
  std::vector<double> hs, us, h_errs, u_errs, chi2w;
  std::vector<double> z0(u_star.size()), sz0(u_star.size());
  for (int rep = 0; rep < 400; ++rep) {
    for (std::size_t i = 0; i < u_star.size(); ++i) {
      z0[i] = z0focalpoint(h_f, u_f, u_star[i]) * std::exp(noise(rng));
      sz0[i] = sigma_ln * z0[i];
    }
    const FocalPointFit f = fit_focal_point(u_star, z0);
    if (rep == 0) {
      BOOST_TEST(std::fabs(f.h_f - h_f) < 3.0 * f.h_f_err);
      BOOST_TEST(std::fabs(f.u_f - u_f) < 3.0 * f.u_f_err);
      BOOST_TEST(f.dof == 13);
    }
    hs.push_back(f.ln_h_f);
    us.push_back(f.u_f);
    h_errs.push_back(f.ln_h_f_err);
    u_errs.push_back(f.u_f_err);
    chi2w.push_back(fit_focal_point(u_star, z0, sz0).chi2_dof);
  }
  const auto sh = scatter(hs), su = scatter(us);
  BOOST_TEST(std::fabs(sh.mean - std::log(h_f)) < 3.0 * sh.sd / std::sqrt(400.0));
  BOOST_TEST(std::fabs(su.mean - u_f) < 3.0 * su.sd / std::sqrt(400.0));
  // reported sigma agrees with the Monte-Carlo scatter within a factor 1.5
  BOOST_TEST(sedrans::models::test::mean(h_errs) / sh.sd == 1.0, tt::tolerance(0.5));
  BOOST_TEST(sedrans::models::test::mean(u_errs) / su.sd == 1.0, tt::tolerance(0.5));
  // weighted fit with the true sigmas: reduced chi2 averages to 1
  BOOST_TEST(sedrans::models::test::mean(chi2w) == 1.0, tt::tolerance(0.1));
}

BOOST_AUTO_TEST_CASE(fit_is_exact_on_noise_free_data) {
  const std::vector<double> u_star = {0.4, 0.6, 0.9, 1.3};
  std::vector<double> z0;
  for (double u : u_star) z0.push_back(z0focalpoint(5.0, 1.7, u));
  const FocalPointFit f = fit_focal_point(u_star, z0);
  BOOST_TEST(f.h_f == 5.0, tt::tolerance(1e-10));
  BOOST_TEST(f.u_f == 1.7, tt::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(rejects_bad_samples_naming_them) {
  const std::vector<double> u = {0.4, 0.6, 0.9}, z_bad = {0.1, -0.2, 0.3}, z = {0.1, 0.2, 0.3};
  BOOST_CHECK_EXCEPTION(fit_focal_point(u, z_bad), std::invalid_argument, names("z0"));
  BOOST_CHECK_EXCEPTION(fit_focal_point(std::vector<double>{0.4, 0.6}, std::vector<double>{1, 2}),
                        std::invalid_argument, names("at least 3"));
  BOOST_CHECK_EXCEPTION(fit_focal_point(u, std::vector<double>{0.1, 0.2}), std::invalid_argument,
                        names("differ in length"));
  BOOST_CHECK_EXCEPTION(z0focalpoint(1.0, 1.0, 0.0), std::invalid_argument, names("u_star"));
  BOOST_CHECK_EXCEPTION(fit_focal_point(u, z, std::vector<double>{0.1, 0.0, 0.1}),
                        std::invalid_argument, names("sigma_z0"));
}

BOOST_AUTO_TEST_SUITE_END()
