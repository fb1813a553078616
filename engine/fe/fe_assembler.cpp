#include "engine/fe/fe_assembler.h"

#include "engine/fe/beam_element.h"
#include "engine/fe/beam_kernel.h"
#include "engine/fe/fe_simd.h"
#include "engine/fe/so3.h"
#include "engine/fe/truss_element.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Block b += c * m at rows r0, columns c0 (column-major 6x6 storage).
SPINE_FE_INLINE void add3(double* b, int r0, int c0, double c, const Matrix3d& m) {
    for (int j = 0; j < 3; ++j) {
        double* col = b + 6 * (c0 + j) + r0;
        col[0] += c * m(0, j);
        col[1] += c * m(1, j);
        col[2] += c * m(2, j);
    }
}

using simd::D4;
using simd::load2;
using simd::load4;
using simd::store2;
using simd::store4;
using simd::V2;
using simd::V4;

// col[0..5] += [a0 a1 a2 b0 b1 b2] (two padded 3-blocks into one 6-row column); = if First.
template <bool First>
SPINE_FE_INLINE void addColumn(double* col, V4 a, V4 b) {
#if defined(__clang__)
    const V4 lo = __builtin_shufflevector(a, b, 0, 1, 2, 4);
#else
    typedef long long V4i __attribute__((vector_size(32)));
    const V4 lo = __builtin_shuffle(a, b, V4i{0, 1, 2, 4});
#endif
    const V2 hi = {b[1], b[2]};
    if constexpr (First) {
        store4(col, lo);
        store2(col + 4, hi);
    } else {
        store4(col, load4(col) + lo);
        store2(col + 4, load2(col + 4) + hi);
    }
}

// The six columns of one node block: column j from (a[j], b[j]) for j < 3 and from (a[j], b[j])
// of the rotation columns; stores on a first write, else adds.
SPINE_FE_INLINE void addBlockColumns(double* blk, bool first, const V4 (&a)[6], const V4 (&b)[6]) {
    if (first) {
        for (int j = 0; j < 6; ++j) {
            addColumn<true>(blk + 6 * j, a[j], b[j]);
        }
    } else {
        for (int j = 0; j < 6; ++j) {
            addColumn<false>(blk + 6 * j, a[j], b[j]);
        }
    }
}

// Scatters cK times the tangent of an element without offsets straight from the chord tangent's
// padded columns: with d = x2 - x1 the node blocks are [Hdd -Hd1; -H1d H11] (end 0),
// [Hdd Hd2; H2d H22] (end 1) and [-Hdd Hd1; -H2d H21] (rows end 1, columns end 0).
SPINE_FE_INLINE void scatterChord(const BeamChordTangent& H, const FeElementBlocks& eb, double cK,
                                  BlockLdlt& K) {
    const auto& c = H.c;
    const double m = -cK;
    V4 a[6], b[6];
    if (eb.diag0 >= 0) {
        for (int j = 0; j < 3; ++j) {
            a[j] = cK * load4(c[j][0]);
            b[j] = m * load4(c[j][1]);
            a[3 + j] = m * load4(c[3 + j][0]);
            b[3 + j] = cK * load4(c[3 + j][1]);
        }
        addBlockColumns(K.block(eb.diag0), eb.first0, a, b);
    }
    if (eb.diag1 >= 0) {
        for (int j = 0; j < 3; ++j) {
            a[j] = cK * load4(c[j][0]);
            b[j] = cK * load4(c[j][2]);
            a[3 + j] = cK * load4(c[6 + j][0]);
            b[3 + j] = cK * load4(c[6 + j][2]);
        }
        addBlockColumns(K.block(eb.diag1), eb.first1, a, b);
    }
    if (eb.off >= 0) {
        if (eb.offRowsEnd1) {
            for (int j = 0; j < 3; ++j) {
                a[j] = m * load4(c[j][0]);
                b[j] = m * load4(c[j][2]);
                a[3 + j] = cK * load4(c[3 + j][0]);
                b[3 + j] = cK * load4(c[3 + j][2]);
            }
        } else {
            for (int j = 0; j < 3; ++j) {
                a[j] = m * load4(c[j][0]);
                b[j] = cK * load4(c[j][1]);
                a[3 + j] = m * load4(c[6 + j][0]);
                b[3 + j] = cK * load4(c[6 + j][1]);
            }
        }
        addBlockColumns(K.block(eb.off), eb.firstOff, a, b);
    }
}

// Node-local 3x3 block (rows r0, columns c0) of node `node`'s diagonal block. A pivot of an
// assembled lane group whose node block is unused (FeBlockStructure::laneDiagTerms: nothing but
// the group's beams and masses there at compile; a load the state attaches to it) takes the
// terms in its lane input (entry e at 8 e), which the factorisation reads.
SPINE_FE_INLINE void addNodeBlock(const FeModel& model, BlockLdlt& K, int node, int r0, int c0,
                                  double c, const Matrix3d& m) {
    const FeBlockStructure& bs = model.blocks;
    const int p = bs.position[static_cast<std::size_t>(node)];
    if (p < 0) {
        return;
    }
    if (p < bs.lanePositions && !bs.laneDiagTerms[static_cast<std::size_t>(p)]) {
        const int li = K.laneInputIndex(p);
        if (li >= 0) {
            double* b = K.laneInput() + li;
            for (int j = 0; j < 3; ++j) {
                for (int i = 0; i < 3; ++i) {
                    b[8 * (6 * (c0 + j) + r0 + i)] += c * m(i, j);
                }
            }
            return;
        }
    }
    add3(K.block(p), r0, c0, c, m);
}

