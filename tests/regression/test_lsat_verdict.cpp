// When a direct L_sat measurement is a result (validation/drivers/
// lsat_verdict.hpp): only a fit inside the measured range with an error bar
// below its value; runaway fits are undetermined, each with the reason the
// profile gives.
#define BOOST_TEST_MODULE lsat_verdict
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "lsat_verdict.hpp"

namespace v = sedrans::validation;

namespace {
v::LsatFit fit(double l, double err, double x10, double bin = 2.0, double x_max = 580.0, double q_far = 0.3) {
  v::LsatFit f;
  f.ok = true; f.bin = bin; f.x_max = x_max; f.l_sat = l; f.l_err = err; f.x10 = x10; f.q_far = q_far;
  return f;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

BOOST_AUTO_TEST_SUITE(lsat_verdict)

BOOST_AUTO_TEST_CASE(a_constrained_fit_inside_the_domain_is_a_result) {
  BOOST_TEST(v::lsat_undetermined(fit(12.0, 3.0, 1.0)).empty());
}

BOOST_AUTO_TEST_CASE(the_runaway_fits_of_the_full_tier_are_undetermined_with_their_reason) {
  // water: 70.8 +- 117 d, x_10 = 29 d -> unconstrained, the entry-length estimate offered
  const auto w = v::lsat_undetermined(fit(70.8, 117.0, 29.0));
  BOOST_TEST(has(w, "does not constrain"));
  BOOST_TEST(has(w, "276"));  // 29 / 0.105
  // s = 20: 9.6e9 d in a 380 d profile whose flux appears only near its end
  const auto s20 = v::lsat_undetermined(fit(9.6e9, 1e10, 359.5, 2.0, 380.0));
  BOOST_TEST(has(s20, "outside the measured range"));
  BOOST_TEST(has(s20, "has not saturated"));
  // s = 50: 2.3e10 d with the flux saturated in the first 2.5 d bin
  const auto s50 = v::lsat_undetermined(fit(2.3e10, 1e9, 1.25, 2.5, 980.0));
  BOOST_TEST(has(s50, "first bin"));
  BOOST_TEST(has(s50, "L_sat < 11.7 d"));  // 2.5 / 0.2146
}

BOOST_AUTO_TEST_CASE(a_fit_from_x50_on_is_judged_on_its_own_range) {
  // saltation: fitted from x_50 = 400 d of a 975 d profile, so lengths up to 575 d are in range
  auto f = fit(500.0, 100.0, 150.0, 2.5, 975.0);
  f.fit_x0 = 400.0;
  BOOST_TEST(v::lsat_undetermined(f).empty());
  f.l_sat = 600.0;  // inside (0, x_max), outside the fit's (0, x_max - x_50)
  const auto w = v::lsat_undetermined(f);
  BOOST_TEST(has(w, "outside the measured range (0, 575 d fitted from x = 400 d)"));
}

BOOST_AUTO_TEST_CASE(the_first_bin_bound_solves_the_bin_average) {
  const double u = v::first_bin_ten_percent_u();
  BOOST_TEST(1.0 - (1.0 - std::exp(-u)) / u == 0.1, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(u == 0.2146, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(negative_lengths_failed_fits_and_dead_flux_are_undetermined_without_nan_in_the_words) {
  BOOST_TEST(has(v::lsat_undetermined(fit(-4.0, 1.0, 10.0)), "outside"));
  v::LsatFit failed;
  failed.failure = "singular Jacobian";
  BOOST_TEST(has(v::lsat_undetermined(failed), "singular Jacobian"));
  const auto dead = v::lsat_undetermined(fit(1e12, 1e12, NAN, 2.0, 580.0, NAN));
  BOOST_TEST(has(dead, "no transport"));
  BOOST_TEST(!has(dead, "nan"));
  const auto no_entry = v::lsat_undetermined(fit(1e12, 1e12, NAN));
  BOOST_TEST(has(no_entry, "no entry length"));
  BOOST_TEST(!has(no_entry, "nan"));
}

BOOST_AUTO_TEST_CASE(a_flux_that_dies_out_or_is_not_resolved_gives_no_l_sat_whatever_the_fit) {
  auto f = fit(15.7, 0.9, 1.0);  // a good-looking fit of a dead flux
  f.far_first = 0.004; f.far_last = 0.0001; f.q_far_err = 0.0005;
  BOOST_TEST(has(v::lsat_undetermined(f), "died out"));
  f.far_last = 0.003;                 // steady enough
  f.q_far = 0.001;                    // but within 3 standard errors of zero
  BOOST_TEST(has(v::lsat_undetermined(f), "not resolved"));
  f.q_far = 0.3; f.q_far_err = 0.01; f.far_first = 0.31; f.far_last = 0.29;
  BOOST_TEST(v::lsat_undetermined(f).empty());
}

BOOST_AUTO_TEST_SUITE_END()
