// Mechanical loading (docs/compression.md): the rigid_plates contact against the MODEL §2.4/§2.5 law, its state
// in save/load, the stadium reference against its own defining equations, and the fresh cell's fast force-gap
// curve against the stadium (the held curve, relaxation and the dried cell are in test_compression_long.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "compression_support.hpp"
#include "test_support.hpp"

using namespace cellsim;
using namespace cellsim::test;

namespace {
constexpr double kPi = std::numbers::pi;

// Two wall beads on the y axis at +-y0 and one fluid particle between them, as the plates see them.
World twoBeads(double y0_m) {
    World w;
    resizeWall(w, 2);
    w.wall.x = {0.0, 0.0};
    w.wall.y = {y0_m, -y0_m};
    w.wall.bead_mass_kg = 1e-12;
    resizeFluid(w, 1, 1e-12, 1000);
    w.dt_s = 1e-8;
    return w;
}

double lj(double s) { return std::pow(s, -12) - std::pow(s, -4); }
}  // namespace

TEST_CASE("rigid_plates: placed touching the wall, then each bead feels f0 [(r0/s)^12 - (r0/s)^4] and the plate the reaction") {
    const double y0 = 50e-6, r0 = 1.5e-6, f0 = 5e-4;
    World w = twoBeads(y0);
    // Close the gap by 0.2 r0 in one step (speed x dt = 0.5 um > 0.3 um), so each bead ends 0.9 r0 from its plate.
    auto plates = makeEffect("rigid_plates", {{"mode", 1}, {"target_gap_m", 2 * y0 - 0.2 * r0}, {"speed_m_s", 50}});
    plates->configure(w);
    plates->run(Phase::Forces, w);
    CHECK(w.plates.engaged);
    CHECK(relativeError(w.plates.contact_gap_m, 2 * y0) <= 1e-12);
    CHECK(relativeError(w.plates.separation_m, 2 * y0 - 0.2 * r0 + 2 * r0) <= 1e-12);
    // At first contact each bead sits r0 from its plate (to round-off): no force.
    CHECK(std::abs(w.wall.fy[0]) < 1e-15);
    CHECK(std::abs(w.plates.force_a_N) < 1e-15);
    clearForces(w);
    plates->run(Phase::Forces, w);
    const double expected = f0 * lj(0.9);  // 1.0077e-3 N: hand value 5e-4 x (0.9^-12 - 0.9^-4) = 5e-4 x 2.0155
    CHECK(relativeError(w.wall.fy[0], -expected) <= 1e-9);  // the top plate pushes down
    CHECK(relativeError(w.wall.fy[1], expected) <= 1e-9);
    CHECK(w.wall.fx[0] == 0.0);
    CHECK(relativeError(w.plates.force_a_N, expected) <= 1e-9);
    CHECK(relativeError(w.plates.force_b_N, expected) <= 1e-9);
    CHECK(w.fluid.fy[0] == 0.0);  // the fluid particle at the centre is out of reach
    CHECK(relativeError(w.plates.strain(), 0.2 * r0 / (2 * y0)) <= 1e-9);
}

TEST_CASE("rigid_plates: any angle, fluid that reaches a plate is pushed back, off removes the plates") {
    const double r0 = 1.5e-6, f0 = 5e-4;
    World w = twoBeads(40e-6);
    // Rotate the beads onto the x axis and the plates with them (axis 90 deg from y: (-1, 0)).
    w.wall.x = {-40e-6, 40e-6};
    w.wall.y = {0.0, 0.0};
    w.dt_s = 2e-8;  // the 0.4 r0 move in one step at 50 m/s
    auto plates = makeEffect("rigid_plates", {{"mode", 1}, {"angle_deg", 90}, {"target_gap_m", 80e-6 - 0.4 * r0},
                                              {"speed_m_s", 50}});
    plates->configure(w);
    plates->run(Phase::Forces, w);
    // Plate B lies on the -axis side, at x = +separation/2; put the fluid particle 0.8 r0 in front of it, as if
    // it had slipped past the wall.
    const double plate_b_x = 0.5 * w.plates.separation_m;
    w.fluid.x[0] = plate_b_x - 0.8 * r0;
    clearForces(w);
    plates->run(Phase::Forces, w);
    CHECK(relativeError(w.wall.fx[1], -f0 * lj(0.8)) <= 1e-9);  // bead at +x: 0.8 r0 from plate B
    CHECK(relativeError(w.fluid.fx[0], -f0 * lj(0.8)) <= 1e-9);
    CHECK(std::abs(w.wall.fy[1]) < 1e-12 * f0);  // cos(90 deg) is 6e-17, not 0
    // Off: no plates, no forces.
    plates->params().setNumber(plates->params().indexOf("mode"), 0);
    plates->configure(w);
    clearForces(w);
    plates->run(Phase::Forces, w);
    CHECK_FALSE(w.plates.engaged);
    CHECK(w.wall.fx[1] == 0.0);
}

