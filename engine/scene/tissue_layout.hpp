#pragma once
// The geometry of a tissue (TISSUE §T1): cells on a hexagonal lattice, each outlined at rest by a regular
// hexagon with rounded corners, neighbouring outlines a bead-line gap g apart along their shared flats.
#include <cstddef>
#include <utility>
#include <vector>

namespace cellsim {

using Point = std::pair<double, double>;  // (x, y) [m]

// A rounded hexagon centred at the origin whose outline has the given perimeter and corner radius; its flats
// face the directions 0, 60, ..., 300 degrees. Flat length F = (perimeter - 2 pi r_c) / 6.
struct RoundedHexagon {
    double perimeter_m = 0, corner_m = 0;
    double flat_m() const;     // F [m]
    double apothem_m() const;  // centre to the middle of a flat: F sqrt(3)/2 + r_c [m]
    // `beads` points at equal arc length along the outline, counter-clockwise, bead 0 at the middle of the flat
    // facing +x. With beads a multiple of 6 every flat holds the same beads mirrored about its middle, so the
    // beads of two neighbours face each other across a shared flat.
    std::vector<Point> beads(std::size_t beads) const;
    // Whether (x, y) lies inside the outline moved inward by inset_m (the fluid's clearance from the wall).
    bool contains(double x, double y, double inset_m) const;
};

// Centres of a hexagonal aggregate: the centre cell, then each ring of 6 r cells counter-clockwise, starting
// in the +x direction; neighbours `spacing_m` apart along the flats' directions. rings = 0, 1, 2, 3 give
// 1, 7, 19, 37 cells.
std::vector<Point> hexagonalCentres(int rings, double spacing_m);

}  // namespace cellsim
