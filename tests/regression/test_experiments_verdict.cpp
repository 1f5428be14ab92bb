// sedrans against experiments (validation/drivers/experiments.hpp): the
// readers of the transport drivers' tables, the fits against analytic
// profiles, the SI conversion of the experiments' conditions, and verdicts
// that flip when the input is perturbed beyond the claim.
#define BOOST_TEST_MODULE experiments_verdict
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "experiments.hpp"

namespace ex = sedrans::validation::experiments;
namespace tt = boost::test_tools;

namespace {
// The header lines the transport drivers write (validate_transport_air's sweep.dat).
const char* kAirHeader =
    "# air sweep (s = 2000, Re = 10): steady-state values per run\n"
    "# Theta_d (this sweep) = 0.005 +- 0.0001\n"
    "# [1]Theta [-] [2]u_bar [sqrt(g d)] [3]u_bar_err [4]u* [sqrt(g d)] [5]lambda [d] [6]lambda_err\n";

ex::Claim claim(const std::string& key, double classical_exponent, double value = NAN, double err = NAN) {
  ex::Claim c;
  c.key = key;
  c.source = "test";
  c.claim = "independent of u_*";
  c.classical_exponent = classical_exponent;
  c.d_m = 242e-6;
  c.rho_p = 2650;
  c.rho_f = 1.2;
  c.nu_m2s = 1.5e-5;
  c.value = value;
  c.value_err = err;
  c.status = "test";
  return c;
}

// An air sweep with u_bar ~ u_*^b_u, lambda constant, and exponential
// concentration and flux profiles whose decay height goes as u_*^b_l.
ex::Inputs air_inputs(double b_u, double b_l) {
  std::ostringstream sweep;
  sweep.precision(17);
  sweep << kAirHeader;
  ex::Inputs in;
  const std::vector<double> thetas{0.006, 0.01, 0.02, 0.03, 0.05};
  for (double th : thetas) {
    const double us = std::sqrt(th * 1999.0);
    const double ub = 25.0 * std::pow(us / 4.0, b_u);
    sweep << th << " " << ub << " " << 0.02 * ub << " " << us << " 30 1\n";
    const double l = 30.0 * std::pow(us / 4.0, b_l);
    // alternating +-1 % scatter so that the fits have a residual
    std::ostringstream prof;
    prof.precision(17);
    prof << "# transport profiles\n# s = 2000, Theta = " << th << ", Re = 10\n"
         << "# [1]z [d] [2]phi [-] [3]phi_over_phi_b [4]theta [sqrt(g d)] [5]u_p [sqrt(g d)]\n";
    for (int i = 0; i <= 600; ++i) {
      const double z = 0.5 * i;
      const double wiggle = 1.0 + 0.01 * ((i % 2) ? 1.0 : -1.0);
      prof << z << " " << 0.01 * std::exp(-z / l) * wiggle << " 0 " << 0.3 * std::exp(-z / l) * wiggle << " " << 0.5 + 0.2 * z
           << "\n";
    }
    std::istringstream ps(prof.str());
    const auto t = ex::parse_named_table(ps);
    BOOST_REQUIRE(t.error.empty());
    in.air_profiles.push_back(ex::analyse_air_profile(t, ex::profile_theta(t)));
  }
  std::istringstream ss(sweep.str());
  in.air = ex::parse_named_table(ss);
  BOOST_REQUIRE(in.air->error.empty());
  in.claims = {claim("saltation_concentration_height", 2.0), claim("saltation_flux_height", 2.0, 40.0, 2.0),
               claim("saltation_grain_velocity", 1.0)};
  return in;
}

const sedrans::validation::Row& row(const std::vector<sedrans::validation::Row>& rows, const std::string& part) {
  for (const auto& r : rows)
    if (r.claim.find(part) != std::string::npos) return r;
  BOOST_FAIL("no row with '" + part + "'");
  return rows.front();
}
}  // namespace

BOOST_AUTO_TEST_SUITE(experiments_verdict)

BOOST_AUTO_TEST_CASE(column_names_come_from_the_numbered_header_and_units_are_skipped) {
  const auto n = ex::header_names("# [1]Theta [-] [2]sqrt(Theta) [-] [3]u* [sqrt(g d)] [4]u_bar/sqrt((s-1)gd) [5]wall [s]");
  BOOST_TEST(n == (std::vector<std::string>{"Theta", "sqrt(Theta)", "u*", "u_bar/sqrt((s-1)gd)", "wall"}),
             tt::per_element());
}

