#pragma once
// Small helpers shared by the models/ unit tests.
#include <cmath>
#include <cstdio>
#include <exception>
#include <numeric>
#include <string>
#include <vector>

namespace sedrans::models::test {

// Predicate for BOOST_CHECK_EXCEPTION: the message names `key`.
inline auto names(std::string key) {
  return [key](const std::exception& e) {
    const bool ok = std::string(e.what()).find(key) != std::string::npos;
    if (!ok) std::fprintf(stderr, "message \"%s\" does not name \"%s\"\n", e.what(), key.c_str());
    return ok;
  };
}

inline std::vector<double> logspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = std::pow(10.0, lo + (hi - lo) * i / (n - 1));
  return v;
}

inline std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (n - 1);
  return v;
}

// Sample mean and standard deviation of Monte-Carlo replicas.
struct Scatter {
  double mean;
  double sd;
};
inline Scatter scatter(const std::vector<double>& v) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return {m, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

inline double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace sedrans::models::test
