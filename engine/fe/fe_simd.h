// Runtime dispatch of the engine's hot kernels (element kernel, scatter, block factorisation and
// solve): GCC/Clang function multi-versioning compiles each marked function three times, for
// x86-64-v4 (AVX-512: 32 vector registers, embedded broadcasts), x86-64-v3 (AVX2, FMA) and the
// baseline, and picks one at load time (ifunc). The build stays portable; on this project's
// machines the kernels run with 4-wide vectors and fused multiply-adds. (The block
// factorisation also has an explicit AVX-512 path, block_ldlt.cpp.)
// Define SPINELAB_NO_TARGET_CLONES to compile the baseline only.
#pragma once

#if defined(__x86_64__) && defined(__ELF__) && defined(__has_attribute) &&                         \
    !defined(SPINELAB_NO_TARGET_CLONES)
#if __has_attribute(target_clones)
#define SPINE_FE_HOT __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#endif
#ifndef SPINE_FE_HOT
#define SPINE_FE_HOT
#endif

/// Forces a kernel helper into its (multi-versioned) caller, so that it is compiled for the
/// caller's target.
#if defined(__GNUC__)
#define SPINE_FE_INLINE __attribute__((always_inline)) inline
#else
#define SPINE_FE_INLINE inline
#endif

#if defined(__GNUC__)
// 4-wide and 2-wide double vectors (GCC/Clang vector extensions): AVX registers in the x86-64-v3
// clones, SSE pairs in the baseline ones. Loads and stores through the aligned(8) types are
// unaligned. A 6-row matrix column is a V4 (rows 0-3) and a V2 (rows 4-5); a 3-vector is a V4
// with a zero last lane.
// The helpers are always inlined into their (multi-versioned) callers, so the ABI of passing a
// 32-byte vector to or from a baseline-target function (-Wpsabi) never matters.
#pragma GCC diagnostic ignored "-Wpsabi"
namespace spine::engine::simd {
typedef double V4 __attribute__((vector_size(32), aligned(8)));
typedef double V2 __attribute__((vector_size(16), aligned(8)));
/// The same 4-wide vector with its natural alignment (a value type: template argument, struct
/// member); loads and stores go through V4.
typedef double D4 __attribute__((vector_size(32)));

SPINE_FE_INLINE V4 load4(const double* p) {
    return *reinterpret_cast<const V4*>(p);
}
SPINE_FE_INLINE V2 load2(const double* p) {
    return *reinterpret_cast<const V2*>(p);
}
SPINE_FE_INLINE void store4(double* p, V4 v) {
    *reinterpret_cast<V4*>(p) = v;
}
SPINE_FE_INLINE void store2(double* p, V2 v) {
    *reinterpret_cast<V2*>(p) = v;
}
} // namespace spine::engine::simd
#endif

#include <cstddef>

namespace spine::engine::simd {
/// x[0..n) = 0 and dst[0..n) = src[0..n) as explicit vector loops (not memset/memcpy calls, whose
/// rep-string instructions valgrind counts byte by byte).
void zero(double* x, std::size_t n);
void copy(double* dst, const double* src, std::size_t n);
} // namespace spine::engine::simd
