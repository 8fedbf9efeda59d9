// Water in a tissue (TISSUE §T3): cell-to-cell exchange conserves the tissue's water, a small moisture
// difference decays at the graph Laplacian's rates, and in the surface drying mode only exposed walls see the
// outside, so the surface cells dry first.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/turgor.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/tissue_layout.hpp"
#include "engine/step/simulation.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kBeads = 102;
const double kPerimeter_m = kBeads * 2 * 75e-6 * std::sin(kPi / kBeads);  // N_w chords on 75 um (setup.cpp)

// The mean rest length l0 of the set-up's wall elements (bond count x l0 is the shared length, TISSUE §T3),
// and the rest length of ring r.
double meanRestLength(const World& w) {
    double l0 = 0;
    for (double l : w.wall.rest_length_m) l0 += l / static_cast<double>(w.wall.size());
    return l0;
}
double ringRestLength(const World& w, std::size_t r) {
    double l = 0;
    for (std::size_t k = w.wall.ringBegin(r); k < w.wall.ringEnd(r); ++k) l += w.wall.rest_length_m[k];
    return l;
}

// 7 cells (centre plus one ring), 102 beads each, r_c = 15 um, t_ml = 1 um, with the given effects and extra
// scene lines.
Scene sevenCells(const std::string& effects, const std::string& extra, bool wall_fixed) {
    return parseScene("name = \"t\"\neffects = [" + effects + "]\n[geometry]\nwall_beads = 102\nfluid_particles = 500" +
                          (wall_fixed ? "\nwall_fixed = true" : "") +
                          "\n[tissue]\nrings = 1\noutline = \"rounded_hexagon\"\ncorner_radius_m = 15e-6\n"
                          "lamella_thickness_m = 1e-6\n" + extra,
                      "tissue_water.toml");
}

// The bonds on one shared flat, counted from the geometry as in test_tissue.cpp: the beads within half a flat
// plus the corner arc whose facing gap opens by at most 0.05 g (bond radius 1.05 g, g = 7 um).
int bondsPerFlat() {
    const RoundedHexagon h{kPerimeter_m, 15e-6};
    const double reach = 0.5 * h.flat_m() + 15e-6 * std::acos(1 - 0.05 * 7e-6 / (2 * 15e-6));
    int n = 0;
    for (int m = -17; m <= 17; ++m)
        if (std::abs(m * kPerimeter_m / kBeads) <= reach) ++n;
    return n;
}

std::vector<double> cellWater(const World& w) {
    std::vector<double> m;
    for (std::size_t c = 0; c < w.fluid.cells(); ++c) m.push_back(cellTurgorAndWaterMass(w, c).water_mass_kg);
    return m;
}

// Cell c's water scaled by s (mass and density, as the transport effects do).
void scaleCell(World& w, std::size_t c, double s) {
    for (std::size_t a = w.fluid.cellBegin(c); a < w.fluid.cellEnd(c); ++a) {
        w.fluid.mass[a] *= s;
        w.fluid.rho[a] *= s;
    }
}

// Flaccid cells: no pressure effect, so P_i = 0 and Psi_i = Pi_i = Pi_ref M_ref,i / M_i (van 't Hoff, solute
// fixed at set-up); the walls held, so only the transport network acts.
const char* kNetworkEffects = "\"lamella_bonds\", \"leapfrog\", \"osmotic_transport\", \"cell_to_cell_transport\"";

}  // namespace

TEST_CASE("tissue water: shared lengths from the bonds; the tissue's water constant while cells exchange") {
    // Full mechanics, 7 cells from rest, no outside exchange (Lp = 0); the centre cell given 1 % more water, so
    // its turgor rises above its neighbours' and it loses water to them.
    Scene scene = sevenCells("\"continuity_density\", \"pressure\", \"morris_viscosity\", \"wall_fluid_contact\", "
                             "\"wall_spring\", \"wall_dashpot\", \"wall_wall_repulsion\", \"lamella_bonds\", "
                             "\"leapfrog\", \"osmotic_transport\", \"cell_to_cell_transport\"",
                             "[osmotic_transport]\npermeability_m_Pa_s = 0\n", false);
    Simulation sim(scene);
    World& w = sim.world();
    // 12 neighbour pairs, each sharing one flat's bonds x l0 (TISSUE §T3).
    REQUIRE(w.cell_contacts.size() == 12);
    for (const auto& k : w.cell_contacts) CHECK(k.shared_length_m == rel(bondsPerFlat() * meanRestLength(w), 1e-12));
    scaleCell(w, 0, 1.01);
    const std::vector<double> m0 = cellWater(w);
    auto total = [](const std::vector<double>& m) {
        double t = 0;
        for (double v : m) t += v;
        return t;
    };
    const double excess_kg = 0.01 / 1.01 * m0[0];
    double moved_kg = 0, drift = 0;  // the most the centre's water departed from its start; the total's drift
    for (int s = 0; s < 300; ++s) {
        sim.step();
        const std::vector<double> m = cellWater(w);
        moved_kg = std::max(moved_kg, std::abs(m[0] - m0[0]));
        drift = std::max(drift, std::abs(total(m) / total(m0) - 1));
    }
    // The cells exchanged: the centre's turgor (200 kPa at first) rings with the walls' acoustic swing, the
    // network being faster than it (TISSUE §T3), and water sloshes out and back; a tenth of the excess or more.
    CHECK(moved_kg > 0.1 * excess_kg);
    // The tissue's water did not change: each step's per-particle scalings of 3,500 particles round at 1e-16,
    // far below 1e-12 of the total after 300 steps; a flux that entered one cell without leaving the other would
    // change it by the 1e-3 moved.
    CHECK(drift < 1e-12);
    CHECK(w.integrated_flux_kg == 0.0);
}

