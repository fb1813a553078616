#include "engine/fe/block_ldlt.h"

#include "engine/fe/fe_model.h"
#include "engine/fe/fe_simd.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

// The AVX-512 path (GCC: #pragma GCC target regions; other compilers use the generic kernels).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) &&                             \
    !defined(SPINELAB_NO_TARGET_CLONES)
#define SPINE_FE_AVX512_PATH 1
#include <immintrin.h>
#endif

namespace spine::engine {
namespace {

using Matrix6d = BlockLdlt::Matrix6d;
using Vector6d = BlockLdlt::Vector6d;

// The kernels below work on local copies (no aliasing, fully unrolled: everything stays in
// registers) and are inlined into the multi-versioned callers (fe_simd.h).

// In-place L D L^T of the lower triangle of a column-major 6x6 block: the strict lower part
// receives the unit lower L, the diagonal D; dinv = 1/D. False if a pivot is zero or not finite.
SPINE_FE_INLINE bool ldl6(double* __restrict A, double* __restrict dinv) {
    double a[6][6]; // a[column][row], lower part
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
        for (int i = j; i < 6; ++i) {
            a[j][i] = A[6 * j + i];
        }
    }
    // Left-looking with the unscaled columns u(i, k) = L(i, k) d_k kept beside L: a column needs
    // no product with the previous pivots' D, and its division runs beside the next column.
    double d[6];
    double inv[6];
    double u[6][6]; // u[column][row], rows below the diagonal
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        double dj = a[j][j];
#pragma GCC unroll 6
        for (int k = 0; k < j; ++k) {
            dj -= u[k][j] * a[k][j]; // u(j, k) L(j, k)
        }
        d[j] = dj;
        inv[j] = 1.0 / dj;
        a[j][j] = dj;
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            double v = a[j][i];
#pragma GCC unroll 6
            for (int k = 0; k < j; ++k) {
                v -= u[k][i] * a[k][j]; // u(i, k) L(j, k)
            }
            u[j][i] = v;
        }
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            a[j][i] = u[j][i] * inv[j];
        }
    }
    double check = 0; // finite iff every pivot is finite and non-zero (1/0 = inf)
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        dinv[j] = inv[j];
        check += inv[j] * 0.0 + d[j] * 0.0;
#pragma GCC unroll 6
        for (int i = j; i < 6; ++i) {
            A[6 * j + i] = a[j][i];
        }
    }
    return check == 0.0;
}

using simd::D4;
using simd::load2;
using simd::load4;
using simd::store2;
using simd::store4;
using simd::V2;
using simd::V4;

// V = A L^-T in place (A: 6x6 column-major off-diagonal block; L: unit lower of a factored
// pivot block): column j of V is A(:, j) - sum_{m < j} L(j, m) V(:, m). T = V D^-1 (scaled copy).
SPINE_FE_INLINE void rightSolveLt(const double* __restrict L, const double* __restrict dinv,
                                  double* __restrict A, double* __restrict T) {
    V4 h[6];
    V2 l2[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        h[j] = load4(A + 6 * j);
        l2[j] = load2(A + 6 * j + 4);
#pragma GCC unroll 6
        for (int m = 0; m < j; ++m) {
            const double l = L[6 * m + j];
            h[j] -= l * h[m];
            l2[j] -= l * l2[m];
        }
        store4(A + 6 * j, h[j]);
        store2(A + 6 * j + 4, l2[j]);
        const double dj = dinv[j];
        store4(T + 6 * j, dj * h[j]);
        store2(T + 6 * j + 4, dj * l2[j]);
    }
}

// T -= X Y^T (6x6 column-major).
SPINE_FE_INLINE void subXYt(const double* __restrict X, const double* __restrict Y,
                            double* __restrict T) {
    V4 xh[6];
    V2 xl[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        xh[j] = load4(X + 6 * j);
        xl[j] = load2(X + 6 * j + 4);
    }
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) {
        V4 ah = load4(T + 6 * c);
        V2 al = load2(T + 6 * c + 4);
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            const double y = Y[6 * j + c];
            ah -= y * xh[j];
            al -= y * xl[j];
        }
        store4(T + 6 * c, ah);
        store2(T + 6 * c + 4, al);
    }
}

