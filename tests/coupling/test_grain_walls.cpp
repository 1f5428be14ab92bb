// Friction of the lateral walls of a quasi-2D flume on the grains
// (models::GrainWallFriction, channel.grain_wall_mu; a model: Janssen's
// lateral load from the buoyant weight of the grains above, Coulomb friction
// against the grain's slip).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "coupling/dem_access.hpp"
#include "helpers.hpp"
#include "models/channel.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

BOOST_AUTO_TEST_SUITE(grain_walls)

BOOST_AUTO_TEST_CASE(wall_load_is_janssens_lateral_stress_over_the_wall_area_of_a_grain) {
  models::GrainWallFriction w;
  w.mu = 0.4;
  w.k_janssen = 0.5;
  w.width = 1.0;
  // a grain under 3 d of packing at phi = 0.6, s = 2.5: P = 1.8 (rho_p - rho_f) g d on each wall
  // the lateral stress K P over (pi/6)/(phi W) d^2: N = 2 K P (pi/6)/(phi W) (rho_p - rho_f) g d^3
  const double P = 3.0 * 0.6, s = 2.5;
  const double n_si = 2.0 * 0.5 * P * (M_PI / 6.0) / 0.6 * (1.0 - 1.0 / s);  // in (pi/6) rho_p g d^3 ... of m g
  BOOST_TEST(models::grain_wall_load(w, P, 0.6, s) == n_si / (M_PI / 6.0), tt::tolerance(1e-14));
  // no load above the grains; the dilute floor of phi
  BOOST_TEST(models::grain_wall_load(w, 0.0, 0.3, s) == 0.0);
  BOOST_TEST(models::grain_wall_load(w, 0.1, 0.001, s) == models::grain_wall_load(w, 0.1, 0.05, s));
}

BOOST_AUTO_TEST_CASE(coulomb_friction_opposes_the_slip_with_magnitude_mu_n_above_the_regularisation) {
  models::GrainWallFriction w;
  w.mu = 0.4;
  double fx = 0, fz = 0;
  models::grain_wall_friction(w, 2.0, 0.3, -0.4, fx, fz);
  BOOST_TEST(std::hypot(fx, fz) == 0.4 * 2.0, tt::tolerance(1e-14));
  BOOST_TEST(fx * 0.3 + fz * -0.4 == -0.8 * 0.5, tt::tolerance(1e-14));  // antiparallel to v (|v| = 0.5)
  // below v_reg: linear in v, zero at rest
  models::grain_wall_friction(w, 2.0, 0.5 * w.v_reg, 0.0, fx, fz);
  BOOST_TEST(fx == -0.4, tt::tolerance(1e-14));
  models::grain_wall_friction(w, 2.0, 0.0, 0.0, fx, fz);
  BOOST_TEST(fx == 0.0);
  BOOST_TEST(fz == 0.0);
}

BOOST_AUTO_TEST_CASE(a_grain_sliding_along_the_walls_decelerates_at_mu_n_over_m) {
  // one free grain (no gravity, no contacts) launched at v0 along x under a
  // constant wall load n: v(t) = v0 - mu n t/m, m = d^3 = 1 [m], until it
  // stops (below v_reg the friction is viscous, v -> 0 exponentially)
  dem::System sys{test::quasi2d(20.0), dem::ContactModel::paper()};
  sys.set_gravity({0.0, 0.0, 0.0});
  sys.mutable_particles().add({5.0, 0.5, 5.0}, 1.0, {1.0, 0.0, 0.0});
  models::GrainWallFriction w;
  w.mu = 0.4;
  const double n = 0.5, v0 = 1.0, a = w.mu * n;
  auto ext = [&](const dem::Particles& p, double, dem::ForceView v) {
    const auto g = coupling::dem_access::grain(p, 0);
    double fx = 0, fz = 0;
    models::grain_wall_friction(w, n, g.vx, g.vz, fx, fz);
    coupling::dem_access::add_force(v, 0, fx, 0.0, fz);
  };
  const double t_half = 0.5 * v0 / a;  // v = v0/2
  const long steps = std::lround(t_half / sys.dt());
  for (long i = 0; i < steps; ++i) sys.step(ext);
  const double t = static_cast<double>(steps) * sys.dt();
  BOOST_TEST(sys.particles().velocity(0).x == v0 - a * t, tt::tolerance(1e-9));
  BOOST_TEST(sys.particles().position(0).x == 5.0 + v0 * t - 0.5 * a * t * t, tt::tolerance(1e-6));
  // run past the stopping time v0/a: the grain stops (|v| < v_reg) and stays
  for (long i = 0; i < steps + std::lround(20.0 / sys.dt()); ++i) sys.step(ext);
  BOOST_TEST(std::fabs(sys.particles().velocity(0).x) < w.v_reg);
  BOOST_TEST(sys.particles().velocity(0).x >= 0.0);
}

