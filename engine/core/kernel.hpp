#pragma once
// 2-D SPH smoothing kernels, all with support radius 2h (MODEL §2.8).
// W has unit m^-2 (2-D); grad_factor = (dW/dr)/r has unit m^-4, so grad_a W_ab = grad_factor * r_ab.
#include <numbers>
#include <string>
#include <string_view>

#include "engine/core/simd4.hpp"

namespace cellsim {

enum class KernelType { Quartic, CubicSpline, WendlandC2 };

KernelType kernelFromName(std::string_view name);  // "quartic", "cubic_spline", "wendland_c2"
const char* kernelName(KernelType k);

struct KernelValue {
    double w;            // W(r, h) [m^-2]
    double grad_factor;  // (dW/dr) / r [m^-4]
};

// Liu, Liu & Lam (2003) "new quartic" kernel, alpha_2 = 15/(7 pi h^2) (MODEL §2.8).
inline KernelValue quarticKernel(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return {0.0, 0.0};
    const double a = 15.0 / (7.0 * std::numbers::pi * h * h);
    const double w = a * (2.0 / 3.0 - 9.0 / 8.0 * q * q + 19.0 / 24.0 * q * q * q - 5.0 / 32.0 * q * q * q * q);
    // dW/dr = (a/h)(-9/4 q + 19/8 q^2 - 5/8 q^3); divided by r = q h the q cancels (finite at r = 0).
    const double g = a / (h * h) * (-9.0 / 4.0 + 19.0 / 8.0 * q - 5.0 / 8.0 * q * q);
    return {w, g};
}

// Monaghan & Lattanzio cubic B-spline, alpha_2 = 10/(7 pi h^2).
inline KernelValue cubicSplineKernel(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return {0.0, 0.0};
    const double a = 10.0 / (7.0 * std::numbers::pi * h * h);
    if (q < 1.0) return {a * (1.0 - 1.5 * q * q + 0.75 * q * q * q), a / (h * h) * (-3.0 + 2.25 * q)};
    const double t = 2.0 - q;
    return {a * 0.25 * t * t * t, a / (h * h) * (-0.75 * t * t / q)};
}

// Wendland C2 in 2-D with support 2h, alpha_2 = 7/(4 pi h^2).
inline KernelValue wendlandC2Kernel(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return {0.0, 0.0};
    const double a = 7.0 / (4.0 * std::numbers::pi * h * h);
    const double t = 1.0 - 0.5 * q;
    const double t3 = t * t * t;
    return {a * t3 * t * (2.0 * q + 1.0), a / (h * h) * (-5.0 * t3)};
}

// The same kernels with the h-dependent constants computed once, for the per-pair loop of every step
// (a division per pair costs as much as the polynomial).
class KernelEvaluator {
public:
    KernelEvaluator(KernelType k, double h) : type_(k), inv_h_(1.0 / h) {
        const double norm = k == KernelType::Quartic       ? 15.0 / (7.0 * std::numbers::pi)
                            : k == KernelType::CubicSpline ? 10.0 / (7.0 * std::numbers::pi)
                                                           : 7.0 / (4.0 * std::numbers::pi);
        a_w_ = norm * inv_h_ * inv_h_;
        a_g_ = a_w_ * inv_h_ * inv_h_;
    }
    KernelValue operator()(double r) const {
        switch (type_) {
        case KernelType::CubicSpline: return evaluate<KernelType::CubicSpline>(r);
        case KernelType::WendlandC2: return evaluate<KernelType::WendlandC2>(r);
        case KernelType::Quartic: break;
        }
        return evaluate<KernelType::Quartic>(r);
    }
    template <KernelType K>
    KernelValue evaluate(double r) const {
        const double q = r * inv_h_;
        if (q >= 2.0) return {0.0, 0.0};
        double w = 0;
        switch (K) {
        case KernelType::CubicSpline:
            if (q < 1.0) w = a_w_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
            else {
                const double t = 2.0 - q;
                w = a_w_ * 0.25 * t * t * t;
            }
            break;
        case KernelType::WendlandC2: {
            const double t = 1.0 - 0.5 * q, t3 = t * t * t;
            w = a_w_ * t3 * t * (2.0 * q + 1.0);
            break;
        }
        case KernelType::Quartic:
            w = a_w_ * (2.0 / 3.0 - 9.0 / 8.0 * q * q + 19.0 / 24.0 * q * q * q - 5.0 / 32.0 * q * q * q * q);
            break;
        }
        return {w, gradFactor<K>(r, r * r)};
    }

    // (dW/dr)/r [m^-4] at r = sqrt(r2) < 2h (the caller applies the support), for one distance (T = double) or
    // four (T = simd::f64x4, engine/simd4.hpp): one formula for both. The quartic takes its q^2 from r2, so only
    // one multiply-add waits for the square root.
    template <KernelType K, class T>
    T gradFactor(T r, T r2) const {
        const T q = r * inv_h_;
        switch (K) {
        case KernelType::CubicSpline: {
            // Both pieces are computed for four lanes; the outer one divides by q, inf at q = 0, never chosen.
            const T t = 2.0 - q;
            return simd::select(q < 1.0, a_g_ * (-3.0 + 2.25 * q), a_g_ * (-0.75 * t * t / q));
        }
        case KernelType::WendlandC2: {
            const T t = 1.0 - 0.5 * q;
            return a_g_ * (-5.0 * (t * t * t));
        }
        case KernelType::Quartic: break;
        }
        return a_g_ * ((-9.0 / 4.0 - 5.0 / 8.0 * (r2 * (inv_h_ * inv_h_))) + 19.0 / 8.0 * q);
    }

private:
    KernelType type_;
    double inv_h_, a_w_, a_g_;
};

inline KernelValue evaluateKernel(KernelType k, double r, double h) {
    switch (k) {
    case KernelType::CubicSpline: return cubicSplineKernel(r, h);
    case KernelType::WendlandC2: return wendlandC2Kernel(r, h);
    case KernelType::Quartic: break;
    }
    return quarticKernel(r, h);
}

}  // namespace cellsim
