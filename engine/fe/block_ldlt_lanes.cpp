// The lane groups of the block LDL^T (FeBlockStructure::LaneGroup): up to eight independent runs
// of pivots (the disc chains of beam nodes, each eliminated from one of its vertebrae, the run's
// anchor) factorised side by side, one run per lane of an 8-wide vector, in structure-of-arrays
// form: every entry of a pivot's 6x6 blocks is one vector holding that entry for the eight
// runs. Each step of a group eliminates the k-th pivot of every run with the same arithmetic as
// the node-by-node kernels of block_ldlt.cpp (L D L^T of the pivot block, V = A L^-T for its two
// neighbours, three Schur updates), with no broadcasts or horizontal sums, and its dependency
// chain runs beside seven others. The assembled node blocks come in through 8x8 transpositions;
// a group assembled in lanes (LaneGroup::assembled) has its pivot and next blocks in
// structure-of-arrays form already (BlockLdlt::laneInput, written by the assembler), and its
// factor overwrites them. What a run passes from one pivot to the next (the Schur update of the
// next pivot block, its coupling with the anchor, the forward substitution's update) stays in
// vectors; the anchor's updates are summed per run and added to the anchor's blocks once, at
// the end of the group, as are the updates of the last pivot's other neighbour.
#include "engine/fe/block_ldlt.h"

#include "engine/fe/fe_model.h"
#include "engine/fe/fe_simd.h"

#include <cstdint>

