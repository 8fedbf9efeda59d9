// Each effect's physical consequence, run through the stepper (Simulation) so that the effect's registration,
// its phases and the fused fluid pair pass are exercised too: a small scene in which the effect's presence
// changes a measured quantity by a known amount (a decay rate, an oscillation frequency, a stopped
// interpenetration, a displacement). Each takes well under a second.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/geometry.hpp"
#include "engine/core/kernel.hpp"
#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {

constexpr double kPi = std::numbers::pi;

Simulation simulation(const std::string& effects, const std::string& tables) {
    return Simulation(parseScene("name = \"t\"\neffects = [" + effects + "]\n" + tables, "effect_physics.toml"));
}

// Slope of ln(y) against t by least squares.
double logSlope(const std::vector<double>& t, const std::vector<double>& y) {
    double st = 0, sl = 0, stt = 0, stl = 0;
    const double n = static_cast<double>(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double l = std::log(y[i]);
        st += t[i];
        sl += l;
        stt += t[i] * t[i];
        stl += t[i] * l;
    }
    return (n * stl - st * sl) / (n * stt - st * st);
}

// Mean radial velocity of the wall beads about the origin [m/s].
double meanRadialVelocity(const WallState& w) {
    double s = 0;
    for (std::size_t k = 0; k < w.size(); ++k) s += (w.x[k] * w.vx[k] + w.y[k] * w.vy[k]) / std::hypot(w.x[k], w.y[k]);
    return s / static_cast<double>(w.size());
}

}  // namespace

TEST_CASE("wall_dashpot: the ring's breathing mode decays at 2 gamma sin^2(pi/N) / m_w") {
    // A ring of N = 100 beads at its rest lengths, every bead started outwards at 1 mm/s: the breathing mode
    // r(t) of the linearised chain, m r'' + 4 gamma s^2 r' + 4 k_s s^2 r = 0 with s = sin(pi/N) (a bead's two
    // bonds stretch by 2 s dr, their relative velocity along the bond is 2 s r', and each pulls it inwards with
    // the radial share s). Amplitude decay rate alpha = 2 gamma s^2 / m_w, frequency omega = 2 s sqrt(k_s/m_w)
    // (MODEL §2.1, §2.2). gamma = 1e-4 N s/m makes alpha = 1.1e5 1/s, so 20 us cover 2.2 e-folds and 30 periods.
    Simulation sim = simulation(R"("wall_spring", "wall_dashpot", "leapfrog")", R"(
[geometry]
fluid_particles = 0
[numerics]
dt_s = 2e-9
threads = 1
[wall_dashpot]
damping_N_s_m = 1e-4
)");
    World& w = sim.world();
    for (std::size_t k = 0; k < w.wall.size(); ++k) {
        const double r = std::hypot(w.wall.x[k], w.wall.y[k]);
        w.wall.vx[k] = 1e-3 * w.wall.x[k] / r;
        w.wall.vy[k] = 1e-3 * w.wall.y[k] / r;
    }
    const double s = std::sin(kPi / 100), m = w.wall.bead_mass_kg, gamma = 1e-4;
    const double ks = 4 * 80e6 * 6e-6 * 100e-6 / w.wall.rest_length_m[0];
    const double alpha = 2 * gamma * s * s / m, omega = 2 * s * std::sqrt(ks / m);
    // Peaks of the mean radial velocity: they fall by exp(-alpha T) per damped period whatever the phase.
    std::vector<double> t, peak;
    double v_prev2 = 0, v_prev = meanRadialVelocity(w.wall);
    for (int i = 0; i < 10000; ++i) {
        sim.step();
        const double v = meanRadialVelocity(w.wall);
        if (i > 1 && v_prev > v_prev2 && v_prev >= v && v_prev > 0) {
            t.push_back(w.time_s - w.dt_s);
            peak.push_back(v_prev);
        }
        v_prev2 = v_prev;
        v_prev = v;
    }
    REQUIRE(peak.size() >= 20);
    const double measured = -logSlope(t, peak);
    const double period = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    MESSAGE("decay rate ", measured, " 1/s (", alpha, "), period ", period, " s (", 2 * kPi / omega, ")");
    // 1 %: peaks sampled every 1/330 of a period (2e-4 relative error each), leapfrog's (omega dt)^2 ~ 4e-4 and
    // the predicted velocity the dashpot sees (measured +0.02 %). No dashpot gives 0, a negated one growth,
    // gamma off by 2 fails by 50 % or more.
    CHECK(measured == rel(alpha, 0.01));
    CHECK(period == rel(2 * kPi / std::sqrt(omega * omega - alpha * alpha), 0.01));
}