// The lower triangle of T -= X Y^T (a diagonal block: symmetric update, only its lower part is
// read). Columns 0-1: rows 0-5; columns 2-3: rows 2-5; columns 4-5: rows 4-5 (a few upper
// entries are computed too, harmlessly).
SPINE_FE_INLINE void subXYtLower(const double* __restrict X, const double* __restrict Y,
                                 double* __restrict T) {
#pragma GCC unroll 2
    for (int c = 0; c < 2; ++c) {
        V4 ah = load4(T + 6 * c);
        V2 al = load2(T + 6 * c + 4);
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            const double y = Y[6 * j + c];
            ah -= y * load4(X + 6 * j);
            al -= y * load2(X + 6 * j + 4);
        }
        store4(T + 6 * c, ah);
        store2(T + 6 * c + 4, al);
    }
#pragma GCC unroll 2
    for (int c = 2; c < 4; ++c) {
        V4 a = load4(T + 6 * c + 2);
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            a -= Y[6 * j + c] * load4(X + 6 * j + 2);
        }
        store4(T + 6 * c + 2, a);
    }
#pragma GCC unroll 2
    for (int c = 4; c < 6; ++c) {
        V2 a = load2(T + 6 * c + 4);
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            a -= Y[6 * j + c] * load2(X + 6 * j + 4);
        }
        store2(T + 6 * c + 4, a);
    }
}

// Forward step of the solve at one node: x_i <- D^-1 L^-1 x_i.
SPINE_FE_INLINE void forwardPivot(const double* __restrict L, const double* __restrict dinv,
                                  double* __restrict xi) {
    double z[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        z[j] = xi[j];
    }
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            z[i] -= L[6 * j + i] * z[j];
        }
    }
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        xi[j] = z[j] * dinv[j];
    }
}

// x_a -= V u (6x6 column-major V).
SPINE_FE_INLINE void subVu(const double* __restrict V, const double* __restrict u,
                           double* __restrict xa) {
    V4 ah = load4(xa);
    V2 al = load2(xa + 4);
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        const double uj = u[j];
        ah -= uj * load4(V + 6 * j);
        al -= uj * load2(V + 6 * j + 4);
    }
    store4(xa, ah);
    store2(xa + 4, al);
}

// t += V^T x (6x6 column-major V): six dot products of the columns with x, summed pairwise in
// vector registers.
SPINE_FE_INLINE void addVtx(const double* __restrict V, const double* __restrict xa,
                            double* __restrict t) {
    const V4 xh = load4(xa);
    const V2 xl = load2(xa + 4);
    D4 p[6];
    V2 q[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        p[j] = xh * load4(V + 6 * j);
        q[j] = xl * load2(V + 6 * j + 4);
    }
    typedef long long V4i __attribute__((vector_size(32)));
    typedef long long V2i __attribute__((vector_size(16)));
    // Columns 0-3: {p0 p1 p2 p3} lane sums; columns 4-5 below.
    const D4 h01 = __builtin_shuffle(p[0], p[1], V4i{0, 4, 2, 6}) +
                   __builtin_shuffle(p[0], p[1], V4i{1, 5, 3, 7});
    const D4 h23 = __builtin_shuffle(p[2], p[3], V4i{0, 4, 2, 6}) +
                   __builtin_shuffle(p[2], p[3], V4i{1, 5, 3, 7});
    const D4 h45 = __builtin_shuffle(p[4], p[5], V4i{0, 4, 2, 6}) +
                   __builtin_shuffle(p[4], p[5], V4i{1, 5, 3, 7});
    const D4 s03 =
        __builtin_shuffle(h01, h23, V4i{0, 1, 4, 5}) + __builtin_shuffle(h01, h23, V4i{2, 3, 6, 7});
    const V2 q01 =
        __builtin_shuffle(q[0], q[1], V2i{0, 2}) + __builtin_shuffle(q[0], q[1], V2i{1, 3});
    const V2 q23 =
        __builtin_shuffle(q[2], q[3], V2i{0, 2}) + __builtin_shuffle(q[2], q[3], V2i{1, 3});
    const V2 q45 =
        __builtin_shuffle(q[4], q[5], V2i{0, 2}) + __builtin_shuffle(q[4], q[5], V2i{1, 3});
    const D4 q03 = {q01[0], q01[1], q23[0], q23[1]};
    const D4 t03 = s03 + q03;
    t[0] += t03[0];
    t[1] += t03[1];
    t[2] += t03[2];
    t[3] += t03[3];
    t[4] += (h45[0] + h45[2]) + q45[0];
    t[5] += (h45[1] + h45[3]) + q45[1];
}