namespace spine::engine {
namespace {

#if defined(__GNUC__)
typedef double V8 __attribute__((vector_size(64), aligned(8)));
#endif

constexpr int kL = FeBlockStructure::kLanes;
static_assert(kL == 8, "the lane kernels are written for 8-wide vectors");

// Packed lower triangle of a symmetric 6x6 block, column by column (21 entries).
constexpr int lower(int i, int j) {
    return j * (11 - j) / 2 + i;
}
// Packed strict lower triangle of the unit lower factor (15 entries).
constexpr int strict(int i, int j) {
    return j * (9 - j) / 2 + i - 1;
}

// Per step of a group: the factor of the 8 pivots (L, 1/D, V of the next and anchor blocks) and
// the forward substitution's u, in vectors of 8.
constexpr int kOffL = 0;
constexpr int kOffDinv = 15;
constexpr int kOffVn = 21;
constexpr int kOffVa = 57;
constexpr int kOffU = 93;
constexpr int kStepVectors = 99;

// Where the factor of one step is. A group assembled in lanes keeps it in its input, which the
// step has read (L, 1/D and u over the pivot blocks, Vn over the blocks with the next pivots),
// only Va apart: less memory to stream through for the large models.
struct StepFactor {
    V8* L;
    V8* dinv;
    V8* Vn;
    V8* Va;
    V8* u;
};

SPINE_FE_INLINE StepFactor stepFactor(const FeBlockStructure::LaneGroup& g, int k, V8* store,
                                      V8* input) {
    const std::ptrdiff_t step = g.firstStep + k;
    V8* f = store + step * kStepVectors;
    if (g.assembled) {
        V8* in = input + step * (BlockLdlt::kLaneInputStep / kL);
        return {in, in + 15, in + 36, f, in + 21};
    }
    return {f + kOffL, f + kOffDinv, f + kOffVn, f + kOffVa, f + kOffU};
}

SPINE_FE_INLINE V8 gather(const double* const* p, int e) {
    return V8{p[0][e], p[1][e], p[2][e], p[3][e], p[4][e], p[5][e], p[6][e], p[7][e]};
}

typedef long long I8 __attribute__((vector_size(64)));

// The entries e0 .. e0+7 of eight lanes' blocks, each a vector over the lanes: eight loads and
// an 8x8 transposition (24 two-source shuffles).
SPINE_FE_INLINE void loadTransposed(const double* const* p, int e0, V8* __restrict out) {
    V8 r[8];
#pragma GCC unroll 8
    for (int l = 0; l < 8; ++l) {
        r[l] = *reinterpret_cast<const V8*>(p[l] + e0);
    }
    V8 t[8];
#pragma GCC unroll 4
    for (int l = 0; l < 8; l += 2) {
        t[l] = __builtin_shuffle(r[l], r[l + 1], I8{0, 8, 2, 10, 4, 12, 6, 14});
        t[l + 1] = __builtin_shuffle(r[l], r[l + 1], I8{1, 9, 3, 11, 5, 13, 7, 15});
    }
    V8 u[8]; // u[h + m]: lanes 4h .. 4h+3 of entries m and m + 4 (m = 0..3)
#pragma GCC unroll 2
    for (int h = 0; h < 8; h += 4) {
        u[h + 0] = __builtin_shuffle(t[h], t[h + 2], I8{0, 1, 8, 9, 4, 5, 12, 13});
        u[h + 2] = __builtin_shuffle(t[h], t[h + 2], I8{2, 3, 10, 11, 6, 7, 14, 15});
        u[h + 1] = __builtin_shuffle(t[h + 1], t[h + 3], I8{0, 1, 8, 9, 4, 5, 12, 13});
        u[h + 3] = __builtin_shuffle(t[h + 1], t[h + 3], I8{2, 3, 10, 11, 6, 7, 14, 15});
    }
#pragma GCC unroll 4
    for (int m = 0; m < 4; ++m) {
        out[m] = __builtin_shuffle(u[m], u[4 + m], I8{0, 1, 2, 3, 8, 9, 10, 11});
        out[m + 4] = __builtin_shuffle(u[m], u[4 + m], I8{4, 5, 6, 7, 12, 13, 14, 15});
    }
}

// A whole 6x6 block of eight lanes (column-major entries 0..35): tiles 0, 8, 16, 24 and 28
// (the last overlaps, so nothing beyond a block is read).
SPINE_FE_INLINE void loadBlockTransposed(const double* const* p, V8* __restrict out) {
    loadTransposed(p, 0, out);
    loadTransposed(p, 8, out + 8);
    loadTransposed(p, 16, out + 16);
    loadTransposed(p, 28, out + 28);
    loadTransposed(p, 24, out + 24);
}

// Where the lanes of one step read and write.
struct StepPointers {
    const double* diag[kL];
    const double* next[kL];   ///< block (next, pivot)
    const double* anchor[kL]; ///< block (anchor, pivot), or the zero block if it is fill
    const double* x[kL];
    bool anchorTerms = false;   ///< some lane's anchor block has element terms
    bool diagTerms = true;      ///< load the node blocks diag[] (else only the lane input)
    const V8* inDiag = nullptr; ///< an assembled group's input: pivot blocks
    const V8* inNext = nullptr; ///< and blocks with the next pivots (not at a run's end)
};

} // namespace

double* BlockLdlt::laneData() {
    double* p = m_laneStorage.data();
    return p + (64 - reinterpret_cast<std::uintptr_t>(p) % 64) % 64 / sizeof(double);
}
const double* BlockLdlt::laneData() const {
    return const_cast<BlockLdlt*>(this)->laneData();
}

double* BlockLdlt::laneInputData() {
    double* p = m_laneInputStorage.data();
    return p + (64 - reinterpret_cast<std::uintptr_t>(p) % 64) % 64 / sizeof(double);
}
const double* BlockLdlt::laneInputData() const {
    return const_cast<BlockLdlt*>(this)->laneInputData();
}

BlockLdlt::Matrix6d BlockLdlt::assembled(int b) const {
    Matrix6d m = m_blocks[static_cast<std::size_t>(b)];
    const int i = laneInputIndex(b);
    if (i >= 0) {
        const double* in = laneInputData() + i;
        for (int e = 0; e < 36; ++e) {
            m.data()[e] += in[8 * e];
        }
    }
    return m;
}

void BlockLdlt::allocateLanes(const FeBlockStructure& s) {
    int steps = 0;
    bool assembled = false;
    for (const FeBlockStructure::LaneGroup& g : s.laneGroups) {
        steps += g.steps;
        assembled = assembled || g.assembled;
    }
    m_laneStorage.assign(static_cast<std::size_t>(steps * kStepVectors * kL + 8), 0.0);
    m_laneInputStorage.assign(assembled ? static_cast<std::size_t>(steps * kLaneInputStep + 8) : 0,
                              0.0);
    m_laneInputOf.assign(assembled ? static_cast<std::size_t>(s.blockCount) : 0, -1);
    for (const FeBlockStructure::LaneGroup& g : s.laneGroups) {
        if (!g.assembled) {
            continue;
        }
        for (int k = 0; k < g.steps; ++k) {
            const int base = (g.firstStep + k) * kLaneInputStep;
            for (int l = 0; l < g.lanes; ++l) {
                const int p = g.first + k * g.lanes + l;
                m_laneInputOf[static_cast<std::size_t>(p)] = base + l;
                if (k + 1 < g.steps) {
                    m_laneInputOf[static_cast<std::size_t>(
                        s.laneNextBlock[static_cast<std::size_t>(p)])] = base + 36 * kL + l;
                }
            }
        }
    }
    m_identity.fill(0.0);
    for (int i = 0; i < 6; ++i) {
        m_identity[static_cast<std::size_t>(7 * i)] = 1.0;
    }
    m_zeroBlock.fill(0.0);
    m_dummyX.fill(0.0);
}

namespace {

// The pointers of step k of group g (idle lanes: the identity pivot, zero blocks).
SPINE_FE_INLINE void stepPointers(const FeBlockStructure& s, const FeBlockStructure::LaneGroup& g,
                                  int k, const double* blocks, const double* input, const double* x,
                                  const double* identity, const double* zero, const double* dummyX,
                                  StepPointers& out) {
    out.anchorTerms = false;
    out.diagTerms = true;
    out.inDiag = nullptr;
    out.inNext = nullptr;
    if (g.assembled) {
        out.inDiag =
            reinterpret_cast<const V8*>(input + (g.firstStep + k) * BlockLdlt::kLaneInputStep);
        if (k + 1 < g.steps) {
            out.inNext = out.inDiag + 36;
        }
        out.diagTerms = g.lanes < kL; // the idle lanes' identity pivots
    }
    const int p0 = g.first + k * g.lanes;
    const int* next = s.laneNextBlock.data() + p0;
    const int* anchor = s.laneAnchorBlock.data() + p0;
    const int* node = s.order.data() + p0;
#pragma GCC unroll 8
    for (int l = 0; l < kL; ++l) {
        if (l < g.lanes) {
            if (g.assembled && !s.laneDiagTerms[static_cast<std::size_t>(p0 + l)]) {
                out.diag[l] = zero;
            } else {
                out.diag[l] = blocks + 36 * (p0 + l);
                out.diagTerms = true;
            }
            out.next[l] = blocks + 36 * next[l];
            out.anchor[l] = anchor[l] >= 0 ? blocks + 36 * anchor[l] : zero;
            out.anchorTerms = out.anchorTerms || anchor[l] >= 0;
            out.x[l] = x != nullptr ? x + 6 * node[l] : dummyX;
        } else {
            out.diag[l] = identity;
            out.next[l] = zero;
            out.anchor[l] = zero;
            out.x[l] = dummyX;
        }
    }
}

// What a run carries from one pivot to the next.
struct LaneCarry {
    V8 dn[21]; ///< Schur update of the next pivot block (to add; lower triangle)
    V8 f[36];  ///< block (anchor, next), column-major
    V8 sa[21]; ///< summed Schur updates of the anchor block (to add)
    V8 xn[6];  ///< forward substitution: update of x_next (to add)
    V8 xa[6];  ///< summed update of x_anchor (to add)
};

// Forward substitution of one step: u = D^-1 L^-1 (x_p + carried update), the updates of x_next
// (replaces c.xn) and x_anchor (added to c.xa).
SPINE_FE_INLINE void laneForward(const StepFactor& F, const StepPointers& ptr, bool first,
                                 LaneCarry& c) {
    V8 z[6];
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i) {
        z[i] = gather(ptr.x, i);
        if (!first) {
            z[i] += c.xn[i];
        }
    }
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            z[i] -= F.L[strict(i, j)] * z[j];
        }
    }
    V8 u[6];
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        u[j] = z[j] * F.dinv[j];
        F.u[j] = u[j];
    }
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i) {
        V8 n = F.Vn[i] * -u[0];
        V8 a = c.xa[i] - F.Va[i] * u[0];
#pragma GCC unroll 5
        for (int j = 1; j < 6; ++j) {
            n -= F.Vn[6 * j + i] * u[j];
            a -= F.Va[6 * j + i] * u[j];
        }
        c.xn[i] = n;
        c.xa[i] = a;
    }
}

