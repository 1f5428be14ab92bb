// Scene-file validation: every bad input is refused with a message that names
// the file, the line, the key, the value and the allowed range, and all
// problems of one file are reported together (STYLE.md "Scenes").
#define BOOST_TEST_MODULE scene
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <unistd.h>

#include "core/errors.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"

namespace fs = std::filesystem;
using sedrans::InputError;
using sedrans::scene::load_scene;

namespace {
fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("sedrans_test_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const fs::path& p, const std::vector<std::string>& sets = {}) {
  try {
    load_scene(p.string(), sets);
  } catch (const InputError& e) {
    return e.what();
  }
  BOOST_FAIL("scene " + p.string() + " was accepted but should have been refused");
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  if (s.find(part) != std::string::npos) return true;
  BOOST_TEST_MESSAGE("message lacks '" << part << "':\n" << s);
  return false;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(scene_validation)

BOOST_AUTO_TEST_CASE(valid_scene_fills_defaults_and_records_origin) {
  auto p = write_scene("ok.toml", "[static_bed]\nRe_star = 100\n");
  const auto s = load_scene(p.string());
  BOOST_TEST(s.kind() == "static_bed");
  BOOST_TEST(s.real("static_bed", "Re_star") == 100.0);
  BOOST_TEST(s.real("static_bed", "phi_b") == 0.6);
  BOOST_TEST(s.has("solver"));  // option section read by this kind, defaults filled
  BOOST_TEST(s.str("solver", "stepper") == "rkck");  // the work_precision study's choice
  BOOST_TEST(contains(s.sections.at("static_bed").at("Re_star").origin, "ok.toml:2"));
  BOOST_TEST(contains(s.to_toml(), "phi_b = 0.6"));
}

BOOST_AUTO_TEST_CASE(missing_file_is_refused_with_its_path) {
  const std::string m = error_of("/nonexistent/dir/none.toml");
  BOOST_TEST(contains(m, "/nonexistent/dir/none.toml"));
  BOOST_TEST(contains(m, "cannot open"));
}

BOOST_AUTO_TEST_CASE(syntax_error_names_line_and_column) {
  auto p = write_scene("syntax.toml", "[static_bed]\nRe_star = 10\nphi_b = = 0.6\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "syntax.toml:3"));
  BOOST_TEST(contains(m, "syntax error"));
}

BOOST_AUTO_TEST_CASE(unknown_key_gets_did_you_mean) {
  auto p = write_scene("typo.toml", "[static_bed]\nRe_stra = 10\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "typo.toml:2"));
  BOOST_TEST(contains(m, "static_bed.Re_stra"));
  BOOST_TEST(contains(m, "did you mean 'Re_star'"));
}

BOOST_AUTO_TEST_CASE(unknown_section_gets_did_you_mean) {
  auto p = write_scene("section.toml", "[static_bd]\nRe_star = 10\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "[static_bd]"));
  BOOST_TEST(contains(m, "did you mean 'static_bed'"));
}

BOOST_AUTO_TEST_CASE(wrong_type_names_expected_type) {
  auto p = write_scene("type.toml", "[static_bed]\nRe_star = \"ten\"\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "static_bed.Re_star"));
  BOOST_TEST(contains(m, "\"ten\""));
  BOOST_TEST(contains(m, "expected a real number"));
}

BOOST_AUTO_TEST_CASE(nan_and_infinity_are_refused) {
  auto p = write_scene("nan.toml", "[static_bed]\nRe_star = nan\nphi_b = inf\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "static_bed.Re_star"));
  BOOST_TEST(contains(m, "static_bed.phi_b"));
  BOOST_TEST(contains(m, "not a finite number"));
}

BOOST_AUTO_TEST_CASE(out_of_range_value_names_the_allowed_range) {
  auto p = write_scene("range.toml", "[static_bed]\nRe_star = -1\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "range.toml:2"));
  BOOST_TEST(contains(m, "static_bed.Re_star"));
  BOOST_TEST(contains(m, "-1"));
  BOOST_TEST(contains(m, "allowed [0.001, 1e+06]"));
}

BOOST_AUTO_TEST_CASE(all_problems_of_one_file_are_reported_together) {
  auto p = write_scene("many.toml", "[static_bed]\nRe_star = -1\nphi_b = 0.9\nfoo = 1\n[solver]\nstepper = \"euler\"\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "4 problems"));
  BOOST_TEST(contains(m, "static_bed.Re_star"));
  BOOST_TEST(contains(m, "static_bed.phi_b"));
  BOOST_TEST(contains(m, "static_bed.foo"));
  BOOST_TEST(contains(m, "solver.stepper"));
}

BOOST_AUTO_TEST_CASE(scene_without_a_kind_is_refused) {
  auto p = write_scene("nokind.toml", "[solver]\nstepper = \"rk8pd\"\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "names nothing to run"));
}

BOOST_AUTO_TEST_CASE(section_the_scene_does_not_use_is_refused) {
  auto p = write_scene("two.toml", "[static_bed]\n[smooth_wall]\n");
  BOOST_TEST(contains(error_of(p), "more than one thing to run"));
}

BOOST_AUTO_TEST_CASE(grid_that_cannot_resolve_the_bed_is_refused) {
  auto p = write_scene("grid.toml", "[static_bed]\n[solver]\ndz_fraction = 2.0\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "solver.dz_fraction"));
  BOOST_TEST(contains(m, "cannot resolve"));
}

BOOST_AUTO_TEST_CASE(bed_thinner_than_the_fluid_start_depth_is_refused) {
  // 10 grains on 200 d cannot reach coupling.start_depth = 5 d below the
  // surface: refused when the scene is converted (before anything runs),
  // naming the key, its origin and the smallest count that works.
  auto p = write_scene("thin.toml", "[transport]\ns = 2.0\ntheta = 0.3\n[grains]\nlength = 200.0\ncount = 10\n");
  const auto sc = load_scene(p.string());
  std::string m;
  try {
    sedrans::scene::transport_case(sc);
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(contains(m, "thin.toml:6"));
  BOOST_TEST(contains(m, "grains.count = 10"));
  BOOST_TEST(contains(m, "coupling.start_depth = 5"));
  BOOST_TEST(contains(m, "grains.count >= 1223"));
  // the shipped scenes pass the same check
  for (const char* f : {"transport_water.toml", "transport_air.toml"})
    BOOST_CHECK_NO_THROW(sedrans::scene::transport_case(
        load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + f)));
}

// transport.theta_step (ThetaSquareWave): bad steps are refused naming the
// key, its value and the fix, before anything runs; the shipped T_sat scene passes.
BOOST_AUTO_TEST_CASE(bad_theta_steps_are_refused_by_name) {
  const std::string base = "[transport]\ns = 2.0\ntheta = 0.3\nduration = 100.0\n";
  auto refusal = [&](const std::string& name, const std::string& extra, const std::vector<std::string>& sets = {}) {
    const auto p = write_scene(name, base + extra);
    std::string m;
    try {
      sedrans::scene::transport_case(load_scene(p.string(), sets));
    } catch (const InputError& e) {
      m = e.what();
    }
    return m;
  };
  // schema bounds: negative times, a Shields number outside (0, 10]
  BOOST_TEST(contains(error_of(write_scene("neg.toml", base + "theta_step = 0.5\nstep_start = -1.0\n")),
                      "transport.step_start"));
  BOOST_TEST(contains(error_of(write_scene("big.toml", base + "theta_step = 12.0\n")), "transport.theta_step"));
  BOOST_TEST(contains(error_of(write_scene("neg2.toml", base + "theta_step = 0.5\nstep_interval = -3.0\n")),
                      "transport.step_interval"));
  // the cross-checks of transport_case
  std::string m = refusal("late.toml", "theta_step = 0.5\nstep_start = 100.0\n");
  BOOST_TEST(contains(m, "late.toml:6"));
  BOOST_TEST(contains(m, "transport.step_start = 100"));
  BOOST_TEST(contains(m, "no step would happen"));
  m = refusal("same.toml", "theta_step = 0.3\n");
  BOOST_TEST(contains(m, "transport.theta_step = 0.3 equals transport.theta"));
  m = refusal("orphan.toml", "step_start = 10.0\n");
  BOOST_TEST(contains(m, "transport.step_start = 10 without transport.theta_step"));
  m = refusal("short.toml", "theta_step = 0.5\nstep_interval = 0.01\n");
  BOOST_TEST(contains(m, "transport.step_interval = 0.01 is shorter than transport.sample_interval"));
  m = refusal("target.toml", "theta_step = 0.5\ntarget_rel_error = 0.05\n");
  BOOST_TEST(contains(m, "with transport.target_rel_error"));
  m = refusal("inflow.toml", "theta_step = 0.5\n[grains]\nlength = 200.0\ncount = 3000\n[inflow]\nwidth = 20.0\n");
  BOOST_TEST(contains(m, "with [inflow]"));
  BOOST_CHECK_NO_THROW(sedrans::scene::transport_case(
      load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/tsat_water.toml")));
}

// The square wave counts DEM steps: switches on whole samples, Theta after
// each switch the other value, a single step with interval -1, and off
// (theta_step = 0) Theta is transport.theta at every step.
BOOST_AUTO_TEST_CASE(theta_square_wave_switches_on_whole_samples) {
  sedrans::scene::ThetaSquareWave w;
  w.base = 0.2;
  w.other = 0.4;
  w.start = 1.03;    // 10.3 samples of 10 steps of 0.01: the first switch after step 100
  w.interval = 0.47;  // 4.7 samples: 50 steps
  const double dt = 0.01;
  const long every = 10;
  BOOST_TEST(w.first_step(dt, every) == 100);
  BOOST_TEST(w.interval_steps(dt, every) == 50);
  BOOST_TEST(w.after(0, dt, every) == 0.2);
  BOOST_TEST(w.after(99, dt, every) == 0.2);
  BOOST_TEST(!w.switches_after(99, dt, every));
  BOOST_TEST(w.switches_after(100, dt, every));
  BOOST_TEST(w.after(100, dt, every) == 0.4);
  BOOST_TEST(w.after(149, dt, every) == 0.4);
  BOOST_TEST(w.switches_after(150, dt, every));
  BOOST_TEST(w.after(150, dt, every) == 0.2);
  BOOST_TEST(w.after(200, dt, every) == 0.4);
  BOOST_TEST(!w.switches_after(175, dt, every));
  w.interval = -1.0;  // a single step
  BOOST_TEST(w.interval_steps(dt, every) == 0);
  BOOST_TEST(w.after(10000, dt, every) == 0.4);
  BOOST_TEST(!w.switches_after(150, dt, every));
  w.other = 0.0;  // off
  for (long k : {0L, 100L, 150L, 10000L}) {
    BOOST_TEST(w.after(k, dt, every) == 0.2);
    BOOST_TEST(!w.switches_after(k, dt, every));
  }
}

BOOST_AUTO_TEST_CASE(missing_profile_file_is_refused) {
  auto p = write_scene("prof.toml", "[static_bed]\nprofile = \"file\"\nprofile_file = \"/no/such/phi.dat\"\n");
  const std::string m = error_of(p);
  BOOST_TEST(contains(m, "static_bed.profile_file"));
  BOOST_TEST(contains(m, "file not found"));
}

BOOST_AUTO_TEST_CASE(set_overrides_are_checked_like_the_file) {
  auto p = write_scene("set.toml", "[static_bed]\n");
  const auto s = load_scene(p.string(), {"static_bed.Re_star=1000"});
  BOOST_TEST(s.real("static_bed", "Re_star") == 1000.0);
  BOOST_TEST(s.sections.at("static_bed").at("Re_star").origin == "--set");
  const std::string m = error_of(p, {"static_bed.phi_b=1.5", "static_bed.Re_strr=3"});
  BOOST_TEST(contains(m, "static_bed.phi_b"));
  BOOST_TEST(contains(m, "did you mean 'Re_star'"));
}

BOOST_AUTO_TEST_CASE(control_characters_and_bad_utf8_are_refused_with_position) {
  const std::string nul("[static_bed]\nRe_star = 1\0\n", 26);
  std::string m;
  try {
    sedrans::scene::load_scene_text(nul, "nul.toml");
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(contains(m, "nul.toml:2:12"));
  BOOST_TEST(contains(m, "control character 0x00"));
  m.clear();
  try {
    sedrans::scene::load_scene_text("[static_bed]\n# caf\xe9\n", "latin1.toml");
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(contains(m, "latin1.toml:2:6"));
  BOOST_TEST(contains(m, "invalid UTF-8"));
  // Byte sequences of the right shape that are not UTF-8 (RFC 3629): beyond
  // U+10FFFF (the fuzzer's input, in a literal string, which took toml11
  // 3.7.1 past its buffer), overlong, a surrogate, a lead byte above F4.
  const std::pair<const char*, const char*> bad[] = {
      {"'\xf6\x8f\x97\x91'", "F6 8F 97 91"}, {"'\xf4\x90\x80\x80'", "F4 90 80 80"}, {"'\xc0\x80'", "C0 80"},
      {"'\xe0\x80\x80'", "E0 80 80"},         {"'\xed\xa0\x80'", "ED A0 80"},         {"'\xf0\x80\x80\x80'", "F0 80 80 80"}};
  for (const auto& [bytes, name] : bad) {
    m.clear();
    try {
      sedrans::scene::load_scene_text(std::string("[static_bed]\nclosure = ") + bytes + "\n", "bad.toml");
    } catch (const InputError& e) {
      m = e.what();
    }
    BOOST_TEST(contains(m, "bad.toml:2:12"), name);
    BOOST_TEST(contains(m, "invalid UTF-8"), name);
  }
  // well-formed multi-byte text passes the encoding check (in a comment;
  // the scene may still be refused for what it lacks)
  m.clear();
  try {
    sedrans::scene::load_scene_text("[static_bed]\n# caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80 \xf4\x8f\xbf\xbf\n",
                                    "utf8.toml");
  } catch (const InputError& e) {
    m = e.what();
  }
  BOOST_TEST(!contains(m, "invalid UTF-8"));
}

BOOST_AUTO_TEST_CASE(edit_distance_is_levenshtein) {
  BOOST_TEST(sedrans::scene::edit_distance("kitten", "sitting") == 3u);
  BOOST_TEST(sedrans::scene::edit_distance("", "abc") == 3u);
  BOOST_TEST(sedrans::scene::edit_distance("same", "same") == 0u);
}

// ---- [contact]: the law and its physical targets ----
namespace {
const std::string transport_head = "[transport]\ns = 2.0\ntheta = 0.3\n[grains]\nlength = 200.0\ncount = 3000\n[contact]\n";
}

BOOST_AUTO_TEST_CASE(contact_targets_replace_stiffness_and_damping) {
  const auto s = load_scene(write_scene("targets.toml", transport_head + "restitution = 0.9\ncontact_time = 0.02\n").string());
  const auto m = sedrans::scene::contact_model(s);
  BOOST_TEST(m.is_linear());
  BOOST_TEST(m.normal.restitution(0.5) == 0.9, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(m.normal.contact_time(0.5) == 0.02, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(m.tangential.k_t == 2.0 / 7.0 * m.normal.k, boost::test_tools::tolerance(1e-12));
  // one target alone: the other at its default (the paper's pair: t_c = 0.031451)
  const auto s1 = load_scene(write_scene("target1.toml", transport_head + "restitution = 0.7\n").string());
  const auto m1 = sedrans::scene::contact_model(s1);
  BOOST_TEST(m1.normal.restitution(0.5) == 0.7, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(m1.normal.contact_time(0.5) == 0.031451, boost::test_tools::tolerance(1e-12));
  // neither: k and gamma (the paper's)
  const auto m0 = sedrans::scene::contact_model(load_scene(write_scene("paper.toml", transport_head).string()));
  BOOST_TEST(m0.normal.k == 5000.0);
  BOOST_TEST(m0.normal.gamma == 4.7);
}

BOOST_AUTO_TEST_CASE(stiffness_and_targets_together_are_refused_by_name) {
  const std::string m = error_of(write_scene("both.toml", transport_head + "k = 6000\nrestitution = 0.9\n"));
  BOOST_TEST(contains(m, "both.toml:8"));
  BOOST_TEST(contains(m, "contact.k"));
  BOOST_TEST(contains(m, "either k and gamma or the targets restitution and contact_time"));
  const std::string g = error_of(write_scene("both2.toml", transport_head + "gamma = 3\ncontact_time = 0.02\n"));
  BOOST_TEST(contains(g, "contact.gamma"));
}

BOOST_AUTO_TEST_CASE(hertz_mindlin_is_selected_by_contact_law) {
  const auto s = load_scene(write_scene("hertz.toml", transport_head + "law = \"hertz_mindlin\"\nrestitution = 0.8\n"
                                                                       "hertz_modulus = 1e5\npoisson = 0.25\n").string());
  const auto m = sedrans::scene::contact_model(s);
  BOOST_TEST(!m.is_linear());
  BOOST_TEST(m.hertz.E_star == 1e5);
  BOOST_TEST(m.hertz.poisson == 0.25);
  BOOST_TEST(m.hertz.restitution() == 0.8, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(m.tangential.mu == 0.5);
}

BOOST_AUTO_TEST_CASE(keys_of_the_other_law_are_refused_by_name) {
  const std::string h = error_of(write_scene("hk.toml", transport_head + "law = \"hertz_mindlin\"\nk = 6000\ncontact_time = 0.02\n"));
  BOOST_TEST(contains(h, "contact.k"));
  BOOST_TEST(contains(h, "has no k or gamma"));
  BOOST_TEST(contains(h, "contact.contact_time"));
  const std::string l = error_of(write_scene("lh.toml", transport_head + "hertz_modulus = 1e5\n"));
  BOOST_TEST(contains(l, "contact.hertz_modulus"));
  BOOST_TEST(contains(l, "only for contact.law = \"hertz_mindlin\""));
  const std::string u = error_of(write_scene("lu.toml", transport_head + "law = \"hooke\"\n"));
  BOOST_TEST(contains(u, "contact.law"));
  BOOST_TEST(contains(u, "hertz_mindlin"));
}

BOOST_AUTO_TEST_SUITE_END()
