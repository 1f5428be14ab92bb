// Controls for the saturation transients (validate_saturation): a step change
// of the Shields number of a running solver, and the inflow strip of zero flux.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>

#include "coupling/dem_access.hpp"
#include "coupling/inflow.hpp"
#include "helpers.hpp"

namespace tt = boost::test_tools;
using namespace sedrans;

namespace {
struct Bed {
  dem::System sys{test::quasi2d(40.0), dem::ContactModel::paper()};
  double zs;
  std::unique_ptr<coupling::CoupledSolver> solver;
  explicit Bed(double theta) {
    zs = test::hex_bed(sys, 12, 40);
    coupling::FlowParams flow;
    flow.theta = theta;
    coupling::LayerSpec l;
    l.height = 20.0;
    solver = std::make_unique<coupling::CoupledSolver>(sys, flow, coupling::ColumnSpec{}, l, coupling::Schedule{}, zs);
    solver->initialise();
  }
};
}  // namespace

BOOST_AUTO_TEST_SUITE(transient)

BOOST_AUTO_TEST_CASE(set_theta_gives_the_fluid_of_a_solver_built_at_the_new_theta) {
  Bed stepped(0.3), direct(0.15);
  stepped.solver->set_theta(0.15);
  BOOST_TEST(stepped.solver->flow().theta == 0.15);
  for (double dz : {-1.0, 0.0, 0.5, 2.0, 10.0}) {
    const double z = stepped.zs + dz;
    BOOST_TEST(stepped.solver->fluid_u(z) == direct.solver->fluid_u(z), tt::tolerance(1e-6));
  }
  BOOST_CHECK_THROW(stepped.solver->set_theta(-1.0), InputError);
}

BOOST_AUTO_TEST_CASE(inflow_strip_holds_its_grains_and_with_refill_recycles_those_above_the_cut) {
  Bed b(0.3);
  auto& sys = b.sys;
  coupling::InflowSpec in;
  in.width = 5.0;
  in.recycle_interval = sys.dt();  // recycle at every apply
  in.refill = true;
  coupling::InflowStrip strip(sys, in, b.zs);
  auto& p = sys.mutable_particles();
  // a bed grain in the strip, moving
  std::size_t bed_grain = p.size();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (strip.in_strip(p.pos[i].x) && p.pos[i].z < b.zs) { bed_grain = i; break; }
  BOOST_REQUIRE(bed_grain < p.size());
  p.mot[bed_grain].vx = 1.0;
  // a grain above the cut in the strip (arrived through the periodic boundary)
  const std::size_t flyer = sys.add({2.0, 0.5, b.zs + 3.0}, 1.0, {3.0, 0.0, 0.5});
  coupling::InflowStrip strip2(sys, in, b.zs);  // after add: the particle arrays may have moved
  strip2.apply(sys);
  const auto& q = sys.particles();
  BOOST_TEST(q.mot[bed_grain].vx == 0.0);
  BOOST_TEST(strip2.stats().recycled == 1);
  BOOST_TEST(!strip2.in_strip(q.pos[flyer].x));
  BOOST_TEST(q.mot[flyer].vx == 0.0);
  BOOST_TEST(q.mot[flyer].vz == 0.0);
  // no overlap with any other grain
  for (std::size_t j = 0; j < q.size(); ++j) {
    if (j == flyer) continue;
    const double dx = q.pos[j].x - q.pos[flyer].x, dz = q.pos[j].z - q.pos[flyer].z;
    BOOST_TEST(std::hypot(dx, dz) >= q.pos[j].r + q.pos[flyer].r);
  }
}

BOOST_AUTO_TEST_CASE(inflow_strip_refuses_a_strip_wider_than_half_the_box) {
  Bed b(0.3);
  coupling::InflowSpec in;
  in.width = 30.0;
  BOOST_CHECK_THROW(coupling::InflowStrip(b.sys, in, b.zs), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
