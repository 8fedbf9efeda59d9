#pragma once
// Shared by the compression tests: a plate run of a scene, recorded as (gap, force) samples, and the stadium
// reference built from the scene's constants and its measured uncompressed state (docs/compression.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "engine/study/compression_reference.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"

namespace cellsim::test {

struct PlateSample {
    std::size_t stage = 0;
    double time_s = 0, gap_m = 0, strain = 0, force_N = 0, turgor_Pa = 0, area_m2 = 0, mass_kg = 0;
};

struct PlateRun {
    std::vector<PlateSample> samples;  // every measurement with the plates engaged
    std::vector<StageRecord> stages;
    StadiumCell cell;                  // the reference cell of the state the plates first touched
    double contact_gap_m = 0;          // D0 of the strain
    double contact_mass_kg = 0;        // fluid mass (water and any solids) when the plates touched [kg]
    double contact_turgor_Pa = 0;
    bool healthy = true;
    std::string failure;
};

// |a / b - 1|: doctest's Approx is absolute for SI values far below 1.
inline double relativeError(double a, double b) { return std::abs(a / b - 1); }

inline Scene compressionScene(const std::string& name) {
    return loadScene(std::string(CELLSIM_SCENE_DIR) + "/" + name + ".toml");
}

inline ParamChange change(const std::string& table, const std::string& key, double value) {
    return ParamChange{table, key, value};
}

// The stadium of the world as it is: constants from the scene, the contact layer from the wall's area less the
// fluid's own area at the measured turgor (MODEL §2.6 equation of state).
inline StadiumCell stadiumOf(const Simulation& sim) {
    const World& w = sim.world();
    StadiumCell c;
    c.rest_length_m = std::accumulate(w.wall.rest_length_m.begin(), w.wall.rest_length_m.end(), 0.0);
    c.shear_modulus_Pa = sim.parameter("wall_spring", "shear_modulus_Pa") * w.wall_modulus_factor;
    c.wall_thickness_m = w.wall_thickness_m;
    c.height_m = w.height_m;
    c.bulk_modulus_Pa = w.bulk_modulus_Pa;
    c.rest_density_kg_m3 = w.rest_density_kg_m3;
    const Measurements m = sim.measure();
    c.length_excess = m.perimeter_m / std::sqrt(4 * std::numbers::pi * m.area_m2) - 1;
    c.layer_area_m2 = m.area_m2 - w.fluidMass() / (w.rest_density_kg_m3 * (1 + m.turgor_Pa / w.bulk_modulus_Pa) * w.height_m);
    return c;
}

// Runs the scene's stages; records every measurement taken with the plates engaged, and the stadium of the
// state in which they first touched.
inline PlateRun runPlates(Scene scene) {
    Runner runner(std::move(scene));
    PlateRun r;
    bool touched = false;
    while (runner.advance(RunTarget{-1, true})) {
        const Simulation& sim = runner.sim();
        const PlateReadings& p = sim.world().plates;
        if (!p.engaged) continue;
        if (!touched) {
            touched = true;
            r.cell = stadiumOf(sim);
            r.contact_gap_m = p.contact_gap_m;
            r.contact_mass_kg = sim.world().fluidMass();
            r.contact_turgor_Pa = runner.last().turgor_Pa;
        }
        const Measurements& m = runner.last();
        r.samples.push_back({runner.protocol().stageIndex(), m.time_s, m.plate_gap_m, m.plate_strain, m.plate_force_N,
                             m.turgor_Pa, m.area_m2, sim.world().fluidMass()});
    }
    r.stages = runner.protocol().records();
    r.healthy = runner.healthy();
    r.failure = runner.failure().message;
    return r;
}

// The measured force at gap g of one stage's samples (linear between the two samples either side; the gap falls
// monotonically while the plates close).
inline double forceAtGap(const PlateRun& r, std::size_t stage, double gap_m) {
    const PlateSample* prev = nullptr;
    for (const PlateSample& s : r.samples) {
        if (s.stage != stage) continue;
        if (prev && prev->gap_m >= gap_m && s.gap_m <= gap_m) {
            const double f = (prev->gap_m - gap_m) / (prev->gap_m - s.gap_m);
            return prev->force_N + f * (s.force_N - prev->force_N);
        }
        prev = &s;
    }
    return std::nan("");
}

// compression_fresh inflated as the scene does, then closed to `strain` at 0.2 m/s with the wall shut to water
// (Lp = 0): about 150 us to 20 %, 13x the period of the slowest shape mode (86 kHz, MODEL §0.4 P10), with
// settling damping on; slowing to 0.05 m/s moves the forces by under 1 %.
inline Scene fastCompressionScene(double strain) {
    Scene scene = compressionScene("compression_fresh");
    const Stage fresh = scene.stages.at(0);
    const double speed = 0.2;
    Stage press{"fast compression",
                {change("osmotic_transport", "permeability_m_Pa_s", 0.0), change("rigid_plates", "mode", 1),
                 change("rigid_plates", "target_strain", strain), change("rigid_plates", "speed_m_s", speed)},
                0.0, false, strain * 152e-6 / speed + 5e-6, false, false};
    scene.stages = {fresh, press};
    return scene;
}

}  // namespace cellsim::test