TEST_CASE("settling_damping: fluid and wall velocities decay as exp(-c_d t)") {
    // Every particle and bead moving at 1 m/s with nothing else acting: dv/dt = -c_d v (MODEL §0.4 P9).
    Simulation sim = simulation(R"("settling_damping", "leapfrog")", R"(
[geometry]
fluid_particles = 100
[numerics]
dt_s = 5e-9
threads = 1
[settling_damping]
rate_per_s = 1e5
)");
    World& w = sim.world();
    std::fill(w.fluid.vx.begin(), w.fluid.vx.end(), 1.0);
    std::fill(w.wall.vy.begin(), w.wall.vy.end(), -1.0);
    sim.run(2000);  // 10 us: one e-fold
    // The leapfrog damps with the predicted velocity, which departs from exp(-c dt) by ~(c dt)^2 / 2 per step:
    // c t (c dt) / 2 = 2.5e-4 after c t = 1 (measured +2.5e-4); 1e-3 relative. No damping gives 1 (+172 %), a
    // negated one e^+1.
    const double expected = std::exp(-1e5 * w.time_s);
    CHECK(w.time_s == rel(1e-5, 1e-9));
    CHECK(w.fluid.vx[7] == rel(expected, 1e-3));
    CHECK(w.wall.vy[3] == rel(-expected, 1e-3));
}

TEST_CASE("morris_viscosity: a shear wave's initial decay rate is nu k^2") {
    // v_y = U cos(k x) in a lattice of spacing 2.5 um (2800 particles in the 75 um ring, which they do not
    // touch: no contact effect), wavelength 100 um: the Navier-Stokes shear wave decays at nu k^2 = 3.95e4 1/s
    // with nu = eta/rho0 = 1e-5 m^2/s (MODEL §2.9). Measured on the particles farther than 2h from the edge of
    // the lattice, the least-squares rate -sum a v / sum v^2 after one step (a = dv/dt of the first step).
    Simulation sim = simulation(R"("morris_viscosity", "leapfrog")", R"(
[geometry]
fluid_spacing_m = 2.5e-6
smoothing_ratio = 2.0
[numerics]
dt_s = 1e-9
threads = 1
[morris_viscosity]
viscosity_Pa_s = 1e-2
)");
    World& w = sim.world();
    const double k = 2 * kPi / 100e-6, u = 1e-3;
    for (std::size_t a = 0; a < w.fluid.size(); ++a) w.fluid.vy[a] = u * std::cos(k * w.fluid.x[a]);
    double edge = 0;
    for (std::size_t a = 0; a < w.fluid.size(); ++a) edge = std::max(edge, std::hypot(w.fluid.x[a], w.fluid.y[a]));
    sim.step();
    double av = 0, vv = 0, ax_max = 0;
    std::size_t used = 0;
    for (std::size_t a = 0; a < w.fluid.size(); ++a) {
        if (std::hypot(w.fluid.x[a], w.fluid.y[a]) > edge - 2.5 * w.smoothing_length_m) continue;
        const double v = u * std::cos(k * w.fluid.x[a]);
        av += w.fluid.ay_prev[a] * v;
        vv += v * v;
        ax_max = std::max(ax_max, std::abs(w.fluid.ax_prev[a]));
        ++used;
    }
    const double rate = -av / vv, nu_k2 = 1e-2 / 1000 * k * k;
    MESSAGE("shear decay rate ", rate, " 1/s against nu k^2 = ", nu_k2, " (", used, " particles)");
    REQUIRE(used > 1000);
    // 3 %: the kernel-smoothed Laplacian misses nu k^2 by about (kh)^2 / 8 = 1.2 % at kh = 0.31, and the
    // lattice sum its first moment by under 1 % at h = 2 Delta (tests/test_kernels.cpp). No viscosity gives
    // 0, a negated one -100 %, eta instead of eta_a + eta_b -50 %.
    CHECK(rate == rel(nu_k2, 0.03));
    // The flow is along y: nothing pushes along x but round-off.
    CHECK(ax_max <= 1e-9 * nu_k2 * u);
}