// True if the slot's node is one of the model's (a detached slot, node -1, acts nowhere).
SPINE_FE_INLINE bool attached(const FeModel& model, int node) {
    return static_cast<unsigned>(node) < static_cast<unsigned>(model.X0.size());
}

inline Matrix3d rotatedTriad(const Matrix3d& R, const Matrix3d& Q, bool identity) {
    if (identity) {
        return R;
    }
    return R * Q;
}

} // namespace

Vector3d FeAssembler::pointOf(const FeModel&, const FeState& state, const FeEnd& end) {
    return state.x[static_cast<std::size_t>(end.node)] +
           state.R[static_cast<std::size_t>(end.node)] * end.offset;
}

namespace {

void zeroDoubles(double* x, std::size_t n) {
    simd::zero(x, n);
}

void copyDoubles(double* dst, const double* src, std::size_t n) {
    simd::copy(dst, src, n);
}

// True if every entry is finite (x * 0 is NaN for NaN and +-Inf).
SPINE_FE_HOT bool allFiniteDoubles(const double* __restrict x, std::size_t n) {
    simd::D4 acc = {0, 0, 0, 0};
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        acc += simd::load4(x + i) * 0.0;
    }
    double a = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (; i < n; ++i) {
        a += x[i] * 0.0;
    }
    return a == 0.0;
}

SPINE_FE_INLINE void zeroBlock(double* b) {
    const V4 z = {0, 0, 0, 0};
#pragma GCC unroll 9
    for (int i = 0; i < 36; i += 4) {
        store4(b + i, z);
    }
}

// Equal configurations (bitwise, as doubles).
bool sameDoubles(const double* a, const double* b, std::size_t n) {
    return std::memcmp(a, b, n * sizeof(double)) == 0;
}

// 4x4 transpose: lanes of (x0, x1, x2, x3) become the rows.
SPINE_FE_INLINE void transpose4(V4& x0, V4& x1, V4& x2, V4& x3) {
#if defined(__clang__)
    const V4 t0 = __builtin_shufflevector(x0, x1, 0, 4, 2, 6);
    const V4 t1 = __builtin_shufflevector(x0, x1, 1, 5, 3, 7);
    const V4 t2 = __builtin_shufflevector(x2, x3, 0, 4, 2, 6);
    const V4 t3 = __builtin_shufflevector(x2, x3, 1, 5, 3, 7);
    x0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    x1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    x2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    x3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
#else
    typedef long long V4i __attribute__((vector_size(32)));
    const V4 t0 = __builtin_shuffle(x0, x1, V4i{0, 4, 2, 6});
    const V4 t1 = __builtin_shuffle(x0, x1, V4i{1, 5, 3, 7});
    const V4 t2 = __builtin_shuffle(x2, x3, V4i{0, 4, 2, 6});
    const V4 t3 = __builtin_shuffle(x2, x3, V4i{1, 5, 3, 7});
    x0 = __builtin_shuffle(t0, t2, V4i{0, 1, 4, 5});
    x1 = __builtin_shuffle(t1, t3, V4i{0, 1, 4, 5});
    x2 = __builtin_shuffle(t0, t2, V4i{2, 3, 6, 7});
    x3 = __builtin_shuffle(t1, t3, V4i{2, 3, 6, 7});
#endif
}

// Column j of [r]x as a padded vector. Here and in P the 4th lane is a don't-care (scatterChord
// reads lanes 0-2; no zero-extending moves: valgrind 3.19 decodes vmovq xmm, xmm only in one
// encoding).
SPINE_FE_INLINE V4 skewColumn(const Vector3d& r, int j) {
    return j == 0 ? V4{0.0, r(2), -r(1), -r(1)}
                  : (j == 1 ? V4{-r(2), 0.0, r(0), r(0)} : V4{r(1), -r(0), 0.0, -r(0)});
}

// sum_k A[k] x[k] (A: padded columns; the matrix times the vector x).
SPINE_FE_INLINE V4 combine(V4 a0, V4 a1, V4 a2, V4 x) {
    return (a0 * x[0] + a1 * x[1]) + a2 * x[2];
}

// C (padded columns) += 0.5 (f r^T + r f^T) - (f.r) I (addOffsetGeometric).
SPINE_FE_INLINE void addGeometricColumns(V4 (&C)[3], const Vector3d& f, const Vector3d& r) {
    const double fr = f.dot(r);
    const V4 fv = {f(0), f(1), f(2), f(2)};
    const V4 rv = {r(0), r(1), r(2), r(2)};
    for (int j = 0; j < 3; ++j) {
        V4 e = 0.5 * (fv * r(j) + rv * f(j));
        e[j] -= fr;
        C[j] += e;
    }
}

