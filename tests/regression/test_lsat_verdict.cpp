// When a direct L_sat measurement is a result (validation/drivers/
// lsat_verdict.hpp): only a fit inside the measured range with an error bar
// below its value; runaway fits are undetermined, each with the reason the
// profile gives.
#define BOOST_TEST_MODULE lsat_verdict
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "lsat_verdict.hpp"
#include "scene/inflow_run.hpp"
#include "transport_sweep.hpp"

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

// The scalars of an [inflow] run's summary.json come back as they were
// written (scene::write_inflow_summary / read_inflow_summary), through the
// file and the reader validate_saturation uses: every value, a failed fit's
// reason, and a NaN (null in the file) as NaN; a missing count is refused by name.
BOOST_AUTO_TEST_CASE(inflow_summary_round_trips_through_summary_json) {
  sedrans::scene::InflowSummary in;
  in.below_base = 3; in.kicked = 0; in.fixed = 412; in.caught = 1234; in.caught_volume = 1234.5678;
  in.feeder_max_lift = 0.75; in.feeder_mean_lift = 1.0 / 3.0; in.fluid_segments = 20; in.bins = 87;
  auto& f = in.fit;
  f.q_far = 0.3141592653589793; f.q_far_err = 0.012; f.far_first = 0.31; f.far_last = 0.32;
  f.x10 = 1.0; f.x50 = 7.0; f.x_max = 174.0; f.fit_x0 = 0.0; f.ok = false; f.failure = "no \"convergence\" after 100 steps";
  f.l_sat = 12.345678901234567; f.l_err = std::nan(""); f.q_sat = 0.315; f.q0 = -0.001; f.chi2_dof = 1.25; f.loo_rejected = 2;
  in.scour.scour = 0.5; in.scour.far_change = -0.125;
  sedrans::core::Summary sum;
  sedrans::scene::write_inflow_summary(sum, in);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("sedrans_test_inflow_summary_" + std::to_string(::getpid()) + ".json");
  sedrans::core::write_file_atomic(file, sum.to_json());
  for (const auto& back : {sedrans::scene::read_inflow_summary(sum),
                           sedrans::scene::read_inflow_summary(v::transport::read_summary(file))}) {
    BOOST_TEST(back.below_base == in.below_base);
    BOOST_TEST(back.fixed == in.fixed);
    BOOST_TEST(back.caught == in.caught);
    BOOST_TEST(back.caught_volume == in.caught_volume);
    BOOST_TEST(back.feeder_max_lift == in.feeder_max_lift);
    BOOST_TEST(back.feeder_mean_lift == in.feeder_mean_lift);
    BOOST_TEST(back.fluid_segments == in.fluid_segments);
    BOOST_TEST(back.bins == in.bins);
    const auto& b = back.fit;
    BOOST_TEST(b.q_far == f.q_far);
    BOOST_TEST(b.q_far_err == f.q_far_err);
    BOOST_TEST(b.far_first == f.far_first);
    BOOST_TEST(b.far_last == f.far_last);
    BOOST_TEST(b.x10 == f.x10);
    BOOST_TEST(b.x50 == f.x50);
    BOOST_TEST(b.x_max == f.x_max);
    BOOST_TEST(b.fit_x0 == f.fit_x0);
    BOOST_TEST(b.ok == f.ok);
    BOOST_TEST(b.l_sat == f.l_sat);
    BOOST_TEST(std::isnan(b.l_err));
    BOOST_TEST(b.q_sat == f.q_sat);
    BOOST_TEST(b.q0 == f.q0);
    BOOST_TEST(b.chi2_dof == f.chi2_dof);
    BOOST_TEST(b.loo_rejected == f.loo_rejected);
    BOOST_TEST(back.scour.scour == in.scour.scour);
    BOOST_TEST(back.scour.far_change == in.scour.far_change);
  }
  // (the file's reader keeps a string's escapes; the in-memory one the text)
  BOOST_TEST(sedrans::scene::read_inflow_summary(sum).fit.failure == f.failure);
  std::filesystem::remove(file);
  sedrans::core::Summary partial;
  partial.set("grains_below_base", 1LL);
  std::string m;
  try {
    sedrans::scene::read_inflow_summary(partial);
  } catch (const sedrans::InputError& e) {
    m = e.what();
  }
  BOOST_TEST(has(m, "grains_kicked"), m);
}

BOOST_AUTO_TEST_SUITE_END()