TEST_CASE("pressure, continuity_density, morris_viscosity together: a sound wave's initial rates") {
    // A plane wave in the lattice: rho = rho0 (1 + d cos kx), v_x = U cos kx. Linear acoustics gives
    // a_x = -(1/rho0) dP/dx = K d k sin kx / rho0 (MODEL §2.6: P = K(rho/rho0 - 1)) and
    // d rho/dt = -rho0 dv_x/dx = rho0 U k sin kx (MODEL §2.7); the viscous term adds a_x = -nu k^2 U cos kx
    // (MODEL §2.9). The three run in one fused pair pass, each registered by its effect. The pressure term is
    // odd in x and the viscous one even, so on the lattice (symmetric about x = 0) the projections on sin kx
    // and cos kx separate them exactly. Measured like the shear wave, on the interior.
    Simulation sim = simulation(R"("continuity_density", "pressure", "morris_viscosity", "leapfrog")", R"(
[geometry]
fluid_spacing_m = 2.5e-6
smoothing_ratio = 2.0
[numerics]
dt_s = 1e-10
threads = 1
)");
    World& w = sim.world();
    const double k = 2 * kPi / 100e-6, d = 1e-4, u = 1e-2, rho0 = 1000, bulk = 20e6, nu = 1e-2 / rho0;
    for (std::size_t a = 0; a < w.fluid.size(); ++a) {
        const double c = std::cos(k * w.fluid.x[a]);
        w.fluid.rho[a] = rho0 * (1 + d * c);
        w.fluid.vx[a] = u * c;
    }
    double edge = 0;
    for (std::size_t a = 0; a < w.fluid.size(); ++a) edge = std::max(edge, std::hypot(w.fluid.x[a], w.fluid.y[a]));
    sim.step();
    double as = 0, ac = 0, rs = 0, ss = 0, cc = 0;
    for (std::size_t a = 0; a < w.fluid.size(); ++a) {
        if (std::hypot(w.fluid.x[a], w.fluid.y[a]) > edge - 2.5 * w.smoothing_length_m) continue;
        const double sn = std::sin(k * w.fluid.x[a]), cs = std::cos(k * w.fluid.x[a]);
        as += w.fluid.ax_prev[a] * sn;
        ac += w.fluid.ax_prev[a] * cs;
        rs += w.fluid.drho_prev[a] * sn;
        ss += sn * sn;
        cc += cs * cs;
    }
    const double accel = as / ss, drho = rs / ss, viscous = -ac / cc / u;
    MESSAGE("pressure: a = ", accel, " m/s^2 (", bulk / rho0 * d * k, "), continuity: drho/dt = ", drho, " (",
            rho0 * u * k, "), viscous rate ", viscous, " 1/s (", nu * k * k, ")");
    // 3 %: the same kernel-smoothing and lattice errors as the shear wave (a first derivative: smaller). A
    // missing term gives 0, a negated one -100 %.
    CHECK(accel == rel(bulk / rho0 * d * k, 0.03));
    CHECK(drho == rel(rho0 * u * k, 0.03));
    CHECK(viscous == rel(nu * k * k, 0.03));
}