// One step: factor of the eight pivots into F, Schur updates into the carry. False if a pivot
// is zero or not finite.
// (The factor may overwrite the step's input, read first: no restrict on its pointers.)
SPINE_FE_INLINE bool laneStep(const StepPointers& ptr, bool first, LaneCarry& c,
                              const StepFactor& F) {
    // L D L^T of the pivot block, right-looking on its lower triangle (21 vectors, which stay
    // in registers). Its entries come from the transposed tiles 0, 8, 16 and 28 of the blocks.
    V8 a[21];
    if (!ptr.diagTerms) {
#pragma GCC unroll 21
        for (int e = 0; e < 21; ++e) {
            a[e] = V8{};
        }
    } else {
        V8 t[8];
        loadTransposed(ptr.diag, 0, t);
#pragma GCC unroll 6
        for (int i = 0; i < 6; ++i) {
            a[lower(i, 0)] = t[i];
        }
        a[lower(1, 1)] = t[7];
        loadTransposed(ptr.diag, 8, t);
#pragma GCC unroll 4
        for (int i = 2; i < 6; ++i) {
            a[lower(i, 1)] = t[i - 2];
        }
        a[lower(2, 2)] = t[6];
        a[lower(3, 2)] = t[7];
        loadTransposed(ptr.diag, 16, t);
        a[lower(4, 2)] = t[0];
        a[lower(5, 2)] = t[1];
        a[lower(3, 3)] = t[5];
        a[lower(4, 3)] = t[6];
        a[lower(5, 3)] = t[7];
        loadTransposed(ptr.diag, 28, t);
        a[lower(4, 4)] = t[0];
        a[lower(5, 4)] = t[1];
        a[lower(5, 5)] = t[7];
    }
    if (ptr.inDiag != nullptr) {
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
            for (int i = j; i < 6; ++i) {
                a[lower(i, j)] += ptr.inDiag[6 * j + i];
            }
        }
    }
    if (!first) {
#pragma GCC unroll 21
        for (int e = 0; e < 21; ++e) {
            a[e] += c.dn[e];
        }
    }
    V8 dinv[6];
    V8 check = V8{};
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        const V8 d = a[lower(j, j)];
        dinv[j] = 1.0 / d;
        check += dinv[j] * 0.0 + d * 0.0;
        F.dinv[j] = dinv[j];
        V8 l[6];
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            l[i] = a[lower(i, j)] * dinv[j];
            F.L[strict(i, j)] = l[i];
        }
        // Trailing update with the unscaled column: a(i, q) -= L(i, j) D_j L(q, j).
