// Kernels (MODEL §2.8): normalisation, compact support, gradient = derivative of W, antisymmetry, and the
// lattice moment conditions that SPH consistency rests on.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "engine/core/kernel.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

namespace {
const KernelType kAll[] = {KernelType::Quartic, KernelType::CubicSpline, KernelType::WendlandC2};
}

TEST_CASE("kernels are normalised in 2-D: integral of W over the plane is 1") {
    const double h = 6.794e-6;
    for (KernelType k : kAll) {
        // Composite Simpson on 2 pi r W(r) over [0, 2h] with 20000 intervals: the integrand is a piecewise
        // polynomial (C1 at most), so the quadrature error is far below the 1e-8 tolerance.
        const int n = 20000;
        const double dr = 2 * h / n;
        double s = 0;
        for (int i = 0; i <= n; ++i) {
            const double r = i * dr;
            const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            s += wgt * 2 * std::numbers::pi * r * evaluateKernel(k, r, h).w;
        }
        s *= dr / 3;
        INFO(kernelName(k));
        CHECK(s == rel(1.0, 1e-8));
    }
}

TEST_CASE("kernels vanish with their slope at the support radius 2h") {
    const double h = 1.0;
    for (KernelType k : kAll) {
        INFO(kernelName(k));
        CHECK(evaluateKernel(k, 2.0 * h, h).w == 0.0);
        CHECK(std::abs(evaluateKernel(k, 2.0 * h - 1e-9, h).w) < 1e-12);
        CHECK(std::abs(evaluateKernel(k, 2.0 * h - 1e-9, h).grad_factor) < 1e-6);
    }
}

TEST_CASE("kernel gradient factor equals (dW/dr)/r from a central difference") {
    const double h = 2.0;
    for (KernelType k : kAll) {
        for (double q : {0.1, 0.5, 0.83, 1.0, 1.3, 1.7, 1.95}) {
            const double r = q * h, e = 1e-6 * h;
            const double dwdr = (evaluateKernel(k, r + e, h).w - evaluateKernel(k, r - e, h).w) / (2 * e);
            INFO(kernelName(k), " q=", q);
            // Central difference error O(e^2 W''') ~ 1e-12 relative; 1e-6 allows round-off in the difference.
            CHECK(evaluateKernel(k, r, h).grad_factor * r == rel(dwdr, 1e-6));
        }
    }
}

TEST_CASE("kernel gradient sums to zero on a lattice and its first moment converges to the identity") {
    // On a square lattice of spacing d: sum_b V_b grad_a W_ab = 0 by symmetry (the pair antisymmetry
    // grad_a W_ab = -grad_b W_ba holds by construction: W depends on |r_ab| only), and the first moment
    // M_xx = sum_b V_b (x_b - x_a) dW_ab/dx_a tends to the integral of W = 1
    // as h/d grows (integration by parts, the SPH gradient consistency condition). At the seed's
    // h = 1.2 d the lattice sum misses it by up to 8 % (quartic 0.921, cubic 0.991, Wendland 0.964, measured);
    // at h = 3 d it is within 0.3 %: the test asserts that convergence, not a tuned number.
    const double d = 1.0;
    for (KernelType k : kAll) {
        double err_prev = 1e9;
        for (double ratio : {1.2, 3.0}) {
            const double h = ratio * d;
            double gx = 0, gy = 0, mxx = 0, mxy = 0;
            for (int i = -8; i <= 8; ++i)
                for (int j = -8; j <= 8; ++j) {
                    if (i == 0 && j == 0) continue;
                    const double xb = i * d, yb = j * d;
                    const double rab_x = -xb, rab_y = -yb;  // r_a - r_b with a at the origin
                    const double g = evaluateKernel(k, std::hypot(xb, yb), h).grad_factor;
                    const double grad_ax = g * rab_x, grad_ay = g * rab_y;
                    gx += d * d * grad_ax;
                    gy += d * d * grad_ay;
                    mxx += d * d * xb * grad_ax;
                    mxy += d * d * xb * grad_ay;
                }
            INFO(kernelName(k), " h/d=", ratio);
            CHECK(std::abs(gx) < 1e-12);
            CHECK(std::abs(gy) < 1e-12);
            CHECK(std::abs(mxy) < 1e-12);
            const double err = std::abs(mxx - 1.0);
            CHECK(err < (ratio < 2 ? 0.1 : 0.003));
            CHECK(err < err_prev);
            err_prev = err;
        }
    }
}
