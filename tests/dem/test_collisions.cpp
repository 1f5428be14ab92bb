// Binary collisions against the closed form of the linear spring-dashpot
// (paper "Contact forces"; NormalLinear header for the formulas).
#include <boost/test/unit_test.hpp>
#include <cmath>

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

BOOST_AUTO_TEST_SUITE_END()
