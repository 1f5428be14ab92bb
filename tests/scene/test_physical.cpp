// Scenes written in SI ([physical], src/scene/physical.hpp): converted once
// into the dimensionless keys they replace, with the values of
// models/conversions.hpp; every clash or missing input refused with a
// message naming the key; the resolved scene reads back into the same
// scene; summary.json gains the results in SI.
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "core/errors.hpp"
#include "models/conversions.hpp"
#include "scene/physical.hpp"
#include "scene/runner.hpp"
#include "scene/schema.hpp"
#include "scene/transport_checkpoint.hpp"

namespace fs = std::filesystem;
namespace tt = boost::test_tools;
using sedrans::InputError;
using sedrans::scene::load_scene_text;

namespace {
// Gravel, d = 2 mm, in water at 10 C, u* = 5 cm/s (hand values in
// tests/models/test_conversions_si.cpp: s = 2.650795, Theta = 0.0771876,
// Re = 275.602).
const std::string kPhysical =
    "[physical]\nd = 2e-3\nrho_p = 2650.0\nrho_f = 999.7\nnu = 1.306e-6\n";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    load_scene_text(text, "si.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  BOOST_FAIL("scene was accepted but should have been refused:\n" + text);
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  if (s.find(part) != std::string::npos) return true;
  BOOST_TEST_MESSAGE("message lacks '" << part << "':\n" << s);
  return false;
}

double number(const sedrans::core::Summary& s, const std::string& key) {
  const auto* v = s.find(key);
  BOOST_TEST_REQUIRE(v != nullptr, "summary lacks " + key);
  return std::get<double>(*v);
}
}  // namespace

BOOST_AUTO_TEST_SUITE(physical_units)

BOOST_AUTO_TEST_CASE(physical_section_sets_s_theta_re_of_a_transport_scene) {
  const auto s = load_scene_text("[transport]\n" + kPhysical + "u_star = 0.05\n", "si.toml");
  BOOST_TEST(s.real("transport", "s") == 2.650795, tt::tolerance(1e-6));
  BOOST_TEST(s.real("transport", "theta") == 0.0771876, tt::tolerance(1e-5));
  BOOST_TEST(s.real("transport", "Re") == 275.602, tt::tolerance(1e-5));
  BOOST_TEST(s.sections.at("transport").at("theta").derived);
  BOOST_TEST(!s.sections.at("transport").at("duration").derived);
  // the same numbers as the model functions: one conversion, written once
  const auto c = sedrans::models::control_parameters_si(sedrans::scene::physical_inputs(s), 0.05);
  BOOST_TEST(s.real("transport", "theta") == c.theta);
}