TEST_CASE("tissue water: a small moisture difference decays at the graph Laplacian's rates (TISSUE §T3)") {
    // The 7 cells form a wheel graph: the centre joined to 6 ring cells, each joined to its 2 ring neighbours,
    // every edge with the same weight g = rho_w L_cc H L_ij. Flaccid cells have the capacitance
    // C = dPsi/dM = -Pi_ref / M_ref (Psi = Pi_ref M_ref / M), so a deviation along a Laplacian eigenvector of
    // eigenvalue lambda decays at lambda g C. The wheel's eigenvalues: 7 for (6, -1, ..., -1) (centre against
    // ring), 3 - 2 cos(2 pi k / 6) for ring waves with the centre at rest: 2 for k = 1, the slowest.
    Scene scene = sevenCells(kNetworkEffects,
                             "[osmotic_transport]\npermeability_m_Pa_s = 0\nosmotic_law = \"van_t_hoff\"\n"
                             "osmotic_potential_Pa = -300e3\n[cell_to_cell_transport]\nconductance_m_Pa_s = 2.5e-6\n"
                             "[numerics]\ndt_s = 2e-8\n",
                             true);
    const double rho_w = 1000, l_cc = 2.5e-6, height = 100e-6;
    struct Mode {
        std::string name;
        double eigenvalue;
        std::vector<double> shape;  // per cell: centre, then the ring in angular order (setup.cpp)
    };
    std::vector<Mode> modes = {{"centre against ring", 7.0, {6, -1, -1, -1, -1, -1, -1}}, {"ring wave k = 1", 2.0, {0}}};
    Simulation probe(scene);
    const World& pw = probe.world();
    const double g = rho_w * l_cc * height * bondsPerFlat() * meanRestLength(pw);  // [kg Pa^-1 s^-1]
    // The ring cells' angles from their centres (the wave follows the lattice, whatever order the set-up uses).
    for (std::size_t c = 1; c < 7; ++c) {
        double cx = 0, cy = 0;
        for (std::size_t k = pw.wall.ringBegin(c); k < pw.wall.ringEnd(c); ++k) cx += pw.wall.x[k] / kBeads, cy += pw.wall.y[k] / kBeads;
        modes[1].shape.push_back(std::cos(std::atan2(cy, cx)));
    }
    for (const Mode& mode : modes) {
        CAPTURE(mode.name);
        Simulation sim(scene);
        World& w = sim.world();
        const double m_ref = cellWater(w)[0];
        const double capacitance = 300e3 / m_ref;  // -Pi_ref / M_ref [Pa/kg]
        const double rate = mode.eigenvalue * g * capacitance;  // [1/s]
        // A deviation of 1e-3 of the mass: Psi is linear in it to 1e-3, so the rate to ~0.1 %.
        double norm = 0;
        for (double v : mode.shape) norm = std::max(norm, std::abs(v));
        for (std::size_t c = 0; c < 7; ++c) scaleCell(w, c, 1.0 + 1e-3 * mode.shape[c] / norm);
        auto amplitude = [&] {  // the projection of the masses on the mode [kg]
            const std::vector<double> m = cellWater(w);
            double a = 0;
            for (std::size_t c = 0; c < 7; ++c) a += mode.shape[c] * m[c];
            return a;
        };
        const double a0 = amplitude(), t0 = w.time_s;
        // Over one decay time: 1/rate (about 50 us and 170 us) in 2e-8 s steps.
        while (w.time_s - t0 < 1.0 / rate) sim.step();
        const double measured = std::log(a0 / amplitude()) / (w.time_s - t0);
        // TISSUE §T3 asks for 5 %; the explicit update's error is rate dt / 2 < 1e-3.
        CHECK(measured == rel(rate, 0.05));
        MESSAGE(mode.name << ": measured " << measured << " 1/s, graph Laplacian " << rate << " 1/s");
    }
}

