// Each force effect on a tiny fixed configuration against hand-computed values (MODEL §2), plus momentum
// conservation of the pair forces and exact leapfrog kinematics.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "engine/core/kernel.hpp"
#include "engine/core/turgor.hpp"
#include "engine/core/worker_pool.hpp"
#include "test_support.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using namespace cellsim::test;
using cellsim::test::rel;

namespace {

// A square ring of 4 beads with side s, centred on the origin, counter-clockwise.
World squareRing(double side_m, double rest_m) {
    World w;
    resizeWall(w, 4);
    const double hs = 0.5 * side_m;
    w.wall.x = {-hs, hs, hs, -hs};
    w.wall.y = {-hs, -hs, hs, hs};
    w.wall.rest_length_m.assign(4, rest_m);
    w.wall.bead_mass_kg = 1.77e-12;
    return w;
}

}  // namespace

TEST_CASE("wall_spring: neo-Hookean tension in stretch, linear k_s in compression, forces along the bonds") {
    const double l0 = 4.7116e-6, G = 80e6, t = 6e-6, H = 100e-6;
    for (double lambda : {1.02, 0.97}) {
        World w = squareRing(lambda * l0, l0);
        w.wall_thickness_m = t;
        w.height_m = H;
        auto e = makeEffect("wall_spring");
        e->configure(w);
        e->run(Phase::Forces, w);
        // Hand values: T = G t H (lambda - lambda^-3) = 8e7 * 6e-6 * 1e-4 * (1.02 - 1.02^-3) for stretch;
        // T = 4 G t H / l0 * (l - l0) for compression.
        const double expected = lambda >= 1 ? G * t * H * (lambda - std::pow(lambda, -3))
                                            : 4 * G * t * H / l0 * (lambda * l0 - l0);
        INFO("lambda=", lambda);
        for (double tk : w.wall.tension_N) CHECK(tk == rel(expected, 1e-12));
        // Bead 0 at (-s/2, -s/2): element 0 pulls it towards +x with T, element 3 (3 -> 0) towards +y with T.
        CHECK(w.wall.fx[0] == rel(expected, 1e-12));
        CHECK(w.wall.fy[0] == rel(expected, 1e-12));
        double sx = 0, sy = 0;
        for (int k = 0; k < 4; ++k) {
            sx += w.wall.fx[k];
            sy += w.wall.fy[k];
        }
        CHECK(std::abs(sx) < 1e-18);
        CHECK(std::abs(sy) < 1e-18);
    }
}

TEST_CASE("wall_spring: stability limit is sqrt(m_w / k_s) with k_s = 4 G t H / l0 (MODEL §5.3: 6.6e-9 s)") {
    World w;
    resizeWall(w, 100);
    w.wall.rest_length_m.assign(100, 2 * 75e-6 * std::sin(std::numbers::pi / 100));
    w.wall.bead_mass_kg = 1.77e-12;
    auto e = makeEffect("wall_spring");
    e->configure(w);
    // MODEL §2.1 table: k_s = 4.07e4 N/m, dt_crit 6.6e-9 s; 0.2 % is the table's three digits. A limit off by
    // sqrt 2 (2/omega taken as 1/omega, or k_s for 2 k_s) fails by 40 %.
    CHECK(e->stepLimit(w).dt_s == rel(6.59e-9, 2e-3));
}

TEST_CASE("wall_dashpot: central form projects the relative velocity on the bond") {
    World w = squareRing(1e-6, 1e-6);
    w.wall.vx_pred = {1.0, 0.0, 0.0, 0.0};  // bead 0 moving +x at 1 m/s, the rest at rest
    w.wall.vy_pred = {0.5, 0.0, 0.0, 0.0};
    auto e = makeEffect("wall_dashpot", {{"damping_N_s_m", 2e-6}});
    e->configure(w);
    e->run(Phase::Forces, w);
    // Bond 0-1 lies along x: force on 0 is gamma (v1 - v0).x = -2e-6 N in x; bond 3-0 lies along y: -1e-6 N in y.
    // Relative 1e-12: round-off of the projection; a missing or negated force fails by 100 % or 200 %, the full
    // form (no projection: the transverse 0.5 m/s adds -1e-6 N to fx[0]) by 50 %.
    CHECK(w.wall.fx[0] == rel(-2e-6));
    CHECK(w.wall.fy[0] == rel(-1e-6));
    CHECK(w.wall.fx[1] == rel(2e-6));
    CHECK(w.wall.fy[3] == rel(1e-6));
    CHECK(std::abs(w.wall.fy[1]) <= 1e-18);  // the x bond gives no y force on bead 1 (round-off of 1e-6 N)
}

