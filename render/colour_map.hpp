#pragma once
// Colour maps for the particle field.
//
// Default: viridis (matplotlib's, by van der Walt, Smith and Firing; CC0). It is perceptually
// uniform, monotonic in lightness (so it survives greyscale printing and a washed-out classroom
// projector) and readable with the common colour-vision deficiencies.
// Alternative: BlueWhiteRed, a diverging map (ColorBrewer RdBu reversed) for signed fields such
// as pressure when the fluid is partly in tension; with an automatic range it is centred on zero.
#include "render/colour.hpp"

namespace cellsim::render {

enum class ColourMapKind { Viridis, BlueWhiteRed };

// Colour at t in [0, 1] (clamped; NaN maps to 0), linearly interpolated between table entries.
Rgb colourMap(ColourMapKind kind, double t);

}  // namespace cellsim::render
