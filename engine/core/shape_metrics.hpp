#pragma once
// Soundness metrics of a dried cell (MODEL §4.4, §4.4.1 "Metrics used"): is the protoplasm one connected
// body without voids, does the wall fold in lobes of several particles (not single-particle petals), and does
// the wall polygon area match the fluid's own area plus the wall-fluid gap layer?
#include "engine/core/world.hpp"

namespace cellsim {

struct ShapeMetrics {
    double spacing_m = 0;            // Delta = sqrt(m / (rho H)) of the mean particle [m]
    double fluid_area_m2 = 0;        // M / (rho_mean H) [m^2]
    double gap_layer_m2 = 0;         // sum over wall segments of (gap to the fluid) x (segment length) [m^2]
    double area_balance = 1;         // wall polygon area / (fluid area + gap layer)
    double void_fraction = 0;        // empty grid nodes inside the fluid body / nodes inside it (grid spacing Delta)
    int fluid_pieces = 1;            // connected components of the fluid at 1.5 Delta
    int min_lobe_particles = 0;      // fewest fluid particles behind any wall neck that holds fluid (all if none)
    int empty_lobes = 0;             // necks with no fluid behind them: folds of wall on wall (pleats); any open
                                     // space such a fold encloses is counted by void_fraction
    int necks = 0;                   // wall necks: beads >= 3 apart and >= 6 r0 of wall apart on the ring, < 2 r0 apart in space
};

// The wall's necks and what lies behind them (the lobe part of ShapeMetrics; also a health monitor).
struct WallLobes {
    int necks = 0, empty_lobes = 0;
    int min_lobe_particles = 0;  // fewest fluid particles behind a neck that holds fluid; all of them if none
    std::size_t smallest_first = 0, smallest_count = 0;  // that lobe's beads: smallest_count from smallest_first
};
WallLobes wallLobes(const World& world, double contact_r0_m);

// contact_r0_m: the wall-fluid contact distance r0 (the standoff of the fluid from the wall line).
ShapeMetrics measureShape(const World& world, double contact_r0_m);

}  // namespace cellsim
