#include "fluid/volume_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"

namespace sedrans::fluid {

namespace {

// Inverse of erfc on (0, 1] by bisection (only used once per solve).
double erfc_inverse(double y) {
  double lo = 0.0, hi = 30.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (std::erfc(mid) > y) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TabulatedVolumeFraction read_volume_fraction_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("volume fraction table '" + path.string() + "': cannot open the file");
  TabulatedVolumeFraction t;
  t.source = path.string();
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream row(line);
    double z = 0.0, p = 0.0;
    if (!(row >> z >> p))
      throw InputError("volume fraction table '" + t.source + "', line " + std::to_string(lineno) +
                       ": expected two numbers 'z phi', got '" + line + "'");
    t.z.push_back(z);
    t.phi.push_back(p);
  }
  validate(VolumeFraction{t});
  return t;
}

void validate(const VolumeFraction& phi) {
  if (const auto* a = std::get_if<AnalyticVolumeFraction>(&phi)) {
    if (!(a->phi_b > 0.0 && a->phi_b < 0.75))
      throw InputError("volume fraction: phi_b = " + core::format_double(a->phi_b) +
                       " is outside (0, 0.75) (random packings of spheres: 0.55-0.64)");
    if (!(a->width > 0.0 && a->width < 10.0))
      throw InputError("volume fraction: width = " + core::format_double(a->width) +
                       " is outside (0, 10) d (a grain-scale surface: ~0.5)");
    return;
  }
  const auto& t = std::get<TabulatedVolumeFraction>(phi);
  const std::string where = "volume fraction table '" + t.source + "'";
  if (t.z.size() < 2 || t.z.size() != t.phi.size())
    throw InputError(where + ": needs at least 2 rows of (z, phi)");
  for (std::size_t i = 0; i < t.z.size(); ++i) {
    if (!std::isfinite(t.z[i]) || !(t.phi[i] >= 0.0 && t.phi[i] < 1.0))
      throw InputError(where + ", row " + std::to_string(i + 1) + ": phi = " + core::format_double(t.phi[i]) +
                       " is outside [0, 1)");
    if (i > 0 && !(t.z[i] > t.z[i - 1]))
      throw InputError(where + ", row " + std::to_string(i + 1) + ": z = " + core::format_double(t.z[i]) +
                       " does not increase (previous " + core::format_double(t.z[i - 1]) + ")");
  }
  if (!(t.phi.front() > 0.0))
    throw InputError(where + ": the first row must lie inside the bed (phi > 0)");
  if (t.phi.back() > 0.01 * t.phi.front())
    throw InputError(where + ": the last row has phi = " + core::format_double(t.phi.back()) +
                     " > 1% of the bed value; extend the table above the transport layer");
}

double volume_fraction(const VolumeFraction& phi, double z) {
  if (const auto* a = std::get_if<AnalyticVolumeFraction>(&phi)) {
    if (a->shape == PhiShape::erfc) return 0.5 * a->phi_b * std::erfc(z / a->width);
    return 0.5 * a->phi_b * (1.0 - std::tanh(z / a->width));
  }
  const auto& t = std::get<TabulatedVolumeFraction>(phi);
  if (z <= t.z.front()) return t.phi.front();
  if (z >= t.z.back()) return 0.0;
  const auto it = std::upper_bound(t.z.begin(), t.z.end(), z);
  const std::size_t i = static_cast<std::size_t>(it - t.z.begin());
  const double s = (z - t.z[i - 1]) / (t.z[i] - t.z[i - 1]);
  return t.phi[i - 1] + s * (t.phi[i] - t.phi[i - 1]);
}

double bed_volume_fraction(const VolumeFraction& phi) {
  if (const auto* a = std::get_if<AnalyticVolumeFraction>(&phi)) return a->phi_b;
  return std::get<TabulatedVolumeFraction>(phi).phi.front();
}

double volume_fraction_top(const VolumeFraction& phi, double eps) {
  if (const auto* a = std::get_if<AnalyticVolumeFraction>(&phi)) {
    // phi/phi_b = erfc(x)/2 < eps; tanh: (1 - tanh x)/2 ~ exp(-2x) < eps.
    if (a->shape == PhiShape::erfc) return a->width * erfc_inverse(2.0 * eps);
    return a->width * 0.5 * std::log(1.0 / eps);
  }
  return std::get<TabulatedVolumeFraction>(phi).z.back();
}

double volume_fraction_bottom(const VolumeFraction& phi, double eps) {
  if (const auto* a = std::get_if<AnalyticVolumeFraction>(&phi)) {
    if (a->shape == PhiShape::erfc) return -a->width * erfc_inverse(2.0 * eps);
    return -a->width * 0.5 * std::log(1.0 / eps);
  }
  const auto& t = std::get<TabulatedVolumeFraction>(phi);
  // The table is taken as homogeneous below its first row.
  for (std::size_t i = 0; i < t.z.size(); ++i)
    if (std::fabs(t.phi[i] - t.phi.front()) > eps * t.phi.front()) return t.z[i == 0 ? 0 : i - 1];
  return t.z.front();
}

double penetration_length(double phi_b) {
  if (!(phi_b > 0.0 && phi_b < 1.0))
    throw InputError("penetration_length: phi_b = " + core::format_double(phi_b) + " is outside (0, 1)");
  return std::sqrt((1.0 - phi_b) / (18.0 * phi_b));
}

}  // namespace sedrans::fluid
