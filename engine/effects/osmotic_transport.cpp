// Water transport through the semi-permeable wall (MODEL §3):
//   dM/dt = rho_w Lp A_w (Psi_e - Psi_c),   Psi_c = P_T + Pi,   A_w = H sum_k l_k
// P_T is the interior turgor (MODEL §3.4, §0.4 P1), the same quantity the outputs report.
// Pi is constant (seed-literal, MODEL §3.5) or van 't Hoff, Pi = Pi_ref M_ref / M (fixed solute, MODEL §4.2 P2);
// M_ref is the water mass at the moment the van 't Hoff law is switched on, unless given.
// The mass change is spread uniformly: m_a <- s m_a and rho_a <- s rho_a with s = 1 + dM/M (MODEL §3.3), so the
// particle volume is kinematic and added water first raises pressure. M is the water mass: with dry solids
// (dry_solids effect) only each particle's water share w_a = m_a - s_a is scaled, w_a <- (1 + dM/M) w_a, the
// density by the particle's own mass ratio, and Pi = Pi_ref M_ref/M counts the solute per water (van 't Hoff).
#include <algorithm>
#include <cmath>

#include "engine/effects/cell_water.hpp"
#include "engine/effects/effects.hpp"
#include "engine/core/turgor.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim::effects {
namespace {

class OsmoticTransport final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        tissue_ = world.fluid.cells() > 1;
        surface_ = params_.choice("exchange") == "surface";
        lp_ = params_.real("permeability_m_Pa_s");
        pi_ref_Pa_ = params_.real("osmotic_potential_Pa");
        psi_e_Pa_ = params_.real("external_potential_Pa");
        clip_Pa_ = params_.real("max_potential_difference_Pa");
        max_step_fraction_ = params_.real("max_mass_change_per_step");
        const bool vant_hoff = params_.choice("osmotic_law") == "van_t_hoff";
        if (vant_hoff && !vant_hoff_) {
            const double given = params_.real("reference_mass_kg");
            m_ref_kg_ = given > 0 ? given : world.waterMass();
            cell_m_ref_kg_.clear();
            if (world.fluid.cells() > 1)  // each cell keeps its own solute (TISSUE §T3)
                for (std::size_t c = 0; c < world.fluid.cells(); ++c)
                    cell_m_ref_kg_.push_back(given > 0 ? given : cellTurgorAndWaterMass(world, c).water_mass_kg);
        }
        vant_hoff_ = vant_hoff;
        world.has_transport = true;
        world.permeability_m_Pa_s = lp_;
        world.external_potential_Pa = psi_e_Pa_;
        world.osmotic_potential_Pa = osmoticPotential(world.waterMass());
    }
    void run(Phase, World& world) override {
        if (world.fluid.cells() > 1) return runTissue(world);
        auto& f = world.fluid;
        const TurgorAndWater tw = interiorTurgorAndWaterMass(world);
        const double m = tw.water_mass_kg, turgor = tw.turgor_Pa;
        if (m <= 0) return;
        const double pi = osmoticPotential(m);
        double gap = psi_e_Pa_ - (turgor + pi);
        world.water_potential_gap_Pa = gap;
        if (clip_Pa_ > 0) gap = std::clamp(gap, -clip_Pa_, clip_Pa_);
        const double area_m2 = world.height_m * wallLength(world.wall);
        double flux_kg_s = world.rest_density_kg_m3 * lp_ * area_m2 * gap;
        // MODEL §3.2 (c): the mass changed per step stays below a small fraction of the mass. The seed's runs
        // change it by ~1e-5 per step; an absurd drive (Psi_e = -100 MPa, dry air) would remove 7 % per step and
        // tear the fluid apart, so the explicit update is capped there (the water balance counts what is applied).
        const double cap_kg_s = max_step_fraction_ * m / world.dt_s;
        flux_kg_s = std::clamp(flux_kg_s, -cap_kg_s, cap_kg_s);
        const double dm = flux_kg_s * world.dt_s;
        const double s = 1.0 + dm / m;
        WorkerPool::forRanges(world.pool, f.size(), [&](std::size_t a0, std::size_t a1) {
            if (f.solid_mass.empty()) {
                for (std::size_t a = a0; a < a1; ++a) {
                    f.mass[a] *= s;
                    f.rho[a] *= s;
                }
            } else {
                for (std::size_t a = a0; a < a1; ++a) {
                    const double m_new = f.solid_mass[a] + s * (f.mass[a] - f.solid_mass[a]);
                    f.rho[a] *= m_new / f.mass[a];
                    f.mass[a] = m_new;
                }
            }
        });
        world.integrated_flux_kg += dm;
        world.last_flux_kg_s = flux_kg_s;
        world.osmotic_potential_Pa = pi;
    }
    // A tissue: each cell exchanges with the outside with its own turgor, water and solute (TISSUE §T3), over
    // its whole wall (uniform mode) or only its exposed wall (surface mode); the world's scalars are the
    // tissue's: flux summed, Pi and the potential gap averaged over the cells; each cell's Pi is shared in
    // world.cell_osmotic_potential_Pa for the exchange between cells.
    void runTissue(World& world) {
        auto& f = world.fluid;
        const std::size_t cells = f.cells();
        world.cell_osmotic_potential_Pa.resize(cells);
        const std::vector<double> exposed = surface_ ? exposedFractions(world) : std::vector<double>{};
        double flux_sum = 0, pi_sum = 0, gap_sum = 0;
        for (std::size_t c = 0; c < cells; ++c) {
            const TurgorAndWater tw = cellTurgorAndWaterMass(world, c);
            const double m = tw.water_mass_kg;
            if (m <= 0) continue;
            const double pi = vant_hoff_ && m > 0 ? pi_ref_Pa_ * cell_m_ref_kg_[c] / m : pi_ref_Pa_;
            world.cell_osmotic_potential_Pa[c] = pi;
            double gap = psi_e_Pa_ - (tw.turgor_Pa + pi);
            gap_sum += gap;
            pi_sum += pi;
            if (clip_Pa_ > 0) gap = std::clamp(gap, -clip_Pa_, clip_Pa_);
            const double area_m2 = world.height_m * ringLength(world.wall, c) * (surface_ ? exposed[c] : 1.0);
            const double cap_kg_s = max_step_fraction_ * m / world.dt_s;
            const double flux_kg_s = std::clamp(world.rest_density_kg_m3 * lp_ * area_m2 * gap, -cap_kg_s, cap_kg_s);
            const double dm = flux_kg_s * world.dt_s;
            scaleCellWater(f, c, 1.0 + dm / m);
            world.integrated_flux_kg += dm;
            flux_sum += flux_kg_s;
        }
        world.last_flux_kg_s = flux_sum;
        world.osmotic_potential_Pa = pi_sum / static_cast<double>(cells);
        world.water_potential_gap_Pa = gap_sum / static_cast<double>(cells);
    }
    void serializeState(StateArchive& ar) override {
        ar.io(m_ref_kg_);
        ar.io(vant_hoff_);
        if (tissue_) ar.io(cell_m_ref_kg_);
    }
    StepLimit stepLimit(const World& world) const override {
        // Explicit exchange: a mass step dM/M changes P by about -K dM/M, which feeds back through the flux;
        // the update is stable for Lp A_w K dt / V < 2, i.e. dt < 2 V/(Lp A_w K) = 2 A/(Lp L K) (L wall length).
        if (lp_ <= 0 || world.wall.size() < 3) return {};
        const double length = wallLength(world.wall);
        double twice_area = 0;
        const auto& w = world.wall;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const std::size_t k1 = w.next(k);
            twice_area += w.x[k] * w.y[k1] - w.x[k1] * w.y[k];
        }
        return {std::abs(twice_area) / (lp_ * length * world.bulk_modulus_Pa), "water exchange 2V/(Lp A_w K)"};
    }

