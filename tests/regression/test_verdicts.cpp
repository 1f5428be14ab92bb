// The verdict of a claim (validation/drivers/driver.hpp, Row): PASS / FAIL /
// DIFFERS / UNRESOLVED / INFO, its margin in error bars, and the driver's
// results.tsv and exit code. Each verdict flips when its quantity is moved
// across the tolerance: a claim that cannot fail is caught here; a value
// within one error bar of the boundary is UNRESOLVED, with the flip
// probability between two runs that the rule implies.
#define BOOST_TEST_MODULE verdicts
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "driver.hpp"
#include "transport_sweep.hpp"

namespace fs = std::filesystem;
namespace tt = boost::test_tools;
using sedrans::validation::Driver;
using sedrans::validation::Row;

namespace {
Row claim(double value, double error_bar, double reference, double tolerance) {
  Row r;
  r.claim = "c";
  r.metric = "m";
  r.value = value;
  r.error_bar = error_bar;
  r.reference = reference;
  r.paper_value = std::nan("");
  r.tolerance = tolerance;
  return r;
}
std::vector<std::vector<std::string>> read_tsv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, '\t')) cells.push_back(cell);
    if (!line.empty() && line.back() == '\t') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(verdicts)

BOOST_AUTO_TEST_CASE(a_tolerance_row_flips_when_moved_across_its_boundary) {
  // reference 2, tolerance 10 %: boundary at 1.8 and 2.2; error bars small
  // enough that these values are decided (margin >= 10 error bars)
  for (double v : {2.0, 2.19, 1.81}) BOOST_TEST(std::string(claim(v, 0.001, 2.0, 0.1).verdict()) == "PASS");
  for (double v : {2.21, 1.79, 0.0, 4.0}) BOOST_TEST(std::string(claim(v, 0.001, 2.0, 0.1).verdict()) == "FAIL");
  // an exact value (no error bar) is decided by the tolerance alone, however near
  BOOST_TEST(std::string(claim(2.1999, 0.0, 2.0, 0.1).verdict()) == "PASS");
  BOOST_TEST(std::string(claim(2.2001, 0.0, 2.0, 0.1).verdict()) == "FAIL");
  BOOST_TEST(std::string(claim(std::nan(""), 0.01, 2.0, 0.1).verdict()) == "FAIL");
  BOOST_TEST(std::string(claim(2.0, 0.01, 2.0, std::nan("")).verdict()) == "INFO");
}