// Backward step at one node: x_i <- L^-T (x_i - D^-1 t).
SPINE_FE_INLINE void backwardPivot(const double* __restrict L, const double* __restrict dinv,
                                   const double* __restrict t, double* __restrict xi) {
    double y[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        y[j] = xi[j] - dinv[j] * t[j];
    }
#pragma GCC unroll 6
    for (int j = 5; j >= 0; --j) {
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            y[j] -= L[6 * j + i] * y[i];
        }
    }
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        xi[j] = y[j];
    }
}

} // namespace

namespace simd {

// (no-tree-loop-distribute-patterns: GCC would turn the loops back into memset/memcpy calls.)
__attribute__((optimize("no-tree-loop-distribute-patterns"))) SPINE_FE_HOT void
zero(double* __restrict x, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = 0.0;
    }
}

__attribute__((optimize("no-tree-loop-distribute-patterns"))) SPINE_FE_HOT void
copy(double* __restrict dst, const double* __restrict src, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        dst[i] = src[i];
    }
}

} // namespace simd

void BlockLdlt::allocate(const FeBlockStructure& s, bool nonSymmetric) {
    m_nonSymmetric = nonSymmetric;
#if defined(SPINE_FE_AVX512_PATH)
    m_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512dq");
#endif
    m_scratch.assign(static_cast<std::size_t>(2 * 48 * std::max(1, s.maxNeighbours) + 8), 0.0);
    m_blocks.assign(static_cast<std::size_t>(std::max(1, s.blockCount)), Matrix6d::Zero());
    m_upper.assign(nonSymmetric ? m_blocks.size() : 0, Matrix6d::Zero());
    m_tmp.assign(static_cast<std::size_t>(std::max(1, s.maxNeighbours)), Matrix6d::Zero());
    m_dinv.assign(static_cast<std::size_t>(std::max(1, s.positions)), Vector6d::Zero());
    allocateLanes(s);
}

void BlockLdlt::setZero() {
    simd::zero(m_blocks.front().data(), 36 * m_blocks.size());
    std::fill(m_laneInputStorage.begin(), m_laneInputStorage.end(), 0.0);
}

void BlockLdlt::scale(double factor) {
    for (Matrix6d& b : m_blocks) {
        b *= factor;
    }
    for (double& v : m_laneInputStorage) {
        v *= factor;
    }
}