// An element with offset ends rho_k (world; S_k = [rho_k]x, dp_k = dx_k - S_k dth_k) has the node
// blocks of an element without offsets (scatterChord) whose chord tangent is
// P = [Hdd X1 X2; X1^T T11 T21^T; X2^T T21 T22], X1 = Hd1 + Hdd S1, X2 = Hd2 - Hdd S2,
// T11 = H11 - S1 X1 + H1d S1 + G(-gd, rho0), T22 = H22 + S2 X2 - H2d S2 + G(gd, rho1),
// T21 = H21 + H2d S1 + S2 X1 (G: the geometric term of a force at a rotating offset,
// addGeometricColumns; H is exactly symmetric: H1d = Hd1^T). P on padded columns. Truss: H = Hdd
// (the other blocks zero, their products left out).
template <bool Truss>
SPINE_FE_INLINE void offsetChordTangent(const BeamChordTangent& H, const Vector3d& rho0,
                                        const Vector3d& rho1, bool off0, bool off1,
                                        const Vector3d& gd, BeamChordTangent& P) {
    const auto& c = H.c;
    const V4 z = {0, 0, 0, 0};
    V4 dd[3], X1[3], X2[3], T11[3], T22[3], T21[3];
    for (int j = 0; j < 3; ++j) {
        dd[j] = load4(c[j][0]);
        X1[j] = Truss ? z : load4(c[3 + j][0]);
        X2[j] = Truss ? z : load4(c[6 + j][0]);
        T11[j] = Truss ? z : load4(c[3 + j][1]);
        T22[j] = Truss ? z : load4(c[6 + j][2]);
        T21[j] = Truss ? z : load4(c[3 + j][2]);
    }
    if (off0) {
        const V4 s10 = skewColumn(rho0, 0);
        const V4 s11 = skewColumn(rho0, 1);
        const V4 s12 = skewColumn(rho0, 2);
        const V4 S1[3] = {s10, s11, s12};
        for (int j = 0; j < 3; ++j) {
            X1[j] += combine(dd[0], dd[1], dd[2], S1[j]);
        }
        for (int j = 0; j < 3; ++j) {
            T11[j] -= combine(s10, s11, s12, X1[j]);
        }
        if constexpr (!Truss) {
            const V4 h1d[3] = {load4(c[0][1]), load4(c[1][1]), load4(c[2][1])};
            const V4 h2d[3] = {load4(c[0][2]), load4(c[1][2]), load4(c[2][2])};
            for (int j = 0; j < 3; ++j) {
                T11[j] += combine(h1d[0], h1d[1], h1d[2], S1[j]);
                T21[j] += combine(h2d[0], h2d[1], h2d[2], S1[j]);
            }
        }
        addGeometricColumns(T11, -gd, rho0);
    }
    if (off1) {
        const V4 s20 = skewColumn(rho1, 0);
        const V4 s21 = skewColumn(rho1, 1);
        const V4 s22 = skewColumn(rho1, 2);
        const V4 S2[3] = {s20, s21, s22};
        for (int j = 0; j < 3; ++j) {
            X2[j] -= combine(dd[0], dd[1], dd[2], S2[j]);
        }
        for (int j = 0; j < 3; ++j) {
            T22[j] += combine(s20, s21, s22, X2[j]);
        }
        if constexpr (!Truss) {
            const V4 h2d[3] = {load4(c[0][2]), load4(c[1][2]), load4(c[2][2])};
            for (int j = 0; j < 3; ++j) {
                T22[j] -= combine(h2d[0], h2d[1], h2d[2], S2[j]);
            }
        }
        addGeometricColumns(T22, gd, rho1);
        for (int j = 0; j < 3; ++j) {
            T21[j] += combine(s20, s21, s22, X1[j]);
        }
    }
    auto& o = P.c;
    for (int j = 0; j < 3; ++j) {
        store4(o[j][0], dd[j]);
        store4(o[3 + j][0], X1[j]);
        store4(o[6 + j][0], X2[j]);
        store4(o[3 + j][1], T11[j]);
        store4(o[6 + j][2], T22[j]);
        store4(o[3 + j][2], T21[j]);
    }
    V4 a0 = X1[0], a1 = X1[1], a2 = X1[2], a3 = X1[2];
    transpose4(a0, a1, a2, a3);
    store4(o[0][1], a0);
    store4(o[1][1], a1);
    store4(o[2][1], a2);
    a0 = X2[0], a1 = X2[1], a2 = X2[2], a3 = X2[2];
    transpose4(a0, a1, a2, a3);
    store4(o[0][2], a0);
    store4(o[1][2], a1);
    store4(o[2][2], a2);
    a0 = T21[0], a1 = T21[1], a2 = T21[2], a3 = T21[2];
    transpose4(a0, a1, a2, a3);
    store4(o[6][1], a0);
    store4(o[7][1], a1);
    store4(o[8][1], a2);
}

// Four beams without offsets: the chord kernel on vector lanes (beam_kernel.h), then per beam the
// forces and the scatter of its tangent.
// The tangent of four lane beams (FeLaneBeamBatch: no offsets, end 0 at the pivots of a lane
// group's step k, end 1 at those of step k + 1) straight from the kernel's lanes into the
// group's structure-of-arrays input, entry by entry (the node blocks as in scatterChord): the
// pivot blocks of step k (stored at the group's first step, else added to), their blocks with
// the next pivots and the pivot blocks of step k + 1 (stored).
SPINE_FE_INLINE void laneScatter(const kernel::BeamOut<D4>& out, const FeLaneBeamBatch& lb,
                                 double cK, BlockLdlt& K) {
    double* d0 = K.laneInput() + lb.step * BlockLdlt::kLaneInputStep + 4 * lb.half;
    double* b0 = d0 + 36 * 8;
    double* d1 = d0 + BlockLdlt::kLaneInputStep;
    const V4 w = cK * load4(lb.laneMask.data());
    const V4 mw = -w;
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        const bool force = j < 3; // a translation column
#pragma GCC unroll 6
        for (int i = 0; i < 6; ++i) {
            const bool top = i < 3;
            const int r = top ? i : i - 3;
            const int e = 8 * (6 * j + i);
            // end 0: [Hdd -Hd1; -H1d H11]; end 1: [Hdd Hd2; H2d H22]; rows end 1: [-Hdd Hd1'; ...]
            const V4 v0 = out.H[j][(top ? 0 : 3) + r] * (top == force ? w : mw);
            const V4 v1 = out.H[force ? j : j + 3][(top ? 0 : 6) + r] * w;
            const V4 vo = out.H[j][(top ? 0 : 6) + r] * (force ? mw : w);
            if (lb.firstOfRun) {
                store4(d0 + e, v0);
            } else {
                store4(d0 + e, load4(d0 + e) + v0);
            }
            store4(d1 + e, v1);
            store4(b0 + e, vo);
        }
    }
}

