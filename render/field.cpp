#include "render/field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace cellsim::render {
namespace {

double at(const std::vector<double>& values, std::size_t i) {
    return i < values.size() ? values[i] : 0.0;
}

struct Prefix {
    const char* symbol;
    double factor;
};

// Largest prefix whose unit does not exceed max_abs_si, so the shown maximum is >= 1.
Prefix choosePrefix(double max_abs_si, const std::array<Prefix, 6>& prefixes) {
    for (const Prefix& p : prefixes) {
        if (max_abs_si >= p.factor) return p;
    }
    return prefixes.back();
}

}  // namespace

std::vector<double> fieldValues(const Snapshot& s, Field field) {
    const std::size_t n = s.fluid_x_m.size();
    std::vector<double> values(n, 0.0);
    if (field == Field::CellWater || field == Field::CellTurgor) {
        auto ofCell = [&](const Snapshot::CellReadout& c) {
            return field == Field::CellWater ? c.moisture_ratio : c.turgor_Pa;
        };
        const bool tissue = !s.cells.empty() && s.fluid_cell_start.size() == s.cells.size() + 1;
        if (!tissue) {  // one cell: its own readouts
            std::fill(values.begin(), values.end(), field == Field::CellWater ? s.moisture_ratio : s.turgor_Pa);
            return values;
        }
        for (std::size_t c = 0; c < s.cells.size(); ++c)
            for (std::size_t i = s.fluid_cell_start[c]; i < std::min<std::size_t>(s.fluid_cell_start[c + 1], n); ++i)
                values[i] = ofCell(s.cells[c]);
        return values;
    }
    for (std::size_t i = 0; i < n; ++i) {
        switch (field) {
            case Field::Pressure: values[i] = at(s.fluid_pressure_Pa, i); break;
            case Field::Density: values[i] = at(s.fluid_density_kg_m3, i); break;
            case Field::Speed: values[i] = std::hypot(at(s.fluid_vx_m_s, i), at(s.fluid_vy_m_s, i)); break;
            case Field::Mass: values[i] = at(s.fluid_mass_kg, i); break;
            case Field::CellWater:
            case Field::CellTurgor: break;  // per cell, above
        }
    }
    return values;
}

FieldUnit fieldUnit(Field field, double max_abs_si) {
    switch (field) {
        case Field::Pressure: return {"pressure", "kPa", 1e3};
        case Field::Density: return {"density", "kg/m³", 1.0};
        case Field::CellWater: return {"cell water", "X/X₀", 1.0};
        case Field::CellTurgor: return {"cell turgor", "kPa", 1e3};
        case Field::Speed: {
            static const std::array<Prefix, 6> speeds = {
                {{"m/s", 1.0}, {"mm/s", 1e-3}, {"µm/s", 1e-6}, {"nm/s", 1e-9}, {"pm/s", 1e-12}, {"fm/s", 1e-15}}};
            const Prefix p = choosePrefix(max_abs_si, speeds);
            return {"speed", p.symbol, p.factor};
        }
        case Field::Mass: {
            // Masses are stored in kg; the grams ladder reads better (a 1.5 µm particle is a few pg).
            static const std::array<Prefix, 6> masses = {
                {{"g", 1e-3}, {"mg", 1e-6}, {"µg", 1e-9}, {"ng", 1e-12}, {"pg", 1e-15}, {"fg", 1e-18}}};
            if (max_abs_si >= 1.0) return {"mass", "kg", 1.0};
            const Prefix p = choosePrefix(max_abs_si, masses);
            return {"mass", p.symbol, p.factor};
        }
    }
    return {"value", "", 1.0};
}

}  // namespace cellsim::render
