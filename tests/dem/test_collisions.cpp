// Binary collisions against the closed form of the linear spring-dashpot
// (paper "Contact forces"; NormalLinear header for the formulas).
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::dem;
using namespace sedrans::dem::test;

BOOST_AUTO_TEST_SUITE(dem_collisions)

BOOST_AUTO_TEST_CASE(paper_parameters_give_stated_restitution_and_contact_time) {
  // k = 5000, gamma = 4.7 (paper): t_c = pi/sqrt(2k/m - (gamma/m)^2) for a pair.
  const NormalLinear n{5000.0, 4.7};
  const double tc_pair = M_PI / std::sqrt(2 * 5000.0 - 4.7 * 4.7);
  BOOST_TEST(n.contact_time(0.5) == tc_pair, tt::tolerance(1e-12));
  BOOST_TEST(n.contact_time(0.5) == 0.0314506, tt::tolerance(1e-5));
  BOOST_TEST(n.restitution(0.5) == 0.862590, tt::tolerance(1e-5));
  // against the base (m_eff = m) the same law gives e = 0.90: the paper's "e = 0.9"
  BOOST_TEST(n.restitution(1.0) == 0.900806, tt::tolerance(1e-5));
  BOOST_TEST(n.contact_time(1.0) == 0.0444538, tt::tolerance(1e-5));
}