TEST_CASE("wall_bending: the ring's flexural mode n = 2 rings at the thin-ring frequency") {
    // The wall alone, started at rest as the mode r = R (1 + 0.02 cos 2 phi) with its beads at equal arc length
    // and its rest lengths the actual bead spacings, so that only bending is out of balance (the scene's
    // wall_mode keeps the angles equal instead, which stretches the chain by +-2 % and rings its extensional
    // modes). Inextensible thin ring (the spring is 1e4 times stiffer): omega_n^2 = EI / (rho_l R^4)
    // n^2 (n^2 - 1)^2 / (n^2 + 1) with EI = k_b l0 (MODEL §2.3: the beam estimate's inverse) and
    // rho_l = m_w / l0; n = 2: omega = 5.1e5 rad/s, period 12.3 us. Without bending the ring has no restoring
    // force at all (a string under no tension).
    Simulation sim = simulation(R"("wall_spring", "wall_bending", "leapfrog")", R"(
[geometry]
fluid_particles = 0
[numerics]
dt_s = 5e-9
threads = 1
[wall_bending]
stiffness_N_m_rad = 9.2e-8
)");
    World& w = sim.world();
    const std::size_t n = w.wall.size();
    const double r0 = 75e-6, amp = 0.02;
    {
        // Equal arc length along r(phi), from a fine polyline.
        const int fine = 200000;
        std::vector<double> s(fine + 1, 0.0);
        auto at = [&](double phi) {
            const double r = r0 * (1 + amp * std::cos(2 * phi));
            return std::pair{r * std::cos(phi), r * std::sin(phi)};
        };
        for (int i = 1; i <= fine; ++i) {
            const auto [x0, y0] = at(2 * kPi * (i - 1) / fine);
            const auto [x1, y1] = at(2 * kPi * i / fine);
            s[static_cast<std::size_t>(i)] = s[static_cast<std::size_t>(i) - 1] + std::hypot(x1 - x0, y1 - y0);
        }
        std::size_t i = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const double target = s.back() * static_cast<double>(k) / static_cast<double>(n);
            while (s[i + 1] < target) ++i;
            const double phi = 2 * kPi * (static_cast<double>(i) + (target - s[i]) / (s[i + 1] - s[i])) / fine;
            std::tie(w.wall.x[k], w.wall.y[k]) = at(phi);
        }
        for (std::size_t k = 0; k < n; ++k)
            w.wall.rest_length_m[k] =
                std::hypot(w.wall.x[(k + 1) % n] - w.wall.x[k], w.wall.y[(k + 1) % n] - w.wall.y[k]);
    }
    double l0 = 0;
    for (double l : w.wall.rest_length_m) l0 += l / static_cast<double>(n);
    const double kb = 9.2e-8, m = w.wall.bead_mass_kg, radius = static_cast<double>(n) * l0 / (2 * kPi);
    const double omega = std::sqrt(kb * l0 / (m / l0 * std::pow(radius, 4)) * 4 * 9 / 5);
    // Elongation of the ring: bead 0 (phi = 0) against the mean radius; the breathing mode cancels out.
    auto elongation = [&] {
        double mean = 0;
        for (std::size_t k = 0; k < n; ++k) mean += std::hypot(w.wall.x[k], w.wall.y[k]);
        mean /= static_cast<double>(n);
        return std::hypot(w.wall.x[0], w.wall.y[0]) / mean - 1;
    };
    std::vector<double> rising;  // times it crosses 0 upwards: one per period
    double e_prev = elongation(), e_max = std::abs(e_prev);
    for (int i = 0; i < 10000; ++i) {  // 50 us: four periods
        sim.step();
        const double e = elongation();
        e_max = std::max(e_max, std::abs(e));
        if (e >= 0 && e_prev < 0) rising.push_back(w.time_s - w.dt_s * e / (e - e_prev));
        e_prev = e;
    }
    REQUIRE(rising.size() >= 3);
    const double period = (rising.back() - rising.front()) / static_cast<double>(rising.size() - 1);
    MESSAGE("n = 2 period ", period, " s against ", 2 * kPi / omega, " s; largest elongation ", e_max);
    // 2 %: the discrete ring (N = 100, curvature error ~ (n/N)^2) and the mode's finite amplitude (0.02); no
    // bending gives no crossing, a negated stiffness an unstable ring, k_b off by 2 a period off by 29 %.
    CHECK(period == rel(2 * kPi / omega, 0.02));
    CHECK(e_max <= 1.05 * amp);  // the amplitude never grows
}

