#include "diagnostics/vtk.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/output.hpp"
#include "coupling/dem_access.hpp"
#include "coupling/solver.hpp"

namespace sedrans::diagnostics {

namespace {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big);
constexpr const char* kByteOrder = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

template <class T>
std::string raw_bytes(const std::vector<T>& v) {
  std::string b(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
  return b;
}

// Appended block: UInt64 byte count (header_type="UInt64"), then the data.
void append_block(std::string& out, const std::string& data) {
  const std::uint64_t n = data.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out += data;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace

VtuFile::VtuFile(std::vector<double> xyz, CellKind cells) : xyz_(std::move(xyz)), cells_(cells) {
  if (xyz_.size() % 3 != 0) throw std::invalid_argument("VtuFile: point coordinates are not triples");
}

void VtuFile::add(const std::string& name, int components, const std::vector<double>& v) {
  if (v.size() != xyz_.size() / 3 * static_cast<std::size_t>(components))
    throw std::invalid_argument("VtuFile: array '" + name + "' has the wrong length");
  point_.push_back({name, "Float64", components, raw_bytes(v)});
}
void VtuFile::add(const std::string& name, int components, const std::vector<std::int32_t>& v) {
  if (v.size() != xyz_.size() / 3 * static_cast<std::size_t>(components))
    throw std::invalid_argument("VtuFile: array '" + name + "' has the wrong length");
  point_.push_back({name, "Int32", components, raw_bytes(v)});
}
void VtuFile::add(const std::string& name, int components, const std::vector<std::uint8_t>& v) {
  if (v.size() != xyz_.size() / 3 * static_cast<std::size_t>(components))
    throw std::invalid_argument("VtuFile: array '" + name + "' has the wrong length");
  point_.push_back({name, "UInt8", components, raw_bytes(v)});
}

std::string VtuFile::str() const {
  const std::size_t n = xyz_.size() / 3;
  // cells: n vertices, or one poly-line through the n points (none if n < 2)
  std::vector<std::int64_t> conn, offs;
  std::vector<std::uint8_t> types;
  if (cells_ == CellKind::vertices) {
    for (std::size_t i = 0; i < n; ++i) {
      conn.push_back(static_cast<std::int64_t>(i));
      offs.push_back(static_cast<std::int64_t>(i + 1));
      types.push_back(1);  // VTK_VERTEX
    }
  } else if (n >= 2) {
    for (std::size_t i = 0; i < n; ++i) conn.push_back(static_cast<std::int64_t>(i));
    offs.push_back(static_cast<std::int64_t>(n));
    types.push_back(4);  // VTK_POLY_LINE
  }
  std::string data;  // the appended section; offsets count from its first byte
  std::ostringstream x;
  auto array = [&](const std::string& type, const std::string& name, int comps, const std::string& bytes) {
    x << "      <DataArray type=\"" << type << "\"";
    if (!name.empty()) x << " Name=\"" << xml_escape(name) << "\"";
    x << " NumberOfComponents=\"" << comps << "\" format=\"appended\" offset=\"" << data.size() << "\"/>\n";
    append_block(data, bytes);
  };
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"" << kByteOrder << "\" header_type=\"UInt64\">\n"
    << "  <UnstructuredGrid>\n";
  if (has_time_) {
    x << "    <FieldData>\n";
    x << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"appended\" offset=\""
      << data.size() << "\"/>\n";
    append_block(data, raw_bytes(std::vector<double>{time_}));
    x << "    </FieldData>\n";
  }
  x << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << types.size() << "\">\n";
  x << "      <PointData>\n";
  for (const auto& a : point_) array(a.type, a.name, a.components, a.bytes);
  x << "      </PointData>\n      <Points>\n";
  array("Float64", "Points", 3, raw_bytes(xyz_));
  x << "      </Points>\n      <Cells>\n";
  array("Int64", "connectivity", 1, raw_bytes(conn));
  array("Int64", "offsets", 1, raw_bytes(offs));
  array("UInt8", "types", 1, raw_bytes(types));
  x << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
    << "  <AppendedData encoding=\"raw\">\n_";
  std::string out = x.str();
  out += data;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

void write_grains_vtu(const std::filesystem::path& file, const dem::System& sys, double t,
                      const std::function<double(double, double)>& fluid_u) {
  const auto& p = sys.particles();
  const std::size_t n = p.size();
  std::vector<double> xyz, vel, omega, uf, diam;
  std::vector<std::uint8_t> fixed;
  std::vector<std::int32_t> contacts, tag;
  const auto nc = sys.contacts_per_grain();
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = coupling::dem_access::grain(p, i);
    xyz.insert(xyz.end(), {g.x, g.y, g.z});
    const auto v = p.velocity(i);
    vel.insert(vel.end(), {v.x, v.y, v.z});
    const auto w = p.omega(i);
    omega.insert(omega.end(), {w.x, w.y, w.z});
    // the fluid a grain sees: u(z) of its column along x, for the grains
    // the fluid acts on (mobile); a fixed grain feels none
    const double u = fluid_u && g.mobile ? fluid_u(g.x, g.z) : 0.0;
    uf.insert(uf.end(), {u, 0.0, 0.0});
    diam.push_back(2.0 * g.r);
    fixed.push_back(g.mobile ? 0 : 1);
    contacts.push_back(static_cast<std::int32_t>(nc[i]));
    tag.push_back(static_cast<std::int32_t>(p.tag[i]));
  }
  VtuFile f(std::move(xyz), VtuFile::CellKind::vertices);
  f.time(t);
  f.add("velocity", 3, vel);
  f.add("angular_velocity", 3, omega);
  f.add("fluid_velocity", 3, uf);
  f.add("diameter", 1, diam);
  f.add("fixed", 1, fixed);
  f.add("contacts", 1, contacts);
  f.add("tag", 1, tag);
  core::write_file_atomic(file, f.str());
}

void write_fluid_vtu(const std::filesystem::path& file, const coupling::CoupledSolver& s, double t) {
  const auto& sol = s.fluid();
  const auto& cf = s.averaged_feedback();
  const std::size_t n = sol.z.size();
  const auto taup = s.column().grain_stress(cf);
  const double us = s.flow().u_star();
  std::vector<double> xyz, uvec, u, l, tf, tp, phi, zb;
  for (std::size_t j = 0; j < n; ++j) {
    xyz.insert(xyz.end(), {0.0, 0.0, sol.z[j]});
    const double uj = j < sol.u.size() ? sol.u[j] * us : 0.0;  // column units u_* -> sqrt(g d)
    uvec.insert(uvec.end(), {uj, 0.0, 0.0});
    u.push_back(uj);
    l.push_back(j < sol.l.size() ? sol.l[j] : 0.0);
    tf.push_back(j < sol.tau.size() ? sol.tau[j] : 0.0);
    tp.push_back(j < taup.size() ? taup[j] : 0.0);
    // the averaged feedback holds phi at the column's evaluation points:
    // node j is point 2j (coupling/column.hpp)
    phi.push_back(2 * j < cf.phi.size() ? cf.phi[2 * j] : 0.0);
    zb.push_back(sol.z[j] - s.z_surface());
  }
  VtuFile f(std::move(xyz), VtuFile::CellKind::poly_line);
  f.time(t);
  f.add("fluid_velocity", 3, uvec);
  f.add("u", 1, u);
  f.add("l", 1, l);
  f.add("tau_f", 1, tf);
  f.add("tau_p", 1, tp);
  f.add("phi", 1, phi);
  f.add("z_above_bed", 1, zb);
  core::write_file_atomic(file, f.str());
}

std::string pvd_text(const std::vector<PvdEntry>& entries) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- sedrans snapshots: time = time since the flow started [sqrt(d/g)], the clock of timeseries.dat;"
       " part 0 grains, part 1 fluid column -->\n"
    << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"" << kByteOrder << "\">\n  <Collection>\n";
  for (const auto& e : entries)
    o << "    <DataSet timestep=\"" << core::format_double(e.time) << "\" part=\"" << e.part << "\" name=\""
      << xml_escape(e.name) << "\" file=\"" << xml_escape(e.file) << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  return o.str();
}

std::vector<PvdEntry> read_pvd(const std::filesystem::path& file) {
  std::vector<PvdEntry> out;
  std::ifstream in(file);
  if (!in) return out;
  std::string line;
  auto attr = [](const std::string& l, const std::string& key, std::string& v) {
    const auto a = l.find(" " + key + "=\"");
    if (a == std::string::npos) return false;
    const auto b = a + key.size() + 3, e = l.find('"', b);
    if (e == std::string::npos) return false;
    v = l.substr(b, e - b);
    return true;
  };
  while (std::getline(in, line)) {
    if (line.find("<DataSet") == std::string::npos) continue;
    PvdEntry e;
    std::string ts, part;
    try {
      if (!attr(line, "timestep", ts) || !attr(line, "part", part) || !attr(line, "name", e.name) ||
          !attr(line, "file", e.file))
        throw std::invalid_argument("attribute missing");
      e.time = std::stod(ts);
      e.part = std::stoi(part);
    } catch (const std::exception&) {
      throw IoError(file.string() + ": unreadable DataSet line '" + line + "' (not written by sedrans?)");
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace sedrans::diagnostics