BOOST_AUTO_TEST_CASE(margin_counts_error_bars_to_the_boundary) {
  // |2.1 - 2| = 0.1, room 0.2: 0.1 / 0.05 = +2 error bars; 2.3: -2.
  BOOST_TEST(claim(2.1, 0.05, 2.0, 0.1).margin_se() == 2.0, tt::tolerance(1e-12));
  BOOST_TEST(claim(2.3, 0.05, 2.0, 0.1).margin_se() == -2.0, tt::tolerance(1e-12));
  BOOST_TEST(std::isnan(claim(2.1, 0.0, 2.0, 0.1).margin_se()));
  BOOST_TEST(std::isnan(claim(2.1, 0.05, 2.0, std::nan("")).margin_se()));
  Row e = claim(0.03, 0.01, 0.0, 0.05);  // error metric: room = tol - value
  e.is_error_metric = true;
  BOOST_TEST(e.margin_se() == 2.0, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(a_value_within_one_error_bar_of_its_bound_is_unresolved) {
  // reference 2, tolerance 10 % (bound 2.2), error bar 0.05
  for (double v : {2.16, 2.24, 2.2, 1.77}) {
    const Row r = claim(v, 0.05, 2.0, 0.1);
    BOOST_TEST(std::string(r.verdict()) == "UNRESOLVED");
    BOOST_TEST(r.unresolved());
    BOOST_TEST(!r.pass());
    BOOST_TEST(!r.fails());
  }
  BOOST_TEST(std::string(claim(2.149, 0.05, 2.0, 0.1).verdict()) == "PASS");  // +1.02 error bars
  BOOST_TEST(std::string(claim(2.26, 0.05, 2.0, 0.1).verdict()) == "FAIL");   // -1.2
  // exactly one error bar from the bound is decided (tolerance 50 %: bound 3, error bar 0.25)
  BOOST_TEST(claim(2.75, 0.25, 2.0, 0.5).margin_se() == 1.0);
  BOOST_TEST(std::string(claim(2.75, 0.25, 2.0, 0.5).verdict()) == "PASS");
  BOOST_TEST(std::string(claim(3.25, 0.25, 2.0, 0.5).verdict()) == "FAIL");
  // an explanation does not decide an unresolved row
  Row x = claim(2.24, 0.05, 2.0, 0.1);
  x.explained = "why; evidence: paper_open";
  BOOST_TEST(std::string(x.verdict()) == "UNRESOLVED");
  x.value = 2.3;
  BOOST_TEST(std::string(x.verdict()) == "DIFFERS");
  // error metrics: value <= tolerance, the same band
  Row e = claim(0.98, 0.05, 0.0, 1.0);
  e.is_error_metric = true;
  BOOST_TEST(std::string(e.verdict()) == "UNRESOLVED");
  e.value = 0.9;
  BOOST_TEST(std::string(e.verdict()) == "PASS");
  e.value = 1.06;
  BOOST_TEST(std::string(e.verdict()) == "FAIL");
}

BOOST_AUTO_TEST_CASE(two_runs_of_a_claim_on_its_bound_contradict_each_other_five_percent_of_the_time) {
  // The claim's true value sits on its bound; each run measures it with a
  // Gaussian run-to-run spread of one error bar. Two runs contradict each
  // other (one PASS, one FAIL) with probability 2 Phi(-1)^2 = 0.0503 under
  // the one-error-bar rule, and 2 (1/2)^2 = 0.5 with the tolerance alone.
  const double p_rule = 2.0 * std::pow(0.5 * std::erfc(1.0 / std::sqrt(2.0)), 2);
  BOOST_TEST(p_rule == 0.0503, tt::tolerance(0.002));
  std::mt19937_64 rng(29);
  std::normal_distribution<double> spread(0.0, 0.05);
  const int n = 200000;
  int contradict = 0, contradict_raw = 0;
  for (int i = 0; i < n; ++i) {
    const Row a = claim(2.2 + spread(rng), 0.05, 2.0, 0.1), b = claim(2.2 + spread(rng), 0.05, 2.0, 0.1);
    const std::string va = a.verdict(), vb = b.verdict();
    if ((va == "PASS" && vb == "FAIL") || (va == "FAIL" && vb == "PASS")) ++contradict;
    if (a.inside() != b.inside()) ++contradict_raw;
  }
  // binomial standard errors: 0.0005 and 0.0011
  BOOST_TEST(static_cast<double>(contradict) / n == p_rule, tt::tolerance(0.05));
  BOOST_TEST(static_cast<double>(contradict_raw) / n == 0.5, tt::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(interpolation_at_an_uncertain_point_adds_the_slope_times_its_error) {
  using sedrans::validation::interp_linear;
  const std::vector<double> x{0, 1, 2}, y{0, 2, 3}, e{0.1, 0.1, 0.2};
  // midway on the first segment (slope 2): 1 +- hypot(0.05, 0.05), with
  // the point's error 0.1 also 2 x 0.1 in quadrature
  auto [v, err] = interp_linear(x, y, e, 0.5);
  BOOST_TEST(v == 1.0, tt::tolerance(1e-12));
  BOOST_TEST(err == std::hypot(0.05, 0.05), tt::tolerance(1e-12));
  std::tie(v, err) = interp_linear(x, y, e, 0.5, 0.1);
  BOOST_TEST(err == std::hypot(std::hypot(0.05, 0.05), 0.2), tt::tolerance(1e-12));
  // beyond the last point: the last segment (slope 1) extrapolated, 4 +- hypot(0.1, 0.4)
  std::tie(v, err) = interp_linear(x, y, e, 3.0);
  BOOST_TEST(v == 4.0, tt::tolerance(1e-12));
  BOOST_TEST(err == std::hypot(0.1, 0.4), tt::tolerance(1e-12));
  BOOST_TEST(std::isnan(interp_linear({1.0}, {1.0}, {0.1}, 1.0).first));
}

BOOST_AUTO_TEST_CASE(an_explanation_turns_only_a_failure_into_differs) {
  Row r = claim(3.0, 0.1, 2.0, 0.1);
  r.explained = "why; evidence: paper_open";
  BOOST_TEST(std::string(r.verdict()) == "DIFFERS");
  r.value = 2.05;  // the same row inside its tolerance stays a PASS
  BOOST_TEST(std::string(r.verdict()) == "PASS");
  r.value = 3.0;
  r.explained.clear();
  BOOST_TEST(std::string(r.verdict()) == "FAIL");
}

BOOST_AUTO_TEST_CASE(driver_writes_margin_and_explanation_and_counts_differs_apart) {
  const fs::path dir = fs::temp_directory_path() / ("sedrans_verdicts_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string out = dir.string();
  std::vector<std::string> args = {"test", "--out", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  {
    Driver drv("verdicts", static_cast<int>(argv.size()), argv.data());
    drv.add(claim(2.1, 0.05, 2.0, 0.1));
    Row d = claim(3.0, 0.1, 2.0, 0.1);
    d.explained = "the paper's number is inconsistent; evidence: paper_open";
    drv.add(d);
    BOOST_TEST(drv.finish() == 0);  // a DIFFERS row is not a failure
    BOOST_TEST(drv.add(claim(2.24, 0.05, 2.0, 0.1)));  // UNRESOLVED
    BOOST_TEST(drv.finish() == 0);  // nor is an UNRESOLVED one
    BOOST_TEST(!drv.add(claim(3.0, 0.1, 2.0, 0.1)));
    BOOST_TEST(drv.finish() == 1);  // a FAIL row is
  }
  const auto rows = read_tsv(dir / "results.tsv");
  BOOST_TEST_REQUIRE(rows.size() == 5u);
  BOOST_TEST(rows[0].size() == 15u);
  BOOST_TEST(rows[0][13] == "margin_se");
  BOOST_TEST(rows[0][14] == "explanation");
  BOOST_TEST(rows[1][10] == "PASS");
  BOOST_TEST(std::stod(rows[1][13]) == 2.0, tt::tolerance(1e-12));
  BOOST_TEST(rows[2][10] == "DIFFERS");
  BOOST_TEST(rows[2][14] == "the paper's number is inconsistent; evidence: paper_open");
  BOOST_TEST(rows[3][10] == "UNRESOLVED");
  BOOST_TEST(std::stod(rows[3][13]) == -0.8, tt::tolerance(1e-9));
  BOOST_TEST(rows[4][10] == "FAIL");
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(a_tolerance_that_cannot_fail_gives_no_verdict) {
  namespace tr = sedrans::validation::transport;
  // The physics tolerance alone: the error bar is not added to it (the
  // verdict's band accounts for it once).
  BOOST_TEST(tr::claim_tolerance(0.3) == 0.3);
  // With a 5 % error bar, a value 27 % off is UNRESOLVED (0.6 error bars
  // inside), not a PASS earned by widening the tolerance with the error bar.
  BOOST_TEST(std::string(claim(1.27, 0.05, 1.0, tr::claim_tolerance(0.3)).verdict()) == "UNRESOLVED");
  // A tolerance of 100 %: any value from 0 to twice the reference would
  // pass. No verdict.
  const double tol = tr::claim_tolerance(1.0);
  BOOST_TEST(std::isnan(tol));
  Row r = claim(0.2, 0.6, 1.0, tol);
  BOOST_TEST(std::string(r.verdict()) == "INFO");
  // Driver::add names it undetermined.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sedrans_undet_" + std::to_string(::getpid()));
  std::string out = dir.string();
  std::vector<std::string> args = {"test", "--out", out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  Driver drv("undetermined", static_cast<int>(argv.size()), argv.data());
  drv.add(r);
  drv.finish();
  const auto rows = read_tsv(dir / "results.tsv");
  BOOST_TEST_REQUIRE(rows.size() == 2u);
  BOOST_TEST(rows[1][12].find("undetermined") != std::string::npos);
  std::filesystem::remove_all(dir);
}

// make validate-stability's second bed seed must reach every run: a run
// that names its own grains.seed (a driver's seed ensemble) gets another
// realisation of that member, not the key twice (which the scene refuses).
BOOST_AUTO_TEST_CASE(the_bed_seed_reaches_runs_with_their_own_seed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sedrans_seed_" + std::to_string(::getpid()));
  std::string out = dir.string();
  auto make = [&](std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return Driver("seed", static_cast<int>(argv.size()), argv.data());
  };
  const std::vector<std::string> own = {"grains.count=10", "grains.seed=3"}, plain = {"grains.count=10"};
  {
    const Driver d = make({"test", "--out", out});
    BOOST_TEST(d.with_scene_overrides(own) == own);
    BOOST_TEST(d.with_scene_overrides(plain) == plain);
  }
  {
    const Driver d = make({"test", "--out", out, "--bed-seed", "2"});
    const std::vector<std::string> own2 = {"grains.count=10", "grains.seed=2003"},
                                   plain2 = {"grains.count=10", "grains.seed=2"};
    BOOST_TEST(d.with_scene_overrides(own) == own2);
    BOOST_TEST(d.with_scene_overrides(plain) == plain2);
  }
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