SPINE_FE_INLINE void assembleBeamBatch(const FeModel& model, const FeState& state,
                                       const FeBeamBatch& batch, const FeLaneBeamBatch* lane,
                                       bool tangent, double cK, double* fint, double& strain,
                                       double& forceScale2, BlockLdlt& K) {
    using kernel::Vec3;
    alignas(32) double g[15][4]; // d, t12, t13, t22, t23 by component, lane = beam
    Vector3d rho[4][2];          // world offsets of the ends (beams with offsets)
    for (int l = 0; l < 4; ++l) {
        const FeBeam& b =
            model.beams[static_cast<std::size_t>(batch.beam[static_cast<std::size_t>(l)])];
        const auto n0 = static_cast<std::size_t>(b.end[0].node);
        const auto n1 = static_cast<std::size_t>(b.end[1].node);
        const Matrix3d& R0 = state.R[n0];
        const Matrix3d& R1 = state.R[n1];
        Vector3d d = b.nodeChord0 + (state.u[n1] - state.u[n0]);
        if (b.offset[0]) {
            rho[l][0].noalias() = R0 * b.end[0].offset;
            d -= rho[l][0];
        }
        if (b.offset[1]) {
            rho[l][1].noalias() = R1 * b.end[1].offset;
            d += rho[l][1];
        }
        Vector3d t[4];
        if (b.identityQ[0]) {
            t[0] = R0.col(1);
            t[1] = R0.col(2);
        } else {
            t[0].noalias() = R0 * b.Q[0].col(1);
            t[1].noalias() = R0 * b.Q[0].col(2);
        }
        if (b.identityQ[1]) {
            t[2] = R1.col(1);
            t[3] = R1.col(2);
        } else {
            t[2].noalias() = R1 * b.Q[1].col(1);
            t[3].noalias() = R1 * b.Q[1].col(2);
        }
        for (int k = 0; k < 3; ++k) {
            g[k][l] = d(k);
            for (int m = 0; m < 4; ++m) {
                g[3 + 3 * m + k][l] = t[m](k);
            }
        }
    }
    auto vec = [&](int row) {
        return Vec3<D4>{load4(g[row]), load4(g[row + 1]), load4(g[row + 2])};
    };
    kernel::BeamIn<D4> in;
    in.L0 = load4(batch.stiffness[0].data());
    in.axial = load4(batch.stiffness[1].data());
    in.torsion = load4(batch.stiffness[2].data());
    in.y11 = load4(batch.stiffness[3].data());
    in.y12 = load4(batch.stiffness[4].data());
    in.z11 = load4(batch.stiffness[5].data());
    in.z12 = load4(batch.stiffness[6].data());
    in.d = vec(0);
    in.t12 = vec(3);
    in.t13 = vec(6);
    in.t22 = vec(9);
    in.t23 = vec(12);
    kernel::BeamOut<D4> out;
    if (tangent) {
        kernel::beam<D4, true>(in, out);
    } else {
        kernel::beam<D4, false>(in, out);
    }
    alignas(32) BeamChordTangent H[4];
    if (tangent && lane == nullptr) {
        for (int q = 0; q < 9; ++q) {
            for (int bl = 0; bl < 3; ++bl) {
                V4 x0 = out.H[q][3 * bl];
                V4 x1 = out.H[q][3 * bl + 1];
                V4 x2 = out.H[q][3 * bl + 2];
                V4 x3 = x2;
                transpose4(x0, x1, x2, x3);
                store4(H[0].c[q][bl], x0);
                store4(H[1].c[q][bl], x1);
                store4(H[2].c[q][bl], x2);
                store4(H[3].c[q][bl], x3);
            }
        }
    }
    for (int l = 0; l < batch.count; ++l) {
        const int e = batch.beam[static_cast<std::size_t>(l)];
        const FeBeam& b = model.beams[static_cast<std::size_t>(e)];
        strain += out.energy[l];
        const Vector3d gd(out.gd.x[l], out.gd.y[l], out.gd.z[l]);
        forceScale2 += gd.squaredNorm();
        Vector3d m0(out.g1.x[l], out.g1.y[l], out.g1.z[l]);
        Vector3d m1(out.g2.x[l], out.g2.y[l], out.g2.z[l]);
        const bool off0 = b.offset[0];
        const bool off1 = b.offset[1];
        if (off0) {
            m0 -= rho[l][0].cross(gd);
        }
        if (off1) {
            m1 += rho[l][1].cross(gd);
        }
        double* f0 = fint + 6 * b.end[0].node;
        double* f1 = fint + 6 * b.end[1].node;
        for (int k = 0; k < 3; ++k) {
            f0[k] -= gd(k);
            f0[3 + k] += m0(k);
            f1[k] += gd(k);
            f1[3 + k] += m1(k);
        }
        if (tangent && lane == nullptr) {
            const FeElementBlocks& eb = model.beamBlocks[static_cast<std::size_t>(e)];
            if (!off0 && !off1) {
                scatterChord(H[l], eb, cK, K);
            } else {
                alignas(32) BeamChordTangent P;
                offsetChordTangent<false>(H[l], rho[l][0], rho[l][1], off0, off1, gd, P);
                scatterChord(P, eb, cK, K);
            }
        }
    }
    if (tangent && lane != nullptr) {
        laneScatter(out, *lane, cK, K);
    }
}