void BlockLdlt::multiply(const FeBlockStructure& s, const Eigen::VectorXd& v,
                         Eigen::VectorXd& out) const {
    // v restricted to the free DOFs of each node in the system.
    auto vOf = [&](int p) {
        Vector6d x = v.segment<6>(6 * s.order[static_cast<std::size_t>(p)]);
        const int q = s.partialIndex[static_cast<std::size_t>(p)];
        if (q >= 0) {
            for (int k = 0; k < 6; ++k) {
                if (s.partialFixed[static_cast<std::size_t>(q)][static_cast<std::size_t>(k)]) {
                    x(k) = 0;
                }
            }
        }
        return x;
    };
    for (int p = 0; p < s.positions; ++p) {
        const auto i = static_cast<Eigen::Index>(6 * s.order[static_cast<std::size_t>(p)]);
        out.segment<6>(i).noalias() = assembled(p) * vOf(p);
    }
    for (int p = 0; p < s.positions; ++p) {
        const auto i = static_cast<Eigen::Index>(6 * s.order[static_cast<std::size_t>(p)]);
        const Vector6d vi = vOf(p);
        for (int k = s.nbrStart[static_cast<std::size_t>(p)];
             k < s.nbrStart[static_cast<std::size_t>(p) + 1]; ++k) {
            const int q = s.nbrPos[static_cast<std::size_t>(k)];
            const auto a = static_cast<Eigen::Index>(6 * s.order[static_cast<std::size_t>(q)]);
            const Matrix6d B = assembled(s.nbrBlock[static_cast<std::size_t>(k)]);
            out.segment<6>(a).noalias() += B * vi;
            out.segment<6>(i).noalias() += B.transpose() * vOf(q);
        }
    }
}

void BlockLdlt::mask(const FeBlockStructure& s) {
    for (std::size_t q = 0; q < s.partialNodes.size(); ++q) {
        const auto& fx = s.partialFixed[q];
        Matrix6d& D = m_blocks[static_cast<std::size_t>(s.partialNodes[q])];
        for (int k = 0; k < 6; ++k) {
            if (fx[static_cast<std::size_t>(k)]) {
                D.row(k).setZero();
                D.col(k).setZero();
                D(k, k) = 1.0;
            }
        }
        for (int m = s.maskStart[q]; m < s.maskStart[q + 1]; ++m) {
            Matrix6d& B =
                m_blocks[static_cast<std::size_t>(s.maskBlock[static_cast<std::size_t>(m)])];
            const bool row = s.maskRow[static_cast<std::size_t>(m)] != 0;
            for (int k = 0; k < 6; ++k) {
                if (fx[static_cast<std::size_t>(k)]) {
                    if (row) {
                        B.row(k).setZero();
                    } else {
                        B.col(k).setZero();
                    }
                }
            }
        }
    }
}

bool BlockLdlt::factorize(const FeBlockStructure& s) {
    mask(s);
    if (m_nonSymmetric) {
        return factorizeGeneral(s);
    }
    if (s.lanePositions > 0 && !factorizeLanes(s, nullptr)) {
        return false;
    }
    return m_avx512 ? factorizeSymmetricAvx512(s, nullptr) : factorizeSymmetric(s, nullptr);
}

bool BlockLdlt::factorizeAndSolve(const FeBlockStructure& s, Eigen::VectorXd& b) {
    mask(s);
    if (m_nonSymmetric) {
        if (!factorizeGeneral(s)) {
            return false;
        }
        solveInPlace(s, b);
        return true;
    }
    if (s.lanePositions > 0 && !factorizeLanes(s, b.data())) {
        return false;
    }
    if (!(m_avx512 ? factorizeSymmetricAvx512(s, b.data()) : factorizeSymmetric(s, b.data()))) {
        return false;
    }
    backward(s, b.data());
    return true;
}

SPINE_FE_HOT
bool BlockLdlt::factorizeSymmetric(const FeBlockStructure& s, double* x) {
    const int* order = s.order.data();
    const int* nbrStart = s.nbrStart.data();
    const int* nbrPos = s.nbrPos.data();
    const int* nbrBlock = s.nbrBlock.data();
    const int* updStart = s.updStart.data();
    const int* upd = s.upd.data();
    for (int p = s.lanePositions; p < s.positions; ++p) {
        double* D = m_blocks[static_cast<std::size_t>(p)].data();
        double* dinv = m_dinv[static_cast<std::size_t>(p)].data();
        if (!ldl6(D, dinv)) {
            return false;
        }
        const int s0 = nbrStart[p];
        const int cnt = nbrStart[p + 1] - s0;
        for (int k = 0; k < cnt; ++k) {
            rightSolveLt(D, dinv, m_blocks[static_cast<std::size_t>(nbrBlock[s0 + k])].data(),
                         m_tmp[static_cast<std::size_t>(k)].data());
        }
        if (x != nullptr) { // the forward substitution of this node, while its blocks are hot
            double* xi = x + 6 * order[p];
            forwardPivot(D, dinv, xi);
            for (int k = 0; k < cnt; ++k) {
                subVu(m_blocks[static_cast<std::size_t>(nbrBlock[s0 + k])].data(), xi,
                      x + 6 * order[nbrPos[s0 + k]]);
            }
        }
        for (int u = updStart[p]; u < updStart[p + 1]; u += 3) {
            const int ka = upd[u];
            const int kb = upd[u + 1];
            const int target = upd[u + 2];
            const double* Va = m_blocks[static_cast<std::size_t>(nbrBlock[s0 + ka])].data();
            const double* Tb = m_tmp[static_cast<std::size_t>(kb)].data();
            double* T = m_blocks[static_cast<std::size_t>(target)].data();
            if (ka == kb) {
                subXYtLower(Va, Tb, T);
            } else {
                subXYt(Va, Tb, T);
            }
        }
    }
    return true;
}

