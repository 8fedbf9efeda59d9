// Equation of state and SPH pressure force (MODEL §2.6):
//   P_a = K (rho_a/rho0 - 1)
//   F_a = - sum_b m_a mu_b ( (P_a + p_b)/rho_a^2 + (P_b + p_b)/rho_b^2 ) grad_a W_ab     (symmetric form, Liu pa_sph=2)
// Optional background pressure p_b (MODEL §4.4.1 recipe step 1): added to the pressure in the momentum equation
// only, balanced by an equal external pressure on every wall segment, so in the continuum it cancels exactly
// while discretely it keeps the fluid in compression for tensions below p_b (no tensile instability).
// Turgor, the flux law and all outputs keep P = K(rho/rho0 - 1).
// The pair force is written once, in pressure.hpp; the stepper sums it over the fluid pairs in its fused pair
// pass (engine/step/fluid_pair_pass.cpp), after the density phase has set the coefficients below.
#include <cmath>

#include "engine/effects/effects.hpp"
#include "engine/core/worker_pool.hpp"

namespace cellsim::effects {
namespace {

class Pressure final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        bulk_Pa_ = params_.real("bulk_modulus_Pa");
        background_Pa_ = params_.real("background_pressure_Pa");
        world.bulk_modulus_Pa = bulk_Pa_;
        world.request.fluid_blocks = true;
        world.pair_terms.pressure = true;
    }
    void run(Phase phase, World& world) override {
        if (phase == Phase::Density) computePressure(world);
        else applyForces(world);
    }
    StepLimit stepLimit(const World& world) const override {
        // Acoustic CFL (MODEL §5.3): dt <= 0.25 h / c0 with c0 = sqrt(K / rho0).
        const double c0 = std::sqrt(bulk_Pa_ / world.rest_density_kg_m3);
        return {0.25 * world.smoothing_length_m / c0, "fluid acoustic CFL 0.25 h/c0"};
    }

private:
    void computePressure(World& world) {
        auto& f = world.fluid;
        const double k_over_rho0 = bulk_Pa_ / world.rest_density_kg_m3;
        // Per particle: P_a, and m_a (P_a + p_b)/rho_a^2 so the pair loop needs no division.
        mass_p_over_rho2_.resize(f.size());
        WorkerPool::forRanges(world.pool, f.size(), [&](std::size_t a0, std::size_t a1) {
            for (std::size_t a = a0; a < a1; ++a) {
                f.pressure[a] = k_over_rho0 * f.rho_pred[a] - bulk_Pa_;
                mass_p_over_rho2_[a] =
                    f.mass[a] * (f.pressure[a] + background_Pa_) / (f.rho_pred[a] * f.rho_pred[a]);
            }
        });
        world.pair_terms.pressure_coeff = mass_p_over_rho2_.data();
    }
    // The pair force is the stepper's; the Forces phase adds only the background pressure's load on the wall.
    void applyForces(World& world) const {
        if (background_Pa_ > 0.0) loadWallWithExternalPressure(world);
    }
    // Inward force p_b * H * (segment length) along the segment normal, half to each end bead.
    void loadWallWithExternalPressure(World& world) const {
        auto& w = world.wall;
        const std::size_t n = w.size();
        double twice_area = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t k1 = w.next(k);
            twice_area += w.x[k] * w.y[k1] - w.x[k1] * w.y[k];
        }
        const double orient = twice_area >= 0 ? 1.0 : -1.0;  // +1 for a counter-clockwise ring
        const double s = 0.5 * background_Pa_ * world.height_m * orient;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t k1 = w.next(k);
            const double ex = w.x[k1] - w.x[k], ey = w.y[k1] - w.y[k];
            // Outward normal of a CCW segment times its length is (ey, -ex); push inward, half per bead.
            const double fx = -s * ey, fy = s * ex;
            w.fx[k] += fx;
            w.fy[k] += fy;
            w.fx[k1] += fx;
            w.fy[k1] += fy;
        }
    }
    double bulk_Pa_ = 0, background_Pa_ = 0;
    std::vector<double> mass_p_over_rho2_;  // m_a (P_a + p_b) / rho_a^2 [kg Pa m^6 kg^-2], per step
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("bulk_modulus_Pa", "Pa", 20e6, 1e3, 1e10, "fluid compression modulus K (seed Table 1: 20 MPa)"),
        realParam("background_pressure_Pa", "Pa", 0.0, 0.0, 1e7,
                  "background pressure p_b in the momentum equation, balanced on the wall (MODEL §4.4.1; 0 = off)"),
    };
    return s;
}

}  // namespace

EffectInfo pressureInfo() {
    return {"pressure", "equation of state P = K(rho/rho0 - 1) and symmetric SPH pressure force (MODEL §2.6)",
            phaseBit(Phase::Density) | phaseBit(Phase::Forces), specs(),
            [](ParamSet ps) { return std::make_unique<Pressure>(std::move(ps)); }};
}

}  // namespace cellsim::effects