BOOST_AUTO_TEST_CASE(shear_stress_sets_the_flow_of_its_shear_velocity) {
  const auto a = load_scene_text("[transport]\n" + kPhysical + "u_star = 0.05\n", "si.toml");
  const auto b = load_scene_text("[transport]\n" + kPhysical + "shear_stress = 2.49925\n", "si.toml");
  BOOST_TEST(b.real("transport", "theta") == a.real("transport", "theta"), tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(settling_scene_takes_s_and_re_from_physical) {
  const auto s = load_scene_text("[settling]\n" + kPhysical, "si.toml");
  BOOST_TEST(s.real("settling", "s") == 2.650795, tt::tolerance(1e-6));
  BOOST_TEST(s.real("settling", "Re") == 275.602, tt::tolerance(1e-5));
}

BOOST_AUTO_TEST_CASE(dimensionless_key_beside_physical_is_refused_by_name) {
  const auto m = error_of("[transport]\ntheta = 0.3\n" + kPhysical + "u_star = 0.05\n");
  BOOST_TEST(contains(m, "si.toml:2"));
  BOOST_TEST(contains(m, "'transport.theta' = 0.3: given beside [physical]"));
  BOOST_TEST(contains(m, "remove transport.theta"));
  const auto m2 = error_of("[transport]\n" + kPhysical + "u_star = 0.05\n", {"transport.s=2"});
  BOOST_TEST(contains(m2, "--set: 'transport.s'"));
  const auto m3 = error_of("[settling]\nRe = 10\n" + kPhysical);
  BOOST_TEST(contains(m3, "'settling.Re'"));
}

BOOST_AUTO_TEST_CASE(transport_scene_without_the_flow_or_with_it_twice_is_refused) {
  BOOST_TEST(contains(error_of("[transport]\n" + kPhysical), "give physical.u_star [m/s] or physical.shear_stress [Pa]"));
  const auto m = error_of("[transport]\n" + kPhysical + "u_star = 0.05\nshear_stress = 2.5\n");
  BOOST_TEST(contains(m, "'physical.shear_stress' = 2.5: the flow is given twice"));
  BOOST_TEST(contains(error_of("[transport]\n" + kPhysical + "u_star = 0.0\n"), "'physical.u_star' = 0.0: must be > 0"));
  BOOST_TEST(contains(error_of("[settling]\n" + kPhysical + "u_star = 0.05\n"), "'physical.u_star' = 0.05: a [settling] scene has no flow"));
}

BOOST_AUTO_TEST_CASE(grain_lighter_than_the_fluid_and_missing_inputs_are_refused_by_name) {
  const auto m = error_of("[settling]\n[physical]\nd = 2e-3\nrho_p = 900.0\nrho_f = 999.7\nnu = 1.306e-6\n");
  BOOST_TEST(contains(m, "'physical.rho_p' = 900.0: not denser than physical.rho_f"));
  const auto m2 = error_of("[settling]\n[physical]\nrho_p = 2650.0\nrho_f = 999.7\n");
  BOOST_TEST(contains(m2, "'physical.d': required key is missing"));
  BOOST_TEST(contains(m2, "'physical.nu': required key is missing"));
  const auto m3 = error_of("[settling]\n[physical]\nd = -2e-3\nrho_p = 2650.0\nrho_f = 999.7\nnu = 1.306e-6\n");
  BOOST_TEST(contains(m3, "'physical.d' = -0.002: out of range: allowed (0, 1] [m]"));
}

BOOST_AUTO_TEST_CASE(derived_value_out_of_its_key_range_is_refused_naming_the_key_and_the_units) {
  // d = 2 mm given as 2 (metres): Theta = 0.0025 x 999.7/(1650.3 x 9.81 x 2) ~ 8e-5 is fine, but
  // Re = 2/1.306e-6 x sqrt(1.65 x 9.81 x 2) ~ 8.8e6 exceeds the range of transport.Re
  const auto m = error_of("[transport]\n[physical]\nd = 1.0\nrho_p = 2650.0\nrho_f = 999.7\nnu = 1.306e-6\nu_star = 0.05\n");
  BOOST_TEST(contains(m, "'transport.Re'"));
  BOOST_TEST(contains(m, "outside the allowed range"));
  BOOST_TEST(contains(m, "SI units"));
}

BOOST_AUTO_TEST_CASE(physical_section_is_refused_by_scene_kinds_without_grains_in_a_fluid) {
  BOOST_TEST(contains(error_of("[smooth_wall]\n" + kPhysical), "'[physical]': section not used by a [smooth_wall] scene"));
}

BOOST_AUTO_TEST_CASE(resolved_scene_reads_back_into_the_same_scene) {
  const auto s = load_scene_text("[transport]\n" + kPhysical + "u_star = 0.05\n", "si.toml");
  const std::string resolved = s.to_toml();
  BOOST_TEST(contains(resolved, "# theta = 0.0771876"));  // derived: shown as a comment
  BOOST_TEST(contains(resolved, "derived from [physical]: theta = rho_f u*^2/((rho_p - rho_f) g d)"));
  BOOST_TEST(contains(resolved, "\nu_star = 0.05  # [m/s]"));
  BOOST_TEST(contains(resolved, "units of the run (paper, tab:units): length d = 0.002 m, time sqrt(d/g) = 0.01427"));
  // a resumed run reads scene.resolved.toml: no clash, the same scene hash
  const auto back = load_scene_text(resolved, "scene.resolved.toml");
  BOOST_TEST(back.real("transport", "theta") == s.real("transport", "theta"));
  BOOST_TEST(sedrans::scene::scene_hash(back) == sedrans::scene::scene_hash(s));
}

BOOST_AUTO_TEST_CASE(settling_run_in_si_reports_its_velocities_and_times_in_si) {
  const auto s = load_scene_text("[settling]\n" + kPhysical, "si.toml");
  sedrans::scene::RunOptions o;
  o.out_dir = fs::temp_directory_path() / ("sedrans_test_physical_settling_" + std::to_string(::getpid()));
  o.quiet = true;
  o.force = true;  // the second run below replaces the first in the same folder
  const auto sum = sedrans::scene::run_scene(s, o);
  const double v = std::sqrt(9.81 * 2e-3), t = std::sqrt(2e-3 / 9.81);
  BOOST_TEST(number(sum, "w_terminal_m_per_s") == number(sum, "w_terminal") * v, tt::tolerance(1e-14));
  BOOST_TEST(number(sum, "relaxation_time_s") == number(sum, "relaxation_time") * t, tt::tolerance(1e-14));
  BOOST_TEST(number(sum, "physical_d_m") == 2e-3);
  BOOST_TEST(number(sum, "unit_velocity_m_per_s") == v, tt::tolerance(1e-14));
  BOOST_TEST(sum.find("physical_u_star_m_per_s") == nullptr);  // no flow given
  // a dimensionless scene gains no SI keys
  const auto plain = load_scene_text("[settling]\ns = 2.650795\nRe = 275.6\n", "plain.toml");
  const auto sum2 = sedrans::scene::run_scene(plain, o);
  BOOST_TEST(sum2.find("w_terminal_m_per_s") == nullptr);
  fs::remove_all(o.out_dir);
}

BOOST_AUTO_TEST_SUITE_END()