#if defined(SPINE_FE_AVX512_PATH)
// AVX-512 block kernels: a 6-row block column is one 8-wide vector (masked loads and stores of
// the blocks; lanes 6, 7 are zero). The pivot's V and V D^-1 blocks also go to 8-row scratch
// blocks (unmasked stores, so that the loads that follow are forwarded), from which the Schur
// updates and the forward substitution read them. Same operations in the same order as the
// generic kernels (fused multiply-adds): the results agree to round-off.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq,avx2,fma,bmi,bmi2,lzcnt,popcnt")
#pragma GCC diagnostic push
// GCC 12 warns inside its own intrinsics (_mm256_undefined_pd) when they are inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace {

constexpr __mmask8 kRows6 = 0x3F;

inline __m512d loadColumn(const double* p) {
    const __m512d lo = _mm512_insertf64x4(_mm512_setzero_pd(), _mm256_loadu_pd(p), 0);
    return _mm512_insertf64x2(lo, _mm_loadu_pd(p + 4), 2);
}
inline void storeColumn(double* p, __m512d v) {
    _mm256_storeu_pd(p, _mm512_castpd512_pd256(v));
    _mm_storeu_pd(p + 4, _mm512_extractf64x2_pd(v, 2));
}

// V = A L^-T, stored in A (6-row columns) and in v8 (8-row columns); t8 = V D^-1 (8-row).
inline void rightSolveLt512(const double* __restrict L, const double* __restrict dinv,
                            double* __restrict A, double* __restrict v8, double* __restrict t8) {
    __m512d h[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        h[j] = loadColumn(A + 6 * j);
#pragma GCC unroll 6
        for (int m = 0; m < j; ++m) {
            h[j] = _mm512_fnmadd_pd(_mm512_set1_pd(L[6 * m + j]), h[m], h[j]);
        }
        storeColumn(A + 6 * j, h[j]);
        _mm512_store_pd(v8 + 8 * j, h[j]);
        _mm512_store_pd(t8 + 8 * j, _mm512_mul_pd(_mm512_set1_pd(dinv[j]), h[j]));
    }
}

// T -= X Y^T (T: 6x6 block; X, Y: 8-row scratch blocks). For a diagonal target only the lower
// triangle matters; the whole columns are computed (one vector each).
inline void subXYt512(const double* __restrict X, const double* __restrict Y,
                      double* __restrict T) {
    __m512d x[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        x[j] = _mm512_load_pd(X + 8 * j);
    }
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) {
        __m512d a = loadColumn(T + 6 * c);
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            a = _mm512_fnmadd_pd(_mm512_set1_pd(Y[8 * j + c]), x[j], a);
        }
        storeColumn(T + 6 * c, a);
    }
}

// x_a -= V u (V: 8-row scratch block).
inline void subVu512(const double* __restrict V, const double* __restrict u,
                     double* __restrict xa) {
    __m512d a = loadColumn(xa);
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        a = _mm512_fnmadd_pd(_mm512_set1_pd(u[j]), _mm512_load_pd(V + 8 * j), a);
    }
    storeColumn(xa, a);
}

} // namespace

