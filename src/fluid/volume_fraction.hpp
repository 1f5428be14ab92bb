#pragma once
// Grain volume fraction phi(z) of a granular bed, as seen by the 1D RANS
// column (paper section "Static bed"). Heights in grain diameters d, with the
// paper's convention z = 0 where phi = phi_b / 2 (section "Mobile bed").
//
// Two kinds of profile:
//  - analytic: phi = (phi_b/2) erfc(z/w)  (default, w = 0.5 d: the surface of a
//    random packing is rough on the scale of a grain radius), or
//    phi = (phi_b/2) (1 - tanh(z/w)). Both -> phi_b deep in the bed, -> 0 above.
//  - tabulated: (z, phi) pairs from a 2-column text file (a DEM average),
//    linearly interpolated; below the first row phi = first value (the bulk
//    bed), above the last row phi = 0, so the table must reach the bed surface
//    region's top (its last value must be below 1% of the first).
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace sedrans::fluid {

enum class PhiShape { erfc, tanh };

struct AnalyticVolumeFraction {
  PhiShape shape = PhiShape::erfc;
  double phi_b = 0.6;   // bulk bed volume fraction (paper: ~0.6 for spheres)
  double width = 0.5;   // surface width w in d
};

struct TabulatedVolumeFraction {
  std::vector<double> z;    // strictly increasing, in d
  std::vector<double> phi;  // 0 <= phi < 1
  std::string source;       // file name (or "inline") for messages
};

using VolumeFraction = std::variant<AnalyticVolumeFraction, TabulatedVolumeFraction>;

// Reads '#'-commented 2-column text (z phi). Throws InputError naming the file,
// line and value for unreadable rows, non-increasing z or phi outside [0, 1).
TabulatedVolumeFraction read_volume_fraction_table(const std::filesystem::path& path);

// Checks a profile (InputError naming the field and the allowed range).
void validate(const VolumeFraction& phi);

double volume_fraction(const VolumeFraction& phi, double z);
// Bulk value phi_b: the analytic parameter, or the first row of a table.
double bed_volume_fraction(const VolumeFraction& phi);
// Height above which phi < eps * phi_b (drag from higher up is negligible).
double volume_fraction_top(const VolumeFraction& phi, double eps = 1e-15);
// Depth below which phi > (1 - eps) phi_b (the bed is homogeneous).
double volume_fraction_bottom(const VolumeFraction& phi, double eps = 1e-12);

// Penetration length of the flow into a static bed, in d (paper, "Asymptotic
// velocity profile"): lambda_b = sqrt((1 - phi_b) / (18 phi_b)); ~0.19 for 0.6.
double penetration_length(double phi_b);

}  // namespace sedrans::fluid
