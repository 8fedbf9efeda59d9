#pragma once
// What one frame shows and how: the only input besides the Snapshot.
// Frames drawn with equal width, height, half_extent_m, show_labels and show_colour_bar have the same scale
// (pixels per metre), whatever the snapshots hold: use that for side-by-side comparisons.
#include <string>

#include "render/colour.hpp"
#include "render/colour_map.hpp"

namespace cellsim::render {

// The fluid field the particles are coloured by.
enum class Field {
    Pressure,  // Snapshot::fluid_pressure_Pa, shown in kPa
    Density,   // Snapshot::fluid_density_kg_m3, shown in kg/m³
    Speed,     // |(vx, vy)| [m/s], shown with an SI prefix that fits the range (e.g. mm/s)
    Mass,      // Snapshot::fluid_mass_kg, shown with an SI prefix that fits the range (e.g. pg)
    CellWater, // each particle takes its cell's X_i/X0_i (Snapshot::cells; the cell's X/X0 for a single cell)
    CellTurgor,// each particle takes its cell's turgor P_i, shown in kPa (the cell's turgor for a single cell)
};

// Colour bar range in the field's SI unit (Pa, kg/m³, m/s, kg).
struct ColourRange {
    bool automatic = true;  // true: min..max of the snapshot's values (symmetric about 0 for BlueWhiteRed)
    double min = 0.0;       // used when !automatic
    double max = 1.0;
};

// Colours chosen for a projector: light background, near-black wall and text, magenta for alarms.
struct FrameStyle {
    Rgb8 background{246, 246, 241};  // warm off-white: less glare than pure white, still "light"
    Rgb8 wall{40, 40, 40};           // the cell-wall band
    Rgb8 bead{205, 205, 205};        // bead dots drawn on the band (show_beads)
    Rgb8 text{0, 0, 0};
    Rgb8 highlight{255, 0, 255};     // rings around flagged particles
    Rgb8 warning{200, 0, 0};         // "unhealthy" message
};

struct RenderOptions {
    int width_px = 1024;
    int height_px = 1024;

    Field field = Field::Pressure;
    ColourMapKind colour_map = ColourMapKind::Viridis;
    ColourRange range;

    bool show_beads = false;       // small dots at the wall beads
    bool show_labels = true;       // header text (scene, time, turgor, X/X0) and the panel label
    bool show_colour_bar = true;   // reserves a column on the right
    bool show_scale_bar = true;    // "50 µm"-style bar, bottom left of the plot area

    // View. The plot area is the image less the header strip (show_labels) and the colour-bar
    // column (show_colour_bar); the centre maps to the middle of the plot area and half_extent_m
    // to half of its shorter side.
    bool auto_centre = true;       // true: centroid of the wall polygon
    double centre_x_m = 0.0;
    double centre_y_m = 0.0;
    double half_extent_m = 0.0;    // 0: fit the wall (plus its thickness) with a 10 % margin

    std::string panel_label;       // e.g. "(a)": drawn bold before the scene name (show_labels)

    // Every text drawn into the picture (header, colour bar, scale bar, overlays) and the columns that hold it,
    // times this: the window's large-font mode and `render --text-scale` for a projector (1 = 1/30 of the height).
    float text_scale = 1.0f;

    FrameStyle style;
};

}  // namespace cellsim::render