bool BlockLdlt::factorizeSymmetricAvx512(const FeBlockStructure& s, double* x) {
    const int* order = s.order.data();
    const int* nbrStart = s.nbrStart.data();
    const int* nbrPos = s.nbrPos.data();
    const int* nbrBlock = s.nbrBlock.data();
    const int* updStart = s.updStart.data();
    const int* upd = s.upd.data();
    double* scratch = m_scratch.data();
    scratch += (64 - reinterpret_cast<std::uintptr_t>(scratch) % 64) % 64 / sizeof(double);
    const int stride = 48 * std::max(1, s.maxNeighbours);
    for (int p = s.lanePositions; p < s.positions; ++p) {
        double* D = m_blocks[static_cast<std::size_t>(p)].data();
        double* dinv = m_dinv[static_cast<std::size_t>(p)].data();
        if (!ldl6(D, dinv)) {
            return false;
        }
        const int s0 = nbrStart[p];
        const int cnt = nbrStart[p + 1] - s0;
        for (int k = 0; k < cnt; ++k) {
            rightSolveLt512(D, dinv, m_blocks[static_cast<std::size_t>(nbrBlock[s0 + k])].data(),
                            scratch + 48 * k, scratch + stride + 48 * k);
        }
        if (x != nullptr) { // the forward substitution of this node, while its blocks are hot
            double* xi = x + 6 * order[p];
            forwardPivot(D, dinv, xi);
            for (int k = 0; k < cnt; ++k) {
                subVu512(scratch + 48 * k, xi, x + 6 * order[nbrPos[s0 + k]]);
            }
        }
        for (int u = updStart[p]; u < updStart[p + 1]; u += 3) {
            subXYt512(scratch + 48 * upd[u], scratch + stride + 48 * upd[u + 1],
                      m_blocks[static_cast<std::size_t>(upd[u + 2])].data());
        }
    }
    return true;
}
#pragma GCC diagnostic pop
#pragma GCC pop_options
#else
bool BlockLdlt::factorizeSymmetricAvx512(const FeBlockStructure& s, double* x) {
    return factorizeSymmetric(s, x);
}
#endif

bool BlockLdlt::factorizeGeneral(const FeBlockStructure& s) {
    // Upper blocks (rows: the earlier node) start as the transposes of the assembled lower ones.
    for (int b = s.positions; b < s.blockCount; ++b) {
        m_upper[static_cast<std::size_t>(b)] = m_blocks[static_cast<std::size_t>(b)].transpose();
    }
    for (int p = 0; p < s.positions; ++p) {
        Matrix6d& P = m_blocks[static_cast<std::size_t>(p)];
        const Eigen::PartialPivLU<Matrix6d> lu(P);
        P = lu.inverse();
        if (!P.allFinite() || !(std::abs(lu.determinant()) > 0)) {
            return false;
        }
        const int s0 = s.nbrStart[static_cast<std::size_t>(p)];
        const int cnt = s.nbrStart[static_cast<std::size_t>(p) + 1] - s0;
        for (int k = 0; k < cnt; ++k) {
            Matrix6d& A =
                m_blocks[static_cast<std::size_t>(s.nbrBlock[static_cast<std::size_t>(s0 + k)])];
            m_tmp[static_cast<std::size_t>(k)].noalias() = A * P; // L_a = A_ai P^-1
        }
        for (int u = s.updStart[static_cast<std::size_t>(p)];
             u < s.updStart[static_cast<std::size_t>(p) + 1]; u += 3) {
            const auto ka = static_cast<std::size_t>(s.upd[static_cast<std::size_t>(u)]);
            const auto kb = static_cast<std::size_t>(s.upd[static_cast<std::size_t>(u) + 1]);
            const auto target = static_cast<std::size_t>(s.upd[static_cast<std::size_t>(u) + 2]);
            const auto ba = static_cast<std::size_t>(s.nbrBlock[static_cast<std::size_t>(s0) + ka]);
            const auto bb = static_cast<std::size_t>(s.nbrBlock[static_cast<std::size_t>(s0) + kb]);
            // (a, b) -= L_a U_b; (b, a) -= L_b U_a (upper copy of the off-diagonal target).
            if (ka == kb) {
                m_blocks[target].noalias() -= m_tmp[ka] * m_upper[bb];
            } else {
                m_blocks[target].noalias() -= m_tmp[ka] * m_upper[bb];
                m_upper[target].noalias() -= m_tmp[kb] * m_upper[ba];
            }
        }
        for (int k = 0; k < cnt; ++k) {
            m_blocks[static_cast<std::size_t>(s.nbrBlock[static_cast<std::size_t>(s0 + k)])] =
                m_tmp[static_cast<std::size_t>(k)];
        }
    }
    return true;
}

