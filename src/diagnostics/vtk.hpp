#pragma once
// Snapshots of a transport run for ParaView (docs/output.md): XML VTK
// UnstructuredGrid files (.vtu, VTK file format version 1.0, binary data
// appended raw after the XML, UInt64 size headers, the machine's byte order)
// and a ParaView data collection (.pvd) that lists them against time.
//
//   grains_NNNNN.vtu  one VTK_VERTEX cell per grain; point data velocity,
//                     angular_velocity, fluid_velocity (the fluid at the
//                     grain centre, the u(z) the drag sees), diameter,
//                     fixed (1: base grain or parked), contacts, tag
//   fluid_NNNNN.vtu   the fluid column as one VTK_POLY_LINE along z at
//                     x = 0 (a horizontal average has no x); point data
//                     fluid_velocity, u, l, tau_f, tau_p, phi, z_above_bed
//
// Units: the paper's (d, sqrt(d/g), sqrt(g d), rho_f u_*^2). The time of a
// snapshot (FieldData TimeValue and the .pvd timestep) is the clock of
// timeseries.dat: time since the flow started, bed preparation not counted.
// Every file is written atomically (tmp + rename) like every output.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dem/system.hpp"

namespace sedrans::coupling {
class CoupledSolver;
}

namespace sedrans::diagnostics {

// An XML UnstructuredGrid with its arrays, serialised with appended raw data.
class VtuFile {
 public:
  enum class CellKind { vertices, poly_line };  // one vertex per point, or one line through all points
  VtuFile(std::vector<double> xyz, CellKind cells);
  void time(double t) { time_ = t; has_time_ = true; }
  void add(const std::string& name, int components, const std::vector<double>& v);        // Float64
  void add(const std::string& name, int components, const std::vector<std::int32_t>& v);  // Int32
  void add(const std::string& name, int components, const std::vector<std::uint8_t>& v);  // UInt8
  std::string str() const;

 private:
  struct Array {
    std::string name, type;
    int components;
    std::string bytes;
  };
  std::vector<double> xyz_;
  CellKind cells_;
  std::vector<Array> point_;
  double time_ = 0;
  bool has_time_ = false;
};

// The grains of `sys` at flow time t. fluid_u(x, z): the fluid velocity
// [sqrt(g d)] a grain at (x, z) sees; empty: zero (no fluid).
void write_grains_vtu(const std::filesystem::path& file, const dem::System& sys, double t,
                      const std::function<double(double, double)>& fluid_u = {});

// The fluid column of `s` (segment 0) at flow time t.
void write_fluid_vtu(const std::filesystem::path& file, const coupling::CoupledSolver& s, double t);

// One data set of a .pvd collection: its time, part (0 grains, 1 fluid), a
// block name and the file, relative to the .pvd.
struct PvdEntry {
  double time = 0;
  int part = 0;
  std::string name, file;
};
std::string pvd_text(const std::vector<PvdEntry>& entries);
// The entries of a .pvd written by pvd_text (missing file: none); throws
// IoError naming the file when a DataSet line cannot be read.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& file);

}  // namespace sedrans::diagnostics