#pragma GCC unroll 6
        for (int q = j + 1; q < 6; ++q) {
#pragma GCC unroll 6
            for (int i = q; i < 6; ++i) {
                a[lower(i, q)] -= l[i] * a[lower(q, j)];
            }
        }
    }
    const V8* Lf = F.L;
    // V = A L^-T for the next and the anchor blocks (column j: A(:, j) - sum_m<j L(j, m) V(:, m)).
    V8* Vn = F.Vn;
    V8* Va = F.Va;
    if (ptr.inNext != nullptr) {
        if (ptr.inNext != Vn) {
#pragma GCC unroll 36
            for (int e = 0; e < 36; ++e) {
                Vn[e] = ptr.inNext[e];
            }
        }
    } else {
        loadBlockTransposed(ptr.next, Vn);
    }
    if (ptr.anchorTerms) {
        loadBlockTransposed(ptr.anchor, Va);
        if (!first) {
#pragma GCC unroll 36
            for (int e = 0; e < 36; ++e) {
                Va[e] += c.f[e];
            }
        }
    } else {
#pragma GCC unroll 36
        for (int e = 0; e < 36; ++e) {
            Va[e] = first ? V8{} : c.f[e];
        }
    }
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
        for (int i = 0; i < 6; ++i) {
            V8 n = Vn[6 * j + i];
            V8 an = Va[6 * j + i];
#pragma GCC unroll 6
            for (int m = 0; m < j; ++m) {
                n -= Lf[strict(j, m)] * Vn[6 * m + i];
                an -= Lf[strict(j, m)] * Va[6 * m + i];
            }
            Vn[6 * j + i] = n;
            Va[6 * j + i] = an;
        }
    }
    // Schur updates: next block -= Vn D^-1 Vn^T (lower), (anchor, next) -= Va D^-1 Vn^T,
    // anchor block -= Va D^-1 Va^T (lower, summed over the run).
#pragma GCC unroll 6
    for (int col = 0; col < 6; ++col) {
        V8 tn[6];
        V8 ta[6];
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            tn[j] = Vn[6 * j + col] * dinv[j];
            ta[j] = Va[6 * j + col] * dinv[j];
        }
#pragma GCC unroll 6
        for (int i = 0; i < 6; ++i) {
            V8 fa = Va[i] * -tn[0];
#pragma GCC unroll 5
            for (int j = 1; j < 6; ++j) {
                fa -= Va[6 * j + i] * tn[j];
            }
            c.f[6 * col + i] = fa;
        }