TEST_CASE("rigid_plates: force mode closes while the load is below its target and opens above it") {
    World w = twoBeads(50e-6);
    const double gain = 100;  // m s^-1 N^-1
    auto plates = makeEffect("rigid_plates", {{"mode", 2}, {"target_force_N", 1e-3}, {"speed_m_s", 1},
                                              {"force_gain_m_s_N", gain}});
    plates->configure(w);
    plates->run(Phase::Forces, w);
    // No load yet: the gap closes at gain x 1e-3 N = 0.1 m/s (below the 1 m/s cap).
    CHECK(relativeError(w.plates.gap_m, 100e-6 - gain * 1e-3 * w.dt_s) <= 1e-12);
    // The beads held in place: the load converges on the target (time constant 1 / (gain dt dF/dgap) ~ 200 steps).
    auto settle = [&] {
        for (int i = 0; i < 4000; ++i) {
            clearForces(w);
            plates->run(Phase::Forces, w);
        }
    };
    settle();
    CHECK(relativeError(w.plates.force_N(), 1e-3) <= 1e-6);
    const double closed_gap = w.plates.gap_m;
    plates->params().setNumber(plates->params().indexOf("target_force_N"), 0.5e-3);
    plates->configure(w);
    settle();
    CHECK(w.plates.gap_m > closed_gap);  // above its target the plates open
    CHECK(relativeError(w.plates.force_N(), 0.5e-3) <= 1e-6);
}

TEST_CASE("rigid_plates: a run with the plates pressing continues bit for bit from a saved state") {
    Scene scene = compressionScene("compression_fresh");
    scene.stages = {Stage{"press from the start", {change("rigid_plates", "mode", 1), change("rigid_plates", "speed_m_s", 2.0)},
                          0.0, false, 1.0, false, false}};
    Runner a(scene);
    while (a.sim().world().step < 1500 && a.advance(RunTarget{-1, false})) {
    }
    REQUIRE(a.sim().world().plates.engaged);
    std::vector<std::uint8_t> saved = a.capture();
    Runner b(scene);
    b.loadCapture(saved, "memory");
    CHECK(b.sim().world().plates.gap_m == a.sim().world().plates.gap_m);
    for (int i = 0; i < 10; ++i) {
        a.advance(RunTarget{-1, false});
        b.advance(RunTarget{-1, false});
    }
    CHECK(a.sim().stateHash() == b.sim().stateHash());
    CHECK(a.sim().world().plates.gap_m == b.sim().world().plates.gap_m);
    CHECK(a.sim().world().plates.force_a_N == b.sim().world().plates.force_a_N);
    CHECK(a.sim().world().plates.force_a_N > 0);
}

TEST_CASE("probe: appears at its target as a point, grows to its radius at its speed, pushes a bead by the contact law from its rim, follows the target at its speed") {
    const double r0 = 1.5e-6, f0 = 5e-4, radius = 10e-6;
    World w = twoBeads(50e-6);
    // The probe centred 0.9 r0 + R_p above the top bead: once grown, the bead is 0.9 r0 from its rim.
    auto probe = makeEffect("probe", {{"enabled", 1}, {"target_x_m", 0.0}, {"target_y_m", 50e-6 + radius + 0.9 * r0},
                                      {"speed_m_s", 1.0}});
    probe->configure(w);
    probe->run(Phase::Forces, w);
    CHECK(w.probe.engaged);
    CHECK(relativeError(w.probe.radius_m, 1.0 * w.dt_s) <= 1e-12);  // one step of growth: speed x dt = 10 nm
    CHECK(w.wall.fy[0] == 0.0);                                    // a point far from the bead: no force yet
    // R_p / (speed dt) = 1000 steps to full size, then no further.
    for (int i = 0; i < 1000; ++i) {
        clearForces(w);
        probe->run(Phase::Forces, w);
    }
    CHECK(w.probe.radius_m == radius);
    CHECK(relativeError(w.wall.fy[0], -f0 * lj(0.9)) <= 1e-9);  // pushed away from the probe (down)
    CHECK(relativeError(w.probe.force_y_N, f0 * lj(0.9)) <= 1e-9);  // the reaction pushes the probe up
    CHECK(w.wall.fy[1] == 0.0);
    // A new target 1 um away: one step of 1e-8 s at 1 m/s moves it 1e-8 m towards it.
    probe->params().setNumber(probe->params().indexOf("target_x_m"), 1e-6);
    probe->configure(w);
    clearForces(w);
    probe->run(Phase::Forces, w);
    CHECK(relativeError(w.probe.x_m, 1e-8) <= 1e-9);
    // Switched off: gone, no force.
    probe->params().setNumber(probe->params().indexOf("enabled"), 0);
    probe->configure(w);
    clearForces(w);
    probe->run(Phase::Forces, w);
    CHECK_FALSE(w.probe.engaged);
    CHECK(w.wall.fy[0] == 0.0);
}

