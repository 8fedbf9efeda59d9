// Water between neighbouring cells of a tissue (TISSUE §T3), across the shared wall (two membranes in series):
//   dM_i/dt |_j = rho_w L_cc H L_ij (Psi_j - Psi_i),   Psi_i = P_i + Pi_i
// P_i is cell i's interior turgor (MODEL §3.4, as the outputs report it), Pi_i its osmotic potential as
// osmotic_transport last computed it (that effect owns the solute law), L_ij the bonded length the two cells
// share (lamella_bonds). Each pair's flux leaves one cell and enters the other, so the tissue's water changes
// only through its outside. A cell's change is spread over its particles as osmotic_transport does (MODEL §3.3).
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/turgor.hpp"
#include "engine/effects/cell_water.hpp"
#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

class CellToCellTransport final : public Effect {
public:
    using Effect::Effect;
    void configure(World&) override {
        l_cc_ = params_.real("conductance_m_Pa_s");
        max_step_fraction_ = params_.real("max_mass_change_per_step");
    }
    void run(Phase, World& world) override {
        auto& f = world.fluid;
        const std::size_t cells = f.cells();
        if (cells < 2 || l_cc_ <= 0 || world.cell_contacts.empty()) return;
        std::vector<double> psi(cells), mass(cells), dm(cells, 0.0);
        for (std::size_t c = 0; c < cells; ++c) {
            const TurgorAndWater tw = cellTurgorAndWaterMass(world, c);
            const double pi = c < world.cell_osmotic_potential_Pa.size() ? world.cell_osmotic_potential_Pa[c] : 0.0;
            psi[c] = tw.turgor_Pa + pi;
            mass[c] = tw.water_mass_kg;
        }
        const double g_per_m = world.rest_density_kg_m3 * l_cc_ * world.height_m;  // [kg Pa^-1 s^-1 m^-1]
        for (const World::CellContact& k : world.cell_contacts) {
            const double into_i_kg = g_per_m * k.shared_length_m * (psi[k.j] - psi[k.i]) * world.dt_s;
            dm[k.i] += into_i_kg;
            dm[k.j] -= into_i_kg;
        }
        // MODEL §3.2 (c): no cell's water changes by more than a small fraction in one step. All pair fluxes
        // are scaled by one factor, so the exchange stays antisymmetric (the tissue's water unchanged).
        double scale = 1.0;
        for (std::size_t c = 0; c < cells; ++c)
            if (std::abs(dm[c]) > max_step_fraction_ * mass[c])
                scale = std::min(scale, max_step_fraction_ * mass[c] / std::abs(dm[c]));
        for (std::size_t c = 0; c < cells; ++c)
            if (mass[c] > 0 && dm[c] != 0) scaleCellWater(f, c, 1.0 + scale * dm[c] / mass[c]);
    }
    StepLimit stepLimit(const World& world) const override {
        // Explicit exchange on the graph Laplacian: a cell's mass step dM/M changes its P by at most about
        // K dM/M (fluid compressibility, rigid wall). Gershgorin bounds the largest rate of the network by
        // 2 max_i sum_j rho L_cc H L_ij K / M_i, so the update is stable for dt < A_i / (L_cc K sum_j L_ij)
        // (M_i = rho A_i H, A_i the cell's area).
        const auto& w = world.wall;
        if (l_cc_ <= 0 || world.cell_contacts.empty() || w.rings() < 2) return {};
        const std::vector<double> shared = sharedWallLengths(world);
        double dt = std::numeric_limits<double>::infinity();
        for (std::size_t r = 0; r < w.rings(); ++r) {
            if (shared[r] <= 0) continue;
            double twice_area = 0;
            for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k) {
                const std::size_t k1 = w.next(k);
                twice_area += w.x[k] * w.y[k1] - w.x[k1] * w.y[k];
            }
            dt = std::min(dt, 0.5 * std::abs(twice_area) / (l_cc_ * world.bulk_modulus_Pa * shared[r]));
        }
        return {dt, "cell-to-cell water A_i/(L_cc K sum L_ij)"};
    }

private:
    double l_cc_ = 0, max_step_fraction_ = 1e-3;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("conductance_m_Pa_s", "m Pa^-1 s^-1", 2.5e-6, 0.0, 1e-4,
                  "L_cc across a shared wall, two membranes in series: Lp/2 of the seed's 5e-6 (TISSUE §T3)", true),
        realParam("max_mass_change_per_step", "1", 1e-3, 1e-9, 0.1,
                  "cap on any cell's |dM|/M in one step (MODEL §3.2 c: 0.1 %), all pair fluxes scaled alike"),
    };
    return s;
}

}  // namespace

EffectInfo cellToCellTransportInfo() {
    return {"cell_to_cell_transport",
            "water between neighbouring cells across their shared wall, driven by Psi_j - Psi_i (TISSUE §T3)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<CellToCellTransport>(std::move(ps)); }};
}

}  // namespace cellsim::effects
