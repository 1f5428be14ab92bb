#include "diagnostics/vtk.hpp"

#include <sstream>

#include "coupling/dem_access.hpp"
#include "core/output.hpp"

namespace sedrans::diagnostics {

void write_vtk_snapshot(const std::filesystem::path& file, const dem::System& sys) {
  const auto& p = sys.particles();
  const std::size_t n = p.size();
  std::ostringstream os;
  os.precision(9);
  os << "# vtk DataFile Version 3.0\nsedrans grains t = " << sys.time() << " sqrt(d/g)\nASCII\nDATASET POLYDATA\n";
  os << "POINTS " << n << " double\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    os << g.x << ' ' << g.y << ' ' << g.z << '\n';
  }
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) os << "1 " << i << '\n';
  os << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << coupling::dem_access::grain(p, i).r << '\n';
  os << "SCALARS fixed int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << (coupling::dem_access::grain(p, i).mobile ? 0 : 1) << '\n';
  os << "SCALARS tag int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << p.tag[i] << '\n';
  os << "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = p.velocity(i);
    os << v.x << ' ' << v.y << ' ' << v.z << '\n';
  }
  os << "VECTORS omega double\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto w = p.omega(i);
    os << w.x << ' ' << w.y << ' ' << w.z << '\n';
  }
  core::write_file_atomic(file, os.str());
}

}  // namespace sedrans::diagnostics