TEST_CASE("wall_bending: energy and forces of U = k_b/2 sum (theta - theta0)^2 against an independent evaluation") {
    // The reference energy is written here from the definition: theta_k is the exterior (turning) angle of the
    // polygon at bead k, pi minus the interior angle from acos of the edge vectors, signed by the turn's
    // direction; theta0 = 2 pi / N for a counter-clockwise ring (MODEL §2.3, rest angle "regular"). Forces
    // are its central differences: nothing is shared with the effect's own formula.
    auto reference = [](const std::vector<double>& x, const std::vector<double>& y, double kb) {
        const std::size_t n = x.size();
        double u = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t km = (k + n - 1) % n, kp = (k + 1) % n;
            const double ax = x[km] - x[k], ay = y[km] - y[k], bx = x[kp] - x[k], by = y[kp] - y[k];
            const double interior = std::acos((ax * bx + ay * by) / (std::hypot(ax, ay) * std::hypot(bx, by)));
            const double turn = (x[k] - x[km]) * (y[kp] - y[k]) - (y[k] - y[km]) * (x[kp] - x[k]);
            const double theta = (turn >= 0 ? 1.0 : -1.0) * (std::numbers::pi - interior);
            const double d = theta - 2 * std::numbers::pi / static_cast<double>(n);
            u += 0.5 * kb * d * d;
        }
        return u;
    };
    const double kb = 2.5;
    // The right isosceles triangle (0,0), (1,0), (0,1): turning angles pi/2, 3pi/4, 3pi/4 against 2pi/3, so
    // U = k_b/2 ((pi/6)^2 + 2 (pi/12)^2) = k_b pi^2 / 48 by hand.
    {
        World w;
        resizeWall(w, 3);
        w.wall.x = {0.0, 1.0, 0.0};
        w.wall.y = {0.0, 0.0, 1.0};
        auto e = makeEffect("wall_bending", {{"stiffness_N_m_rad", kb}});
        e->configure(w);
        e->run(Phase::Forces, w);
        CHECK(w.wall_elastic_energy_J == rel(kb * std::numbers::pi * std::numbers::pi / 48));
        CHECK(reference(w.wall.x, w.wall.y, kb) == rel(kb * std::numbers::pi * std::numbers::pi / 48));
        // The sharp corner (bead 0, turning pi/2 < 2pi/3) is pushed outwards, to -x and -y alike by symmetry.
        CHECK(w.wall.fx[0] < 0);
        CHECK(w.wall.fx[0] == rel(w.wall.fy[0]));
    }
    // An irregular pentagon, every bead displaced.
    World w;
    resizeWall(w, 5);
    w.wall.x = {1.0, 0.4, -0.8, -0.7, 0.5};
    w.wall.y = {0.0, 0.9, 0.6, -0.7, -0.8};
    auto e = makeEffect("wall_bending", {{"stiffness_N_m_rad", kb}});
    e->configure(w);
    clearForces(w);
    w.wall_elastic_energy_J = 0;
    e->run(Phase::Forces, w);
    // Energy: the effect's atan2 and this acos agree to round-off (1e-12 of U ~ 1).
    CHECK(w.wall_elastic_energy_J == rel(reference(w.wall.x, w.wall.y, kb)));
    CHECK(w.wall_elastic_energy_J > 0.1);  // the pentagon is far from regular: no vacuous 0 = 0
    const double eps = 1e-6;
    double fmax = 0;
    for (int k = 0; k < 5; ++k) {
        const auto i = static_cast<std::size_t>(k);
        std::vector<double> xp = w.wall.x, xm = w.wall.x, yp = w.wall.y, ym = w.wall.y;
        xp[i] += eps;
        xm[i] -= eps;
        yp[i] += eps;
        ym[i] -= eps;
        const double gx = (reference(xp, w.wall.y, kb) - reference(xm, w.wall.y, kb)) / (2 * eps);
        const double gy = (reference(w.wall.x, yp, kb) - reference(w.wall.x, ym, kb)) / (2 * eps);
        INFO("bead ", k);
        // Difference error (eps^2 times the third derivative, ~1e-12) plus round-off of U / eps (~1e-10), on
        // forces of order 1: 1e-6 relative; a missing, negated or wrongly scaled force fails by 100 % or more.
        CHECK(w.wall.fx[i] == rel(-gx, 1e-6));
        CHECK(w.wall.fy[i] == rel(-gy, 1e-6));
        fmax = std::max({fmax, std::abs(gx), std::abs(gy)});
    }
    CHECK(fmax > 0.1);
}

