// A single grain settling in still fluid reaches the terminal velocity of the
// models/ settling solution (issue: within 1 %).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "coupling/settling.hpp"
#include "models/settling.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

BOOST_AUTO_TEST_SUITE(settling)

BOOST_AUTO_TEST_CASE(terminal_velocity_matches_models_settling_in_water) {
  coupling::SettlingCase c;
  c.flow.s = 2.0;
  c.flow.re = 10.0;
  const auto r = coupling::run_settling(c);
  BOOST_TEST(std::fabs(r.rel_error) < 0.01);
  BOOST_TEST(r.w_terminal == r.w_model, tt::tolerance(1e-5));  // measured: 6e-7
}

BOOST_AUTO_TEST_CASE(terminal_velocity_matches_models_settling_in_air) {
  coupling::SettlingCase c;
  c.flow.s = 2000.0;
  c.flow.re = 10.0;
  const auto r = coupling::run_settling(c);
  BOOST_TEST(std::fabs(r.rel_error) < 0.01);
  BOOST_TEST(r.w_terminal == r.w_model, tt::tolerance(1e-5));
}

BOOST_AUTO_TEST_CASE(larger_grain_settles_faster_as_the_model_predicts) {
  coupling::SettlingCase c;
  c.flow.s = 2.65;
  c.flow.re = 3.0;
  c.diameter = 1.2;
  const auto r = coupling::run_settling(c);
  coupling::SettlingCase c1 = c;
  c1.diameter = 1.0;
  const auto r1 = coupling::run_settling(c1);
  BOOST_TEST(std::fabs(r.rel_error) < 0.01);
  BOOST_TEST(r.w_terminal > r1.w_terminal);
}

BOOST_AUTO_TEST_CASE(approach_to_terminal_velocity_is_monotone) {
  coupling::SettlingCase c;
  c.flow.s = 2.0;
  c.record_every = 20;
  const auto r = coupling::run_settling(c);
  for (std::size_t i = 1; i < r.w.size(); ++i) BOOST_TEST(r.w[i] >= r.w[i - 1] - 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()