BOOST_AUTO_TEST_CASE(column_names_come_from_a_columns_line_too) {
  // the form every table has written since docs/output.md's "# columns:"
  // headers, with the names this reader uses for the renamed columns
  const auto n = ex::header_names("# columns: Theta[-] sqrt_Theta[-] u_bar[sqrt(g*d)] u_star[sqrt(g*d)] vartheta[sqrt(g*d)]");
  BOOST_TEST(n == (std::vector<std::string>{"Theta", "sqrt(Theta)", "u_bar", "u*", "theta"}), tt::per_element());
  std::istringstream ss("# x\n# columns: z[d] phi[-] vartheta[sqrt(g*d)]\n0.5 0.3 0.1\n1.5 0.2 0.05\n");
  const auto t = ex::parse_named_table(ss);
  BOOST_REQUIRE(t.error.empty());
  BOOST_TEST(t.col("theta")[1] == 0.05);
}

BOOST_AUTO_TEST_CASE(a_sweep_table_is_read_by_name_with_its_threshold) {
  std::istringstream ss(std::string(kAirHeader) + "0.01 28.5 0.8 4.47 32.4 1.25\n0.02 28.7 0.5 6.32 31.3 1.19\n");
  const auto t = ex::parse_named_table(ss);
  BOOST_REQUIRE(t.error.empty());
  BOOST_TEST(t.rows() == 2u);
  BOOST_TEST(t.col("u*")[1] == 6.32);
  const auto [th_d, err] = ex::comment_value(t, "Theta_d (this sweep)");
  BOOST_TEST(th_d == 0.005);
  BOOST_TEST(err == 0.0001);
  BOOST_CHECK_EXCEPTION(t.col("n"), sedrans::InputError, [](const sedrans::InputError& e) {
    return std::string(e.what()).find("no column 'n'") != std::string::npos;
  });
}

BOOST_AUTO_TEST_CASE(a_short_row_or_a_missing_header_is_an_error) {
  std::istringstream a(std::string(kAirHeader) + "0.01 28.5\n");
  BOOST_TEST(!ex::parse_named_table(a).error.empty());
  std::istringstream b("1 2 3\n");
  BOOST_TEST(!ex::parse_named_table(b).error.empty());
  BOOST_TEST(ex::read_named_table("/nonexistent/sweep.dat").error == "not found");
}

BOOST_AUTO_TEST_CASE(the_decay_height_of_an_exponential_profile_is_recovered) {
  std::vector<double> z, c;
  for (int i = 0; i <= 400; ++i) z.push_back(0.5 * i), c.push_back(3.0 * std::exp(-z.back() / 37.0));
  const auto f = ex::fit_decay_height(z, c, 10.0);
  BOOST_REQUIRE(f.ok);
  BOOST_TEST(f.length == 37.0, tt::tolerance(1e-9));
  // fitted from z_lo until c drops below 1 % of c(z_lo): 10 d + 37 ln 100
  BOOST_TEST(f.z_hi == 10.0 + 37.0 * std::log(100.0), tt::tolerance(0.01));
  // a profile that stops above z_lo cannot be fitted
  const std::vector<double> z3{0, 1, 2, 11, 12}, c3{1, 1, 1, 0.5, 0.4};
  BOOST_TEST(!ex::fit_decay_height(z3, c3, 10.0).ok);
}

