#include "engine/fluid_pair_pass.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "engine/kernel.hpp"
#include "engine/worker_pool.hpp"

namespace cellsim {

namespace {

// Per-particle inputs and the constants of the terms.
struct Inputs {
    const double *vx, *vy, *m, *rho, *mp;  // v* [m/s], m [kg], rho* [kg m^-3], m (P + p_b)/rho^2
    double inv_H;                          // 1/H [m^-1]: mu_b = m_b / H (MODEL §0.3)
    double two_eta;                        // eta_a + eta_b = 2 eta [Pa s] (one fluid)
    double eps2;                           // 0.01 h^2 [m^2], Morris's regulariser of r^2
};

struct Outputs {
    double *drho, *fx, *fy;
};

// Terms are compile-time: C continuity, P pressure, V viscosity (bit 0, 1, 2 of a mask).
template <int Mask>
inline void addPair(const Inputs& in, const Outputs& out, std::uint32_t a, std::uint32_t b, double dx, double dy,
                    double r2, double grad) {
    constexpr bool C = Mask & 1, P = Mask & 2, V = Mask & 4;
    const double dvx = in.vx[a] - in.vx[b], dvy = in.vy[a] - in.vy[b];
    if constexpr (C) {
        // MODEL §2.7: v_ab . grad_a W_ab = (v_ab . r_ab) (dW/dr)/r; the same for b (both factors change sign).
        const double g = (dvx * dx + dvy * dy) * grad * in.inv_H;
        out.drho[a] += in.m[b] * g;
        out.drho[b] += in.m[a] * g;
    }
    if constexpr (P || V) {
        double fx = 0, fy = 0;
        if constexpr (P) {
            // MODEL §2.6: m_a mu_b ((P_a+p_b)/rho_a^2 + (P_b+p_b)/rho_b^2) = (m_b mp_a + m_a mp_b) / H, along
            // r_ab; the pair force is antisymmetric, so linear momentum is exact.
            const double s = -(in.m[b] * in.mp[a] + in.m[a] * in.mp[b]) * in.inv_H * grad;
            fx = s * dx;
            fy = s * dy;
        }
        if constexpr (V) {
            // MODEL §2.9: r_ab . grad_a W_ab = r^2 (dW/dr)/r (< 0): the force opposes the relative velocity.
            const double s = in.m[a] * in.m[b] * in.inv_H * in.two_eta * r2 * grad /
                             (in.rho[a] * in.rho[b] * (r2 + in.eps2));
            fx += s * dvx;
            fy += s * dvy;
        }
        out.fx[a] += fx;
        out.fy[a] += fy;
        out.fx[b] -= fx;
        out.fy[b] -= fy;
    }
}

// Pairs [q0, q1) of the Verlet list: the skin pairs (r >= 2h now) are skipped, the kernel is evaluated here.
template <KernelType K, int Mask>
std::size_t verletRange(const FluidState& f, const FluidPairs& p, double h, const Inputs& in, const Outputs& out,
                        std::size_t q0, std::size_t q1) {
    const double support2 = 4.0 * h * h;
    const KernelEvaluator kernel(K, h);
    const std::uint32_t* li = p.list_i.data();
    const std::uint32_t* lj = p.list_j.data();
    const double* x = f.x.data();
    const double* y = f.y.data();
    std::size_t active = 0;
    for (std::size_t q = q0; q < q1; ++q) {
        const std::uint32_t a = li[q], b = lj[q];
        const double dx = x[a] - x[b], dy = y[a] - y[b];
        const double r2 = dx * dx + dy * dy;
        if (r2 >= support2) continue;
        addPair<Mask>(in, out, a, b, dx, dy, r2, kernel.evaluate<K>(std::sqrt(r2)).grad_factor);
        ++active;
    }
    return active;
}

using RangeFn = std::size_t (*)(const FluidState&, const FluidPairs&, double, const Inputs&, const Outputs&,
                                std::size_t, std::size_t);

template <KernelType K, std::size_t... M>
constexpr std::array<RangeFn, 8> rangeTable(std::index_sequence<M...>) {
    return {&verletRange<K, static_cast<int>(M)>...};
}

RangeFn selectRange(KernelType k, int mask) {
    static constexpr auto quartic = rangeTable<KernelType::Quartic>(std::make_index_sequence<8>{});
    static constexpr auto cubic = rangeTable<KernelType::CubicSpline>(std::make_index_sequence<8>{});
    static constexpr auto wendland = rangeTable<KernelType::WendlandC2>(std::make_index_sequence<8>{});
    switch (k) {
    case KernelType::CubicSpline: return cubic[static_cast<std::size_t>(mask)];
    case KernelType::WendlandC2: return wendland[static_cast<std::size_t>(mask)];
    case KernelType::Quartic: break;
    }
    return quartic[static_cast<std::size_t>(mask)];
}

template <int Mask>
void storedPairs(const FluidPairs& p, const Inputs& in, const Outputs& out) {
    for (std::size_t q = 0; q < p.count; ++q) addPair<Mask>(in, out, p.i[q], p.j[q], p.dx[q], p.dy[q], p.r2[q], p.grad[q]);
}

template <std::size_t... M>
constexpr std::array<void (*)(const FluidPairs&, const Inputs&, const Outputs&), 8> storedTable(std::index_sequence<M...>) {
    return {&storedPairs<static_cast<int>(M)>...};
}

int termMask(const FluidPairTerms& t) {
    return (t.continuity ? 1 : 0) | (t.pressure && t.pressure_coeff ? 2 : 0) | (t.viscosity ? 4 : 0);
}

Inputs inputsOf(const World& world, const FluidPairTerms& t) {
    const auto& f = world.fluid;
    const double h = world.smoothing_length_m;
    return {f.vx_pred.data(), f.vy_pred.data(), f.mass.data(), f.rho_pred.data(), t.pressure_coeff,
            1.0 / world.height_m, 2.0 * t.viscosity_Pa_s, 0.01 * h * h};
}

}  // namespace

void sumStoredPairs(World& world, const FluidPairTerms& terms) {
    static constexpr auto table = storedTable(std::make_index_sequence<8>{});
    auto& f = world.fluid;
    table[static_cast<std::size_t>(termMask(terms))](world.fluid_pairs, inputsOf(world, terms),
                                                     {f.drho.data(), f.fx.data(), f.fy.data()});
}

void FluidPairPass::run(World& world, WorkerPool* pool) {
    const FluidPairTerms& t = world.pair_terms;
    auto& f = world.fluid;
    const auto& p = world.fluid_pairs;
    const std::size_t n = f.size();
    const int mask = termMask(t);
    const Inputs in = inputsOf(world, t);
    const RangeFn range = selectRange(world.kernel, mask);
    const double h = world.smoothing_length_m;
    lane_acc_.assign(static_cast<std::size_t>(kPairLanes - 1) * 3 * n, 0.0);
    const std::size_t np = p.list_i.size();
    std::array<std::size_t, kPairLanes> active{};
    auto lane = [&](int l) {
        const std::size_t q0 = np * static_cast<std::size_t>(l) / kPairLanes;
        const std::size_t q1 = np * static_cast<std::size_t>(l + 1) / kPairLanes;
        double* acc = lane_acc_.data() + static_cast<std::size_t>(l > 0 ? l - 1 : 0) * 3 * n;
        const Outputs out = l == 0 ? Outputs{f.drho.data(), f.fx.data(), f.fy.data()}
                                   : Outputs{acc, acc + n, acc + 2 * n};
        active[static_cast<std::size_t>(l)] = range(f, p, h, in, out, q0, q1);
    };
    if (pool) {
        pool->run(kPairLanes, lane);
    } else {
        for (int l = 0; l < kPairLanes; ++l) lane(l);
    }
    // Reduce in lane order (lane 0 summed into the world's arrays directly).
    for (int l = 1; l < kPairLanes; ++l) {
        const double* acc = lane_acc_.data() + static_cast<std::size_t>(l - 1) * 3 * n;
        if (mask & 1)
            for (std::size_t a = 0; a < n; ++a) f.drho[a] += acc[a];
        if (mask & 6)
            for (std::size_t a = 0; a < n; ++a) {
                f.fx[a] += acc[n + a];
                f.fy[a] += acc[2 * n + a];
            }
    }
    active_ = 0;
    for (std::size_t a : active) active_ += a;
}

}  // namespace cellsim
