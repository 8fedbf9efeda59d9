#include "engine/core/tissue_readout.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/cell_view.hpp"
#include "engine/core/geometry.hpp"
#include "engine/core/tissue_outline.hpp"

namespace cellsim {

std::vector<double> cellWater(const World& world) {
    std::vector<double> water;
    for (const Measurements& m : measureCells(world)) water.push_back(m.mass_kg);
    return water;
}

std::vector<CellReading> readCells(const World& world, const std::vector<double>& fresh_water_kg) {
    const std::vector<Measurements> ms = measureCells(world);
    std::vector<CellReading> out(ms.size());
    const WallState& w = world.wall;
    for (std::size_t c = 0; c < ms.size(); ++c) {
        CellReading& r = out[c];
        r.m = ms[c];
        r.moisture_ratio = c < fresh_water_kg.size() && fresh_water_kg[c] > 0
                               ? ms[c].mass_kg / fresh_water_kg[c]
                               : 1.0;
        r.osmotic_Pa = c < world.cell_osmotic_potential_Pa.size() ? world.cell_osmotic_potential_Pa[c]
                                                                  : world.osmotic_potential_Pa;
        r.surface = c < world.cell_surface.size() ? world.cell_surface[c] != 0 : true;
        if (c < w.rings()) {
            const std::size_t b = w.ringBegin(c), e = w.ringEnd(c);
            const std::vector<double> x(w.x.begin() + static_cast<std::ptrdiff_t>(b), w.x.begin() + static_cast<std::ptrdiff_t>(e));
            const std::vector<double> y(w.y.begin() + static_cast<std::ptrdiff_t>(b), w.y.begin() + static_cast<std::ptrdiff_t>(e));
            const EllipseAxes ax = ellipseAxes(Polygon{x, y});
            r.centre_x_m = ax.cx_m;
            r.centre_y_m = ax.cy_m;
        }
    }
    return out;
}

Spread spreadOf(const std::vector<double>& v) {
    Spread s;
    if (v.empty()) return s;
    const double n = static_cast<double>(v.size());
    s.min = *std::min_element(v.begin(), v.end());
    s.max = *std::max_element(v.begin(), v.end());
    for (double x : v) s.mean += x / n;
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = v.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    return s;
}

TissueReadout readTissue(const World& world, const std::vector<CellReading>& cells) {
    TissueReadout t;
    t.cells = cells.size();
    std::vector<double> x, p, a;
    double sum[2][3] = {{0, 0, 0}, {0, 0, 0}};  // [inner, surface][X/X0, P, A]
    std::size_t count[2] = {0, 0};
    for (const CellReading& c : cells) {
        x.push_back(c.moisture_ratio);
        p.push_back(c.m.turgor_Pa);
        a.push_back(c.m.area_m2);
        const int k = c.surface ? 1 : 0;
        sum[k][0] += c.moisture_ratio;
        sum[k][1] += c.m.turgor_Pa;
        sum[k][2] += c.m.area_m2;
        ++count[k];
    }
    t.moisture_ratio = spreadOf(x);
    t.turgor_Pa = spreadOf(p);
    t.area_m2 = spreadOf(a);
    t.inner_cells = count[0];
    t.surface_cells = count[1];
    auto mean = [&](int k, int q) { return count[k] ? sum[k][q] / static_cast<double>(count[k]) : 0.0; };
    t.inner_moisture_ratio = mean(0, 0);
    t.surface_moisture_ratio = mean(1, 0);
    t.inner_turgor_Pa = mean(0, 1);
    t.surface_turgor_Pa = mean(1, 1);
    t.inner_area_m2 = mean(0, 2);
    t.surface_area_m2 = mean(1, 2);
    const TissueOutline o = measureTissueOutline(world);
    t.outline_area_m2 = o.outline_area_m2;
    t.space_area_m2 = o.space_area_m2;
    t.space_fraction = o.spaceFraction();
    const WallState& w = world.wall;
    for (const World::LamellaBond& b : world.lamella_bonds) {
        ++(b.broken ? t.bonds_broken : t.bonds_intact);
        if (b.broken || world.lamella_thickness_m <= 0) continue;
        const double r = std::hypot(w.x[b.b] - w.x[b.a], w.y[b.b] - w.y[b.a]);
        t.max_lamella_strain = std::max(t.max_lamella_strain, (r - b.rest_m) / world.lamella_thickness_m);
    }
    return t;
}

}  // namespace cellsim
