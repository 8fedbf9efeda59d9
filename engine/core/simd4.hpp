#pragma once
// Four doubles in one register (AVX ymm; the compiler splits them into SSE pairs or scalars on other targets):
// the fused fluid pair pass evaluates one particle against a block of four (engine/step/fluid_pair_pass.cpp).
// GCC/Clang vector extensions, not intrinsics, so the physics formulas are written once for double and for
// four doubles (the arithmetic operators and mixing with a scalar are element-wise, IEEE, no fast-math).
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace cellsim::simd {

typedef double f64x4 __attribute__((vector_size(32)));
typedef std::int64_t i64x4 __attribute__((vector_size(32)));  // lane masks: all ones (true) or zero

inline f64x4 load(const double* p) {
    f64x4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void store(double* p, f64x4 v) { std::memcpy(p, &v, sizeof v); }
inline f64x4 splat(double s) { return f64x4{s, s, s, s}; }

inline f64x4 sqrt(f64x4 v) {
#if defined(__AVX__)
    return reinterpret_cast<f64x4>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
#else
    return f64x4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

// Lane-wise choice; both sides are computed, so a discarded one may be inf (never read).
inline f64x4 select(i64x4 mask, f64x4 a, f64x4 b) {
    return reinterpret_cast<f64x4>((reinterpret_cast<i64x4>(a) & mask) | (reinterpret_cast<i64x4>(b) & ~mask));
}
inline double select(bool mask, double a, double b) { return mask ? a : b; }

// Lanes where mask is false become +0.0 exactly.
inline f64x4 keep(i64x4 mask, f64x4 a) { return reinterpret_cast<f64x4>(reinterpret_cast<i64x4>(a) & mask); }

// Sum of the four lanes in a fixed order, (0 + 1) + (2 + 3).
inline double sum(f64x4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }
inline std::int64_t sum(i64x4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }

}  // namespace cellsim::simd
