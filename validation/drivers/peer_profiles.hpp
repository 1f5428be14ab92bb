#pragma once
// The Yade HydroForceEngine peer's stored profiles, for drivers that draw
// them beside sedrans' own (issue 35): data/external/yade_hydroforceengine/
// profiles.tsv and summary.txt, written by validation/perf/yade_peer_lib.py
// from a run of Yade's two-way coupled example (README.md there: the run,
// the averaging, the peer's model choices). Columns are found by the names
// of the "# columns:" header (docs/output.md), not by position.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/output.hpp"
#include "core/table.hpp"

namespace sedrans::validation {

// Tables with a "# columns: name[unit] ..." header, their columns by name
// (core/table.hpp: InputError naming the file and line for a missing header
// or a row with the wrong number of values).
using core::NamedTable;
using core::read_named_table;

// The "key value" lines of a summary.txt.
std::map<std::string, std::string> read_key_values(const std::string& file);

struct PeerProfiles {
  std::vector<double> z_d;     // height above the base [d]
  std::vector<double> phi;     // solid volume fraction [-]
  std::vector<double> u_p;     // grain velocity [sqrt(g*d)]
  std::vector<double> u_f;     // fluid velocity [sqrt(g*d)]
  double dz_d = 0;             // cell height [d]
  double q_star = 0, q_star_se = 0;  // flux q / sqrt((s-1) g cos(slope) d^3) and its error bar
  double cpu_s_per_grain_per_s = 0;  // the peer's cost over its averaging window
  std::string yade_version, window;  // provenance for captions
  // sum phi u_p dz_d: the flux of the averaged profiles in d*sqrt(g*d)
  double profile_flux() const;
};

// The peer's profiles in DIR (the stored ones: SEDRANS_DATA_DIR "/external/yade_hydroforceengine").
PeerProfiles read_yade_peer(const std::filesystem::path& dir);

// The profiles as a table a driver writes beside its own (Driver::write_table)
// and plots: columns z[d] phi[-] u_p[sqrt(g*d)] u_f[sqrt(g*d)], gnuplot
// `u 2:1`, `u 3:1`, `u 4:1`.
core::Table peer_table(const PeerProfiles& p);

}  // namespace sedrans::validation
