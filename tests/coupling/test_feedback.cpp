// Binning of the grain feedback (eq:F, eq:ff, eq:taup): conservation of the
// grain volume and of the total drag, and the linearised drag identity.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numeric>
#include <vector>

#include "core/errors.hpp"
#include "coupling/feedback.hpp"

namespace tt = boost::test_tools;
using namespace sedrans::coupling;

BOOST_AUTO_TEST_SUITE(feedback)

BOOST_AUTO_TEST_CASE(sphere_slice_weights_sum_to_one_and_are_symmetric) {
  BinGrid g{0.0, 0.1, 200, 10.0};
  for (double zc : {3.0, 3.05, 7.3217, 10.0001}) {
    for (double r : {0.4, 0.5, 0.6}) {
      double sum = 0, first = -1, last = 0;
      for_each_slice(g, zc, r, [&](std::size_t, double w) {
        sum += w;
        if (first < 0) first = w;
        last = w;
      });
      BOOST_TEST(sum == 1.0, tt::tolerance(1e-12));
      if (std::fabs(std::fmod(zc - r, 0.1)) < 1e-12) BOOST_TEST(first == last, tt::tolerance(1e-9));
    }
  }
}

BOOST_AUTO_TEST_CASE(binned_volumes_equal_the_slice_weights_layer_by_layer) {
  // FeedbackBins::add computes each slice from its own faces (vectorised);
  // it must give for_each_slice's weights in every layer, also for spheres
  // cut by the bottom or the top of the grid.
  const BinGrid g{0.0, 0.1, 40, 1.0};
  for (double zc : {0.2, 1.05, 2.3217, 3.9, 4.3}) {
    for (double r : {0.05, 0.4, 0.6}) {
      FeedbackBins fb(g, 1.0, 1.0);
      fb.add(zc, r, 1.0, 0.0, 0.0);
      fb.end_sample();
      fb.close_block();
      std::vector<double> want(g.n, 0.0);
      for_each_slice(g, zc, r, [&](std::size_t k, double w) { want[k] = w; });
      for (std::size_t k = 0; k < g.n; ++k)
        BOOST_TEST(fb.phi()[k] * g.area * g.dz == want[k], tt::tolerance(1e-12));
    }
  }
}

BOOST_AUTO_TEST_CASE(layers_conserve_grain_volume_and_total_drag) {
  const double area = 20.0, to_col = 3.7, u_star = 0.6;
  FeedbackBins fb(BinGrid{0.0, 0.1, 300, area}, to_col, u_star);
  double vol = 0, fx = 0;
  for (int i = 0; i < 50; ++i) {
    const double z = 2.0 + 0.37 * i, r = 0.4 + 0.004 * i, V = M_PI / 6.0 * std::pow(2 * r, 3), f = 0.01 * i - 0.1;
    fb.add(z, r, V, f, 0.2);
    vol += V;
    fx += f;
  }
  fb.end_sample();
  fb.close_block();
  const auto& phi = fb.phi();
  const auto& D = fb.drag();
  BOOST_TEST(std::accumulate(phi.begin(), phi.end(), 0.0) * 0.1 * area == vol, tt::tolerance(1e-12));
  BOOST_TEST(std::accumulate(D.begin(), D.end(), 0.0) * 0.1 * area == to_col * fx, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(cloud_in_cell_keeps_the_first_moment_of_the_drag) {
  // sum_k D_k z_k = sum_p f_p z_p / (A dz): the drag is placed at the grains' heights.
  const double area = 5.0;
  FeedbackBins fb(BinGrid{0.0, 0.1, 100, area}, 1.0, 1.0);
  double m = 0;
  for (int i = 0; i < 30; ++i) {
    const double z = 1.0 + 0.123 * i, f = 0.3 + 0.01 * i;
    fb.add(z, 0.5, 0.5, f, 0.8);
    m += f * z;
  }
  fb.end_sample();
  fb.close_block();
  double mk = 0;
  for (std::size_t k = 0; k < 100; ++k) mk += fb.drag()[k] * fb.grid().centre(k);
  BOOST_TEST(mk * area * 0.1 == m, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(block_means_restart_after_each_block) {
  FeedbackBins fb(BinGrid{0.0, 1.0, 10, 1.0}, 1.0, 1.0);
  fb.add(5.5, 0.3, 1.0, 2.0, 0.0);
  fb.end_sample();
  fb.add(5.5, 0.3, 1.0, 4.0, 0.0);
  fb.end_sample();
  BOOST_TEST(fb.close_block());
  BOOST_TEST(fb.drag()[5] == 3.0, tt::tolerance(1e-14));  // mean over the two samples
  BOOST_TEST(!fb.close_block());                           // nothing sampled since
  fb.add(5.5, 0.3, 1.0, 6.0, 0.0);
  fb.end_sample();
  fb.close_block();
  BOOST_TEST(fb.drag()[5] == 6.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(empty_grid_is_refused) {
  BOOST_CHECK_THROW(FeedbackBins(BinGrid{0.0, 0.1, 1, 1.0}, 1.0, 1.0), sedrans::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
