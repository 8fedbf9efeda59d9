#include "engine/output/vtk_writer.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "engine/core/atomic_file.hpp"

namespace cellsim {
namespace {

double at(const std::vector<double>& values, std::size_t i) { return i < values.size() ? values[i] : 0.0; }

std::string escapeXml(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

// <DataArray ...> v0 v1 ... </DataArray>, `per_line` values to a line so the file stays readable.
// Field data (not tied to points or cells) must state its tuple count: with_tuple_count.
template <typename Value>
void dataArray(std::ostream& out, const char* type, const std::string& name, int components,
               const std::vector<Value>& values, std::size_t per_line = 6, bool with_tuple_count = false) {
    out << "        <DataArray type=\"" << type << "\"";
    if (!name.empty()) out << " Name=\"" << name << "\"";
    if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
    if (with_tuple_count) out << " NumberOfTuples=\"" << values.size() / components << "\"";
    out << " format=\"ascii\">\n";
    for (std::size_t i = 0; i < values.size(); ++i) {
        out << (i % per_line == 0 ? "          " : " ") << values[i];
        if (i % per_line == per_line - 1 || i + 1 == values.size()) out << '\n';
    }
    out << "        </DataArray>\n";
}

void header(std::ostream& out, const Snapshot& s) {
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <PolyData>\n"
           "    <FieldData>\n";
    dataArray(out, "Float64", "TimeValue", 1, std::vector<double>{s.time_s}, 6, true);
    dataArray(out, "Int64", "step", 1, std::vector<long long>{static_cast<long long>(s.step)}, 6, true);
    out << "    </FieldData>\n";
}

void footer(std::ostream& out) {
    out << "    </Piece>\n"
           "  </PolyData>\n"
           "</VTKFile>\n";
}

std::vector<double> pointsXyz(const std::vector<double>& xs, const std::vector<double>& ys, std::size_t n) {
    std::vector<double> xyz;
    xyz.reserve(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        xyz.push_back(xs[i]);
        xyz.push_back(ys[i]);
        xyz.push_back(0.0);
    }
    return xyz;
}

// The cell each of n particles belongs to: particle i is in cell c when starts[c] <= i < starts[c + 1]
// (starts empty: one cell, 0).
std::vector<int> cellIds(const std::vector<std::uint32_t>& starts, std::size_t n) {
    std::vector<int> id(n, 0);
    for (std::size_t c = 0; c + 1 < starts.size(); ++c)
        for (std::size_t i = starts[c]; i < starts[c + 1] && i < n; ++i) id[i] = static_cast<int>(c);
    return id;
}

std::vector<int> flags(const std::vector<std::uint32_t>& flagged, std::size_t n) {
    std::vector<int> out(n, 0);
    for (std::uint32_t i : flagged) {
        if (i < n) out[i] = 1;
    }
    return out;
}

}  // namespace

void writeFluidVtp(const Snapshot& s, const std::string& path) {
    const std::size_t n = std::min(s.fluid_x_m.size(), s.fluid_y_m.size());
    AtomicFile file(path);
    std::ostream& out = file.stream();
    out.precision(17);  // max_digits10: doubles read back exactly
    header(out, s);
    out << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
           "      <PointData Scalars=\"pressure_Pa\" Vectors=\"velocity_m_s\">\n";
    std::vector<double> pressure(n), density(n), velocity(3 * n, 0.0), mass(n);
    for (std::size_t i = 0; i < n; ++i) {
        pressure[i] = at(s.fluid_pressure_Pa, i);
        density[i] = at(s.fluid_density_kg_m3, i);
        velocity[3 * i] = at(s.fluid_vx_m_s, i);
        velocity[3 * i + 1] = at(s.fluid_vy_m_s, i);
        mass[i] = at(s.fluid_mass_kg, i);
    }
    dataArray(out, "Float64", "pressure_Pa", 1, pressure);
    dataArray(out, "Float64", "density_kg_m3", 1, density);
    dataArray(out, "Float64", "velocity_m_s", 3, velocity);
    dataArray(out, "Float64", "mass_kg", 1, mass);
    dataArray(out, "Int32", "flagged", 1, flags(s.flagged_fluid, n), 30);
    dataArray(out, "Int32", "cell_id", 1, cellIds(s.fluid_cell_start, n), 30);
    out << "      </PointData>\n"
           "      <Points>\n";
    dataArray(out, "Float64", "", 3, pointsXyz(s.fluid_x_m, s.fluid_y_m, n));
    out << "      </Points>\n"
           "      <Verts>\n";
    std::vector<long long> connectivity(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
        connectivity[i] = static_cast<long long>(i);
        offsets[i] = static_cast<long long>(i + 1);
    }
    dataArray(out, "Int64", "connectivity", 1, connectivity, 20);
    dataArray(out, "Int64", "offsets", 1, offsets, 20);
    out << "      </Verts>\n";
    footer(out);
    file.commit();
}

void writeWallVtp(const Snapshot& s, const std::string& path) {
    const std::size_t n = std::min(s.wall_x_m.size(), s.wall_y_m.size());
    // A closed ring needs at least two beads to have an element; n == 1 is a lone point.
    const std::size_t elements = n >= 2 ? n : 0;
    AtomicFile file(path);
    std::ostream& out = file.stream();
    out.precision(17);  // max_digits10: doubles read back exactly
    header(out, s);
    out << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << elements
        << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

    std::vector<double> element_tension(elements), bead_tension(n, 0.0);
    for (std::size_t k = 0; k < elements; ++k) element_tension[k] = at(s.wall_tension_N, k);
    for (std::size_t k = 0; k < elements; ++k) {
        bead_tension[k] = 0.5 * (element_tension[k] + element_tension[(k + elements - 1) % elements]);
    }
    out << "      <PointData Scalars=\"tension_N\">\n";
    dataArray(out, "Float64", "tension_N", 1, bead_tension);
    dataArray(out, "Int32", "flagged", 1, flags(s.flagged_wall, n), 30);
    dataArray(out, "Int32", "cell_id", 1, cellIds(s.wall_ring_start, n), 30);
    out << "      </PointData>\n"
           "      <CellData Scalars=\"tension_N\">\n";
    dataArray(out, "Float64", "tension_N", 1, element_tension);
    out << "      </CellData>\n"
           "      <Points>\n";
    dataArray(out, "Float64", "", 3, pointsXyz(s.wall_x_m, s.wall_y_m, n));
    out << "      </Points>\n"
           "      <Lines>\n";
    std::vector<long long> connectivity, offsets;
    for (std::size_t k = 0; k < elements; ++k) {
        connectivity.push_back(static_cast<long long>(k));
        connectivity.push_back(static_cast<long long>(s.wallNext(k) % n));
        offsets.push_back(static_cast<long long>(2 * (k + 1)));
    }
    dataArray(out, "Int64", "connectivity", 1, connectivity, 20);
    dataArray(out, "Int64", "offsets", 1, offsets, 20);
    out << "      </Lines>\n";
    footer(out);
    file.commit();
}

PvdCollection::PvdCollection(std::string pvd_path) : pvd_path_(std::move(pvd_path)) {}

void PvdCollection::add(double time_s, const std::string& file, int part) {
    namespace fs = std::filesystem;
    const fs::path pvd_dir = fs::absolute(fs::path(pvd_path_)).parent_path();
    std::string relative = fs::absolute(fs::path(file)).lexically_normal().lexically_relative(pvd_dir).generic_string();
    if (relative.empty()) relative = file;  // different roots: keep what we were given
    const auto same = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.file == relative; });
    if (same != entries_.end()) {
        *same = {time_s, part, relative};
    } else {
        entries_.push_back({time_s, part, relative});
    }
    rewrite();
}