// The beams and trusses: ws.fintElements, ws.energies.strain, ws.internalForceScale and, if
// tangent, the block tangent (zeroed first) scaled by cK.
SPINE_FE_HOT void assembleElements(const FeModel& model, const FeState& state, FeWorkspace& ws,
                                   bool tangent, double cK) {
    ws.elementsInFint = false;
    zeroDoubles(ws.fintElements.data(), static_cast<std::size_t>(ws.fintElements.size()));
    BlockLdlt& K = ws.blockSolver;
    if (tangent) { // the other blocks are stored into by their first writer
        for (const int b : model.zeroBlocks) {
            zeroBlock(K.block(b));
        }
    }
    double strain = 0;
    double forceScale2 = 0;
    double* fint = ws.fintElements.data();

    // Beams four at a time (one per vector lane): those without offsets first, then those with.
    if (!tangent && !model.forceBatches.empty()) {
        for (const FeBeamBatch& batch : model.forceBatches) {
            assembleBeamBatch(model, state, batch, nullptr, false, cK, fint, strain, forceScale2,
                              K);
        }
    } else {
        for (const FeBeamBatch& batch : model.beamBatches) {
            assembleBeamBatch(model, state, batch, nullptr, tangent, cK, fint, strain, forceScale2,
                              K);
        }
        // The lane groups' beams, straight into their input (in the order of the steps).
        for (const FeLaneBeamBatch& lb : model.laneBeamBatches) {
            assembleBeamBatch(model, state, lb.batch, &lb, tangent, cK, fint, strain, forceScale2,
                              K);
        }
    }
    // Trusses: chord tangent k (3x3) only.
    Matrix3d kt = Matrix3d::Zero();
    alignas(32) BeamChordTangent Hk{}; // only its columns of k are read
    alignas(32) BeamChordTangent P;
    for (std::size_t e = 0; e < model.trusses.size(); ++e) {
        const FeTruss& t = model.trusses[e];
        const auto n0 = static_cast<std::size_t>(t.end[0].node);
        const auto n1 = static_cast<std::size_t>(t.end[1].node);
        const Vector3d rho0 = state.R[n0] * t.end[0].offset;
        const Vector3d rho1 = state.R[n1] * t.end[1].offset;
        const Vector3d d = t.nodeChord0 + (state.u[n1] - state.u[n0]) + (rho1 - rho0);
        const TrussResult r = evaluateTrussChord(
            d, t.EA, t.L0, t.tensionOnly, tangent ? &kt : nullptr, t.toeStrain, t.pretension);
        if (!r.active) {
            continue; // slack
        }
        strain += r.energy;
        forceScale2 += r.force * r.force;
        const Vector3d gd = r.force * r.direction;
        const Vector3d m0 = -rho0.cross(gd);
        const Vector3d m1 = rho1.cross(gd);
        ws.fintElements.segment<3>(static_cast<Eigen::Index>(6 * n0)) -= gd;
        ws.fintElements.segment<3>(static_cast<Eigen::Index>(6 * n0 + 3)) += m0;
        ws.fintElements.segment<3>(static_cast<Eigen::Index>(6 * n1)) += gd;
        ws.fintElements.segment<3>(static_cast<Eigen::Index>(6 * n1 + 3)) += m1;
        if (tangent) {
            for (int j = 0; j < 3; ++j) {
                store4(Hk.c[j][0], V4{kt(0, j), kt(1, j), kt(2, j), kt(2, j)});
            }
            offsetChordTangent<true>(Hk, rho0, rho1, t.end[0].offset.squaredNorm() > 0,
                                     t.end[1].offset.squaredNorm() > 0, gd, P);
            scatterChord(P, model.trussBlocks[e], cK, K);
        }
    }
    ws.energies.strain = strain;
    ws.internalForceScale = std::sqrt(forceScale2);
}