TEST_CASE("tissue water: in surface mode only exposed walls see Psi_e and the surface cells dry first") {
    const std::string dry = "[osmotic_transport]\npermeability_m_Pa_s = 5e-6\nosmotic_law = \"van_t_hoff\"\n"
                            "osmotic_potential_Pa = -300e3\nexternal_potential_Pa = -500e3\n";
    const std::string step = "[numerics]\ndt_s = 2e-8\n";
    // The first step's outside flux: each ring cell shares 3 flats (the centre and its two ring neighbours), so
    // it exchanges over the rest length N_w l0 less 3 flats' bonds x l0; the centre does not exchange.
    {
        Simulation sim(sevenCells(kNetworkEffects, dry + "exchange = \"surface\"\n[cell_to_cell_transport]\nconductance_m_Pa_s = 0\n" + step, true));
        sim.step();
        const World& w = sim.world();
        const double exposed_m = ringRestLength(w, 1) - 3 * bondsPerFlat() * meanRestLength(w);
        const double flux = 6 * 1000 * 5e-6 * 100e-6 * exposed_m * (-500e3 + 300e3);  // [kg/s]
        CHECK(w.last_flux_kg_s == rel(flux, 1e-9));
    }
    // Drying with cell-to-cell water: the centre loses water only through its neighbours, so it stays wetter.
    for (const char* exchange : {"surface", "uniform"}) {
        CAPTURE(exchange);
        Simulation sim(sevenCells(kNetworkEffects, dry + "exchange = \"" + exchange + "\"\n" + step, true));
        World& w = sim.world();
        const std::vector<double> m0 = cellWater(w);
        while (w.time_s < 30e-6) sim.step();  // about one outside-exchange time, rho Lp H L (-Pi/M) = 4e4 1/s
        const std::vector<double> m = cellWater(w);
        const double centre = m[0] / m0[0];
        MESSAGE(std::string(exchange) << ": X/X0 centre " << centre << ", surface cell " << m[1] / m0[1] << " at 30 us");
        for (std::size_t c = 1; c < 7; ++c) {
            CHECK(m[c] / m0[c] < 0.99);  // every cell has dried
            if (std::string(exchange) == "surface")
                CHECK(centre > m[c] / m0[c] + 0.01);  // the inner cell wetter by more than 1 % of X0
            else
                CHECK(centre == rel(m[c] / m0[c], 1e-9));  // uniform: every cell alike (same wall length)
        }
    }
}

TEST_CASE("cell_to_cell_transport: no cell's water changes by more than the cap in a step, and the cap keeps the "
          "exchange antisymmetric") {
    // Flaccid cells, the centre given half as much water again: Psi_0 = -200 kPa against -300 kPa in the ring.
    // At the largest conductance (1e-4 m/(Pa s)) one step of 1e-8 s (half the network's stability limit) would
    // move 1.8e-3 of the centre's water (six contacts of ~40 um: rho_w L_cc H L dPsi dt / M), three and a half
    // times a cap of 5e-4 (the cap of MODEL §3.2 (c), set lower so that it binds).
    Scene scene = sevenCells(kNetworkEffects,
                             "[osmotic_transport]\npermeability_m_Pa_s = 0\nosmotic_law = \"van_t_hoff\"\n"
                             "osmotic_potential_Pa = -300e3\n[cell_to_cell_transport]\nconductance_m_Pa_s = 1e-4\n"
                             "max_mass_change_per_step = 5e-4\n[numerics]\ndt_s = 1e-8\n",
                             true);
    Simulation sim(scene);
    World& w = sim.world();
    scaleCell(w, 0, 1.5);
    const std::vector<double> before = cellWater(w);
    sim.step();
    const std::vector<double> after = cellWater(w);
    double largest = 0, total_before = 0, total_after = 0;
    for (std::size_t c = 0; c < 7; ++c) {
        largest = std::max(largest, std::abs(after[c] / before[c] - 1));
        total_before += before[c];
        total_after += after[c];
    }
    // The centre changes the most and is held to the cap exactly (to the per-particle scalings' round-off);
    // without the cap it changes by 1.8e-3.
    CHECK(std::abs(after[0] / before[0] - 1) == rel(5e-4, 1e-9));
    CHECK(largest <= 5e-4 * (1 + 1e-9));
    CHECK(after[0] < before[0]);  // water leaves the cell of higher potential
    // One factor scales every pair's flux, so what leaves the centre enters the ring: the total to round-off.
    CHECK(total_after == rel(total_before, 1e-13));
}
