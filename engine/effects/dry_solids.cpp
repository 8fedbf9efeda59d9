// Dry matter in the cell (drying study, docs/drying.md): the seed's cell holds only water, so its area follows
// the water to zero; apple parenchyma is 86.67 % water by mass (USDA SR Legacy 09004, apples raw without skin,
// 86.67 g water per 100 g), and its dry matter is mostly sugars in solution (10.1 of the 13.3 g: fructose,
// glucose, sucrose; 1.3 g fibre). That matter keeps its volume as the water leaves, so the content volume tends
// to a finite floor.
//
// When the effect is enabled (a stage after the fresh inflation switches it on), the content the cell holds at
// that moment is declared to be water and dry matter in the fresh proportions:
//   M_s / M_w = (1 - w) / w                             w: fresh moisture, wet basis [1]
//   phi_s = (M_s/rho_s) / (M_w/rho_w + M_s/rho_s)       dry-matter fraction of the content volume [1]
// Nothing moves: each particle keeps its mass and volume; a share s_a of its mass is marked dry matter, as the
// mass of water (rho0) that fills the dry matter's volume (the SPH sums and the equation of state see volumes;
// inertia then misses (rho_s/rho0 - 1) s_a, which changes no steady state). Water transport scales only the
// water share. Two distributions:
//   dissolved  (default): every particle carries s_a = phi_s m_a -- the sugars are in the sap; volumes add
//              (ideal mixing), all particles stay equal and no SPH error comes from unequal particle sizes;
//   inclusions: round(phi_s N) particles, spread through the lattice, are all dry matter (s_a = m_a) and keep
//              their fresh mass while the water particles shrink (the "solid inclusion" variant).
// Mass balance (flaccid, incompressible, fixed H), the law the engine is tested against:
//   A/A0 = phi_s + (1 - phi_s) X/X0,   X = water mass (MODEL §6.2).
#include <cmath>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class DrySolids final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        const bool enabled = params_.boolean("enabled");
        if (!enabled || declared_) return;  // declared once; configure runs again on every parameter change
        const double w = params_.real("moisture_wet_basis");
        const double rho_s = params_.real("solid_density_kg_m3"), rho_w = world.rest_density_kg_m3;
        const double solid_per_water = (1.0 - w) / w;                   // M_s / M_w [1]
        const double v_ratio = solid_per_water * rho_w / rho_s;         // V_s / V_w [1]
        const double phi_s = v_ratio / (1.0 + v_ratio);                 // V_s / (V_w + V_s) [1]
        auto& f = world.fluid;
        const std::size_t n = f.size();
        f.solid_mass.assign(n, 0.0);
        if (params_.choice("distribution") == "inclusions") {
            const auto count = static_cast<std::size_t>(std::llround(phi_s * static_cast<double>(n)));
            // Every (n / count)-th particle of the lattice order (rows): evenly spread through the cell.
            for (std::size_t i = 0; i < count; ++i) {
                const std::size_t a = (2 * i + 1) * n / (2 * count);
                f.solid_mass[a] = f.mass[a];
            }
        } else {
            for (std::size_t a = 0; a < n; ++a) f.solid_mass[a] = phi_s * f.mass[a];
        }
        declared_ = true;
    }
    void run(Phase, World&) override {}  // the declaration is all; transport keeps the shares
    void serializeState(StateArchive& ar) override { ar.io(declared_); }

private:
    bool declared_ = false;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        boolParam("enabled", true, "declare the dry matter now (a stage switches it on at the fresh state)"),
        realParam("moisture_wet_basis", "1", 0.8667, 0.05, 0.999,
                  "fresh water mass fraction w (apple raw without skin 86.67 g/100 g, USDA SR Legacy 09004)"),
        realParam("solid_density_kg_m3", "kg m^-3", 1500.0, 500.0, 3000.0,
                  "density of the dry matter rho_s (sugars 1540-1690, cellulose ~1500; docs/drying.md)"),
        choiceParam("distribution", {"dissolved", "inclusions"}, 0,
                    "dry matter in every particle (sugars in the sap) or whole non-exchanging particles"),
    };
    return s;
}

}  // namespace

EffectInfo drySolidsInfo() {
    return {"dry_solids", "dry matter that keeps its volume as the water leaves (apple 86.67 % water)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<DrySolids>(std::move(ps)); }};
}

}  // namespace cellsim::effects