private:
    // Surface mode (TISSUE §T3): the share of each cell's wall that sees the outside, L_i,out / L_i with
    // L_i,out = rest wall length less the length shared with neighbours; 0 for a cell with no exposed wall
    // (an inner cell: its corners face the closed voids between three cells, not the air). Taken as a share
    // of the rest length and applied to the current length, so a stretched wall exchanges over its stretch.
    static std::vector<double> exposedFractions(const World& world) {
        const auto& w = world.wall;
        const std::vector<double> shared = sharedWallLengths(world);
        std::vector<double> fraction(w.rings(), 0.0);
        for (std::size_t r = 0; r < w.rings(); ++r) {
            if (r < world.cell_surface.size() && world.cell_surface[r] == 0) continue;
            double rest_m = 0;
            for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k) rest_m += w.rest_length_m[k];
            fraction[r] = rest_m > 0 ? std::max(0.0, 1.0 - shared[r] / rest_m) : 0.0;
        }
        return fraction;
    }
    static double ringLength(const WallState& w, std::size_t r) {
        double length = 0;
        for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k) {
            const std::size_t k1 = w.next(k);
            const double dx = w.x[k1] - w.x[k], dy = w.y[k1] - w.y[k];
            length += std::sqrt(dx * dx + dy * dy);
        }
        return length;
    }
    static double wallLength(const WallState& w) {
        double length = 0;
        for (std::size_t k = 0; k < w.size(); ++k) {
            const std::size_t k1 = w.next(k);
            // sqrt of the squares, not std::hypot (several times slower, every step): bead spacings are
            // micrometres, far from overflow or underflow.
            const double dx = w.x[k1] - w.x[k], dy = w.y[k1] - w.y[k];
            length += std::sqrt(dx * dx + dy * dy);
        }
        return length;
    }
    double osmoticPotential(double m) const { return vant_hoff_ && m > 0 ? pi_ref_Pa_ * m_ref_kg_ / m : pi_ref_Pa_; }

    std::vector<double> cell_m_ref_kg_;  // a tissue's M_ref per cell (empty for one cell)
    bool tissue_ = false;                // more than one cell (the state then holds cell_m_ref_kg_)
    bool surface_ = false;               // a tissue exchanges with the outside over exposed walls only
    double lp_ = 0, pi_ref_Pa_ = 0, psi_e_Pa_ = 0, clip_Pa_ = 0, m_ref_kg_ = 0, max_step_fraction_ = 1e-3;
    bool vant_hoff_ = false;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("permeability_m_Pa_s", "m Pa^-1 s^-1", 5e-6, 0.0, 1e-4,
                  "wall permeability Lp (real 1e-12, seed runs 5e-6; MODEL §3.1)", true),
        realParam("osmotic_potential_Pa", "Pa", -300e3, -1e7, 0.0,
                  "osmotic potential Pi (constant law) or Pi_ref at M_ref (van 't Hoff); seed -300 kPa", true),
        realParam("external_potential_Pa", "Pa", 0.0, -1e8, 0.0,
                  "external water potential Psi_e (0 = pure water; drying lowers it, MODEL §4.2 P2)", true),
        choiceParam("osmotic_law", {"constant", "van_t_hoff"}, 0,
                    "Pi constant (seed) or van 't Hoff Pi = Pi_ref M_ref/M with fixed solute (MODEL §3.5)"),
        realParam("reference_mass_kg", "kg", 0.0, 0.0, 1e-3,
                  "M_ref of the van 't Hoff law; 0 = the fluid mass when the law is switched on"),
        realParam("max_potential_difference_Pa", "Pa", 0.0, 0.0, 1e8,
                  "clip |Psi_e - Psi_c| in the flux law (MODEL §0.4 P8: optional, 50 kPa); 0 = no clip"),
        realParam("max_mass_change_per_step", "1", 1e-3, 1e-9, 0.1,
                  "cap on |dM|/M in one step (MODEL §3.2 c: 0.1 %); the seed's runs stay near 1e-5"),
        choiceParam("exchange", {"uniform", "surface"}, 0,
                    "a tissue's cells see Psi_e over their whole wall (uniform) or only over the wall not shared "
                    "with a neighbour (surface: inner cells dry through their neighbours, TISSUE §T3)"),
    };
    return s;
}

}  // namespace

EffectInfo osmoticTransportInfo() {
    return {"osmotic_transport",
            "water exchange through the wall driven by interior turgor and osmotic potential (MODEL §3)",
            phaseBit(Phase::Transport), specs(),
            [](ParamSet ps) { return std::make_unique<OsmoticTransport>(std::move(ps)); }};
}

}  // namespace cellsim::effects