TEST_CASE("wall_fluid_contact: (12,4) shifted force on a fluid particle, reactions on bead and virtual bead") {
    World w;
    resizeWall(w, 3);
    w.wall.x = {0.0, 1e-3, 0.0};  // a large triangle: only bead 0 (and later one virtual bead) is near the fluid
    w.wall.y = {0.0, 0.0, 1e-3};
    w.virt.x = {0.5e-3, 0.5e-3, 0.0};
    w.virt.y = {0.0, 0.5e-3, 0.5e-3};
    resizeFluid(w, 1, 3.2e-12, 1000);
    w.fluid.x = {2.5e-6};
    w.fluid.y = {0.0};
    w.contact_pairs.fluid = {0};
    w.contact_pairs.centre = {0};
    auto e = makeEffect("wall_fluid_contact");
    e->configure(w);
    e->run(Phase::Forces, w);
    // Hand value at r = 2.5 um: f0 [(3/2.5)^12 - (3/2.5)^4 - ((3/6)^12 - (3/6)^4)]
    //   = 6e-5 * (8.916100448 - 2.0736 - (0.000244141 - 0.0625)) = 4.14286e-4 N, pushing the particle to +x.
    const double expected = 6e-5 * (std::pow(1.2, 12) - std::pow(1.2, 4) - (std::pow(0.5, 12) - std::pow(0.5, 4)));
    CHECK(expected == rel(4.14286e-4, 1e-5));
    CHECK(w.fluid.fx[0] == rel(expected, 1e-12));
    CHECK(std::abs(w.fluid.fy[0]) <= 1e-12 * expected);  // along x only: round-off of a zero dy
    CHECK(w.wall.fx[0] == rel(-expected, 1e-12));

    // The same particle near virtual bead 0 (centre index N_w + 0): the reaction lands on the virtual bead;
    // the stepper then splits it 1/2-1/2 onto beads 0 and 1.
    clearForces(w);
    w.fluid.x = {0.5e-3};
    w.fluid.y = {2.5e-6};
    w.contact_pairs.centre = {3};
    e->run(Phase::Forces, w);
    CHECK(w.fluid.fy[0] == rel(expected, 1e-12));
    CHECK(w.virt.fy[0] == rel(-expected, 1e-12));
    CHECK(w.wall.fy[0] == 0.0);
}