BOOST_AUTO_TEST_CASE(the_power_law_and_the_velocity_line_are_recovered) {
  std::vector<double> x, y, e;
  for (double u = 2; u < 12; u += 1.5) x.push_back(u), y.push_back(7.0 * std::pow(u, 0.3)), e.push_back(0.01 * y.back());
  const auto p = ex::fit_power_law(x, y, e);
  BOOST_TEST(p.exponent == 0.3, tt::tolerance(1e-9));
  // u_bar/sqrt((s-1)gd) = 4.2 (sqrt(Theta) - sqrt(0.1)) for s = 2
  std::ostringstream ss;
  ss.precision(17);
  ss << "# [1]Theta [-] [2]u_bar [3]u_bar_err [4]u*\n";
  for (double th : {0.14, 0.2, 0.3, 0.4, 0.5}) ss << th << " " << 4.2 * (std::sqrt(th) - std::sqrt(0.1)) << " 0.01 " << std::sqrt(th) << "\n";
  std::istringstream is(ss.str());
  const auto v = ex::fit_velocity_slope(ex::parse_named_table(is), 2.0);
  BOOST_TEST(v.a == 4.2, tt::tolerance(1e-9));
  BOOST_TEST(v.theta_zero == 0.1, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(the_experiment_reynolds_number_is_the_si_closed_form) {
  const auto c = claim("x", 1.0);
  const double s = 2650.0 / 1.2;
  BOOST_TEST(ex::experiment_reynolds(c) == 242e-6 / 1.5e-5 * std::sqrt((s - 1.0) * 9.81 * 242e-6), tt::tolerance(1e-12));
  auto unknown = c;
  unknown.d_m = NAN;
  BOOST_TEST(std::isnan(ex::experiment_reynolds(unknown)));
}

BOOST_AUTO_TEST_CASE(the_stored_claims_file_parses_and_names_its_sources) {
  std::ifstream in(std::string(SEDRANS_DATA_DIR) + "/external/transport_experiments/claims.tsv");
  BOOST_REQUIRE(in);
  std::string error;
  const auto cs = ex::parse_claims(in, error);
  BOOST_TEST(error.empty());
  BOOST_TEST(cs.size() == 4u);
  const auto zq = ex::find_claim(cs, "saltation_flux_height");
  BOOST_REQUIRE(zq.has_value());
  BOOST_TEST(zq->value == 40.0);
  BOOST_TEST(zq->value_err == 2.0);
  BOOST_TEST(zq->d_m == 242e-6);
  const auto lmc = ex::find_claim(cs, "bedload_grain_velocity");
  BOOST_REQUIRE(lmc.has_value());
  BOOST_TEST(std::isnan(lmc->value));  // not confirmed: no verdict
  std::istringstream bad("key\tsource\nonly\ttwo\n");
  ex::parse_claims(bad, error);
  BOOST_TEST(!error.empty());
}

BOOST_AUTO_TEST_CASE(independent_heights_and_velocity_pass_and_classical_scalings_fail) {
  const auto ok = ex::experiment_rows(air_inputs(0.1, 0.0));
  BOOST_TEST(std::string(row(ok, "mean grain velocity").verdict()) == "PASS");
  BOOST_TEST(std::string(row(ok, "concentration decay height").verdict()) == "PASS");
  BOOST_TEST(std::string(row(ok, "flux decay height l_q independent").verdict()) == "PASS");
  BOOST_TEST(row(ok, "flux decay height l_q independent").margin_se() > 0);
  // the decay height in d is recovered (to the 1 % wiggle's bias of the fit)
  // and shown without a verdict (Re differs)
  BOOST_TEST(row(ok, "flux decay height l_q in grain").value == 30.0, tt::tolerance(1e-3));
  BOOST_TEST(std::string(row(ok, "flux decay height l_q in grain").verdict()) == "INFO");

  // velocity growing like u_*^0.8 (towards the classical u_p ~ u_*): fails
  const auto fast = ex::experiment_rows(air_inputs(0.8, 0.0));
  BOOST_TEST(std::string(row(fast, "mean grain velocity").verdict()) == "FAIL");
  BOOST_TEST(row(fast, "mean grain velocity").margin_se() < 0);
  BOOST_TEST(std::string(row(fast, "concentration decay height").verdict()) == "PASS");
  // heights growing like u_*^1.5 (towards the hop height ~ u_*^2): fail
  const auto tall = ex::experiment_rows(air_inputs(0.1, 1.5));
  BOOST_TEST(std::string(row(tall, "concentration decay height").verdict()) == "FAIL");
  BOOST_TEST(std::string(row(tall, "flux decay height l_q independent").verdict()) == "FAIL");
}

BOOST_AUTO_TEST_CASE(the_bed_load_slope_has_no_verdict_without_a_confirmed_reference) {
  std::ostringstream ss;
  ss.precision(17);
  ss << "# Theta_d (this sweep) = 0.12 +- 0.002\n# [1]Theta [-] [2]u_bar [3]u_bar_err [4]u*\n";
  for (double th : {0.14, 0.2, 0.3, 0.4, 0.5}) ss << th << " " << 4.0 * (std::sqrt(th) - 0.3) << " 0.01 " << std::sqrt(th) << "\n";
  std::istringstream is(ss.str());
  ex::Inputs in;
  in.water = ex::parse_named_table(is);
  auto c = claim("bedload_grain_velocity", NAN);
  c.status = "not confirmed";
  in.claims = {c};
  const auto rows = ex::experiment_rows(in);
  const auto& a = row(rows, "grain velocity slope");
  BOOST_TEST(a.value == 4.0, tt::tolerance(1e-9));
  BOOST_TEST(std::string(a.verdict()) == "INFO");
  BOOST_TEST(a.note.find("not confirmed") != std::string::npos);
  BOOST_TEST(row(rows, "extrapolated to zero").value == 0.09, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_SUITE_END()
