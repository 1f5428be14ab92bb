// Binning of the grain feedback (eq:F, eq:ff, eq:taup): conservation of the
// grain volume and of the total drag, and the linearised drag identity.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numeric>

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

BOOST_AUTO_TEST_CASE(layers_conserve_grain_volume_and_total_drag) {
  const double area = 20.0, to_col = 3.7, u_star = 0.6;
  FeedbackBins fb(BinGrid{0.0, 0.1, 300, area}, to_col, u_star);
  double vol = 0, fx = 0;
  for (int i = 0; i < 50; ++i) {
    const double z = 2.0 + 0.37 * i, r = 0.4 + 0.004 * i, V = M_PI / 6.0 * std::pow(2 * r, 3), f = 0.01 * i - 0.1;
    fb.add(z, r, V, f, 0.2, 0.3);
    vol += V;
    fx += f;
  }
  fb.end_sample();
  fb.close_block(1.0);
  const auto& phi = fb.phi();
  const auto& D = fb.drag();
  BOOST_TEST(std::accumulate(phi.begin(), phi.end(), 0.0) * 0.1 * area == vol, tt::tolerance(1e-12));
  BOOST_TEST(std::accumulate(D.begin(), D.end(), 0.0) * 0.1 * area == to_col * fx, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(linear_drag_has_no_source_term) {
  // f = G u_p exactly (Stokes drag on a static grain): A0 = 0 and
  // A0 + A1 u reproduces the drag wherever u is linear across the layers.
  FeedbackBins fb(BinGrid{0.0, 0.1, 100, 5.0}, 1.0, 1.0);
  for (int i = 0; i < 30; ++i) {
    const double z = 1.0 + 0.123 * i, u = 0.5 * z;
    fb.add(z, 0.5, 0.5, 0.8 * u, 0.8, u);
  }
  fb.end_sample();
  fb.close_block(1.0);
  for (std::size_t k = 0; k < 100; ++k) {
    BOOST_TEST(fb.a0()[k] == 0.0, tt::tolerance(1e-12));
    const double z = fb.grid().centre(k);
    BOOST_TEST(fb.a0()[k] + fb.a1()[k] * 0.5 * z == fb.drag()[k], tt::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(moving_average_weights_blocks_by_the_schedule) {
  FeedbackBins fb(BinGrid{0.0, 1.0, 10, 1.0}, 1.0, 1.0);
  fb.add(5.5, 0.3, 1.0, 2.0, 0.0, 0.0);
  fb.end_sample();
  fb.close_block(0.25);  // the first block replaces the averages
  BOOST_TEST(fb.drag()[5] == 2.0, tt::tolerance(1e-14));
  fb.add(5.5, 0.3, 1.0, 6.0, 0.0, 0.0);
  fb.end_sample();
  fb.close_block(0.25);
  BOOST_TEST(fb.drag()[5] == 0.75 * 2.0 + 0.25 * 6.0, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(empty_grid_is_refused) {
  BOOST_CHECK_THROW(FeedbackBins(BinGrid{0.0, 0.1, 0, 1.0}, 1.0, 1.0), sedrans::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
