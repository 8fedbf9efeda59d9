// Mechanical loading, the long checks (ctest -L long): the fresh cell's held force-gap curve against the
// stadium, release back to the fresh area, relaxation at a held gap against MODEL §3.2 scaled to the stadium,
// and the dried cell against the fresh one at equal strain (docs/compression.md).
#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "compression_support.hpp"

using namespace cellsim;
using namespace cellsim::test;

namespace {
// compression_fresh to its end, run once for the two checks that read it.
const PlateRun& freshRun() {
    static const PlateRun r = runPlates(compressionScene("compression_fresh"));
    return r;
}

// The measured force-gap curve of stage 1 against the model at gap/D0 = ratios. The curve agrees within 5 %
// when at every gap the difference is at most 5 % of the model's force at the end of the range (near first
// contact the force tends to zero and a pointwise ratio measures only how round the settled cell is: a 0.5 %
// ellipticity moves the contact by 0.8 um, 10 % of the force at gap/D0 = 0.95), and at the end within 5 %.
void checkCurve(const PlateRun& r, const std::vector<double>& ratios, const std::function<StadiumPoint(double)>& model,
                const char* what) {
    const double scale = model(ratios.back() * r.contact_gap_m).force_N;
    for (double ratio : ratios) {
        const double d = ratio * r.contact_gap_m;
        const double measured = forceAtGap(r, 1, d);
        const StadiumPoint m = model(d);
        MESSAGE(std::string(what) << " gap/D0 " << ratio << ": F " << measured << " N, stadium " << m.force_N << " N (P " << m.turgor_Pa
                     << " Pa), ratio " << measured / m.force_N << ", difference " << (measured - m.force_N) / scale
                     << " of the end force");
        CHECK(std::abs(measured - m.force_N) <= 0.05 * scale);
    }
    CHECK(relativeError(forceAtGap(r, 1, ratios.back() * r.contact_gap_m), scale) <= 0.05);
}

// The mean force at strain e over the loading stage's samples (linear between the two either side).
double forceAtStrain(const PlateRun& r, std::size_t stage, double strain) {
    return forceAtGap(r, stage, (1 - strain) * r.contact_gap_m);
}
}  // namespace

TEST_CASE("compression_fresh, held limit: plate force against the stadium within 5 % for gap/D0 1.0 -> 0.5") {
    const PlateRun& r = freshRun();
    REQUIRE_MESSAGE(r.healthy, r.failure);
    REQUIRE(r.stages.size() == 3);
    // Held: the water potential back at Psi_e = 0 with the constant Pi = -300 kPa: P = 300 kPa.
    const double held_turgor = 300e3;
    const std::vector<double> ratios = {0.95, 0.9, 0.8, 0.7, 0.6, 0.5};
    checkCurve(r, ratios, [&](double d) { return stadiumHeld(r.cell, d, held_turgor); }, "held");
}

TEST_CASE("compression_fresh at N_f = 2000, fast limit (Lp = 0): plate force against the stadium within 5 % for gap/D0 1.0 -> 0.8") {
    // Four times the fluid particles (and twice the wall beads, the contact lengths halved, as the resolution
    // presets scale them): the edge layer that makes the N_f = 500 cell softer (docs/compression.md) halves.
    Scene scene = fastCompressionScene(0.21);
    for (const char* p : {"geometry.fluid_particles=2000", "geometry.wall_beads=200", "wall_fluid_contact.zero_force_distance_m=1.5e-6",
                          "wall_fluid_contact.cutoff_m=3e-6", "wall_fluid_contact.strength_N=5e-4", "wall_mass_scaling.factor=1"})
        applyOverride(scene, p);
    const PlateRun r = runPlates(scene);
    REQUIRE_MESSAGE(r.healthy, r.failure);
    checkCurve(r, {0.95, 0.9, 0.85, 0.8}, [&](double d) { return stadiumFast(r.cell, d, r.contact_mass_kg); }, "fast");
}

TEST_CASE("compression_fresh: released, the cell re-inflates to its fresh area within 1 %") {
    const PlateRun& r = freshRun();
    REQUIRE_MESSAGE(r.healthy, r.failure);
    REQUIRE(r.stages.size() == 3);
    const double fresh = r.stages[0].end.area_m2, compressed = r.stages[1].end.area_m2, released = r.stages[2].end.area_m2;
    MESSAGE("area fresh " << fresh << " m^2, at 50 % " << compressed << " m^2, released " << released << " m^2 ("
                          << released / fresh << ")");
    CHECK(compressed < 0.9 * fresh);  // water did leave while pressed
    CHECK(r.stages[2].steady);
    CHECK(r.stages[2].end.plate_force_N == 0.0);  // the plates are clear of the cell
    CHECK(relativeError(released, fresh) <= 0.01);
}