// The load terms of the configuration (x, R) with the state's load inputs (FeLoadInputs): the
// spring forces (fint = fintElements + springs), the applied loads (fext) and their energies.
// Without an active spring fint is the element forces: the vectors are swapped, not copied, and
// ws.elementsInFint records where the element forces are.
void assembleLoadForces(const FeModel& model, const FeState& state, FeWorkspace& ws) {
    const auto n6 = static_cast<std::size_t>(ws.fint.size());
    bool springs = false;
    for (std::size_t s = 0; s < model.springs.size(); ++s) {
        springs =
            springs || (state.springStiffness[s] > 0 && attached(model, state.springAt[s].node));
    }
    if (!springs) {
        if (!ws.elementsInFint) {
            ws.fint.swap(ws.fintElements);
            ws.elementsInFint = true;
        }
    } else {
        if (ws.elementsInFint) {
            copyDoubles(ws.fintElements.data(), ws.fint.data(), n6);
            ws.elementsInFint = false;
        }
        copyDoubles(ws.fint.data(), ws.fintElements.data(), n6);
    }
    zeroDoubles(ws.fext.data(), static_cast<std::size_t>(ws.fext.size()));
    ws.energies.spring = 0;
    ws.energies.external = 0;
    // Virtual springs (haptic coupling): energy 1/2 k |p - y|^2.
    for (std::size_t s = 0; s < model.springs.size(); ++s) {
        const double k = state.springStiffness[s];
        const FeEnd& at = state.springAt[s];
        if (k <= 0 || !attached(model, at.node)) {
            continue;
        }
        const auto n = static_cast<std::size_t>(at.node);
        const Vector3d rho = state.R[n] * at.offset;
        const Vector3d d = state.x[n] + rho - state.springTarget[s];
        const Vector3d fs = k * d;
        ws.energies.spring += 0.5 * k * d.squaredNorm();
        ws.fint.segment<3>(static_cast<Eigen::Index>(6 * n)) += fs;
        ws.fint.segment<3>(static_cast<Eigen::Index>(6 * n + 3)) += rho.cross(fs);
    }
    const double lambda = state.loadScale;
    for (std::size_t i = 0; i < model.forces.size(); ++i) {
        const bool follower = model.forces[i].follower;
        const FeEnd& at = state.forceAt[i];
        if (!attached(model, at.node)) {
            continue;
        }
        const auto n = static_cast<std::size_t>(at.node);
        const Vector3d rho = state.R[n] * at.offset;
        const Vector3d F =
            lambda * (follower ? Vector3d(state.R[n] * state.force[i]) : state.force[i]);
        ws.fext.segment<3>(static_cast<Eigen::Index>(6 * n)) += F;
        ws.fext.segment<3>(static_cast<Eigen::Index>(6 * n + 3)) += rho.cross(F);
        if (!follower) {
            const Vector3d p0 = model.X0[n] + model.R0[n] * at.offset;
            ws.energies.external -= F.dot(state.x[n] + rho - p0);
        }
    }
    for (std::size_t i = 0; i < model.moments.size(); ++i) {
        const int node = state.momentNode[i];
        if (!attached(model, node)) {
            continue;
        }
        const auto n = static_cast<std::size_t>(node);
        const Vector3d M =
            lambda *
            (model.moments[i].follower ? Vector3d(state.R[n] * state.moment[i]) : state.moment[i]);
        ws.fext.segment<3>(static_cast<Eigen::Index>(6 * n + 3)) += M;
    }
    const Vector3d gravity = lambda * model.spec().gravity;
    if (gravity.squaredNorm() > 0) {
        for (std::size_t n = 0; n < model.X0.size(); ++n) {
            const Vector3d F = model.mass[n] * gravity;
            ws.fext.segment<3>(static_cast<Eigen::Index>(6 * n)) += F;
            ws.energies.external -= F.dot(state.x[n] - model.X0[n]);
        }
    }
}

// c * the tangent terms of the springs and of the applied loads at the configuration (x, R)
// with the load inputs `in`. In the exponential chart the tangent of the residual is the
// symmetric Hessian of the elastic energy plus -1/2 [tau]x per node (tau: the node's residual
// moment, zero at equilibrium) plus, per load, K_load = -d(fext)/d(q) - 1/2 [m_ext]x: a dead
// force at an offset gives the symmetric (F.rho) I - sym(F rho^T); a dead moment M0 gives
// -1/2 [M0]x; a follower moment M gives +1/2 [M]x; a follower force F at rho gives [F]x
// (translation-rotation) and +1/2 [rho x F]x. With these Newton converges quadratically (tests
// FollowerLoads.*, Tangent.*). Every term is on the loaded node's diagonal block.
void addLoadTangent(const FeModel& model, const std::vector<Vector3d>& x,
                    const std::vector<Matrix3d>& R, const FeLoadInputs& in, double c,
                    BlockLdlt& K) {
    for (std::size_t s = 0; s < model.springs.size(); ++s) {
        const double k = in.springStiffness[s];
        const FeEnd& at = in.springAt[s];
        if (k <= 0 || !attached(model, at.node)) {
            continue;
        }
        const auto n = static_cast<std::size_t>(at.node);
        const Vector3d rho = R[n] * at.offset;
        const Vector3d fs = k * (x[n] + rho - in.springTarget[s]);
        const Matrix3d S = skew(rho);
        const int node = at.node;
        addNodeBlock(model, K, node, 0, 0, c * k, Matrix3d::Identity());
        addNodeBlock(model, K, node, 0, 3, -c * k, S);
        addNodeBlock(model, K, node, 3, 0, c * k, S);
        const Matrix3d geo = 0.5 * (fs * rho.transpose() + rho * fs.transpose()) -
                             fs.dot(rho) * Matrix3d::Identity();
        addNodeBlock(model, K, node, 3, 3, c, Matrix3d(-k * S * S + geo));
    }
    const double lambda = in.loadScale;
    for (std::size_t i = 0; i < model.forces.size(); ++i) {
        const bool follower = model.forces[i].follower;
        const FeEnd& at = in.forceAt[i];
        if (!attached(model, at.node)) {
            continue;
        }
        const auto n = static_cast<std::size_t>(at.node);
        const Vector3d rho = R[n] * at.offset;
        const Vector3d F = lambda * (follower ? Vector3d(R[n] * in.force[i]) : in.force[i]);
        if (!follower) {
            if (rho.squaredNorm() > 0) {
                const Matrix3d geo = 0.5 * (F * rho.transpose() + rho * F.transpose()) -
                                     F.dot(rho) * Matrix3d::Identity();
                addNodeBlock(model, K, at.node, 3, 3, -c, geo);
            }
        } else {
            addNodeBlock(model, K, at.node, 0, 3, c, skew(F));
            addNodeBlock(model, K, at.node, 3, 3, 0.5 * c, skew(rho.cross(F)));
        }
    }
    for (std::size_t i = 0; i < model.moments.size(); ++i) {
        const int node = in.momentNode[i];
        if (!attached(model, node)) {
            continue;
        }
        const bool follower = model.moments[i].follower;
        const auto n = static_cast<std::size_t>(node);
        const Vector3d M = lambda * (follower ? Vector3d(R[n] * in.moment[i]) : in.moment[i]);
        addNodeBlock(model, K, node, 3, 3, (follower ? 0.5 : -0.5) * c, skew(M));
    }
}