TEST_CASE("probe: put down inside the fresh cell (a click on it), it opens a hole in the fluid and the run stays healthy") {
    // Appearing at full size there, it started with fluid particles inside its rim, each at the bounded force
    // (f0 x 12.1): the speed monitor stopped that run at step 100, a particle at 722 m/s.
    Scene scene = compressionScene("compression_fresh");
    scene.stages = {Stage{"probe at the centre", {change("probe", "enabled", 1), change("probe", "target_x_m", 0.0),
                                                  change("probe", "target_y_m", 0.0)},
                          0.0, false, 1.0, false, false}};
    Runner runner(scene);
    while (runner.sim().world().step < 3000 && runner.advance(RunTarget{-1, false})) {
    }
    CHECK_MESSAGE(runner.healthy(), runner.failure().message);
    CHECK(relativeError(runner.sim().world().probe.radius_m, 10e-6) <= 1e-12);  // grown to R_p: 10 us at 1 m/s
    // No fluid particle left inside the disc's rim: each was pushed out as it grew.
    const World& w = runner.sim().world();
    double closest_m = 1;
    for (std::size_t a = 0; a < w.fluid.size(); ++a)
        closest_m = std::min(closest_m, std::hypot(w.fluid.x[a] - w.probe.x_m, w.fluid.y[a] - w.probe.y_m));
    CHECK(closest_m > 0.8 * 10e-6);
}

TEST_CASE("rigid_plates on a tissue: the plates press the seven cells, and the tissue's measurements carry their readings") {
    Scene scene = compressionScene("tissue_compression");
    scene.stages = {Stage{"press from the start", {change("rigid_plates", "mode", 1), change("rigid_plates", "speed_m_s", 2.0)},
                          0.0, false, 1.0, false, false}};
    Runner runner(scene);
    const World& w = runner.sim().world();
    REQUIRE(w.fluid.cells() == 7);
    while (w.step < 4000 && !(w.plates.engaged && w.plates.force_N() > 0) && runner.advance(RunTarget{-1, false})) {
    }
    REQUIRE(w.plates.force_N() > 0);
    const Measurements m = measure(w);  // what timeseries.csv and summary.json are written from
    CHECK(m.plate_force_N == w.plates.force_N());
    CHECK(m.plate_gap_m == w.plates.gap_m);
    CHECK(m.plate_strain == w.plates.strain());
    CHECK(m.contact_length_m == w.plates.contactLength_m());
    CHECK_MESSAGE(runner.healthy(), runner.failure().message);
}