TEST_CASE("wall_wall_repulsion: two facing wall segments driven together stop short of each other") {
    // The 100 wall beads laid out as a flat loop (two straight runs 20 um apart joined by half circles) at the
    // rest spacing l0 = r0, the two runs driven towards each other at 2 m/s each, nothing else acting (no
    // spring: the beads are free, the repulsion alone decides). Without it they pass through each other after
    // 5 us. Two facing beads carry 7e-12 J of relative kinetic energy (reduced mass m_w/2, 4 m/s); the (12,4)
    // repulsion near r0 is 8 f0 x / r0 for an approach x (MODEL §2.5), whose work 4 f0 x^2 / r0 absorbs that
    // within x = 0.03 r0, so they stop at ~r0 and bounce.
    Simulation sim = simulation(R"("wall_wall_repulsion", "leapfrog")", R"(
[geometry]
fluid_particles = 0
[numerics]
dt_s = 5e-9
threads = 1
)");
    World& w = sim.world();
    const std::size_t n = w.wall.size();
    const double l0 = w.wall.rest_length_m[0], gap = 20e-6, rc = 0.5 * gap;
    const double length = 0.5 * (static_cast<double>(n) * l0 - kPi * gap);  // each straight run [m]
    const double perimeter = 2 * length + 2 * kPi * rc, ds = perimeter / static_cast<double>(n);
    std::vector<int> side(n, 0);  // -1 bottom run (moves up), +1 top run (moves down)
    for (std::size_t k = 0; k < n; ++k) {
        double s = ds * static_cast<double>(k);
        if (s < length) {
            w.wall.x[k] = -0.5 * length + s, w.wall.y[k] = -rc, side[k] = -1;
        } else if ((s -= length) < kPi * rc) {
            w.wall.x[k] = 0.5 * length + rc * std::sin(s / rc), w.wall.y[k] = -rc * std::cos(s / rc);
        } else if ((s -= kPi * rc) < length) {
            w.wall.x[k] = 0.5 * length - s, w.wall.y[k] = rc, side[k] = 1;
        } else {
            s -= length;
            w.wall.x[k] = -0.5 * length - rc * std::sin(s / rc), w.wall.y[k] = rc * std::cos(s / rc);
        }
    }
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = (k + 1) % n;
        w.wall.rest_length_m[k] = std::hypot(w.wall.x[k1] - w.wall.x[k], w.wall.y[k1] - w.wall.y[k]);
        w.wall.vy[k] = -2.0 * side[k];
    }
    const double r0 = l0;  // zero_force_distance_m = 0: the rest spacing when the effect was configured
    double closest = 1;
    bool crossed = false;
    for (int i = 0; i < 3000; ++i) {  // 15 us
        sim.step();
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b)
                if (side[a] == 1 && side[b] == -1)
                    closest = std::min(closest, std::hypot(w.wall.x[a] - w.wall.x[b], w.wall.y[a] - w.wall.y[b]));
        crossed = crossed || selfIntersects(Polygon{w.wall.x, w.wall.y});
    }
    MESSAGE("closest approach of the runs ", closest / r0, " r0");
    // 0.9 r0: the energy estimate above stops them within 0.03 r0 of r0; without the repulsion (or with it
    // attracting) they meet at 0 and cross.
    CHECK(closest >= 0.9 * r0);
    CHECK_FALSE(crossed);
}

