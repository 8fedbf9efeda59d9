#pragma once
// Small hand-made worlds and effect construction for unit tests.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/effects/effect.hpp"
#include "engine/core/world.hpp"
#include "engine/step/fluid_pair_pass.hpp"
#include "engine/step/neighbour_search.hpp"

namespace cellsim::test {

// A path in the temporary directory unique to this process: parallel ctest jobs, and test runs of other
// checkouts on the same machine, never share (or delete) each other's files.
inline std::filesystem::path scratchPath(const std::string& name) {
    return std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
}

// An effect from the registry with its defaults, after `overrides` (key, value) are applied.
inline std::unique_ptr<Effect> makeEffect(const std::string& name,
                                          const std::vector<std::pair<std::string, double>>& overrides = {}) {
    const EffectInfo* info = findEffect(name);
    ParamSet ps(name, &info->params);
    for (const auto& [k, v] : overrides) ps.setNumber(ps.indexOf(k), v);
    return info->make(std::move(ps));
}

inline void resizeWall(World& w, std::size_t n) {
    auto& s = w.wall;
    for (auto* v : {&s.x, &s.y, &s.vx, &s.vy, &s.vx_pred, &s.vy_pred, &s.fx, &s.fy, &s.ax_prev, &s.ay_prev,
                    &s.tension_N})
        v->assign(n, 0.0);
    s.rest_length_m.assign(n, 1.0);
    w.virt.x.assign(n, 0.0);
    w.virt.y.assign(n, 0.0);
    w.virt.vx.assign(n, 0.0);
    w.virt.vy.assign(n, 0.0);
    w.virt.fx.assign(n, 0.0);
    w.virt.fy.assign(n, 0.0);
}

inline void resizeFluid(World& w, std::size_t n, double mass_kg, double rho_kg_m3) {
    auto& f = w.fluid;
    for (auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.vx_pred, &f.vy_pred, &f.drho, &f.drho_prev, &f.pressure, &f.fx,
                    &f.fy, &f.ax_prev, &f.ay_prev})
        v->assign(n, 0.0);
    f.rho.assign(n, rho_kg_m3);
    f.rho_pred.assign(n, rho_kg_m3);
    f.mass.assign(n, mass_kg);
    f.near_wall.assign(n, 0);
}

// Zero forces on the wall beads and the fluid particles, as the stepper does before the force phase.
inline void clearForces(World& w) {
    std::fill(w.wall.fx.begin(), w.wall.fx.end(), 0.0);
    std::fill(w.wall.fy.begin(), w.wall.fy.end(), 0.0);
    std::fill(w.fluid.fx.begin(), w.fluid.fx.end(), 0.0);
    std::fill(w.fluid.fy.begin(), w.fluid.fy.end(), 0.0);
}

// All fluid pairs within 2h, with kernel values (what NeighbourSearch provides, computed by brute force).
inline void allFluidPairs(World& w) {
    auto& p = w.fluid_pairs;
    p = FluidPairs{};
    const auto& f = w.fluid;
    for (std::uint32_t a = 0; a < f.size(); ++a)
        for (std::uint32_t b = a + 1; b < f.size(); ++b) {
            const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b];
            const double r2 = dx * dx + dy * dy;
            const KernelValue kv = evaluateKernel(w.kernel, std::sqrt(r2), w.smoothing_length_m);
            p.i.push_back(a);
            p.j.push_back(b);
            p.dx.push_back(dx);
            p.dy.push_back(dy);
            p.r2.push_back(r2);
            p.w.push_back(kv.w);
            p.grad.push_back(kv.grad_factor);
        }
    p.count = p.i.size();
}

// The fluid pair terms the configured effects registered in w.pair_terms, summed as the stepper sums them
// (engine/step/simulation.cpp): the pair blocks from a neighbour search, then the fused pair pass on one
// thread, added to f.drho, f.fx, f.fy. Returns the pairs within 2h.
inline std::size_t runFluidPairPass(World& w) {
    NeighbourSearch search(0.15 * w.smoothing_length_m);
    search.update(w);
    FluidPairPass pass;
    pass.run(w, nullptr);
    return pass.activePairs();
}

}  // namespace cellsim::test
