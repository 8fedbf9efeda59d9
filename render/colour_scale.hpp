#pragma once
// The mapping value -> colour used for the particles and drawn as the colour bar.
#include <cmath>
#include <vector>

#include "engine/snapshot.hpp"

#include "render/colour_map.hpp"
#include "render/render_options.hpp"

namespace cellsim::render {

struct ColourScale {
    ColourMapKind map = ColourMapKind::Viridis;
    double min_si = 0.0;   // maps to t = 0 (bottom of the colour bar)
    double max_si = 1.0;   // maps to t = 1 (top)

    double normalised(double value_si) const { return (value_si - min_si) / (max_si - min_si); }
    Rgb colourOf(double value_si) const { return colourMap(map, normalised(value_si)); }
};

// Fixed range as given (swapped if reversed); automatic: the 2nd to 98th percentile of the values, or
// -max|v|..+max|v| for the diverging map so white stays at zero. With a finite centre_si (the interior turgor
// for the pressure field), automatic is centred there instead: centre +- twice the 75th percentile of |v - centre|,
// so the interior's spread fills the bar and the wall layer (a sixth of the particles, far from the turgor)
// takes the end colours. A zero-width range is widened (by 1 % of the value, or by 1 SI unit around 0) so
// there is always a bar to draw.
ColourScale resolveColourScale(const std::vector<double>& values_si, const RenderOptions& options,
                               double centre_si = NAN);

// The centre the automatic range uses for a field: the snapshot's interior turgor for pressure, else none.
double colourCentre(const Snapshot& snapshot, Field field);

}  // namespace cellsim::render
