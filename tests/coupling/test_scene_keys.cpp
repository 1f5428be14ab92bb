// The coupled scene kinds refuse bad input before anything runs, naming the key.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "helpers.hpp"
#include "scene/schema.hpp"
#include "scene/transport_case.hpp"

using namespace sedrans;

namespace {
using test::error_of;
}  // namespace

BOOST_AUTO_TEST_SUITE(scene_keys)

BOOST_AUTO_TEST_CASE(density_ratio_not_above_one_is_refused_by_name) {
  const auto e = error_of("[transport]\ns = 0.5\n");
  BOOST_TEST(e.find("transport.s") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(unknown_coupling_key_is_refused_by_name) {
  const auto e = error_of("[transport]\n[coupling]\nfluid_intervall = 0.1\n");
  BOOST_TEST(e.find("fluid_intervall") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(quasi_2d_box_thicker_than_one_grain_is_refused) {
  const auto e = error_of("[transport]\n[grains]\nwidth = 3.0\n");
  BOOST_TEST(e.find("grains.width") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(settling_scene_refuses_grains_section) {
  const auto e = error_of("[settling]\n[grains]\ncount = 10\n");
  BOOST_TEST(e.find("grains") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(shipped_scenes_are_valid) {
  for (const char* f : {"transport_water.toml", "transport_air.toml", "saltation_rigid_bed_air.toml", "settling_water.toml",
                        "settling_air.toml", "suspension_water.toml"})
    BOOST_CHECK_NO_THROW(scene::load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + f));
}

BOOST_AUTO_TEST_CASE(channel_refuses_a_given_shields_number_by_name) {
  const auto e = error_of("[transport]\ntheta = 0.2\n[channel]\nslope = 0.1\nwater_depth = 2.0\n");
  BOOST_TEST(e.find("transport.theta") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(channel_refuses_a_given_shear_velocity_by_name) {
  const auto e = error_of("[physical]\nd = 6e-3\nrho_p = 2500.0\nrho_f = 1000.0\nnu = 1e-6\nu_star = 0.1\n"
                          "[transport]\n[channel]\nslope = 0.1\nwater_depth = 2.0\n");
  BOOST_TEST(e.find("physical.u_star") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(channel_needs_slope_and_depth_and_bounds_them_by_name) {
  BOOST_TEST(error_of("[transport]\n[channel]\nslope = 0.1\n").find("channel.water_depth") != std::string::npos);
  BOOST_TEST(error_of("[transport]\n[channel]\nslope = 2.0\nwater_depth = 2.0\n").find("channel.slope") !=
             std::string::npos);
  BOOST_TEST(error_of("[transport]\n[channel]\nslope = 0.1\nwater_depth = 2.0\nwall_width = -1.0\n")
                 .find("channel.wall_width") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(settling_scene_refuses_channel_section) {
  BOOST_TEST(error_of("[settling]\n[channel]\nslope = 0.1\nwater_depth = 2.0\n").find("channel") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(channel_derives_the_shields_number_from_slope_and_depth) {
  // u_*^2 = g h sin(alpha): Theta = h sin(alpha)/(s - 1), the same from [physical]
  const auto a = scene::transport_case(
      scene::load_scene_text("[transport]\ns = 2.5\n[channel]\nslope = 0.1\nwater_depth = 2.0\n", "a.toml"));
  BOOST_TEST(a.flow.theta == 2.0 * std::sin(0.1) / 1.5, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(a.flow.slope == 0.1);
  BOOST_TEST(a.column.channel_depth == 2.0);
  const auto b = scene::transport_case(scene::load_scene_text(
      "[physical]\nd = 6e-3\nrho_p = 2500.0\nrho_f = 1000.0\nnu = 1e-6\n[transport]\n[channel]\nslope = 0.1\n"
      "water_depth = 2.0\n",
      "b.toml"));
  BOOST_TEST(b.flow.theta == a.flow.theta, boost::test_tools::tolerance(1e-12));
  // the shear-driven scene keeps its horizontal bed and boundary layer
  const auto c = scene::transport_case(scene::load_scene_text("[transport]\n", "c.toml"));
  BOOST_TEST(c.flow.slope == 0.0);
  BOOST_TEST(!c.column.channel());
}

BOOST_AUTO_TEST_CASE(hindrance_grain_walls_and_mesh_keys_are_read_bounded_and_refused_by_name) {
  const auto a = scene::transport_case(scene::load_scene_text(
      "[transport]\ns = 2.5\n[coupling]\nhindrance_exponent = 3.1\nviscous_mesh = false\n[channel]\nslope = 0.1\n"
      "water_depth = 2.0\ngrain_wall_mu = 0.4\ngrain_wall_k = 0.6\n",
      "a.toml"));
  BOOST_TEST(a.flow.hindrance_exponent == 3.1);
  BOOST_TEST(!a.column.viscous_mesh);
  BOOST_TEST(a.grain_walls.mu == 0.4);
  BOOST_TEST(a.grain_walls.k_janssen == 0.6);
  // off by default
  const auto b = scene::transport_case(scene::load_scene_text("[transport]\n", "b.toml"));
  BOOST_TEST(!b.flow.hindered());
  BOOST_TEST(b.column.viscous_mesh);
  BOOST_TEST(!b.grain_walls.enabled());
  BOOST_TEST(error_of("[transport]\n[coupling]\nhindrance_exponent = -1.0\n").find("coupling.hindrance_exponent") !=
             std::string::npos);
  BOOST_TEST(error_of("[transport]\n[channel]\nslope = 0.1\nwater_depth = 2.0\ngrain_wall_mu = -0.1\n")
                 .find("channel.grain_wall_mu") != std::string::npos);
  // the walls of a quasi-2D box only
  std::string e;
  try {
    scene::transport_case(scene::load_scene_text(
        "[transport]\n[grains]\nlayout = \"periodic_3d\"\nwidth = 4.0\n[channel]\nslope = 0.1\nwater_depth = 2.0\n"
        "grain_wall_mu = 0.4\n",
        "c.toml"));
  } catch (const InputError& x) {
    e = x.what();
  }
  BOOST_TEST(e.find("channel.grain_wall_mu") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(shipped_channel_scenes_are_valid) {
  for (const char* f : {"channel_frey2014_exp6.toml", "channel_frey2014_exp14.toml", "channel_frey2014_exp20.toml",
                        "channel_peer_yade.toml"})
    BOOST_CHECK_NO_THROW(scene::load_scene(std::string(SEDRANS_SOURCE_DIR) + "/validation/scenes/" + f));
}

BOOST_AUTO_TEST_SUITE_END()