bool finiteForces(const FeWorkspace& ws) {
    return allFiniteDoubles(ws.fint.data(), static_cast<std::size_t>(ws.fint.size())) &&
           allFiniteDoubles(ws.fext.data(), static_cast<std::size_t>(ws.fext.size()));
}

} // namespace

bool FeAssembler::assemble(const FeModel& model, const FeState& state, FeWorkspace& ws,
                           const Options& options) {
    ws.lastEvaluation.valid = false;
    const bool tangent = options.tangent;
    const double cK = options.stiffnessFactor;
    assembleElements(model, state, ws, tangent, cK);
    if (tangent && options.massFactor != 0.0) {
        addMassToTangent(model, state, options.massFactor, ws);
    }
    assembleLoadForces(model, state, ws);
    if (tangent) {
        addLoadTangent(model, state.x, state.R, state, cK, ws.blockSolver);
    }
    if (tangent && options.sparseTangent) {
        fillSparseTangent(model, ws);
    }
    return finiteForces(ws);
}

bool FeAssembler::sameAsLastEvaluation(const FeState& state, const FeWorkspace& ws) {
    const FeWorkspace::Evaluation& ev = ws.lastEvaluation;
    const std::size_t nn = state.x.size();
    return ev.valid && sameDoubles(state.u.front().data(), ev.u.front().data(), 3 * nn) &&
           sameDoubles(state.x.front().data(), ev.x.front().data(), 3 * nn) &&
           sameDoubles(state.R.front().data(), ev.R.front().data(), 9 * nn);
}

bool FeAssembler::assembleImplicit(const FeModel& model, const FeState& state, FeWorkspace& ws,
                                   double cK, double cM, bool sameConfiguration) {
    FeWorkspace::Evaluation& ev = ws.lastEvaluation;
    const bool reuse = sameConfiguration && ev.cK == cK && ev.cM == cM;
    ev.valid = false;
    if (reuse) {
        ws.energies.strain = ev.strain;
        ws.internalForceScale = ev.forceScale;
        // The load terms depend on the configuration (the record's) and the load inputs: if
        // those are the record's too, fint, fext, their energies and the blocks (elements,
        // mass, load terms) are the record's, as left in the workspace.
        if (state.sameLoads(ev.loads)) {
            return true;
        }
        // The blocks hold the last evaluation's tangent (elements, mass, old load terms; its
        // configuration is state's).
        addLoadTangent(model, state.x, state.R, ev.loads, -cK, ws.blockSolver);
    } else {
        assembleElements(model, state, ws, true, cK);
        addMassToTangent(model, state, cM, ws);
    }
    assembleLoadForces(model, state, ws);
    addLoadTangent(model, state.x, state.R, state, cK, ws.blockSolver);
    // No separate finiteness pass: every entry of fint and fext enters the integrator's residual
    // (the fixed ones times 0, and 0 * NaN = 0 * Inf = NaN), whose norm it checks.
    return true;
}

void FeAssembler::recordImplicitEvaluation(const FeState& state, FeWorkspace& ws, double cK,
                                           double cM) {
    FeWorkspace::Evaluation& ev = ws.lastEvaluation;
    const std::size_t nn = state.x.size();
    simd::copy(ev.u.front().data(), state.u.front().data(), 3 * nn);
    simd::copy(ev.x.front().data(), state.x.front().data(), 3 * nn);
    simd::copy(ev.R.front().data(), state.R.front().data(), 9 * nn);
    ev.loads.assignLoads(state);
    ev.cK = cK;
    ev.cM = cM;
    ev.strain = ws.energies.strain;
    ev.forceScale = ws.internalForceScale;
    ev.valid = true;
}

SPINE_FE_HOT void FeAssembler::addMassToTangent(const FeModel& model, const FeState& state,
                                                double cM, FeWorkspace& ws) {
    const FeBlockStructure& bs = model.blocks;
    BlockLdlt& K = ws.blockSolver;
    // The assembled lane groups' steps: eight pivots per vector (two 4-wide halves).
    for (const FeModel::LaneMass& lm : model.laneMasses) {
        double* b = K.laneInput() + lm.step * BlockLdlt::kLaneInputStep;
        for (int h = 0; h < 8; h += 4) {
            const V4 m = cM * load4(lm.mass.data() + h);
            const V4 j = cM * load4(lm.inertia.data() + h);
            for (const int e : {0, 7, 14}) {
                store4(b + 8 * e + h, load4(b + 8 * e + h) + m);
            }
            for (const int e : {21, 28, 35}) {
                store4(b + 8 * e + h, load4(b + 8 * e + h) + j);
            }
        }
    }
    for (int p = 0; p < bs.positions; ++p) {
        if (p < bs.lanePositions && model.massInLanes[static_cast<std::size_t>(p)]) {
            continue;
        }
        const auto n = static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)]);
        const int li = K.laneInputIndex(p);
        if (li >= 0) { // an assembled lane group's pivot: into its input (entry e at 8 e)
            double* b = K.laneInput() + li;
            const double m = cM * model.mass[n];
            b[0] += m;
            b[8 * 7] += m;
            b[8 * 14] += m;
            const double j = model.isotropicInertia[n];
            if (j >= 0) {
                b[8 * 21] += cM * j;
                b[8 * 28] += cM * j;
                b[8 * 35] += cM * j;
            } else {
                const Matrix3d Jw = state.R[n] * model.inertiaBody[n] * state.R[n].transpose();
                for (int c = 0; c < 3; ++c) {
                    for (int r = 0; r < 3; ++r) {
                        b[8 * (6 * (3 + c) + 3 + r)] += cM * Jw(r, c);
                    }
                }
            }
            continue;
        }
        double* b = K.block(p);
        const double m = cM * model.mass[n];
        b[0] += m;
        b[7] += m;
        b[14] += m;
        const double j = model.isotropicInertia[n];
        if (j >= 0) {
            b[21] += cM * j;
            b[28] += cM * j;
            b[35] += cM * j;
        } else {
            const Matrix3d Jw = state.R[n] * model.inertiaBody[n] * state.R[n].transpose();
            add3(b, 3, 3, cM, Jw);
        }
    }
}