BOOST_AUTO_TEST_CASE(targets_round_trip_to_stiffness_and_damping) {
  for (double e : {0.3, 0.6, 0.9, 0.99}) {
    for (double meff : {0.5, 1.0}) {
      const NormalLinear n = NormalLinear::from_targets(0.02, e, meff);
      BOOST_TEST(n.contact_time(meff) == 0.02, tt::tolerance(1e-12));
      BOOST_TEST(n.restitution(meff) == e, tt::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(restitution_and_contact_time_match_spring_dashpot_for_grain_pairs) {
  // several (k, gamma), equal and unequal grains (reduced mass). N = 200 steps per t_c: the
  // restitution error grows like eta dt (dashpot evaluated with half-step
  // velocities, as in LAMMPS); see restitution_error_shrinks_with_steps_per_contact
  struct Case { double k, gamma, d0, d1; };
  for (Case c : {Case{5000, 4.7, 1, 1}, Case{2000, 20, 1, 1}, Case{20000, 2, 1, 1}, Case{5000, 4.7, 0.8, 1.2},
                 Case{1e5, 100, 1.2, 0.9}}) {
    ContactModel m;
    m.normal = {c.k, c.gamma};
    m.tangential.k_t = 2.0 / 7.0 * c.k;
    const double meff = reduced_mass(c.d0, c.d1);
    const Collision r = collide(m, c.d0, c.d1, false, 1.0, 0.0, 200);
    BOOST_TEST_CONTEXT("k = " << c.k << " gamma = " << c.gamma << " d = " << c.d0 << "," << c.d1) {
      BOOST_TEST(r.restitution == m.normal.restitution(meff), tt::tolerance(5e-3));
      BOOST_TEST(r.contact_time == m.normal.contact_time(meff), tt::tolerance(5e-3));
    }
  }
}

BOOST_AUTO_TEST_CASE(restitution_and_contact_time_match_spring_dashpot_against_base) {
  for (double gamma : {4.7, 30.0}) {
    ContactModel m;
    m.normal.gamma = gamma;
    for (bool floor : {false, true}) {
      const double d0 = 1.1;
      const double meff = d0 * d0 * d0;  // the base does not move
      const Collision r = collide(m, d0, floor ? 0.0 : 1.0, true, 1.0, 0.0, 200);
      BOOST_TEST_CONTEXT((floor ? "flat floor" : "fixed grain") << " gamma = " << gamma) {
        BOOST_TEST(r.restitution == m.normal.restitution(meff), tt::tolerance(5e-3));
        BOOST_TEST(r.contact_time == m.normal.contact_time(meff), tt::tolerance(5e-3));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(restitution_error_shrinks_with_steps_per_contact) {
  // accuracy study behind default_steps_per_contact = 50
  const ContactModel m;
  double prev = 1.0;
  for (int N : {12, 25, 50, 100, 200}) {
    const Collision r = collide(m, 1, 1, false, 1.0, 0.0, N);
    const double err = std::abs(r.restitution / m.normal.restitution(0.5) - 1.0);
    BOOST_TEST_MESSAGE("N = " << N << ": relative restitution error " << err);
    BOOST_TEST(err < prev);
    if (N == 50) BOOST_TEST(err < 1e-3);  // paper parameters at the default N
    prev = err;
  }
}

BOOST_AUTO_TEST_CASE(quasi_2d_kernel_equals_3d_kernel_in_the_plane) {
  const ContactModel m;
  const Collision a = collide(m, 1.0, 0.9, false, 1.0, 0.7, 50, Layout::periodic_3d);
  const Collision b = collide(m, 1.0, 0.9, false, 1.0, 0.7, 50, Layout::quasi_2d);
  // 3D projects the stored displacement onto the tangent plane, quasi-2D turns
  // it exactly (scalar along t): they differ by the ~1e-7 magnitude loss
  BOOST_TEST(a.v_after.x == b.v_after.x, tt::tolerance(1e-5));
  BOOST_TEST(a.v_after.z == b.v_after.z, tt::tolerance(1e-5));
  BOOST_TEST(a.w_after.y == b.w_after.y, tt::tolerance(1e-5));
}

// Oblique impacts on the flat floor. With gamma_n = 0 and k_t = 2/7 k_n the
// normal and tangential oscillations share omega_0, so |F_t|/F_n = (2/7) psi
// stays constant (psi = v_t0/v_n0): the contact sticks throughout iff
// psi <= 7/2 mu, and then the contact-point tangential velocity is exactly
// reversed (tangential restitution beta = 1).
BOOST_AUTO_TEST_CASE(oblique_impact_sticks_and_reverses_tangential_velocity_below_coulomb_limit) {
  ContactModel m;
  m.normal.gamma = 0.0;
  m.tangential.mu = 0.5;
  for (double psi : {0.5, 1.0, 1.7}) {
    const Collision r = collide(m, 1.0, 0.0, true, 1.0, psi, 200);
    const double vt_after = r.v_after.x - 0.5 * r.w_after.y;  // v_x - r w_y at the contact point
    BOOST_TEST_CONTEXT("psi = " << psi) {
      BOOST_TEST(-vt_after / psi == 1.0, tt::tolerance(5e-3));
      BOOST_TEST(r.restitution == 1.0, tt::tolerance(1e-3));
    }
  }
  // for k_t != 2/7 k_n (mu large: sticking) beta = -cos(pi omega_t/omega_0),
  // omega_t = sqrt(7 k_t/(2 m))
  m.tangential.k_t = 0.2 * m.normal.k;
  m.tangential.mu = 1e3;
  const Collision r = collide(m, 1.0, 0.0, true, 1.0, 0.3, 400);
  const double beta = -(r.v_after.x - 0.5 * r.w_after.y) / 0.3;
  BOOST_TEST(beta == -std::cos(M_PI * std::sqrt(3.5 * 0.2)), tt::tolerance(1e-2));
}

BOOST_AUTO_TEST_CASE(oblique_impact_slides_with_coulomb_impulse_above_limit) {
  // Sliding all along the contact: Delta v_x = -mu J/m, with
  // J = int |F_n| dt = m (v0 (1 - e) + 2 u*) for the undamped-clamp-free law,
  // u* = max separation rate (where F_n changes sign).
  const ContactModel m;  // paper parameters, mu = 0.5
  const double vn0 = 1.0, psi = 10.0;
  const double meff = 1.0, eta = m.normal.damping_rate(meff), w = m.normal.angular_frequency(meff);
  const double e = m.normal.restitution(meff);
  const double ts = (M_PI - std::atan(2 * eta * w / (w * w - eta * eta))) / w;
  const double ustar = -vn0 * std::exp(-eta * ts) * (std::cos(w * ts) - eta / w * std::sin(w * ts));
  const double J = meff * (vn0 * (1 - e) + 2 * ustar);
  const Collision r = collide(m, 1.0, 0.0, true, vn0, psi, 200);
  BOOST_TEST(psi - r.v_after.x == m.tangential.mu * J, tt::tolerance(5e-3));
  // rotation: I dw/dt = r mu |F_n|  ->  w = r mu J / I = 0.5 mu J/(1/10)
  BOOST_TEST(r.w_after.y == 0.5 * m.tangential.mu * J / 0.1, tt::tolerance(5e-3));
}

BOOST_AUTO_TEST_CASE(oblique_grain_pair_sticks_and_reverses_tangential_velocity) {
  // grain-grain version (m_eff = m/2 in both directions): the normal turns a
  // little during the contact, hence the looser tolerance.
  ContactModel m;
  m.normal.gamma = 0.0;
  const double psi = 0.5;
  const Collision r = collide(m, 1.0, 1.0, false, 1.0, psi, 200);
  // grain 1 gets the opposite impulse: v_t,rel after = 2 (v_x0 - 0.5 w_y0) for equal grains
  const double vt_after = 2.0 * r.v_after.x - psi - r.w_after.y;
  BOOST_TEST(-vt_after / psi == 1.0, tt::tolerance(2e-2));
}

// ---- Hertz-Mindlin (contact/hertz_mindlin.hpp) ----

BOOST_AUTO_TEST_CASE(hertz_contact_time_constant_is_the_beta_function_integral) {
  // t_c = 2 (delta_max/v) int_0^1 dx/sqrt(1 - x^(5/2)) = (4/5) B(2/5, 1/2) delta_max/v
  const double c = 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  BOOST_TEST(c == 2.943275, tt::tolerance(2e-7));
  // in the form t_c = C (m_eff^2/(R E*^2 v))^(1/5): C = c (15/16)^(2/5)
  const HertzMindlin h;
  const double m = 0.5, R = 0.25, v = 1.7;
  const double form = 2.868266 * std::pow(m * m / (R * h.E_star * h.E_star * v), 0.2);
  BOOST_TEST(c * std::pow(15.0 / 16.0, 0.4) == 2.868266, tt::tolerance(1e-6));
  BOOST_TEST(h.contact_time_elastic(m, R, v) == form, tt::tolerance(1e-6));
  // the scaled collision without damping: e = 1, s_c = c (5/4)^(2/5)
  const auto [e0, s0] = HertzMindlin::scaled_collision(0.0);
  BOOST_TEST(e0 == 1.0, tt::tolerance(1e-6));
  BOOST_TEST(s0 == c * std::pow(1.25, 0.4), tt::tolerance(1e-6));
  BOOST_TEST_MESSAGE("Hertz: C = " << c << ", t_c(m = 1/2, R = 1/4, E* = 8e4, v = 1) = "
                                   << h.contact_time_elastic(0.5, 0.25, 1.0));
}

BOOST_AUTO_TEST_CASE(hertz_elastic_collision_lasts_the_hertz_contact_time) {
  // alpha = 0: the simulated contact time against the closed form, at
  // several impact speeds (t_c ~ v^(-1/5)), equal and unequal grains, a
  // fixed grain and the floor; the energy comes back (e = 1).
  const ContactModel m = ContactModel::hertz_mindlin(8e4, 0.3, 1.0, 0.5);
  struct Case { double d0, d1; bool fixed; };
  for (Case c : {Case{1, 1, false}, Case{0.8, 1.2, false}, Case{1, 1, true}, Case{1.1, 0.0, true}}) {
    for (double v : {0.3, 1.0, 5.0}) {
      const bool floor = c.d1 <= 0.0;
      const double meff = c.fixed ? c.d0 * c.d0 * c.d0 : reduced_mass(c.d0, c.d1);
      const double R = floor ? 0.5 * c.d0 : 0.5 * c.d0 * c.d1 / (c.d0 + c.d1);
      const Collision r = collide(m, c.d0, c.d1, c.fixed, v, 0.0, 200);
      BOOST_TEST_CONTEXT("d = " << c.d0 << "," << c.d1 << (c.fixed ? " fixed" : "") << " v = " << v) {
        BOOST_TEST(r.contact_time == m.hertz.contact_time_elastic(meff, R, v), tt::tolerance(1e-4));  // (200 steps per t_c)
        BOOST_TEST(r.restitution == 1.0, tt::tolerance(1e-5));
      }
      BOOST_TEST_MESSAGE("Hertz elastic d = " << c.d0 << "," << c.d1 << (c.fixed ? " fixed" : "") << " v = " << v
                                             << ": t_c " << r.contact_time << " (closed form "
                                             << m.hertz.contact_time_elastic(meff, R, v) << "), e " << r.restitution);
    }
  }
}

BOOST_AUTO_TEST_CASE(hertz_damping_gives_one_restitution_at_every_impact_speed) {
  // The Tsuji-form damping (delta^(1/4)) makes e a function of alpha alone:
  // the simulated restitution equals the target at impact speeds 0.3 to 5,
  // for a pair and against the floor, and the contact time follows the
  // scaled collision (t* s_c(alpha)).
  for (double e : {0.5, 0.8626, 0.95}) {
    const ContactModel m = ContactModel::hertz_mindlin(8e4, 0.3, e, 0.5);
    BOOST_TEST(m.hertz.restitution() == e, tt::tolerance(1e-6));
    for (double v : {0.3, 1.0, 5.0})
      for (bool floor : {false, true}) {
        const Collision r = collide(m, 1.0, floor ? 0.0 : 1.0, floor, v, 0.0, 200);
        const double meff = floor ? 1.0 : 0.5, R = floor ? 0.5 : 0.25;
        BOOST_TEST_CONTEXT("e = " << e << " v = " << v << (floor ? " floor" : " pair")) {
          BOOST_TEST(r.restitution == e, tt::tolerance(5e-3));
          BOOST_TEST(r.contact_time == m.hertz.contact_time(meff, R, v), tt::tolerance(5e-3));
        }
        if (v == 1.0 && !floor)
          BOOST_TEST_MESSAGE("Hertz e = " << e << " (alpha = " << m.hertz.alpha << "): simulated e = "
                                          << r.restitution << ", t_c = " << r.contact_time);
      }
  }
}

BOOST_AUTO_TEST_CASE(mindlin_tangential_stiffness_follows_the_contact_radius) {
  // k_t = 8 G* sqrt(R delta), k_t / (2 E* sqrt(R delta)) = 2 (1 - nu)/(2 - nu)
  ContactModel m = ContactModel::hertz_mindlin(8e4, 0.25, 0.9, 0.5);
  auto law = HertzMindlin::Law::from(m);
  law.set_pair(0.5, 0.5, 1.0, 1.0);
  for (double delta : {1e-4, 1e-3, 1e-2}) {
    const double kn_tangent = 2.0 * m.hertz.E_star * std::sqrt(0.25 * delta);
    BOOST_TEST(law.tangential(delta).kt / kn_tangent == 2.0 * 0.75 / 1.75, tt::tolerance(1e-12));
    // the elastic normal force (4/3) E* sqrt(R) delta^(3/2)
    BOOST_TEST(law.normal(delta, 0.0) == 4.0 / 3.0 * m.hertz.E_star * 0.5 * std::pow(delta, 1.5), tt::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(hertz_parameters_are_refused_by_name) {
  try { ContactModel::hertz_mindlin(8e4, 0.3, 1.5, 0.5); BOOST_FAIL("e = 1.5 accepted"); }
  catch (const sedrans::InputError& x) { BOOST_TEST(std::string(x.what()).find("contact.restitution") != std::string::npos); }
  ContactModel m = ContactModel::hertz_mindlin(8e4, 0.3, 0.9, 0.5);
  m.hertz.E_star = -1;
  try { m.validate(); BOOST_FAIL("E* < 0 accepted"); }
  catch (const sedrans::InputError& x) { BOOST_TEST(std::string(x.what()).find("contact.hertz_modulus") != std::string::npos); }
  try { contact_law_named("hooke"); BOOST_FAIL("unknown law accepted"); }
  catch (const sedrans::InputError& x) { BOOST_TEST(std::string(x.what()).find("hertz_mindlin") != std::string::npos); }
}

BOOST_AUTO_TEST_SUITE_END()
