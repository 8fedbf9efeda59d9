#pragma once
// A tissue's outline and its intercellular space, measured on a raster of the tissue's material: each cell's
// wall polygon (mid-line) with everything within a half reach of a wall mid-line, so two walls as close as
// the lamella bonds' reach (1.05 g, g = t_w + t_ml, TISSUE §T2) join into one band. The outline is the
// material's outer boundary with every hole inside it filled; the intercellular space is what lies inside
// the outline but in no cell and no wall band: the voids at cell junctions and where walls part.
#include "engine/core/world.hpp"

namespace cellsim {

struct TissueOutline {
    double outline_area_m2 = 0;   // area inside the tissue's outer boundary, holes included [m^2]
    double space_area_m2 = 0;     // intercellular space inside it [m^2]
    // Intercellular space fraction: space area / outline area [1].
    double spaceFraction() const { return outline_area_m2 > 0 ? space_area_m2 / outline_area_m2 : 0.0; }
};

// Material within band_half_width_m of a wall mid-line; pixel_m is the raster spacing (the areas are counts
// of pixel centres, so each boundary contributes at most half a pixel per pixel of its length).
TissueOutline measureTissueOutline(const World& world, double band_half_width_m, double pixel_m);
// The tissue's own band: half the bonds' reach, 1.05 (t_w + t_ml) / 2; pixel half the smaller of t_ml and
// t_w (half a micrometre in the tissue scenes), coarser for a tissue more than 4096 such pixels across.
TissueOutline measureTissueOutline(const World& world);

}  // namespace cellsim