TEST_CASE("xsph: a particle moving through fluid at rest is slowed by the smoothed velocity, momentum kept") {
    // One particle of the lattice at 1 m/s, the rest at rest. Position-only XSPH (MODEL §2.10): after the
    // leapfrog's dt v, particle a moves by -dt eps sum_b 2 mu_b/(rho_a + rho_b) W_ab v_a and each neighbour b
    // by +dt eps 2 mu_a/(rho_a + rho_b) W_ab v_a; the mass-weighted displacement stays m dt v.
    Simulation sim = simulation(R"("leapfrog", "xsph")", R"(
[geometry]
fluid_particles = 200
[numerics]
dt_s = 1e-9
threads = 1
[xsph]
epsilon = 0.3
)");
    World& w = sim.world();
    const auto& f = w.fluid;
    std::size_t a = 0;
    for (std::size_t b = 0; b < f.size(); ++b)
        if (std::hypot(f.x[b], f.y[b]) < std::hypot(f.x[a], f.y[a])) a = b;  // the particle nearest the centre
    w.fluid.vx[a] = 1.0;
    const std::vector<double> x0 = f.x;
    const double h = w.smoothing_length_m, dt = w.dt_s, rho0 = 1000, height = 100e-6;
    double shepard = 0;  // sum_b mu_b W_ab / rho0 over the neighbours (b != a) [1]
    std::vector<double> expected(f.size(), 0.0);
    for (std::size_t b = 0; b < f.size(); ++b) {
        if (b == a) continue;
        const double wab = evaluateKernel(w.kernel, std::hypot(f.x[a] - f.x[b], f.y[a] - f.y[b]), h).w;
        shepard += f.mass[b] / height * wab / rho0;
        expected[b] = dt * 0.3 * f.mass[a] / height * wab / rho0;
    }
    expected[a] = dt * (1 - 0.3 * shepard);
    sim.step();
    double momentum = 0;
    for (std::size_t b = 0; b < f.size(); ++b) momentum += f.mass[b] * (f.x[b] - x0[b]);
    MESSAGE("neighbour sum ", shepard, ": particle a moves ", (f.x[a] - x0[a]) / dt, " dt v");
    REQUIRE(shepard > 0.5);  // a full neighbourhood: XSPH takes away 0.3 x that of a's own step
    // Relative 1e-9: round-off of x + dt v (x ~ 1e-5 m, dt v ~ 1e-9 m) leaves ~1e-12 of the displacement.
    // Without XSPH particle a moves the full dt v (+26 %) and the neighbours 0; negated, 1.21 dt v (+52 %).
    CHECK(f.x[a] - x0[a] == rel(expected[a], 1e-9));
    std::size_t nearest = a == 0 ? 1 : 0;
    for (std::size_t b = 0; b < f.size(); ++b)
        if (b != a && expected[b] > expected[nearest]) nearest = b;
    CHECK(f.x[nearest] - x0[nearest] == rel(expected[nearest], 1e-6));
    CHECK(momentum == rel(f.mass[a] * dt, 1e-6));
}

TEST_CASE("smoothing_rescale: h follows sqrt(m) and each density moves by its summation ratio at the new h") {
    // After the reference step, every particle's mass is scaled by 0.64 (water leaving uniformly): the next
    // update sets h = 0.8 h_ref (MODEL §4.4.1 step 5) and multiplies each rho_a by
    // sum_b m_b W_ab(h_new) / sum_b m_b W_ab(h_old) (MODEL §4.4.2), computed here by brute force.
    Simulation sim = simulation(R"("leapfrog", "smoothing_rescale")", R"(
[geometry]
fluid_particles = 300
[numerics]
dt_s = 1e-9
threads = 1
[smoothing_rescale]
interval_steps = 1
)");
    World& w = sim.world();
    const double h0 = w.smoothing_length_m;
    sim.step();  // takes h_ref and m_ref
    CHECK(w.smoothing_length_m == h0);
    for (double& m : w.fluid.mass) m *= 0.64;
    const auto& f = w.fluid;
    const double h1 = 0.8 * h0;
    std::vector<double> ratio(f.size());
    for (std::size_t a = 0; a < f.size(); ++a) {
        double s_old = 0, s_new = 0;
        for (std::size_t b = 0; b < f.size(); ++b) {
            const double r = std::hypot(f.x[a] - f.x[b], f.y[a] - f.y[b]);
            s_old += f.mass[b] * evaluateKernel(w.kernel, r, h0).w;
            s_new += f.mass[b] * evaluateKernel(w.kernel, r, h1).w;
        }
        ratio[a] = f.rho[a] * s_new / s_old;
    }
    sim.step();  // particles at rest: the positions, at which the ratios are taken, do not move
    // h: one square root (1e-15); without the effect h stays (+25 %), with the ratio inverted 1.25 h_ref.
    CHECK(w.smoothing_length_m == rel(h1, 1e-12));
    // Densities: sums of a few dozen terms in another order than the effect's, 1e-12. The corner particles of
    // the lattice lose more neighbours at the larger h: their ratio is far from 1, which a missing or
    // inverted correction fails.
    double spread = 0;
    for (std::size_t a = 0; a < f.size(); ++a) {
        CHECK(f.rho[a] == rel(ratio[a], 1e-12));
        spread = std::max(spread, std::abs(ratio[a] / 1000 - 1));
    }
    CHECK(spread > 1e-3);
}