BOOST_AUTO_TEST_CASE(walls_load_the_grains_of_a_channel_bed_leave_them_at_rest_alone_and_slow_them_when_kicked) {
  test::StaticChannel free(10.0), walls(10.0, {.grain_wall_mu = 0.4});
  auto forces = [](test::StaticChannel& c) {
    c.sys.prepare();
    std::vector<dem::Load> f(c.sys.particles().size());
    c.solver->add_fluid_forces(c.sys.particles(), coupling::dem_access::make_view(f), false);
    return f;
  };
  // at rest the regularised friction vanishes: the same fluid forces on
  // every grain of the static bed, with walls and without
  const auto f0 = forces(free), f1 = forces(walls);
  for (std::size_t i = 0; i < f0.size(); ++i) {
    BOOST_TEST_REQUIRE(f1[i].fx == f0[i].fx);
    BOOST_TEST_REQUIRE(f1[i].fz == f0[i].fz);
  }
  // a grain deep in the bed sliding along x (above v_reg) is held back by
  // mu N, N > 0 the walls' load of the grains above it (Janssen); the
  // vertical force is unchanged (no vertical slip)
  std::size_t deep = 0;
  for (std::size_t i = 0; i < free.sys.particles().size(); ++i)
    if (std::fabs(free.sys.particles().position(i).z - (free.zs - 4.0)) <
        std::fabs(free.sys.particles().position(deep).z - (free.zs - 4.0)))
      deep = i;
  for (auto* c : {&free, &walls}) coupling::dem_access::set_velocity(c->sys.mutable_particles(), deep, 0.5, 0.0);
  const auto m0 = forces(free), m1 = forces(walls);
  BOOST_TEST(m1[deep].fx < m0[deep].fx);
  BOOST_TEST(m1[deep].fz == m0[deep].fz);
  for (auto* c : {&free, &walls}) coupling::dem_access::set_velocity(c->sys.mutable_particles(), deep, 0.0, 0.0);
  // kicked: the surface grains slow down faster with the walls
  auto kicked = [](test::StaticChannel& c) {
    c.solver->kick_surface(2.0);
    c.solver->run(0.5, 0, {});
    const auto& p = c.sys.particles();
    double su = 0;
    int k = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position(i).z > c.zs - 0.5) { su += p.velocity(i).x; ++k; }
    return su / k;
  };
  const double u0 = kicked(free), u1 = kicked(walls);
  BOOST_TEST_MESSAGE("surface grains' mean u after a kick: " << u0 << " without walls, " << u1 << " with");
  BOOST_TEST(u1 < u0);
}

BOOST_AUTO_TEST_CASE(grain_wall_friction_is_refused_in_a_3d_box) {
  dem::Domain d;
  d.layout = dem::Layout::periodic_3d;
  d.length_x = 10.0;
  d.width_y = 10.0;
  dem::System sys{d, dem::ContactModel::paper()};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) sys.add({i + 0.5, j + 0.5, 0.5}, 1.0);
  coupling::FlowParams flow;
  coupling::LayerSpec l;
  l.height = 10.0;
  coupling::ColumnSpec spec;
  spec.start_depth = 0.6;
  coupling::CoupledSolver solver(sys, flow, spec, l, coupling::Schedule{}, 1.0);
  models::GrainWallFriction w;
  w.mu = 0.4;
  BOOST_CHECK_THROW(solver.set_grain_wall_friction(w), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
