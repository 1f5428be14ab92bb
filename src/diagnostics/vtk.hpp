#pragma once
// Particle snapshots for ParaView: legacy VTK POLYDATA (ASCII), one vertex per
// grain with point data radius, velocity, angular velocity, tag and fixed
// flag. Written atomically (tmp + rename) like every output.
#include <filesystem>

#include "dem/system.hpp"

namespace sedrans::diagnostics {

void write_vtk_snapshot(const std::filesystem::path& file, const dem::System& sys);

}  // namespace sedrans::diagnostics