TEST_CASE("pressure: the background pressure loads every wall bead inwards with p_b H l cos(pi/N)") {
    // p_b acts on the fluid in the momentum equation and, balanced, on the outside of the wall (MODEL §4.4.1
    // step 1): half of p_b H l on each end bead of a segment of length l, along its inward normal. On a regular
    // ring the two halves at a bead add to p_b H l cos(pi/N) towards the centre, and the ring's sum vanishes.
    Simulation sim = simulation(R"("continuity_density", "pressure", "leapfrog")", R"(
[geometry]
fluid_particles = 50
[numerics]
dt_s = 1e-9
threads = 1
[pressure]
background_pressure_Pa = 1e5
)");
    World& w = sim.world();
    const std::size_t n = w.wall.size();
    const double chord = std::hypot(w.wall.x[1] - w.wall.x[0], w.wall.y[1] - w.wall.y[0]);
    const double expected = 1e5 * 100e-6 * chord * std::cos(kPi / static_cast<double>(n));  // 0.047 N
    const std::vector<double> x0 = w.wall.x, y0 = w.wall.y;
    sim.step();
    double sx = 0, sy = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double fx = w.wall.ax_prev[k] * w.wall.bead_mass_kg, fy = w.wall.ay_prev[k] * w.wall.bead_mass_kg;
        const double r = std::hypot(x0[k], y0[k]);
        // Relative 1e-12: a few products. No load gives 0, outward -100 %, the whole p_b H l on each bead +100 %.
        CHECK(-(fx * x0[k] + fy * y0[k]) / r == rel(expected));
        CHECK(std::abs(fx * y0[k] - fy * x0[k]) / r <= 1e-12 * expected);  // nothing tangential
        sx += fx;
        sy += fy;
    }
    CHECK(std::abs(sx) <= 1e-12 * expected * static_cast<double>(n));
    CHECK(std::abs(sy) <= 1e-12 * expected * static_cast<double>(n));
}

TEST_CASE("wall_stiffening: the wall tension follows G (1 + beta (1 - X/X0)) as the water changes") {
    // The ring stretched 2 % over its rest length, the water mass half of the reference (X/X0 = 0.5), beta = 1:
    // the spring's tension is 1.5 G t H (lambda - lambda^-3) (MODEL §2.1, §4.3). Then half the water leaves
    // (X/X0 = 0.25): from the next update, 1.75 times the neo-Hookean value.
    const std::string tables = R"(
[geometry]
fluid_particles = 100
[numerics]
dt_s = 1e-9
threads = 1
[wall_stiffening]
stiffening_coefficient = 1.0
interval_steps = 1
reference_mass_kg = )";
    // The lattice's water mass, to set the reference at twice it.
    double water = 0;
    {
        Simulation probe = simulation(R"("wall_spring", "leapfrog")", "[geometry]\nfluid_particles = 100\n");
        water = probe.world().waterMass();
    }
    char reference[32];
    std::snprintf(reference, sizeof reference, "%.17g\n", 2 * water);
    Simulation sim = simulation(R"("wall_spring", "wall_stiffening", "leapfrog")", tables + reference);
    World& w = sim.world();
    for (double& l0 : w.wall.rest_length_m) l0 /= 1.02;
    auto neoHookean = [&](std::size_t k) {
        const std::size_t k1 = (k + 1) % w.wall.size();
        const double lambda =
            std::hypot(w.wall.x[k1] - w.wall.x[k], w.wall.y[k1] - w.wall.y[k]) / w.wall.rest_length_m[k];
        return 80e6 * 6e-6 * 100e-6 * (lambda - std::pow(lambda, -3));
    };
    const double factor = 1.5;  // 1 + beta (1 - 0.5)
    const double t0 = neoHookean(0), t5 = neoHookean(5);
    sim.step();
    // Relative 1e-12: a few products (the reference printed to 17 digits); the unstiffened wall is 33 % below,
    // beta negated (factor 0.5) 67 %.
    CHECK(w.wall.tension_N[0] == rel(factor * t0));
    CHECK(w.wall.tension_N[5] == rel(factor * t5));
    for (double& m : w.fluid.mass) m *= 0.5;
    sim.step();  // the update at the end of this step sees X/X0 = 0.25
    const double t_next = neoHookean(0);
    sim.step();
    CHECK(w.wall.tension_N[0] == rel(1.75 * t_next));  // a factor that stopped following: 14 % below
}