SPINE_FE_HOT
void BlockLdlt::solveInPlace(const FeBlockStructure& s, Eigen::VectorXd& b) const {
    double* x = b.data();
    const int* order = s.order.data();
    const int* nbrStart = s.nbrStart.data();
    const int* nbrPos = s.nbrPos.data();
    const int* nbrBlock = s.nbrBlock.data();
    if (m_nonSymmetric) {
        for (int p = 0; p < s.positions; ++p) {
            const Eigen::Map<const Vector6d> xi(x + 6 * order[p]);
            for (int k = nbrStart[p]; k < nbrStart[p + 1]; ++k) {
                Eigen::Map<Vector6d> xa(x + 6 * order[nbrPos[k]]);
                xa.noalias() -= m_blocks[static_cast<std::size_t>(nbrBlock[k])] * xi;
            }
        }
        for (int p = s.positions; p-- > 0;) {
            Eigen::Map<Vector6d> xi(x + 6 * order[p]);
            Vector6d t = xi;
            for (int k = nbrStart[p]; k < nbrStart[p + 1]; ++k) {
                const Eigen::Map<const Vector6d> xa(x + 6 * order[nbrPos[k]]);
                t.noalias() -= m_upper[static_cast<std::size_t>(nbrBlock[k])] * xa;
            }
            xi.noalias() = m_blocks[static_cast<std::size_t>(p)] * t;
        }
        return;
    }
    if (s.lanePositions > 0) {
        forwardLanes(s, x);
    }
    for (int p = s.lanePositions; p < s.positions; ++p) {
        double* xi = x + 6 * order[p];
        forwardPivot(m_blocks[static_cast<std::size_t>(p)].data(),
                     m_dinv[static_cast<std::size_t>(p)].data(), xi);
        // x_a -= V_a u (V_a = L_a D).
        for (int k = nbrStart[p]; k < nbrStart[p + 1]; ++k) {
            subVu(m_blocks[static_cast<std::size_t>(nbrBlock[k])].data(), xi,
                  x + 6 * order[nbrPos[k]]);
        }
    }
    backward(s, x);
}

SPINE_FE_HOT
void BlockLdlt::backward(const FeBlockStructure& s, double* x) const {
    const int* order = s.order.data();
    const int* nbrStart = s.nbrStart.data();
    const int* nbrPos = s.nbrPos.data();
    const int* nbrBlock = s.nbrBlock.data();
    for (int p = s.positions; p-- > s.lanePositions;) {
        // x_i = L^-T (u_i - D^-1 sum_a V_a^T x_a).
        double t[6] = {0, 0, 0, 0, 0, 0};
        for (int k = nbrStart[p]; k < nbrStart[p + 1]; ++k) {
            addVtx(m_blocks[static_cast<std::size_t>(nbrBlock[k])].data(), x + 6 * order[nbrPos[k]],
                   t);
        }
        backwardPivot(m_blocks[static_cast<std::size_t>(p)].data(),
                      m_dinv[static_cast<std::size_t>(p)].data(), t, x + 6 * order[p]);
    }
    if (s.lanePositions > 0) {
        backwardLanes(s, x);
    }
}

} // namespace spine::engine