TEST_CASE("relaxation at a held gap: the plate force decays with the time constant of MODEL §3.2 on the stadium") {
    // Press fast (Lp = 0) to 20 % strain, then open the wall to water at Lp = 1e-7 and hold the gap: the
    // excess turgor drains with tau = V / (Lp A_w eps_eff) (about 35 us here, 60x the acoustic time).
    Scene scene = compressionScene("compression_fresh");
    const double lp = 1e-7;
    Stage fresh = scene.stages.at(0);
    Stage press{"fast compression",
                {change("osmotic_transport", "permeability_m_Pa_s", 0.0), change("rigid_plates", "mode", 1),
                 change("rigid_plates", "target_strain", 0.2), change("rigid_plates", "speed_m_s", 0.2)},
                0.0, false, 0.2 * 152e-6 / 0.2 + 10e-6, false, false};
    Stage hold{"hold the gap", {change("osmotic_transport", "permeability_m_Pa_s", lp)}, 0.0, false, 300e-6, false, false};
    scene.stages = {fresh, press, hold};
    const PlateRun r = runPlates(scene);
    REQUIRE_MESSAGE(r.healthy, r.failure);
    std::vector<PlateSample> s;
    for (const PlateSample& p : r.samples)
        if (p.stage == 2) s.push_back(p);
    REQUIRE(s.size() > 100);
    const double f_end = s.back().force_N;
    const double f_start = s.front().force_N;
    const double d = s.back().gap_m;
    // The late decay, where the excess is between 40 % and 5 % of its start (linear regime, transients gone):
    // least squares of ln(F - F_inf) against t, F_inf the force at the end of the hold (300 us, ~8 tau).
    const double f_inf = f_end;
    const double f_held = stadiumHeld(r.cell, d, 300e3).force_N;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (const PlateSample& p : s) {
        const double excess = (p.force_N - f_inf) / (f_start - f_inf);
        if (excess > 0.4 || excess < 0.05) continue;
        const double t = p.time_s - s.front().time_s, y = std::log(p.force_N - f_inf);
        sx += t;
        sy += y;
        sxx += t * t;
        sxy += t * y;
        ++n;
    }
    REQUIRE(n > 10);
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double tau_measured = -1 / slope;
    const double tau_model = stadiumRelaxationTime(r.cell, d, 300e3, lp);
    MESSAGE("relaxation at gap/D0 " << d / r.contact_gap_m << ": F " << f_start << " -> " << f_end << " N (held stadium "
                                    << f_held << " N), tau measured " << tau_measured << " s, MODEL §3.2 stadium "
                                    << tau_model << " s, ratio " << tau_measured / tau_model);
    CHECK(relativeError(f_end, f_held) <= 0.05);
    // 20 %: the estimate is the linearised time constant at the end state; the wall's n = 2 mode and the
    // edge layer's compression are outside it.
    CHECK(relativeError(tau_measured, tau_model) <= 0.2);
}

TEST_CASE("compression_dried: the cell dried to X/X0 0.6 is much softer than the fresh one at equal strain") {
    const PlateRun& fresh = freshRun();
    REQUIRE_MESSAGE(fresh.healthy, fresh.failure);
    const PlateRun dried = runPlates(compressionScene("compression_dried"));
    REQUIRE_MESSAGE(dried.healthy, dried.failure);
    const std::size_t load_stage = dried.stages.size() - 2;  // the stage before the release
    REQUIRE(dried.stages.size() >= 3);
    const double x = dried.contact_mass_kg / fresh.contact_mass_kg;
    MESSAGE("dried X/X0 at contact " << x);
    CHECK(relativeError(x, 0.6) <= 0.05);
    for (double strain : {0.1, 0.2, 0.3, 0.4}) {
        const double f_fresh = forceAtStrain(fresh, 1, strain), f_dried = forceAtStrain(dried, load_stage, strain);
        MESSAGE("strain " << strain << ": fresh " << f_fresh << " N, dried " << f_dried << " N, ratio "
                          << f_dried / f_fresh);
        CHECK(f_dried < 0.5 * f_fresh);
    }
}