#pragma GCC unroll 6
        for (int i = col; i < 6; ++i) {
            V8 dn = Vn[i] * -tn[0];
            V8 sa = Va[i] * ta[0];
#pragma GCC unroll 5
            for (int j = 1; j < 6; ++j) {
                dn -= Vn[6 * j + i] * tn[j];
                sa += Va[6 * j + i] * ta[j];
            }
            c.dn[lower(i, col)] = dn;
            c.sa[lower(i, col)] = first ? -sa : c.sa[lower(i, col)] - sa;
        }
    }
    bool ok = true;
#pragma GCC unroll 8
    for (int l = 0; l < kL; ++l) {
        ok = ok && check[l] == 0.0;
    }
    return ok;
}

// The last pivot of each run: its neighbours (the next, the anchor) and the update targets.
struct LastPivot {
    int qn = 0, qa = 0, slot = 0, offBlock = 0;
};
SPINE_FE_INLINE LastPivot lastPivot(const FeBlockStructure& s, const FeBlockStructure::LaneGroup& g,
                                    int l) {
    const int p = g.first + (g.steps - 1) * g.lanes + l;
    const int s0 = s.nbrStart[static_cast<std::size_t>(p)];
    LastPivot r;
    r.slot = s.laneAnchorSlot[static_cast<std::size_t>(p)];
    r.qn = s.nbrPos[static_cast<std::size_t>(s0 + 1 - r.slot)];
    r.qa = s.nbrPos[static_cast<std::size_t>(s0 + r.slot)];
    // The updates' targets: diagonal q0, block (q1, q0), diagonal q1 (q0 < q1).
    r.offBlock = s.upd[static_cast<std::size_t>(s.updStart[static_cast<std::size_t>(p)] + 5)];
    return r;
}

// Adds the Schur updates carried out of a group's last step to the blocks of each run's anchor
// and last neighbour.
SPINE_FE_INLINE void laneFlushBlocks(const FeBlockStructure& s,
                                     const FeBlockStructure::LaneGroup& g, double* blocks,
                                     const LaneCarry& c) {
    for (int l = 0; l < g.lanes; ++l) {
        const LastPivot q = lastPivot(s, g, l);
        double* __restrict Dn = blocks + 36 * q.qn;
        double* __restrict Da = blocks + 36 * q.qa;
        double* __restrict B = blocks + 36 * q.offBlock;
        for (int j = 0; j < 6; ++j) {
            for (int i = j; i < 6; ++i) {
                Dn[6 * j + i] += c.dn[lower(i, j)][l];
                Da[6 * j + i] += c.sa[lower(i, j)][l];
            }
        }
        // c.f: rows anchor, columns next; block (q1, q0) has the rows of q1.
        if (q.slot == 1) {
            for (int e = 0; e < 36; ++e) {
                B[e] += c.f[e][l];
            }
        } else {
            for (int j = 0; j < 6; ++j) {
                for (int i = 0; i < 6; ++i) {
                    B[6 * i + j] += c.f[6 * j + i][l];
                }
            }
        }
    }
}

// The same for the forward substitution's updates of x.
SPINE_FE_INLINE void laneFlushX(const FeBlockStructure& s, const FeBlockStructure::LaneGroup& g,
                                const LaneCarry& c, double* x) {
    for (int l = 0; l < g.lanes; ++l) {
        const LastPivot q = lastPivot(s, g, l);
        double* xn = x + 6 * s.order[static_cast<std::size_t>(q.qn)];
        double* xa = x + 6 * s.order[static_cast<std::size_t>(q.qa)];
        for (int i = 0; i < 6; ++i) {
            xn[i] += c.xn[i][l];
            xa[i] += c.xa[i][l];
        }
    }
}

} // namespace

SPINE_FE_HOT
bool BlockLdlt::factorizeLanes(const FeBlockStructure& s, double* x) {
    V8* store = reinterpret_cast<V8*>(laneData());
    const double* blocks = m_blocks.front().data();
    double* input = laneInputData();
    LaneCarry c;
    StepPointers ptr;
    for (const FeBlockStructure::LaneGroup& g : s.laneGroups) {
        for (int k = 0; k < g.steps; ++k) {
            stepPointers(s, g, k, blocks, input, x, m_identity.data(), m_zeroBlock.data(),
                         m_dummyX.data(), ptr);
            const StepFactor F = stepFactor(g, k, store, reinterpret_cast<V8*>(input));
            if (!laneStep(ptr, k == 0, c, F)) {
                return false;
            }
            if (x != nullptr) {
                if (k == 0) {
                    for (V8& v : c.xa) {
                        v = V8{};
                    }
                }
                laneForward(F, ptr, k == 0, c);
            }
        }
        laneFlushBlocks(s, g, m_blocks.front().data(), c);
        if (x != nullptr) {
            laneFlushX(s, g, c, x);
        }
    }
    return true;
}