void FeAssembler::addMassTimes(const FeModel& model, const FeState& state,
                               const Eigen::VectorXd& in, double cM, Eigen::VectorXd& out) {
    if (cM == 0.0) {
        return;
    }
    for (std::size_t n = 0; n < model.X0.size(); ++n) {
        const auto i = static_cast<Eigen::Index>(6 * n);
        out.segment<3>(i) += cM * model.mass[n] * in.segment<3>(i);
        const double j = model.isotropicInertia[n];
        if (j >= 0) {
            out.segment<3>(i + 3) += (cM * j) * in.segment<3>(i + 3);
        } else {
            const Matrix3d Jw = state.R[n] * model.inertiaBody[n] * state.R[n].transpose();
            out.segment<3>(i + 3) += cM * (Jw * in.segment<3>(i + 3));
        }
    }
}

double FeAssembler::kineticEnergy(const FeModel& model, const FeState& state) {
    double t = 0;
    for (std::size_t n = 0; n < model.X0.size(); ++n) {
        const auto i = static_cast<Eigen::Index>(6 * n);
        const Vector3d v = state.v.segment<3>(i);
        const Vector3d w = state.v.segment<3>(i + 3);
        const Vector3d wb = state.R[n].transpose() * w;
        t += 0.5 * model.mass[n] * v.squaredNorm() + 0.5 * wb.dot(model.inertiaBody[n] * wb);
    }
    return t;
}

void FeAssembler::tangentTimes(const FeModel& model, const FeWorkspace& ws,
                               const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    out.setZero();
    ws.blockSolver.multiply(model.blocks, v, out);
    for (const int d : model.fixedDofs) {
        out(d) = 0;
    }
}

Eigen::MatrixXd FeAssembler::denseTangent(const FeModel& model, const FeWorkspace& ws) {
    const int nf = model.freeDofCount();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nf, nf);
    const FeBlockStructure& bs = model.blocks;
    auto put = [&](int rowNode, int colNode, const BlockLdlt::Matrix6d& B) {
        for (int i = 0; i < 6; ++i) {
            const int fi = model.dofToFree[static_cast<std::size_t>(6 * rowNode + i)];
            for (int j = 0; j < 6; ++j) {
                const int fj = model.dofToFree[static_cast<std::size_t>(6 * colNode + j)];
                if (fi >= 0 && fj >= 0) {
                    K(fi, fj) += B(i, j);
                }
            }
        }
    };
    for (int p = 0; p < bs.positions; ++p) {
        const int n = bs.order[static_cast<std::size_t>(p)];
        put(n, n, ws.blockSolver.assembled(p));
        for (int k = bs.nbrStart[static_cast<std::size_t>(p)];
             k < bs.nbrStart[static_cast<std::size_t>(p) + 1]; ++k) {
            const int a =
                bs.order[static_cast<std::size_t>(bs.nbrPos[static_cast<std::size_t>(k)])];
            const BlockLdlt::Matrix6d B =
                ws.blockSolver.assembled(bs.nbrBlock[static_cast<std::size_t>(k)]);
            put(a, n, B);
            put(n, a, B.transpose());
        }
    }
    return K;
}

void FeAssembler::fillSparseTangent(const FeModel& model, FeWorkspace& ws) {
    double* values = ws.K.valuePtr();
    std::fill(values, values + ws.K.nonZeros(), 0.0);
    const FeBlockStructure& bs = model.blocks;
    // Adds half of entry (i, j) of block B (rows of node r, columns of node c) to the upper
    // triangle: (i, j) and its mirror each contribute 1/2 (the symmetric part).
    auto put = [&](int r, int c, const BlockLdlt::Matrix6d& B, bool mirror) {
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 6; ++j) {
                const int di = 6 * r + i;
                const int dj = 6 * c + j;
                int pos = model.valueIndex(di, dj);
                if (pos < 0) {
                    pos = model.valueIndex(dj, di);
                }
                if (pos >= 0) {
                    values[pos] += (mirror || di == dj ? 1.0 : 0.5) * B(i, j);
                }
            }
        }
    };
    for (int p = 0; p < bs.positions; ++p) {
        const int n = bs.order[static_cast<std::size_t>(p)];
        put(n, n, ws.blockSolver.assembled(p), false);
        for (int k = bs.nbrStart[static_cast<std::size_t>(p)];
             k < bs.nbrStart[static_cast<std::size_t>(p) + 1]; ++k) {
            const int a =
                bs.order[static_cast<std::size_t>(bs.nbrPos[static_cast<std::size_t>(k)])];
            put(a, n, ws.blockSolver.assembled(bs.nbrBlock[static_cast<std::size_t>(k)]), true);
        }
    }
}

} // namespace spine::engine