TEST_CASE("wall_contraction: the rest lengths follow l0_fresh [1 - c_w (1 - X/X0)] as the water leaves") {
    // The reference step takes M_fresh and l0_fresh; with 40 % of the water gone (X/X0 = 0.6) the next update
    // shortens every element to l0_fresh (1 - 0.364 x 0.4) (MODEL §4.3, §4.4.2).
    Simulation sim = simulation(R"("leapfrog", "wall_contraction")", R"(
[geometry]
fluid_particles = 100
[numerics]
dt_s = 1e-9
threads = 1
[wall_contraction]
coefficient = 0.364
interval_steps = 1
)");
    World& w = sim.world();
    const std::vector<double> fresh = w.wall.rest_length_m;
    sim.step();
    CHECK(w.wall.rest_length_m[0] == rel(fresh[0]));  // X/X0 = 1: unchanged
    for (double& m : w.fluid.mass) m *= 0.6;
    sim.step();
    // Relative 1e-12: one product; no contraction gives +17 %, a negated coefficient +29 %.
    for (std::size_t k : {std::size_t{0}, std::size_t{37}})
        CHECK(w.wall.rest_length_m[k] == rel(fresh[k] * (1 - 0.364 * 0.4)));
}

TEST_CASE("turgor_law: the controller shortens the wall by gain (P_target - P_T) R / (E' t_w) per update") {
    // Fluid at rest density (P_T = 0) and the constant law at 300 kPa: the wall must tighten. One update
    // multiplies every rest length by 1 - gain (P0 - 0) R / (E' t_w) with R = sqrt(A/pi) of the wall polygon
    // (MODEL §4.3): 1 - 0.1 x 3e5 x 75e-6 / (320e6 x 6e-6) = 1 - 1.17e-3, inside the 0.2 % clamp.
    Simulation sim = simulation(R"("leapfrog", "turgor_law")", R"(
[geometry]
fluid_particles = 100
[numerics]
dt_s = 1e-9
threads = 1
[turgor_law]
law = "constant"
gain = 0.1
interval_steps = 1
)");
    World& w = sim.world();
    const double l0 = w.wall.rest_length_m[0];
    const double radius = std::sqrt(std::abs(signedArea(Polygon{w.wall.x, w.wall.y})) / kPi);
    sim.step();
    // Relative 1e-12 on l0 (the polygon moves by nothing in one step at rest); no update gives +1.2e-3, a
    // lengthening wall +2.3e-3: both 1e9 times the tolerance.
    CHECK(w.wall.rest_length_m[0] == rel(l0 * (1 - 0.1 * 300e3 * radius / (320e6 * 6e-6))));
}

TEST_CASE("wall_mass_scaling: the beads carry factor x the scene's wall mass, and the wall limit grows by sqrt") {
    const std::string tables = R"(
[geometry]
fluid_particles = 0
[numerics]
threads = 1
)";
    const Simulation plain = simulation(R"("wall_spring", "leapfrog")", tables);
    const Simulation heavy = simulation(R"("wall_spring", "wall_mass_scaling", "leapfrog")",
                                        tables + "[wall_mass_scaling]\nfactor = 4.0\n");
    // Relative 1e-12: one product; the limit sqrt(m_w / k_s) doubles with a mass 4 times larger (MODEL §5.3).
    CHECK(heavy.world().wall.bead_mass_kg == rel(4 * plain.world().wall.bead_mass_kg));
    CHECK(plain.world().wall.bead_mass_kg == rel(1.77e-10 / 100));
    CHECK(heavy.stepBudget().limit_s == rel(2 * plain.stepBudget().limit_s));
}