SPINE_FE_HOT
void BlockLdlt::forwardLanes(const FeBlockStructure& s, double* x) const {
    // (u goes to the factor's storage: mutable, as the factor of a const solver is.)
    V8* store = const_cast<V8*>(reinterpret_cast<const V8*>(laneData()));
    V8* input = const_cast<V8*>(reinterpret_cast<const V8*>(laneInputData()));
    const double* blocks = m_blocks.front().data();
    LaneCarry c;
    StepPointers ptr;
    for (const FeBlockStructure::LaneGroup& g : s.laneGroups) {
        for (int k = 0; k < g.steps; ++k) {
            stepPointers(s, g, k, blocks, reinterpret_cast<const double*>(input), x,
                         m_identity.data(), m_zeroBlock.data(), m_dummyX.data(), ptr);
            if (k == 0) {
                for (V8& v : c.xa) {
                    v = V8{};
                }
            }
            laneForward(stepFactor(g, k, store, input), ptr, k == 0, c);
        }
        laneFlushX(s, g, c, x);
    }
}

SPINE_FE_HOT
void BlockLdlt::backwardLanes(const FeBlockStructure& s, double* x) const {
    V8* store = const_cast<V8*>(reinterpret_cast<const V8*>(laneData()));
    V8* input = const_cast<V8*>(reinterpret_cast<const V8*>(laneInputData()));
    for (const FeBlockStructure::LaneGroup& g : s.laneGroups) {
        // The anchors' and the last pivots' other neighbours' x (solved already).
        const double* xa[kL];
        const double* xn[kL];
        for (int l = 0; l < kL; ++l) {
            if (l >= g.lanes) {
                xa[l] = m_dummyX.data();
                xn[l] = m_dummyX.data();
                continue;
            }
            const int p = g.first + (g.steps - 1) * g.lanes + l;
            const int s0 = s.nbrStart[static_cast<std::size_t>(p)];
            const int slot = s.laneAnchorSlot[static_cast<std::size_t>(p)];
            xn[l] = x + 6 * s.order[static_cast<std::size_t>(
                                s.nbrPos[static_cast<std::size_t>(s0 + 1 - slot)])];
            xa[l] = x + 6 * s.order[static_cast<std::size_t>(
                                s.nbrPos[static_cast<std::size_t>(s0 + slot)])];
        }
        V8 anchor[6];
        V8 next[6];
#pragma GCC unroll 6
        for (int i = 0; i < 6; ++i) {
            anchor[i] = gather(xa, i);
            next[i] = gather(xn, i);
        }
        for (int k = g.steps; k-- > 0;) {
            const StepFactor S = stepFactor(g, k, store, input);
            // x_p = L^-T (u - D^-1 (Vn^T x_next + Va^T x_anchor)).
            V8 y[6];
#pragma GCC unroll 6
            for (int j = 0; j < 6; ++j) {
                V8 t = S.Vn[6 * j] * next[0] + S.Va[6 * j] * anchor[0];
#pragma GCC unroll 5
                for (int i = 1; i < 6; ++i) {
                    t += S.Vn[6 * j + i] * next[i] + S.Va[6 * j + i] * anchor[i];
                }
                y[j] = S.u[j] - S.dinv[j] * t;
            }
#pragma GCC unroll 6
            for (int j = 5; j >= 0; --j) {
#pragma GCC unroll 5
                for (int i = j + 1; i < 6; ++i) {
                    y[j] -= S.L[strict(i, j)] * y[i];
                }
            }
            for (int l = 0; l < g.lanes; ++l) {
                double* xp = x + 6 * s.order[static_cast<std::size_t>(g.first + k * g.lanes + l)];
                for (int i = 0; i < 6; ++i) {
                    xp[i] = y[i][l];
                }
            }
#pragma GCC unroll 6
            for (int i = 0; i < 6; ++i) {
                next[i] = y[i];
            }
        }
    }
}

} // namespace spine::engine