TEST_CASE("stadium reference: each limit satisfies the equations that define it") {
    StadiumCell c;
    c.rest_length_m = 100 * 2 * 75e-6 * std::sin(kPi / 100);  // the seed wall: 100 chords of a 75 um circle
    c.shear_modulus_Pa = 80e6;
    c.wall_thickness_m = 6e-6;
    c.height_m = 100e-6;
    c.bulk_modulus_Pa = 20e6;
    c.rest_density_kg_m3 = 1000;
    c.layer_area_m2 = 1.2e-9;
    const double p0 = 300e3;
    // The free fresh cell: the round cell at 300 kPa; its diameter is where contact starts.
    const StadiumPoint free = stadiumAtTurgor(c, 1e-3, p0);
    CHECK(free.contact_length_m == 0.0);
    const double d0 = free.wall_length_m / kPi;
    // Hoop strain of the neo-Hookean ring at 300 kPa: 1.21 % (tests/test_physics.cpp's law).
    CHECK(relativeError(free.stretch - 1, std::pow(1 - p0 * 75e-6 / (80e6 * 6e-6), -0.25) - 1) <= 0.01);
    const double mass = free.fluid_mass_kg;
    for (double ratio : {0.95, 0.9, 0.8, 0.6}) {
        INFO("gap/D0 = " << ratio);
        const double d = ratio * d0;
        const StadiumPoint fast = stadiumFast(c, d, mass);
        // Laplace on the half circles, the stadium's area and length, the equation of state, the plate load.
        CHECK(relativeError(2 * fast.tension_N / (c.height_m * d), fast.turgor_Pa) <= 1e-9);
        CHECK(relativeError(fast.area_m2, fast.contact_length_m * d + kPi * d * d / 4) <= 1e-12);
        CHECK(relativeError(fast.wall_length_m, 2 * fast.contact_length_m + kPi * d) <= 1e-12);
        CHECK(relativeError(c.rest_density_kg_m3 * (1 + fast.turgor_Pa / c.bulk_modulus_Pa) * c.height_m *
                                (fast.area_m2 - c.layer_area_m2), mass) <= 1e-9);
        CHECK(relativeError(fast.force_N, fast.turgor_Pa * fast.contact_length_m * c.height_m) <= 1e-12);
        // Held at 300 kPa: the wall tension P H d / 2, the contact length from the stretched wall.
        const StadiumPoint held = stadiumHeld(c, d, p0);
        CHECK(relativeError(held.tension_N, stadiumTension(c, held.stretch)) <= 1e-9);
        CHECK(relativeError(held.contact_length_m, 0.5 * (held.stretch * c.rest_length_m - kPi * d)) <= 1e-12);
        CHECK(held.force_N < fast.force_N);  // water leaving softens the cell
        // Van 't Hoff held: P + Pi_ref M_ref / M = Psi_e.
        const StadiumPoint vh = stadiumHeldVanTHoff(c, d, -p0, mass, 0.0);
        CHECK(std::abs(vh.turgor_Pa - p0 * mass / vh.fluid_mass_kg) <= 1e-6 * p0);
        CHECK(vh.turgor_Pa > p0);  // less water: a stronger solution, more turgor
    }
    // Hand estimates (docs/compression.md): at gap/D0 = 0.8 the fast turgor is already about 2 MPa, the held
    // force F = P H pi (D0 - d) / 2 to first order in the strain.
    // At gap/D0 = 0.8 an incompressible fluid (K -> infinity, no layer) keeps the area: by hand,
    // L_c = (A0 - pi d^2/4) / d, lambda = (2 L_c + pi d) / L_rest, P = 2 G t_w (lambda - lambda^-3) / d.
    {
        StadiumCell rigid = c;
        rigid.bulk_modulus_Pa = 1e30;
        rigid.layer_area_m2 = 0;
        const double a0 = kPi * d0 * d0 / 4, d = 0.8 * d0;
        const double lc = (a0 - kPi * d * d / 4) / d, lam = (2 * lc + kPi * d) / c.rest_length_m;
        const double p_hand = 2 * 80e6 * 6e-6 * (lam - std::pow(lam, -3)) / d;  // 1.13 MPa
        const double mass_rigid = 1000 * c.height_m * a0;
        CHECK(relativeError(stadiumFast(rigid, d, mass_rigid).turgor_Pa, p_hand) <= 1e-6);
        // The fluid's compression at K = 20 MPa gives part of that area back: 0.74 MPa.
        const double p_fast = stadiumFast(c, d, mass).turgor_Pa;
        CHECK(p_fast > 2 * p0);
        CHECK(p_fast < 0.75 * p_hand);
    }
    CHECK(relativeError(stadiumHeld(c, 0.8 * d0, p0).force_N, p0 * c.height_m * kPi * 0.2 * d0 / 2) <= 0.02);
    // The relaxation time at the uncompressed state is MODEL §3.2's R / (2 Lp eps_eff) (0.96 us at Lp = 5e-6).
    CHECK(relativeError(stadiumRelaxationTime(c, 0.999 * d0, p0, 5e-6), 0.96e-6) <= 0.15);
}

TEST_CASE("compression_fresh, fast limit (Lp = 0): plate force against the stadium within 5 % for gap/D0 1.0 -> 0.85") {
    const PlateRun r = runPlates(fastCompressionScene(0.16));
    REQUIRE_MESSAGE(r.healthy, r.failure);
    REQUIRE(r.contact_gap_m > 0);
    // Within 5 % of the model's force at the end of the range at every gap (near first contact the force tends
    // to zero: test_compression_long.cpp says why), and at the end itself. Beyond 0.85 this resolution's edge
    // layer softens the cell past 5 % (6.8 % at 0.8); the long suite runs 1.0 -> 0.8 at N_f = 2000.
    const double scale = stadiumFast(r.cell, 0.85 * r.contact_gap_m, r.contact_mass_kg).force_N;
    for (double ratio : {0.95, 0.9, 0.85}) {
        const double d = ratio * r.contact_gap_m;
        const double measured = forceAtGap(r, 1, d);
        const StadiumPoint model = stadiumFast(r.cell, d, r.contact_mass_kg);
        MESSAGE("fast gap/D0 " << ratio << ": F " << measured << " N, stadium " << model.force_N << " N (P "
                               << model.turgor_Pa << " Pa), ratio " << measured / model.force_N);
        CHECK(std::abs(measured - model.force_N) <= 0.05 * scale);
    }
    CHECK(relativeError(forceAtGap(r, 1, 0.85 * r.contact_gap_m), scale) <= 0.05);
}