void PvdCollection::rewrite() const {
    AtomicFile file(pvd_path_);
    std::ostream& out = file.stream();
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    for (const Entry& e : entries_) {
        out << "    <DataSet timestep=\"" << e.time_s << "\" group=\"\" part=\"" << e.part << "\" file=\""
            << escapeXml(e.file) << "\"/>\n";
    }
    out << "  </Collection>\n"
           "</VTKFile>\n";
    file.commit();
}

VtkSeries::VtkSeries(std::string directory, std::string name)
    : directory_(std::move(directory)),
      name_(std::move(name)),
      pvd_((std::filesystem::path(directory_) / (name_ + ".pvd")).string()) {}

void VtkSeries::write(const Snapshot& s) {
    char step[32];
    std::snprintf(step, sizeof step, "%09llu", static_cast<unsigned long long>(s.step));
    const std::filesystem::path dir(directory_);
    const std::string fluid = (dir / (name_ + "_fluid_" + step + ".vtp")).string();
    const std::string wall = (dir / (name_ + "_wall_" + step + ".vtp")).string();
    writeFluidVtp(s, fluid);
    writeWallVtp(s, wall);
    pvd_.add(s.time_s, fluid, 0);
    pvd_.add(s.time_s, wall, 1);
}

}  // namespace cellsim
