#pragma once
// ParaView output of Snapshots: VTK XML PolyData (.vtp, ASCII) and a .pvd time collection.
//
//   fluid .vtp: one point (x, y, 0) and one vertex cell per fluid particle; PointData
//               pressure_Pa, density_kg_m3, velocity_m_s (3 components, z = 0), mass_kg, flagged, cell_id
//               (the particle's cell of a tissue, 0 for a single cell).
//   wall  .vtp: one point per bead and one 2-point line cell per wall element k -> k+1 (the last
//               to the first), so the lines form the closed wall polyline; CellData tension_N (the
//               element's tension), PointData tension_N (mean of the bead's two elements), flagged, cell_id
//               (the bead's ring).
//   Both carry FieldData TimeValue [s] and step.
// Every file is written to a temporary file and renamed into place (AtomicFile), so ParaView or a
// file watcher never reads half a file. Values are written with 17 significant digits: doubles
// read back exactly. Plain C++17, no GL.
#include <string>
#include <vector>

#include "engine/snapshot.hpp"

namespace cellsim {

// Throw std::runtime_error naming the path if the file cannot be written.
void writeFluidVtp(const Snapshot& snapshot, const std::string& path);
void writeWallVtp(const Snapshot& snapshot, const std::string& path);

// A .pvd collection: (time, part, file) entries, rewritten in full (atomically) after each add,
// so the .pvd on disk is always complete and lists every file written so far.
class PvdCollection {
public:
    struct Entry {
        double time_s;
        int part;          // 0 = fluid, 1 = wall in VtkSeries; ParaView shows parts as blocks
        std::string file;  // as written in the .pvd: relative to the .pvd's directory
    };

    explicit PvdCollection(std::string pvd_path);

    // file: a path (absolute, or relative to the working directory) to a file already written;
    // stored relative to the .pvd's directory so the set can be moved as a whole. Adding the same
    // file again replaces its entry. Throws std::runtime_error naming the .pvd on failure.
    void add(double time_s, const std::string& file, int part = 0);

    const std::vector<Entry>& entries() const { return entries_; }
    const std::string& path() const { return pvd_path_; }

private:
    void rewrite() const;

    std::string pvd_path_;
    std::vector<Entry> entries_;
};

// A time series in one directory: write(s) makes <dir>/<name>_fluid_<step>.vtp and
// <dir>/<name>_wall_<step>.vtp (step zero-padded to 9 digits) and lists both in <dir>/<name>.pvd.
// The directory must exist.
class VtkSeries {
public:
    VtkSeries(std::string directory, std::string name);
    void write(const Snapshot& snapshot);
    const PvdCollection& collection() const { return pvd_; }

private:
    std::string directory_, name_;
    PvdCollection pvd_;
};

}  // namespace cellsim