TEST_CASE("wall_fluid_contact with the fluid in halves (N_f >= 4096): every reaction reaches its bead") {
    // From 4096 particles (kHalvesFrom, engine/effects/wall_fluid_contact.cpp) the contact runs per half of the
    // fluid, the second half's reactions summed apart and added after the first's; a particle of each half
    // pushes on bead 0, one of the second half on virtual bead 0. Same forces on one thread and on two, and
    // none lost.
    const std::size_t n = 4096 + 2;
    for (int threads : {1, 2}) {
        CAPTURE(threads);
        World w;
        resizeWall(w, 3);
        w.wall.x = {0.0, 1e-3, 0.0};
        w.wall.y = {0.0, 0.0, 1e-3};
        w.virt.x = {0.5e-3, 0.5e-3, 0.0};
        w.virt.y = {0.0, 0.5e-3, 0.5e-3};
        resizeFluid(w, n, 3.2e-12, 1000);
        std::fill(w.fluid.x.begin(), w.fluid.x.end(), 0.3e-3);  // far from every centre
        std::fill(w.fluid.y.begin(), w.fluid.y.end(), 0.3e-3);
        const double d = 2.5e-6 / std::sqrt(2.0);  // 2.5 um along the diagonal
        w.fluid.x[0] = 2.5e-6, w.fluid.y[0] = 0.0;        // first half, +x of bead 0
        w.fluid.x[n - 1] = d, w.fluid.y[n - 1] = d;        // second half, diagonal of bead 0
        w.fluid.x[n - 2] = 0.5e-3 + d, w.fluid.y[n - 2] = d;  // second half, diagonal of virtual bead 0
        w.contact_pairs.fluid = {0, static_cast<std::uint32_t>(n - 1), static_cast<std::uint32_t>(n - 2)};
        w.contact_pairs.centre = {0, 0, 3};
        WorkerPool pool(threads);
        w.pool = &pool;
        auto e = makeEffect("wall_fluid_contact");
        e->configure(w);
        e->run(Phase::Forces, w);
        const double expected = 6e-5 * (std::pow(1.2, 12) - std::pow(1.2, 4) - (std::pow(0.5, 12) - std::pow(0.5, 4)));
        const double diagonal = expected / std::sqrt(2.0);  // each component of the diagonal pushes
        CHECK(w.fluid.fx[0] == rel(expected, 1e-12));
        CHECK(w.fluid.fx[n - 1] == rel(diagonal, 1e-12));
        CHECK(w.fluid.fy[n - 2] == rel(diagonal, 1e-12));
        CHECK(w.wall.fx[0] == rel(-expected - diagonal, 1e-12));
        CHECK(w.wall.fy[0] == rel(-diagonal, 1e-12));
        CHECK(w.virt.fx[0] == rel(-diagonal, 1e-12));
        CHECK(w.virt.fy[0] == rel(-diagonal, 1e-12));
    }
}

TEST_CASE("pressure and continuity on two particles against the hand-computed quartic kernel") {
    World w;
    w.height_m = 1e-4;
    w.smoothing_length_m = 6e-6;
    w.rest_density_kg_m3 = 1000;
    resizeFluid(w, 2, 3e-12, 1000);
    w.fluid.x = {0.0, 6e-6};  // q = 1
    w.fluid.rho_pred = {1010.0, 1005.0};
    w.fluid.vx_pred = {1.0, -1.0};
    auto p = makeEffect("pressure");
    auto c = makeEffect("continuity_density");
    p->configure(w);
    c->configure(w);
    p->run(Phase::Density, w);
    c->run(Phase::Density, w);
    REQUIRE(runFluidPairPass(w) == 1);  // the pair sums, as the stepper runs them after the density phase
    p->run(Phase::Forces, w);
    CHECK(w.fluid.pressure[0] == rel(20e6 * 0.010, 1e-12));
    CHECK(w.fluid.pressure[1] == rel(20e6 * 0.005, 1e-12));
    // Quartic at q = 1: dW/dr = (a/h)(-9/4 + 19/8 - 5/8) = -0.5 a/h, a = 15/(7 pi h^2).
    const double h = 6e-6, a = 15.0 / (7.0 * std::numbers::pi * h * h), dwdr = -0.5 * a / h;
    // Particle 0 is at -x of particle 1, so grad_0 W_01 = dW/dr * (x0 - x1)/r = -dW/dr (along +x).
    const double grad0x = -dwdr;
    const double term = 2e5 / (1010.0 * 1010.0) + 1e5 / (1005.0 * 1005.0);
    const double f0x = -3e-12 * (3e-12 / 1e-4) * term * grad0x;  // m_0 mu_1 (...) grad_0 W_01
    CHECK(w.fluid.fx[0] == rel(f0x, 1e-12));
    CHECK(w.fluid.fx[1] == rel(-f0x, 1e-12));
    CHECK(f0x < 0);  // pressure pushes the pair apart: particle 0 to -x
    // Continuity: d rho_0/dt = mu_1 (v_0 - v_1) . grad_0 W_01 = (3e-12/1e-4) * 2 * grad0x (approaching: > 0).
    CHECK(w.fluid.drho[0] == rel(3e-8 * 2.0 * grad0x, 1e-12));
    CHECK(w.fluid.drho[1] == rel(3e-8 * 2.0 * grad0x, 1e-12));
    CHECK(w.fluid.drho[0] > 0);
}

TEST_CASE("morris_viscosity on two particles: hand value, opposes the relative velocity") {
    World w;
    w.height_m = 1e-4;
    w.smoothing_length_m = 6e-6;
    resizeFluid(w, 2, 3e-12, 1000);
    w.fluid.x = {0.0, 3e-6};  // q = 0.5
    w.fluid.vy_pred = {0.2, -0.2};  // shear
    auto v = makeEffect("morris_viscosity");
    v->configure(w);
    REQUIRE(runFluidPairPass(w) == 1);  // the pair sum, as the stepper runs it
    const double h = 6e-6, q = 0.5, a = 15.0 / (7.0 * std::numbers::pi * h * h);
    const double grad = a / (h * h) * (-9.0 / 4.0 + 19.0 / 8.0 * q - 5.0 / 8.0 * q * q);  // (dW/dr)/r
    const double r2 = 9e-12;
    // F_0 = m_0 mu_1 (2 eta) r^2 grad / (rho_0 rho_1 (r^2 + 0.01 h^2)) (v_0 - v_1)
    const double expected = 3e-12 * 3e-8 * 2 * 1e-2 * r2 * grad / (1e6 * (r2 + 0.01 * h * h)) * 0.4;
    CHECK(w.fluid.fy[0] == rel(expected, 1e-12));
    CHECK(w.fluid.fy[1] == rel(-expected, 1e-12));
    CHECK(w.fluid.fy[0] < 0);
}

TEST_CASE("SPH pair forces conserve momentum on a random cloud (pressure also angular momentum)") {
    World w;
    w.height_m = 1e-4;
    w.smoothing_length_m = 6e-6;
    resizeFluid(w, 40, 3e-12, 1000);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(0, 20e-6), vel(-1, 1), rho(990, 1020), mass(2e-12, 4e-12);
    for (std::size_t a = 0; a < 40; ++a) {
        w.fluid.x[a] = pos(rng);
        w.fluid.y[a] = pos(rng);
        w.fluid.vx_pred[a] = vel(rng);
        w.fluid.vy_pred[a] = vel(rng);
        w.fluid.rho_pred[a] = rho(rng);
        w.fluid.mass[a] = mass(rng);
    }
    auto p = makeEffect("pressure", {{"background_pressure_Pa", 0.0}});
    auto v = makeEffect("morris_viscosity");
    // Pressure forces are central: angular momentum is conserved too (Morris viscosity acts along v_ab and
    // conserves linear momentum only). Pressure alone first, on a copy.
    World pw = w;
    p->configure(pw);
    p->run(Phase::Density, pw);
    REQUIRE(runFluidPairPass(pw) > 100);  // most of the 780 pairs are within 2h
    double torque = 0, tscale = 0;
    for (std::size_t a = 0; a < 40; ++a) {
        torque += pw.fluid.x[a] * pw.fluid.fy[a] - pw.fluid.y[a] * pw.fluid.fx[a];
        tscale += std::abs(pw.fluid.x[a] * pw.fluid.fy[a]) + std::abs(pw.fluid.y[a] * pw.fluid.fx[a]);
    }
    REQUIRE(tscale > 0);
    CHECK(std::abs(torque) < 1e-14 * tscale);
    p->configure(w);
    v->configure(w);
    p->run(Phase::Density, w);
    runFluidPairPass(w);
    double sx = 0, sy = 0, scale = 0;
    for (std::size_t a = 0; a < 40; ++a) {
        sx += w.fluid.fx[a];
        sy += w.fluid.fy[a];
        scale += std::abs(w.fluid.fx[a]) + std::abs(w.fluid.fy[a]);
    }
    // Pairwise antisymmetric central forces: the sums vanish to round-off (1e-14 of the force scale).
    CHECK(std::abs(sx) < 1e-14 * scale);
    CHECK(std::abs(sy) < 1e-14 * scale);
}

TEST_CASE("settling_damping: force -c_d m v on fluid and wall") {
    World w;
    resizeWall(w, 3);
    w.wall.bead_mass_kg = 2e-12;
    w.wall.vx_pred = {1.0, 0.0, 0.0};
    resizeFluid(w, 1, 3e-12, 1000);
    w.fluid.vy_pred = {-2.0};
    auto e = makeEffect("settling_damping", {{"rate_per_s", 1e5}});
    e->configure(w);
    e->run(Phase::Forces, w);
    // Relative 1e-12: one product; a missing or negated force fails by 100 % or 200 %, a force without the mass
    // by orders of magnitude.
    CHECK(w.wall.fx[0] == rel(-1e5 * 2e-12 * 1.0));
    CHECK(w.fluid.fy[0] == rel(-1e5 * 3e-12 * -2.0));
}

TEST_CASE("leapfrog integrates constant acceleration exactly: x_n = a (n dt)^2 / 2") {
    World w;
    w.dt_s = w.dt_prev_s = 1e-3;
    resizeFluid(w, 1, 2.0, 1000);
    auto e = makeEffect("leapfrog");
    e->configure(w);
    for (int n = 0; n < 100; ++n) {
        e->run(Phase::Predict, w);
        w.fluid.fx[0] = 2.0 * 3.0;  // a = 3 m/s^2 on a 2 kg particle
        e->run(Phase::Integrate, w);
        w.first_step = false;
    }
    // Leapfrog is exact for constant acceleration; 1e-12 relative covers round-off over 100 steps.
    CHECK(w.fluid.x[0] == rel(0.5 * 3.0 * 0.1 * 0.1, 1e-12));
    CHECK(w.fluid.vx[0] == rel(3.0 * 0.0995, 1e-12));  // v at t = 99.5 dt
}

TEST_CASE("osmotic_transport: dM = rho_w Lp A_w (Psi_e - P_T - Pi) dt, spread uniformly on m and rho") {
    World w;
    w.dt_s = 5e-9;
    w.height_m = 1e-4;
    w.rest_density_kg_m3 = 1000;
    // A square wall 10 um on a side: A_w = H * 40 um.
    const double side = 10e-6;
    resizeWall(w, 4);
    w.wall.x = {0, side, side, 0};
    w.wall.y = {0, 0, side, side};
    resizeFluid(w, 2, 1e-10, 1000);  // dM/M = 1e-4 per step: below the 1e-3 cap (checked below)
    w.fluid.pressure = {100e3, 200e3};
    w.fluid.near_wall = {0, 1};  // only particle 0 is interior: P_T = 100 kPa (MODEL §3.4, §0.4 P1)
    CHECK(interiorTurgor(w) == rel(100e3));
    auto e = makeEffect("osmotic_transport");  // Pi = -300 kPa, Psi_e = 0, Lp = 5e-6
    e->configure(w);
    e->run(Phase::Transport, w);
    const double dm = 1000 * 5e-6 * (1e-4 * 4 * side) * (0 - 100e3 + 300e3) * 5e-9;
    // Relative 1e-12: a few products; any error in A_w, the drive or the spreading is far larger.
    CHECK(w.integrated_flux_kg == rel(dm));
    const double s = 1 + dm / 2e-10;
    CHECK(w.fluid.mass[0] == rel(1e-10 * s));
    CHECK(w.fluid.rho[1] == rel(1000 * s));

    // With a hundredth of the mass the same drive would change it by 1 % in one step: capped at 0.1 %
    // (MODEL §3.2 c), and the water balance counts what was applied.
    World small = w;
    small.fluid.mass = {1e-12, 1e-12};
    small.integrated_flux_kg = 0;
    e->run(Phase::Transport, small);
    // Relative 1e-12: the uncapped drive gives 1e-2 (10 times the flux, mass 1.01e-12 kg), a cap of 1e-2 or no
    // cap fails by 900 % in the flux and 0.9 % in the mass.
    CHECK(small.integrated_flux_kg == rel(1e-3 * 2e-12));
    CHECK(small.fluid.mass[0] == rel(1e-12 * 1.001));
    CHECK(small.fluid.rho[0] == rel(w.fluid.rho[0] * 1.001));
}
